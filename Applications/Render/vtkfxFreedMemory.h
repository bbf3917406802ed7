// vtkfx's programs (vtkfx-render, vtkfx-viewer, vtkfx-bench): keep the memory
// llvmpipe frees at the end of each frame instead of giving it back to the
// kernel.
//
// llvmpipe (Mesa's software rasterizer) allocates its per-frame scene data
// with malloc and frees it after the frame. glibc's defaults return the freed
// top of the heap to the kernel once it exceeds 128 KiB (M_TRIM_THRESHOLD),
// and the next frame faults the same pages back in, zeroed. A frame that
// allocates more (a shader with more outputs a vertex, such as the
// silhouette's N and V) pays more: the unlit silhouette at 19.6k triangles
// drew at 1.28-1.31x plain VTK with the defaults and 1.09x with the freed
// memory kept, in one renderer or two, whatever the arrangement
// (Documentation/benchmarks.md). Applications linking vtkfx get the same with
// MALLOC_TRIM_THRESHOLD_=67108864 in their environment (glibc's tunable).
#ifndef vtkfxFreedMemory_h
#define vtkfxFreedMemory_h

#include <cstddef> // size_t

namespace vtkfx
{
/**
 * Sets glibc's trim threshold to `trim` bytes and its mmap threshold to 32
 * MiB (allocations up to that come from the heap, which keeps what is freed
 * up to the trim threshold). The programs' default, 64 MiB, bounds the memory
 * kept. False where the C library refused (then nothing changes).
 */
bool KeepFreedMemory(std::size_t trim = std::size_t(64) << 20);
}

#endif
