#include "vtkFXTextureLayersEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkFXImageReader.h" // day=FILE, night=FILE
#include "vtkFXLightModel.h"  // the key light
#include "vtkImageData.h"     // the maps
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the wrap modes

#include <algorithm> // std::copy

vtkStandardNewMacro(vtkFXTextureLayersEffect);

namespace
{
enum Uniform
{
  DayUniform,
  NightUniform,
  NightColorUniform,
  KeyLightUniform
};
}

//------------------------------------------------------------------------------
vtkFXTextureLayersEffect::vtkFXTextureLayersEffect()
{
  this->Night = this->AddImage("night");
  this->Uniforms.SetSuffixes({ "day", "night", "nightColor", "keyLight" });
}

vtkFXTextureLayersEffect::~vtkFXTextureLayersEffect() = default;

//------------------------------------------------------------------------------
void vtkFXTextureLayersEffect::SetNightImage(vtkImageData* image)
{
  this->SetImage(this->Night, image);
}

vtkImageData* vtkFXTextureLayersEffect::GetNightImage()
{
  return this->GetImage(this->Night);
}

void vtkFXTextureLayersEffect::SetNightTexture(vtkTexture* texture)
{
  this->SetTexture(this->Night, texture);
}

vtkTexture* vtkFXTextureLayersEffect::GetNightTexture()
{
  return this->GetTexture(this->Night);
}

void vtkFXTextureLayersEffect::SetNightColor(double r, double g, double b)
{
  double c[3] = { r, g, b };
  bool bad = false;
  for (double& x : c)
  {
    bad = bad || !(x >= 0);
    x = x >= 0 ? x : 0; // negative or NaN: 0
  }
  if (bad)
  {
    vtkErrorMacro(<< "texture-layers: NightColor " << r << ", " << g << ", " << b
                  << " has a component below 0 or NaN; it is taken as 0");
  }
  if (c[0] != this->NightColor[0] || c[1] != this->NightColor[1] || c[2] != this->NightColor[2])
  {
    std::copy(c, c + 3, this->NightColor);
    this->Modified();
  }
}

const char* vtkFXTextureLayersEffect::GetLevelAsString(int level)
{
  return level == Vertex ? "vertex" : "pixel";
}

//------------------------------------------------------------------------------
void vtkFXTextureLayersEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  AddTextureCoordinates(code, p);
  code.FragmentDeclarations += "uniform sampler2D " + p + "day;\nuniform sampler2D " + p +
    "night;\nuniform vec3 " + p + "nightColor;\n";
  const std::string uv = "vtkfxTCoord";
  // 1. the day texel is the material's colour, which VTK's lighting then lights
  code.FragmentPreLight += "  vec4 " + p + "dayTexel = " + this->Lookup(0, p, uv) +
    "; // texture layers: the day map\n  diffuseColor *= " + p +
    "dayTexel.rgb;\n  ambientColor *= " + p + "dayTexel.rgb;\n";
  const bool lit = vtkFXLightModel::IsLit(context);
  if (!lit)
  {
    return; // unlit: the day map alone (the level is 1 everywhere)
  }

  // 2. the key light's level: l = min(1, a_k max(0, N.L_k)), per pixel or per vertex
  const bool vertex = this->Level == Vertex;
  const int lights = context.NumberOfLights;
  const std::string keyLight = lights > 1 ? "uniform int " + p + "keyLight;\n" : "";
  std::string level = "    float ak = 0.0;\n    vec3 Lk = vec3(0.0, 0.0, 1.0);\n";
  for (int i = 0; i < lights; ++i)
  {
    const std::string n = std::to_string(i);
    const std::string body = vtkFXLightModel::LightVector(
      context, code, i, "N", vertex ? "vtkfxPosVC.xyz" : context.PositionVC, "L" + n, "a" + n);
    level += (lights > 1 ? "    if (" + p + "keyLight == " + n + ")\n    {\n" : "    {\n") + body +
      "      Lk = L" + n + ";\n      ak = a" + n + ";\n    }\n";
  }
  level += "    float level = min(1.0, ak * max(0.0, dot(N, Lk)));\n";
  if (vertex)
  {
    code.RequireNormal = code.RequireView = true; // vtkfxN, vtkfxV at the vertex
    code.RequireVertexValues = code.VertexValuesOnly = true;
    code.AddVarying("float", p + "level");
    code.VertexDeclarations += vtkFXLightModel::VertexUniforms(context) + keyLight;
    code.VertexImpl += "  { // texture layers: the key light's level at the vertex (the book's)\n"
                       "    vec3 N = vtkfxHasN ? vtkfxN : vtkfxV;\n" +
      level + "    " + p + "levelVSOutput = level;\n  }\n";
  }
  else
  {
    code.RequireSeenNormal = true;
    code.FragmentDeclarations += keyLight;
  }
  // 3. the night map where the key light does not reach
  code.FragmentPostLight += "  { // texture layers (book chapter 20): the night map\n" +
    (vertex ? "    float level = clamp(" + p + "levelVSOutput, 0.0, 1.0);\n"
            : "    vec3 N = vtkfxNSeen;\n" + level) +
    "    gl_FragData[0].rgb += (1.0 - level) * " + p + "nightColor * " +
    this->Lookup(this->Night, p, uv) + ".rgb;\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXTextureLayersEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set3(NightColorUniform, this->NightColor);
}

void vtkFXTextureLayersEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set(KeyLightUniform, vtkFXLightModel::KeyLight(renderer));
  // repeating both ways, as vtkTexture does
  if (this->BindImage(
        0, actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::Repeat, DayUniform))
  {
    this->BindImage(this->Night, actor, renderer, vtkTextureObject::Repeat,
      vtkTextureObject::Repeat, NightUniform);
  }
}

//------------------------------------------------------------------------------
std::string vtkFXTextureLayersEffect::PrepareActor(vtkActor* actor)
{
  return this->MapTextureCoordinates(actor);
}

//------------------------------------------------------------------------------
void vtkFXTextureLayersEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NightColor: " << this->NightColor[0] << ", " << this->NightColor[1] << ", "
     << this->NightColor[2] << "\n";
  os << indent << "Level: " << GetLevelAsString(this->Level) << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeTextureLayers(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXTextureLayersEffect>::New();
  if (const std::string* file = p.Find("day"))
  {
    effect->SetDayImage(ReadImageParameter(*file, "--effect texture-layers:day"));
  }
  if (const std::string* file = p.Find("night"))
  {
    effect->SetNightImage(ReadImageParameter(*file, "--effect texture-layers:night"));
  }
  effect->SetNightColor(VectorOf(p, "night-color", effect->GetNightColor()).data());
  effect->SetLevel(
    ChoiceOf(p, "level", vtkFXTextureLayersEffect::GetLevelAsString(effect->GetLevel())) == "vertex"
      ? vtkFXTextureLayersEffect::Vertex
      : vtkFXTextureLayersEffect::Pixel);
  effect->SetFilter(ChoiceOf(p, "filter",
                      vtkFXTextureLayersEffect::GetFilterAsString(effect->GetFilter())) == "linear"
      ? vtkFXTextureLayersEffect::Linear
      : vtkFXTextureLayersEffect::Mipmap);
  return effect;
}
}

Description TextureLayersDescription()
{
  return { "texture-layers",
    "layers of textures (book chapter 20): a day map lit by VTK's lights and a night map where "
    "the key light does not reach, blended by its N.L, through the mesh's texture coordinates",
    { File("day", "none", "the day map (PNG, JPEG, EXR, TIFF): the colour VTK's lights light"),
      File("night", "none", "the night map, shown as far as the key light does not reach"),
      Color("night-color", "1,1,1", "the night map's colour filter R,G,B (the book's _Color)"),
      Choice("level", "pixel",
        "the key light's N.L at every pixel, or at the vertices and interpolated (the book's)",
        { "pixel", "vertex" }),
      Choice("filter", "mipmap", "through mipmaps or bilinear from the full image",
        { "mipmap", "linear" }) },
    MakeTextureLayers,
    { "--source", "textured-sphere", "--light", "directional:dir=-1,0,-0.4", "--effect",
      "texture-layers:day={data}/planet_map.png,night={data}/planet_night.png" } };
}
}
