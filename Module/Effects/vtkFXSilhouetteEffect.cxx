#include "vtkFXSilhouetteEffect.h"

#include "vtkFXSilhouetteFunctions.h" // GLSL: vtkfxSilhouetteOpacity
#include "vtkObjectFactory.h"         // for vtkStandardNewMacro

vtkStandardNewMacro(vtkFXSilhouetteEffect);

namespace
{
enum Uniform
{
  ExponentUniform
};
}

//------------------------------------------------------------------------------
vtkFXSilhouetteEffect::vtkFXSilhouetteEffect()
{
  this->Uniforms.SetSuffixes({ "exponent" });
}

vtkFXSilhouetteEffect::~vtkFXSilhouetteEffect() = default;

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::SetExponent(double p)
{
  p = p < 0.0 ? 0.0 : (p > 10000.0 ? 10000.0 : p);
  if (p != this->Exponent)
  {
    const bool linear = this->Exponent == 1.0;
    this->Exponent = p;
    if (linear != (p == 1.0) && this->Mode == Fragment)
    {
      this->CodeModified(); // p = 1 has its own code (no pow)
    }
    else
    {
      this->Modified();
    }
  }
}

//------------------------------------------------------------------------------
const char* vtkFXSilhouetteEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : "fragment";
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  code.RequireNormal = true;
  code.RequireView = true;
  code.AddFunction("vtkfxSilhouetteOpacity", vtkFXSilhouetteFunctions);
  code.FragmentDeclarations += "uniform float " + p + "exponent;\n";
  // |V.N| where both are known; 1 (alpha unchanged) where the normal is not.
  const std::string vDotN = "(vtkfxHasN && vtkfxHasV ? dot(vtkfxV, vtkfxN) : 1.0)";
  if (this->Mode == Vertex && context.PointNormals)
  {
    code.RequireVertexValues = true;
    code.VertexDeclarations +=
      "uniform float " + p + "exponent;\n" + "uniform float opacityUniform;\n";
    code.AddVarying("float", p + "alpha");
    code.VertexImpl += "  " + p + "alphaVSOutput = vtkfxSilhouetteOpacity(opacityUniform, " +
      vDotN + ", " + p + "exponent);\n";
    code.FragmentPreLight += "  opacity = " + p + "alphaVSOutput; // silhouette, per vertex\n";
    return;
  }
  // Per fragment only the angle matters: one inverse square root for both vectors.
  // p = 1 (the default) without pow: llvmpipe evaluates both sides of a
  // choice made by a uniform, so the shader for p = 1 has its own call
  const std::string exponent = this->Exponent == 1.0 ? "" : ", " + p + "exponent";
  code.FragmentPreLight += "  {\n    float c = vtkfxAbsCosine(vtkfxVRaw, vtkfxNRaw);\n"
                           "    opacity = vtkfxSilhouetteOpacity(opacity, c < 0.0 ? 1.0 : c" +
    exponent + ");\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(ExponentUniform, this->Exponent);
}

//------------------------------------------------------------------------------
bool vtkFXSilhouetteEffect::IsIdle(vtkActor*)
{
  return this->Exponent == 0.0; // |V.N|^0 = 1: alpha' = min(1, alpha) = alpha
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
}
