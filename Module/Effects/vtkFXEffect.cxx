#include "vtkFXEffect.h"

#include <cmath> // std::isfinite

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
std::string vtkFXEffect::GetLightFactorFunction(const std::string&) const
{
  const char* visibility = this->GetLightVisibilityFunction();
  return visibility ? visibility : std::string();
}

//------------------------------------------------------------------------------
std::string vtkFXEffect::PrepareActor(vtkActor*)
{
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFXEffect::GetIdleReason(vtkActor*)
{
  return std::string();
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

//------------------------------------------------------------------------------
vtkFXEffect::Choice vtkFXEffect::ChooseVariant(
  vtkActor*, const vtkFXShaderCode::DrawScale&, double, int)
{
  return Choice{ 0, "exact", "the effect has one method", 0.0 };
}

//------------------------------------------------------------------------------
vtkFXEffect::Choice vtkFXEffect::ChoosePerVertex(bool vertexAsked, double bound, double tolerance,
  const vtkFXShaderCode::DrawScale& scale, int now, double finest, const char* exact,
  const char* within, const char* unknown, const char* over)
{
  if (vertexAsked)
  {
    return Choice{ 1, "vertex", "mode=vertex", bound };
  }
  if (scale.TrianglesPerPixel >= (now ? 1.25 * finest : finest))
  {
    return Choice{ 0, exact, "too fine: per vertex would be more work", 0.0 };
  }
  if (bound <= tolerance)
  {
    return Choice{ 1, "vertex", within, bound };
  }
  return Choice{ 0, exact,
    tolerance <= 0.0 ? "tolerance 0: the exact method" : (bound == HUGE_VAL ? unknown : over),
    0.0 };
}

//------------------------------------------------------------------------------
bool vtkFXEffect::SetColorParameter(
  const char* parameter, double colour[3], double r, double g, double b)
{
  for (double c : { r, g, b })
  {
    if (!(c >= 0.0) || !std::isfinite(c))
    {
      vtkErrorMacro(<< this->GetEffectName() << ": " << parameter << " (" << r << ", " << g << ", "
                    << b << ") needs finite components >= 0; kept (" << colour[0] << ", "
                    << colour[1] << ", " << colour[2] << ")");
      return false;
    }
  }
  if (colour[0] != r || colour[1] != g || colour[2] != b)
  {
    colour[0] = r;
    colour[1] = g;
    colour[2] = b;
    this->Modified(); // a uniform
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffect::BeginMeasurement(vtkActor*) {}

void vtkFXEffect::SetMeasurement(vtkActor*, vtkTextureObject*) {}

std::string vtkFXEffect::GetCutFractionCode(const std::string&) const
{
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkFXEffect::SetImageParameter(const char*, vtkImageData*)
{
  return false;
}
