#include "vtkFXTwoSidedLightingEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"         // the front material
#include "vtkFXLightModel.h"  // VTK's lights
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkProperty.h"      // the materials

#include <algorithm> // std::min, std::max
#include <sstream>   // generated code

vtkStandardNewMacro(vtkFXTwoSidedLightingEffect);

namespace
{
const char* const Sides[2] = { "front", "back" };
// A side's uniforms: index side * MaterialUniforms + one of these.
const char* const Materials[] = { "Ambient", "Diffuse", "Specular", "Shininess", "Opacity", "Ka",
  "Kd" };
enum Material
{
  AmbientUniform,
  DiffuseUniform,
  SpecularUniform,
  ShininessUniform,
  OpacityUniform,
  KaUniform,
  KdUniform,
  MaterialUniforms
};
}

//------------------------------------------------------------------------------
vtkFXTwoSidedLightingEffect::vtkFXTwoSidedLightingEffect()
{
  std::vector<std::string> suffixes;
  for (const char* side : Sides)
  {
    for (const char* name : Materials)
    {
      suffixes.push_back(std::string(side) + name);
    }
  }
  this->Uniforms.SetSuffixes(suffixes);
}

vtkFXTwoSidedLightingEffect::~vtkFXTwoSidedLightingEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : "pixel";
}

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetBackColoringAsString(int coloring)
{
  switch (coloring)
  {
    case MaterialColors:
      return "material";
    case ScalarsTimesMaterial:
      return "tinted";
    default:
      return "scalars";
  }
}

int vtkFXTwoSidedLightingEffect::GetBackColoringFromString(const std::string& name)
{
  return name == "material" ? MaterialColors
    : name == "tinted"      ? ScalarsTimesMaterial
                            : ScalarColors;
}

