#include "vtkFXGlossyTextureEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"         // the actor refused
#include "vtkFXImageReader.h" // map=FILE
#include "vtkImageData.h"     // the map
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the wrap modes

vtkStandardNewMacro(vtkFXGlossyTextureEffect);

namespace
{
enum Uniform
{
  MapUniform
};
}

//------------------------------------------------------------------------------
vtkFXGlossyTextureEffect::vtkFXGlossyTextureEffect()
{
  this->Uniforms.SetSuffixes({ "map" });
}

vtkFXGlossyTextureEffect::~vtkFXGlossyTextureEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXGlossyTextureEffect::GetGlossAsString(int gloss)
{
  return gloss == OneMinusAlpha ? "one-minus-alpha" : "alpha";
}

//------------------------------------------------------------------------------
void vtkFXGlossyTextureEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  AddTextureCoordinates(code, p);
  code.FragmentDeclarations += "uniform sampler2D " + p + "map;\n";
  const std::string lookup = this->Lookup(p, "vtkfxTCoord");
  // the texel is the material's diffuse and ambient colour; its alpha (or 1 - alpha) scales
  // the specular colour VTK's lighting that follows uses
  std::string pre = "  { // glossy texture\n    vec4 texel = " + lookup +
    ";\n    diffuseColor *= texel.rgb;\n    ambientColor *= texel.rgb;\n";
  if (context.Lit)
  {
    pre += std::string("    specularColor *= ") +
      (this->Gloss == OneMinusAlpha ? "1.0 - texel.a" : "texel.a") + ";\n";
  }
  code.FragmentPreLight += pre + "  }\n";
}

//------------------------------------------------------------------------------
void vtkFXGlossyTextureEffect::SetUniforms(vtkShaderProgram*, const std::string&, vtkActor*)
{
  // the texture's unit depends on the renderer's window: SetRendererUniforms
}

void vtkFXGlossyTextureEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  // repeating both ways, as vtkTexture does
  this->BindImage(actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::Repeat, MapUniform);
}

//------------------------------------------------------------------------------
std::string vtkFXGlossyTextureEffect::PrepareActor(vtkActor* actor)
{
  return this->MapTextureCoordinates(actor);
}

//------------------------------------------------------------------------------
void vtkFXGlossyTextureEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Gloss: " << GetGlossAsString(this->Gloss) << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeGlossyTexture(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXGlossyTextureEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect glossy-texture:map"));
  }
  effect->SetGloss(
    ChoiceOf(p, "gloss", vtkFXGlossyTextureEffect::GetGlossAsString(effect->GetGloss())) ==
        "one-minus-alpha"
      ? vtkFXGlossyTextureEffect::OneMinusAlpha
      : vtkFXGlossyTextureEffect::Alpha);
  effect->SetFilter(ChoiceOf(p, "filter",
                      vtkFXGlossyTextureEffect::GetFilterAsString(effect->GetFilter())) == "linear"
      ? vtkFXGlossyTextureEffect::Linear
      : vtkFXGlossyTextureEffect::Mipmap);
  return effect;
}
}

Description GlossyTextureDescription()
{
  return { "glossy-texture",
    "glossy textures (book chapter 18): an RGBA map through the mesh's texture coordinates, its "
    "RGB the diffuse colour, its alpha the highlight's strength",
    { File("map", "none", "the RGBA image (PNG, JPEG, EXR, TIFF) through the texture coordinates"),
      Choice("gloss", "alpha",
        "the highlight's strength: the alpha (a gloss map) or 1 - alpha "
        "(the book's Earth, glossy water)",
        { "alpha", "one-minus-alpha" }),
      Choice("filter", "mipmap", "through mipmaps or bilinear from the full image",
        { "mipmap", "linear" }) },
    MakeGlossyTexture,
    { "--source", "textured-sphere", "--specular", "0.8", "--specular-power", "30", "--effect",
      "glossy-texture:map={data}/planet_land_alpha.png,gloss=one-minus-alpha" } };
}
}
