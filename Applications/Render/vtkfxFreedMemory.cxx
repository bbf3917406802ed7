#include "vtkfxFreedMemory.h"

#include <climits>  // INT_MAX
#include <malloc.h> // mallopt (glibc)

namespace vtkfx
{
bool KeepFreedMemory(std::size_t trim)
{
  const int bytes = trim > static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<int>(trim);
  return mallopt(M_MMAP_THRESHOLD, 32 << 20) != 0 && mallopt(M_TRIM_THRESHOLD, bytes) != 0;
}
}