//------------------------------------------------------------------------------
vtkProperty* vtkFXTwoSidedLightingEffect::GetBackProperty() const
{
  return this->BackProperty;
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetBackProperty(vtkProperty* property)
{
  if (property != this->BackProperty)
  {
    this->BackProperty = property;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = vtkFXLightModel::IsLit(context);
  const bool vertexMode = lit && this->Mode == Vertex && context.PointNormals;
  code.RequireSide = true;

  std::ostringstream dec;
  for (const char* side : Sides)
  {
    for (int k = 0; k < MaterialUniforms; ++k)
    {
      dec << (k < ShininessUniform ? "uniform vec3 " : "uniform float ") << p << side
          << Materials[k] << ";\n";
    }
  }
  code.FragmentDeclarations += dec.str();
  if (lit)
  {
    code.RequireNormal = true;
    code.RequireView = true;
    code.RequireSeenNormal = !vertexMode;
  }

  // Before VTK's lighting: the side and its material, in VTK's variables, so
  // that effects after this one see them.
  const std::string front = "vtkfxFront";
  std::ostringstream pre;
  pre << "  // two-sided: the side's material\n";
  auto pick = [&](const char* name) {
    return "(" + front + " ? " + p + "front" + name + " : " + p + "back" + name + ")";
  };
  const std::string& S = context.ScalarColor;
  if (S.empty())
  {
    pre << "  ambientColor = " << pick("Ambient") << ";\n"
        << "  diffuseColor = " << pick("Diffuse") << ";\n"
        << "  opacity = " << pick("Opacity") << ";\n";
  }
  else
  {
    // the scalars stand for the ambient and diffuse colours (VTK's default scalar material mode)
    const std::string frontAmbient = p + "frontKa * " + S + ".rgb";
    const std::string frontDiffuse = p + "frontKd * " + S + ".rgb";
    const std::string frontOpacity = p + "frontOpacity * " + S + ".a";
    std::string backAmbient = p + "backKa * " + S + ".rgb";
    std::string backDiffuse = p + "backKd * " + S + ".rgb";
    std::string backOpacity = p + "backOpacity * " + S + ".a";
    if (this->BackColoring == MaterialColors)
    {
      backAmbient = p + "backAmbient";
      backDiffuse = p + "backDiffuse";
      backOpacity = p + "backOpacity";
    }
    else if (this->BackColoring == ScalarsTimesMaterial)
    {
      backAmbient = p + "backAmbient * " + S + ".rgb";
      backDiffuse = p + "backDiffuse * " + S + ".rgb";
    }
    pre << "  ambientColor = " << front << " ? " << frontAmbient << " : " << backAmbient << ";\n"
        << "  diffuseColor = " << front << " ? " << frontDiffuse << " : " << backDiffuse << ";\n"
        << "  opacity = " << front << " ? " << frontOpacity << " : " << backOpacity << ";\n";
  }
  if (context.Edges)
  {
    // VTK's edge colouring, which the lines above replaced, done again
    pre << "  diffuseColor = mix(diffuseColor, vec3(0.0), emix);\n"
           "  ambientColor = mix(ambientColor, edgeColor, emix);\n";
  }
  if (!lit)
  {
    code.FragmentPreLight += pre.str();
    code.FragmentPostLight +=
      "  gl_FragData[0] = vec4(ambientColor + diffuseColor, opacity); // two-sided, unlit\n";
    return;
  }
  pre << "  specularColor = " << pick("Specular") << ";\n"
      << "  specularPower = " << pick("Shininess") << ";\n";
  code.FragmentPreLight += pre.str();

  std::ostringstream post;
  post << "  { // two-sided lighting, " << (vertexMode ? "per vertex" : "per pixel") << "\n";
  if (vertexMode)
  {
    // the factors of both sides were interpolated from the vertices
    post << "    vec3 d = " << front << " ? " << p << "frontDiffuseLightVSOutput : " << p
         << "backDiffuseLightVSOutput;\n"
         << "    vec3 s = " << front << " ? " << p << "frontSpecularLightVSOutput : " << p
         << "backSpecularLightVSOutput;\n";
    for (const char* side : Sides)
    {
      code.AddVarying("vec3", p + side + "DiffuseLight");
      code.AddVarying("vec3", p + side + "SpecularLight");
    }
    code.RequireVertexValues = true;
    code.VertexDeclarations += vtkFXLightModel::VertexUniforms(context) + "uniform float " + p +
      "frontShininess;\nuniform float " + p + "backShininess;\n";
    std::ostringstream vimpl;
    vimpl << "  { // two-sided lighting per vertex: both sides (vertices are bi)\n"
          << "    vec3 N = vtkfxHasN ? vtkfxN : vtkfxV; // no usable normal: facing the viewer\n"
          << "    vec3 NB = vtkfxHasN ? -vtkfxN : vtkfxV;\n"
          << "    vec3 fd = vec3(0.0), fs = vec3(0.0), bd = vec3(0.0), bs = vec3(0.0);\n"
          << vtkFXLightModel::AddLightTerms(
               context, code, "N", "vtkfxV", "vtkfxPosVC.xyz", p + "frontShininess", "fd", "fs")
          << vtkFXLightModel::AddLightTerms(
               context, code, "NB", "vtkfxV", "vtkfxPosVC.xyz", p + "backShininess", "bd", "bs")
          << "    " << p << "frontDiffuseLightVSOutput = fd;\n"
          << "    " << p << "frontSpecularLightVSOutput = fs;\n"
          << "    " << p << "backDiffuseLightVSOutput = bd;\n"
          << "    " << p << "backSpecularLightVSOutput = bs;\n"
          << "  }\n";
    code.VertexImpl += vimpl.str();
  }
  else
  {
    post << "    vec3 d = vec3(0.0), s = vec3(0.0);\n"
         << vtkFXLightModel::AddLightTerms(
              context, code, "vtkfxNSeen", "vtkfxV", context.PositionVC, "specularPower", "d", "s");
  }
  post
    << "    gl_FragData[0] = vec4(ambientColor + d * diffuseColor + s * specularColor, opacity);\n"
    << "  }\n";
  code.FragmentPostLight += post.str();
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  if (!actor)
  {
    return;
  }
  vtkProperty* front = actor->GetProperty();
  vtkProperty* back = this->BackProperty ? this->BackProperty.Get()
    : actor->GetBackfaceProperty()       ? actor->GetBackfaceProperty()
                                         : front;
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  for (int i = 0; i < 2; ++i)
  {
    vtkProperty* m = i == 0 ? front : back;
    const int side = i * MaterialUniforms;
    u.Set3(side + AmbientUniform, m->GetAmbientColor(), m->GetAmbient());
    u.Set3(side + DiffuseUniform, m->GetDiffuseColor(), m->GetDiffuse());
    u.Set3(side + SpecularUniform, m->GetSpecularColor(), m->GetSpecular());
    u.Set(side + ShininessUniform, m->GetSpecularPower());
    u.Set(side + OpacityUniform, m->GetOpacity());
    u.Set(side + KaUniform, m->GetAmbient());
    u.Set(side + KdUniform, m->GetDiffuse());
  }
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "BackColoring: " << GetBackColoringAsString(this->BackColoring) << "\n";
  os << indent << "BackProperty: ";
  if (vtkProperty* back = this->BackProperty)
  {
    const double* d = back->GetDiffuseColor();
    const double* sc = back->GetSpecularColor();
    os << "diffuse " << d[0] << ", " << d[1] << ", " << d[2] << "; specular " << back->GetSpecular()
       << " (colour " << sc[0] << ", " << sc[1] << ", " << sc[2] << ", power "
       << back->GetSpecularPower() << "); ambient " << back->GetAmbient() << "\n";
  }
  else
  {
    os << "(none: the actor's BackfaceProperty, else its Property)\n";
  }
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeTwoSided(const NamedParameters& p, vtkProperty* front)
{
  auto twoSided = vtkSmartPointer<vtkFXTwoSidedLightingEffect>::New();
  twoSided->SetMode(ChoiceOf(p, "mode",
                      vtkFXTwoSidedLightingEffect::GetModeAsString(twoSided->GetMode())) == "vertex"
      ? vtkFXTwoSidedLightingEffect::Vertex
      : vtkFXTwoSidedLightingEffect::Pixel);
  twoSided->SetBackColoring(
    vtkFXTwoSidedLightingEffect::GetBackColoringFromString(ChoiceOf(p, "back-coloring",
      vtkFXTwoSidedLightingEffect::GetBackColoringAsString(twoSided->GetBackColoring()))));
  if (p.Has("back-diffuse") || p.Has("back-specular") || p.Has("back-shininess") ||
    p.Has("back-ambient"))
  {
    // the back starts as a copy of the front and takes what is given
    auto back = vtkSmartPointer<vtkProperty>::New();
    back->DeepCopy(front);
    if (p.Has("back-diffuse"))
    {
      back->SetDiffuseColor(VectorOf(p, "back-diffuse", { 1, 1, 1 }).data());
      back->SetAmbientColor(back->GetDiffuseColor());
    }
    if (p.Has("back-specular"))
    {
      back->SetSpecularColor(VectorOf(p, "back-specular", { 1, 1, 1 }).data());
    }
    back->SetSpecularPower(NumberOf(p, "back-shininess", front->GetSpecularPower()));
    back->SetAmbient(NumberOf(p, "back-ambient", front->GetAmbient()));
    twoSided->SetBackProperty(back);
  }
  return twoSided;
}
}

Description TwoSidedDescription()
{
  return { "two-sided",
    "two-sided lighting (book chapters 12 and 14): the back faces in their own material",
    { Choice("mode", "pixel", "where the lighting is computed", { "pixel", "vertex" }),
      Color("back-diffuse", "the actor's colour", "the back's diffuse colour R,G,B"),
      Color("back-specular", "the actor's", "the back's specular colour R,G,B"),
      Number("back-shininess", "the actor's",
        "the back's specular power (at most 128, as vtkProperty keeps it)", 0.0, 128.0, 100),
      Number("back-ambient", "the actor's", "the back's ambient coefficient", 0.0, 1.0, 1),
      Choice("back-coloring", "scalars", "what the back of a scalar-coloured actor shows",
        { "scalars", "material", "tinted" }) },
    MakeTwoSided };
}
}
