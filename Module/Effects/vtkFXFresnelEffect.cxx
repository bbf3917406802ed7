#include "vtkFXFresnelEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"              // its property
#include "vtkFXFresnelFunctions.h" // GLSL: vtkfxFresnelSchlick, vtkfxFresnelExact
#include "vtkFXLightModel.h"       // the lights, each highlight weighted
#include "vtkObjectFactory.h"      // for vtkStandardNewMacro
#include "vtkProperty.h"           // lighting and specular

vtkStandardNewMacro(vtkFXFresnelEffect);

namespace
{
enum Uniform
{
  IndexUniform
};
}

//------------------------------------------------------------------------------
vtkFXFresnelEffect::vtkFXFresnelEffect()
{
  this->Uniforms.SetSuffixes({ "index" });
}

vtkFXFresnelEffect::~vtkFXFresnelEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXFresnelEffect::GetModeAsString(int mode)
{
  return mode == Exact ? "exact" : "schlick";
}

//------------------------------------------------------------------------------
void vtkFXFresnelEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = vtkFXLightModel::IsLit(context);
  if (!lit && !this->AffectsOpacity)
  {
    return; // nothing to weight
  }
  code.RequireSeenNormal = true;
  code.AddFunction("vtkfxFresnel", vtkFXFresnelFunctions);
  code.FragmentDeclarations += "uniform float " + p + "index;\n";
  const std::string F =
    std::string(this->Mode == Exact ? "vtkfxFresnelExact(" : "vtkfxFresnelSchlick(");
  const std::string body = p + "bodyOpacity";
  if (this->AffectsOpacity)
  {
    // reflected light is not transmitted: the opacity grows with F(N.V)
    code.FragmentPreLight += "  float " + body +
      " = opacity;\n  opacity = 1.0 - (1.0 - opacity) * (1.0 - " + F + "dot(vtkfxNSeen, vtkfxV), " +
      p + "index)); // fresnel\n";
  }
  // With the opacity mode the colour is written so that blending (which
  // multiplies it by the new opacity) leaves the body's colour attenuated by
  // the body's own opacity and the highlight not at all: the book's "neither
  // the diffuse nor the specular reflection multiplied with the total opacity".
  const std::string unblend =
    "opacity > 0.0 ? (" + body + " * body + highlight) / opacity : vec3(0.0)";
  if (!lit)
  {
    code.FragmentPostLight += "  {\n    vec3 body = gl_FragData[0].rgb, highlight = vec3(0.0);\n"
                              "    gl_FragData[0].rgb = " +
      unblend + "; // fresnel, unlit\n  }\n";
    return;
  }
  code.FragmentPostLight += "  { // fresnel: each light's highlight times F(V.H)\n"
                            "    vec3 d = vec3(0.0), s = vec3(0.0);\n" +
    vtkFXLightModel::AddLightTerms(context, code, "vtkfxNSeen", "vtkfxV", context.PositionVC,
      "specularPower", "d", "s", F + "dot(vtkfxV, H), " + p + "index)") +
    "    vec3 body = ambientColor + d * diffuseColor, highlight = s * specularColor;\n" +
    "    gl_FragData[0].rgb = " + (this->AffectsOpacity ? unblend : "body + highlight") +
    ";\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXFresnelEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(IndexUniform, this->RefractiveIndex);
}

//------------------------------------------------------------------------------
std::string vtkFXFresnelEffect::GetIdleReason(vtkActor* actor)
{
  if (!actor || !this->IsIdle(actor))
  {
    return std::string();
  }
  return actor->GetProperty()->GetLighting()
    ? "the actor's specular coefficient is 0 (vtkProperty::SetSpecular): fresnel weights "
      "highlights it has none of"
    : "the actor's lighting is off (vtkProperty::LightingOff), and fresnel weights VTK's "
      "specular highlights";
}

//------------------------------------------------------------------------------
bool vtkFXFresnelEffect::IsIdle(vtkActor* actor)
{
  if (this->AffectsOpacity || !actor)
  {
    return false;
  }
  vtkProperty* property = actor->GetProperty();
  return !property->GetLighting() || property->GetSpecular() == 0.0;
}

//------------------------------------------------------------------------------
void vtkFXFresnelEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "RefractiveIndex: " << this->RefractiveIndex << "\n";
  os << indent << "AffectsOpacity: " << (this->AffectsOpacity ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeFresnel(const NamedParameters& p, vtkProperty*)
{
  auto fresnel = vtkSmartPointer<vtkFXFresnelEffect>::New();
  fresnel->SetMode(
    ChoiceOf(p, "mode", vtkFXFresnelEffect::GetModeAsString(fresnel->GetMode())) == "exact"
      ? vtkFXFresnelEffect::Exact
      : vtkFXFresnelEffect::Schlick);
  fresnel->SetRefractiveIndex(NumberOf(p, "index", fresnel->GetRefractiveIndex()));
  fresnel->SetAffectsOpacity(NumberOf(p, "opacity", fresnel->GetAffectsOpacity()) != 0);
  return fresnel;
}
}

Description FresnelDescription()
{
  return { "fresnel",
    "specular highlights at silhouettes (book chapter 31): each light's highlight times the "
    "Fresnel reflectance F(V.H) of a dielectric",
    { Choice("mode", "schlick", "Schlick's approximation (the book) or the Fresnel equations",
        { "schlick", "exact" }),
      Number("index", "1.5", "the refractive index n (1: no interface)", 1.0, 100.0, 3),
      Flag("opacity", "0", "the opacity grows with F(N.V): 1 - (1 - opacity)(1 - F)") },
    MakeFresnel };
}
}
