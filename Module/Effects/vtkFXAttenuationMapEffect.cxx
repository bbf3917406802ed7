#include "vtkFXAttenuationMapEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkFXImageReader.h" // map=FILE
#include "vtkImageData.h"     // the map
#include "vtkLight.h"         // the light's position
#include "vtkMatrix4x4.h"     // into view coordinates
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the wrap modes

vtkStandardNewMacro(vtkFXAttenuationMapEffect);

namespace
{
enum Uniform
{
  PositionUniform = 2, // after vtkFXLightTextureEffect's
  RangeUniform
};
}

//------------------------------------------------------------------------------
vtkFXAttenuationMapEffect::vtkFXAttenuationMapEffect()
{
  this->Uniforms.SetSuffixes({ "light", "map", "position", "range" });
  this->Filter = Linear; // a table, read as it is
}

vtkFXAttenuationMapEffect::~vtkFXAttenuationMapEffect() = default;

//------------------------------------------------------------------------------
std::string vtkFXAttenuationMapEffect::RefuseLight(vtkLight* light) const
{
  if (!light->GetPositional())
  {
    return "its light is directional (or the headlight), which has no distance: an attenuation "
           "map needs a positional light";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFXAttenuationMapEffect::FactorCode(
  const std::string& p, std::string& declarations) const
{
  declarations += "uniform vec3 " + p + "position;\nuniform float " + p + "range;\n";
  // the book's lookup over distance (its column d / Range, clamped at both ends: the
  // coordinate too, since a huge one (a tiny Range) overflows the texel arithmetic)
  return "  float d = length(P - " + p +
    "position);\n  vec4 t = " + this->Lookup(p, "vec2(clamp(d / " + p + "range, 0.0, 1.0), 0.5)") +
    ";\n  vec3 f = t.rgb * t.a;\n";
}

//------------------------------------------------------------------------------
bool vtkFXAttenuationMapEffect::SetLightUniforms(
  vtkActor* actor, vtkRenderer* renderer, vtkLight* light, vtkMatrix4x4* viewFromWorld)
{
  double p[4] = { 0.0, 0.0, 0.0, 1.0 }, q[4];
  light->GetTransformedPosition(p);
  viewFromWorld->MultiplyPoint(p, q);
  this->Uniforms.Set3(PositionUniform, q);
  this->Uniforms.Set(RangeUniform, this->Range);
  return this->BindImage(
    actor, renderer, vtkTextureObject::ClampToEdge, vtkTextureObject::ClampToEdge, MapUniform);
}

//------------------------------------------------------------------------------
void vtkFXAttenuationMapEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Range: " << this->Range << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeAttenuationMap(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXAttenuationMapEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect attenuation-map:map"));
  }
  effect->SetLightIndex(static_cast<int>(NumberOf(p, "light", effect->GetLightIndex())));
  effect->SetRange(NumberOf(p, "range", effect->GetRange()));
  effect->SetFilter(ChoiceOf(p, "filter",
                      vtkFXAttenuationMapEffect::GetFilterAsString(effect->GetFilter())) == "mipmap"
      ? vtkFXAttenuationMapEffect::Mipmap
      : vtkFXAttenuationMapEffect::Linear);
  return effect;
}
}

Description AttenuationMapDescription()
{
  return { "attenuation-map",
    "light attenuation from a lookup image (book chapter 24): a positional light's colour "
    "times the map at its distance over the range",
    { File("map", "none",
        "the lookup image (PNG, JPEG, EXR, TIFF), read along its middle row: the light at its "
        "left edge, the range at its right"),
      Integer("light", "-1",
        "the light's place in the renderer's lights, from 0; -1: the key light (the brightest)", -1,
        1000000, 8),
      Number("range", "1", "the distance from the light the map's right edge stands for", 1e-30,
        1e30, 20),
      Choice("filter", "linear", "bilinear from the full image or through mipmaps",
        { "linear", "mipmap" }) },
    MakeAttenuationMap,
    { "--source", "plane:size=4,resolution=32", "--camera-position", "0,-3,4", "--light",
      "positional:pos=0,0,1,focal-point=0,0,0", "--effect",
      "attenuation-map:map={data}/attenuation_smooth.png,range=4" } };
}
}
