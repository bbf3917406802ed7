#include "vtkFXSphereCaster.h"

#include "vtkActor.h"  // its mapper
#include "vtkMapper.h" // ... which may be a caster

//------------------------------------------------------------------------------
vtkFXSphereCaster::~vtkFXSphereCaster() = default;

//------------------------------------------------------------------------------
vtkFXSphereCaster* vtkFXSphereCaster::Of(vtkActor* actor)
{
  return actor ? dynamic_cast<vtkFXSphereCaster*>(actor->GetMapper()) : nullptr;
}
