#include "vtkFXAlphaCutoutEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"         // ForceTranslucent
#include "vtkFXImageReader.h" // map=FILE
#include "vtkImageData.h"     // the map
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the wrap modes

vtkStandardNewMacro(vtkFXAlphaCutoutEffect);

namespace
{
enum Uniform
{
  MapUniform,
  ThresholdUniform
};
}

//------------------------------------------------------------------------------
vtkFXAlphaCutoutEffect::vtkFXAlphaCutoutEffect()
{
  this->Uniforms.SetSuffixes({ "map", "threshold" });
}

vtkFXAlphaCutoutEffect::~vtkFXAlphaCutoutEffect() = default;

//------------------------------------------------------------------------------
void vtkFXAlphaCutoutEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  AddTextureCoordinates(code, p);
  code.FragmentDeclarations +=
    "uniform sampler2D " + p + "map;\nuniform float " + p + "threshold;\n";
  // 1. at the start of main, before VTK's depth-peeling and clipping code: the cut reaches
  // every stage (the texel kept for the colour below)
  code.FragmentEarly += "  vec4 " + p + "texel = " + this->Lookup(p, "vtkfxTCoord") +
    "; // alpha cut-out\n  if (" + p + "texel.a < " + p + "threshold)\n  {\n    discard;\n  }\n";
  // 2. the texel is the material's colour; blended, its alpha the opacity
  code.FragmentPreLight += "  diffuseColor *= " + p + "texel.rgb; // alpha cut-out\n  " +
    "ambientColor *= " + p + "texel.rgb;\n" +
    (this->Blend ? "  opacity *= " + p + "texel.a;\n" : std::string());
}

//------------------------------------------------------------------------------
void vtkFXAlphaCutoutEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(ThresholdUniform, this->Threshold);
}

void vtkFXAlphaCutoutEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  // repeating both ways, as vtkTexture does
  this->BindImage(actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::Repeat, MapUniform);
}

//------------------------------------------------------------------------------
std::string vtkFXAlphaCutoutEffect::PrepareActor(vtkActor* actor)
{
  std::string why = this->MapTextureCoordinates(actor);
  if (why.empty() && this->Blend)
  {
    actor->ForceTranslucentOn(); // drawn in the translucent step, sorted by its pass
  }
  return why;
}

//------------------------------------------------------------------------------
void vtkFXAlphaCutoutEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Blend: " << (this->Blend ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeAlphaCutout(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXAlphaCutoutEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect alpha-cutout:map"));
  }
  effect->SetThreshold(NumberOf(p, "threshold", effect->GetThreshold()));
  effect->SetBlend(NumberOf(p, "blend", effect->GetBlend()) != 0);
  effect->SetFilter(
    ChoiceOf(p, "filter", vtkFXTextureEffect::GetFilterAsString(effect->GetFilter())) == "linear"
      ? vtkFXTextureEffect::Linear
      : vtkFXTextureEffect::Mipmap);
  return effect;
}
}

Description AlphaCutoutDescription()
{
  return { "alpha-cutout",
    "transparent textures (book chapter 19): an RGBA map through the mesh's texture "
    "coordinates, cut away where its alpha is below the threshold, or blended",
    { File("map", "none", "the RGBA image (PNG, JPEG, EXR, TIFF) through the texture coordinates"),
      Number("threshold", "0.5", "fragments whose alpha is below it are discarded", 0.0, 1.0, 1.0),
      Flag("blend", "0", "the alpha is the opacity, blended in the translucent step"),
      Choice("filter", "mipmap", "through mipmaps or bilinear from the full image",
        { "mipmap", "linear" }) },
    MakeAlphaCutout,
    { "--source", "textured-sphere", "--effect",
      "alpha-cutout:map={data}/planet_land_alpha.png" } };
}
}
