#include "vtkFXTranslucentSurfaceEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                         // its property
#include "vtkFXLightModel.h"                  // every light
#include "vtkFXTranslucentSurfaceFunctions.h" // GLSL: vtkfxAddTranslucency
#include "vtkObjectFactory.h"                 // for vtkStandardNewMacro
#include "vtkProperty.h"                      // lighting

vtkStandardNewMacro(vtkFXTranslucentSurfaceEffect);

namespace
{
enum Uniform
{
  DiffuseUniform,
  ForwardUniform,
  SharpnessUniform
};
}

//------------------------------------------------------------------------------
vtkFXTranslucentSurfaceEffect::vtkFXTranslucentSurfaceEffect()
{
  this->Uniforms.SetSuffixes({ "diffuseTranslucent", "forwardTranslucent", "sharpness" });
}

vtkFXTranslucentSurfaceEffect::~vtkFXTranslucentSurfaceEffect() = default;

//------------------------------------------------------------------------------
void vtkFXTranslucentSurfaceEffect::SetDiffuseTranslucentColor(double r, double g, double b)
{
  this->SetColorParameter("DiffuseTranslucentColor", this->DiffuseTranslucentColor, r, g, b);
}

void vtkFXTranslucentSurfaceEffect::SetForwardTranslucentColor(double r, double g, double b)
{
  this->SetColorParameter("ForwardTranslucentColor", this->ForwardTranslucentColor, r, g, b);
}

//------------------------------------------------------------------------------
void vtkFXTranslucentSurfaceEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  if (!vtkFXLightModel::IsLit(context))
  {
    return; // no light to transmit
  }
  const std::string& p = context.Prefix;
  code.RequireSeenNormal = true;
  code.AddFunction("vtkfxAddTranslucency", vtkFXTranslucentSurfaceFunctions);
  code.FragmentDeclarations += "uniform vec3 " + p + "diffuseTranslucent;\nuniform vec3 " + p +
    "forwardTranslucent;\nuniform float " + p + "sharpness;\n";
  code.FragmentPostLight += "  { // translucent surface: the light from behind\n"
                            "    vec3 dt = vec3(0.0), ft = vec3(0.0);\n" +
    vtkFXLightModel::ForEachLight(context, code, "vtkfxNSeen", context.PositionVC,
      "    vtkfxAddTranslucency(vtkfxNSeen, vtkfxV, L, a, C, " + p + "sharpness, dt, ft);\n") +
    "    gl_FragData[0].rgb += dt * " + p + "diffuseTranslucent + ft * " + p +
    "forwardTranslucent;\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXTranslucentSurfaceEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set3(DiffuseUniform, this->DiffuseTranslucentColor);
  this->Uniforms.Set3(ForwardUniform, this->ForwardTranslucentColor);
  this->Uniforms.Set(SharpnessUniform, this->Sharpness);
}

//------------------------------------------------------------------------------
std::string vtkFXTranslucentSurfaceEffect::GetIdleReason(vtkActor* actor)
{
  return this->IsIdle(actor)
    ? "the actor's lighting is off (vtkProperty::LightingOff), and translucent-surface "
      "shapes VTK's lighting"
    : "";
}

//------------------------------------------------------------------------------
bool vtkFXTranslucentSurfaceEffect::IsIdle(vtkActor* actor)
{
  return actor && !actor->GetProperty()->GetLighting();
}

//------------------------------------------------------------------------------
void vtkFXTranslucentSurfaceEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DiffuseTranslucentColor: " << this->DiffuseTranslucentColor[0] << ", "
     << this->DiffuseTranslucentColor[1] << ", " << this->DiffuseTranslucentColor[2] << "\n";
  os << indent << "ForwardTranslucentColor: " << this->ForwardTranslucentColor[0] << ", "
     << this->ForwardTranslucentColor[1] << ", " << this->ForwardTranslucentColor[2] << "\n";
  os << indent << "Sharpness: " << this->Sharpness << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeTranslucentSurface(const NamedParameters& p, vtkProperty*)
{
  auto translucent = vtkSmartPointer<vtkFXTranslucentSurfaceEffect>::New();
  translucent->SetDiffuseTranslucentColor(
    VectorOf(p, "diffuse", translucent->GetDiffuseTranslucentColor()).data());
  translucent->SetForwardTranslucentColor(
    VectorOf(p, "forward", translucent->GetForwardTranslucentColor()).data());
  translucent->SetSharpness(NumberOf(p, "sharpness", translucent->GetSharpness()));
  return translucent;
}
}

Description TranslucentSurfaceDescription()
{
  return { "translucent-surface",
    "translucent surfaces (book chapter 33): thin surfaces show the light from behind, "
    "diffusely and forward-scattered",
    { Color("diffuse", "1,1,1", "the diffusely transmitted light's colour R,G,B"),
      Color("forward", "1,1,1", "the forward-scattered light's colour R,G,B"),
      Number("sharpness", "10", "the forward scattering's exponent", 0.0, 1e4, 100) },
    MakeTranslucentSurface };
}
}
