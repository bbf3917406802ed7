#include "vtkFXEffect.h"

//------------------------------------------------------------------------------
vtkFXEffect::vtkFXEffect()
{
  this->CodeTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXEffect::~vtkFXEffect() = default;

//------------------------------------------------------------------------------
void vtkFXEffect::CodeModified()
{
  this->CodeTime.Modified();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Enabled: " << (this->Enabled ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
bool vtkFXEffect::GetDrawsTriangleCopy(vtkActor*, vtkPolyData*)
{
  return false;
}

//------------------------------------------------------------------------------
void vtkFXEffect::SetRendererUniforms(
  vtkShaderProgram*, const std::string&, vtkActor*, vtkRenderer*)
{
}

//------------------------------------------------------------------------------
bool vtkFXEffect::IsIdle(vtkActor*)
{
  return false;
}

//------------------------------------------------------------------------------
bool vtkFXEffect::HidesActor(vtkActor*)
{
  return false;
}
