#include "vtkFXNormalMapEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                // its property
#include "vtkFXEffectTexture.h"      // tangents from texture coordinates
#include "vtkFXImageReader.h"        // map=FILE
#include "vtkFXNormalMapFunctions.h" // GLSL: vtkfxNormalMapDecode, ...Cotangents, ...Turn
#include "vtkImageData.h"            // the map
#include "vtkObjectFactory.h"        // for vtkStandardNewMacro
#include "vtkProperty.h"             // lighting
#include "vtkTextureObject.h"        // the wrap modes

vtkStandardNewMacro(vtkFXNormalMapEffect);

namespace
{
enum Uniform
{
  MapUniform,
  StrengthUniform
};
}

//------------------------------------------------------------------------------
vtkFXNormalMapEffect::vtkFXNormalMapEffect()
{
  this->Uniforms.SetSuffixes({ "map", "strength" });
}

vtkFXNormalMapEffect::~vtkFXNormalMapEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXNormalMapEffect::GetEncodingAsString(int encoding)
{
  return encoding == AG ? "ag" : "rgb";
}

const char* vtkFXNormalMapEffect::GetFrameAsString(int frame)
{
  return frame == Derivatives ? "derivatives" : "tangents";
}

//------------------------------------------------------------------------------
void vtkFXNormalMapEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  if (!context.Lit)
  {
    return; // nothing lights the normal (IsIdle says so)
  }
  const std::string& p = context.Prefix;
  bool tangents = this->Frame == Tangents;
  if (tangents && !context.PointTangents)
  {
    if (!this->ReportedNoTangents)
    {
      vtkErrorMacro(<< "normal-map: Frame is the point tangents, but the mesh has no float "
                       "Tangents array of 3 components (call PrepareActor): the frame comes "
                       "from the derivatives");
      this->ReportedNoTangents = true;
    }
    tangents = false;
  }
  AddTextureCoordinates(code, p);
  code.AddFunction("vtkfxNormalMap", vtkFXNormalMapFunctions);
  code.RequireSeenNormal = true;
  code.RequireTangent = tangents;
  code.FragmentDeclarations +=
    "uniform sampler2D " + p + "map;\nuniform float " + p + "strength;\n";
  const std::string uv = "vtkfxTCoord";
  std::string frame;
  if (tangents)
  {
    frame = "    vec3 T = vtkfxT, B = cross(N, vtkfxT); // the point tangent, B = N x T\n";
  }
  else
  {
    // the derivatives first, in the shader's uniform flow
    frame = "    vec3 T, B; // the cotangent frame of the pixel's triangle\n"
            "    vtkfxNormalMapCotangents(N, dFdx(" +
      context.PositionVC + "), dFdy(" + context.PositionVC + "), dFdx(" + uv + "), dFdy(" + uv +
      "), T, B);\n";
  }
  // the turned normal becomes the one VTK lights with (VTK's sign kept: it may face away
  // from the seen side under a mirroring transform) and the stack's seen normal
  code.FragmentPreLight += "  { // normal map (book chapter 21)\n    vec3 N = vtkfxNSeen;\n" +
    frame + "    vec3 n = vtkfxNormalMapDecode(" + this->Lookup(p, uv) + ", " +
    (this->Encoding == AG ? "true" : "false") + ", " + p + "strength);\n" +
    "    vec3 turned = vtkfxNormalMapTurn(N, T, B, n);\n"
    "    normalVCVSOutput = dot(normalVCVSOutput, N) < 0.0 ? -turned : turned;\n"
    "    vtkfxN = dot(vtkfxN, N) < 0.0 ? -turned : turned;\n"
    "    vtkfxNSeen = turned;\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXNormalMapEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set(StrengthUniform, this->Strength);
}

void vtkFXNormalMapEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  // repeating both ways, as vtkTexture does
  this->BindImage(actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::Repeat, MapUniform);
}

//------------------------------------------------------------------------------
std::string vtkFXNormalMapEffect::PrepareActor(vtkActor* actor)
{
  if (this->Frame == Tangents)
  {
    // first: it may replace the mapper's input, which the coordinates' copy is then added to
    std::string why = vtkfx::AddTangentsFromTextureCoordinates(actor);
    if (!why.empty())
    {
      return why;
    }
  }
  return this->MapTextureCoordinates(actor);
}

//------------------------------------------------------------------------------
bool vtkFXNormalMapEffect::IsIdle(vtkActor* actor)
{
  return !this->GetIdleReason(actor).empty();
}

std::string vtkFXNormalMapEffect::GetIdleReason(vtkActor* actor)
{
  if (actor && !actor->GetProperty()->GetLighting())
  {
    return "the actor's lighting is off (vtkProperty::LightingOff), and normal-map turns the "
           "normal VTK lights with";
  }
  return this->Superclass::GetIdleReason(actor);
}

//------------------------------------------------------------------------------
void vtkFXNormalMapEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "Encoding: " << GetEncodingAsString(this->Encoding) << "\n";
  os << indent << "Frame: " << GetFrameAsString(this->Frame) << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeNormalMap(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXNormalMapEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect normal-map:map"));
  }
  effect->SetStrength(NumberOf(p, "strength", effect->GetStrength()));
  effect->SetEncoding(ChoiceOf(p, "encoding",
                        vtkFXNormalMapEffect::GetEncodingAsString(effect->GetEncoding())) == "ag"
      ? vtkFXNormalMapEffect::AG
      : vtkFXNormalMapEffect::RGB);
  effect->SetFrame(ChoiceOf(p, "frame",
                     vtkFXNormalMapEffect::GetFrameAsString(effect->GetFrame())) == "derivatives"
      ? vtkFXNormalMapEffect::Derivatives
      : vtkFXNormalMapEffect::Tangents);
  effect->SetFilter(
    ChoiceOf(p, "filter", vtkFXNormalMapEffect::GetFilterAsString(effect->GetFilter())) == "linear"
      ? vtkFXNormalMapEffect::Linear
      : vtkFXNormalMapEffect::Mipmap);
  return effect;
}
}

Description NormalMapDescription()
{
  return { "normal-map",
    "normal mapping (book chapter 21): a tangent-space normal map through the mesh's texture "
    "coordinates turns the normal VTK lights with",
    { File("map", "none", "the normal map (PNG, JPEG, EXR, TIFF): x along u, y along v, z out"),
      Number(
        "strength", "1", "the map's tilt applied: 0 the mesh's normal, 1 as stored", 0.0, 100.0, 3),
      Choice("encoding", "rgb", "the texel: 2 rgb - 1, or x, y = 2 (a, g) - 1 (the book's)",
        { "rgb", "ag" }),
      Choice("frame", "tangents",
        "the local frame: point tangents from the texture coordinates, or per pixel from the "
        "derivatives",
        { "tangents", "derivatives" }),
      Choice("filter", "mipmap", "through mipmaps or bilinear from the full image",
        { "mipmap", "linear" }) },
    MakeNormalMap,
    { "--source", "textured-sphere", "--light", "directional:dir=-1,0.3,-0.4", "--effect",
      "normal-map:map={data}/planet_normal.png,strength=2" } };
}
}
