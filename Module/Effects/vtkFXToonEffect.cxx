#include "vtkFXToonEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"           // the diffuse colour, the transform
#include "vtkFXLightModel.h"    // VTK's lights
#include "vtkFXToonFunctions.h" // GLSL: vtkfxToonBand, vtkfxToonHighlight
#include "vtkFXToonTemplate.h"  // GLSL: the fixed code, in sections
#include "vtkObjectFactory.h"   // for vtkStandardNewMacro
#include "vtkPointData.h"       // the hull needs point normals
#include "vtkPolyData.h"        // the hull needs point normals
#include "vtkProperty.h"        // the diffuse colour

#include <algorithm> // std::min

vtkStandardNewMacro(vtkFXToonEffect);

namespace
{
constexpr int MaximumRampColors = 64;

enum Uniform
{
  LitUniform,
  UnlitUniform,
  ThresholdUniform,
  BandsUniform,
  RampUniform,
  OutlineUniform,
  LitThicknessUniform,
  UnlitThicknessUniform,
  SpecularUniform,
  ShininessUniform,
  HullWidthUniform,
  HullWorldUniform,
  KeyLightUniform
};
}

//------------------------------------------------------------------------------
vtkFXToonEffect::vtkFXToonEffect()
{
  this->Uniforms.SetSuffixes(
    { "lit", "unlit", "threshold", "bands", "ramp", "outline", "litThickness", "unlitThickness",
      "specular", "shininess", "hullWidth", "hullWorld", "keyLight" });
}

vtkFXToonEffect::~vtkFXToonEffect() = default;

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetLitColor(double r, double g, double b)
{
  if (r != this->LitColor[0] || g != this->LitColor[1] || b != this->LitColor[2] ||
    this->UseActorColor)
  {
    this->LitColor[0] = r;
    this->LitColor[1] = g;
    this->LitColor[2] = b;
    this->UseActorColor = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::AddRampColor(double r, double g, double b)
{
  if (this->Ramp.size() >= MaximumRampColors)
  {
    vtkErrorMacro(<< "toon: the ramp has " << MaximumRampColors
                  << " colours already, the most it can have; colour not added");
    return;
  }
  this->Ramp.push_back({ r, g, b });
  this->CodeModified(); // the uniform array's size is in the code
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::RemoveAllRampColors()
{
  if (!this->Ramp.empty())
  {
    this->Ramp.clear();
    this->CodeModified();
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::GetRampColor(int i, double rgb[3]) const
{
  if (i < 0 || i >= this->GetNumberOfRampColors())
  {
    vtkErrorMacro(<< "toon: no ramp colour " << i << " (the ramp has "
                  << this->GetNumberOfRampColors() << ")");
    return;
  }
  std::copy(this->Ramp[i].begin(), this->Ramp[i].end(), rgb);
}

//------------------------------------------------------------------------------
const char* vtkFXToonEffect::GetOutlineMethodAsString(int method)
{
  switch (method)
  {
    case NoOutline:
      return "none";
    case HullOutline:
      return "hull";
    default:
      return "normal";
  }
}

//------------------------------------------------------------------------------
bool vtkFXToonEffect::GetDrawsTriangleCopy(vtkActor* actor, vtkPolyData* input)
{
  // the hull is pushed along the point normals, which flat shading drops
  return this->OutlineMethod == HullOutline && input->GetPointData()->GetNormals() &&
    actor->GetProperty()->GetInterpolation() != VTK_FLAT;
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = vtkFXLightModel::IsLit(context);
  const int rampColors = this->GetNumberOfRampColors();
  code.AddFunction("vtkfxToon", vtkFXToonFunctions);
  code.RequireSeenNormal = true;
  const std::string colors = std::to_string(rampColors);
  auto section = [&p, &colors](const char* name, const std::string& light = std::string()) {
    return vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXToonTemplate, name),
      { { "P", p }, { "Colors", colors }, { "I", light } });
  };

  // 1. the uniforms this configuration reads
  const int lights = lit ? context.NumberOfLights : 0;
  std::string dec = section("Declarations");
  dec += section(rampColors > 0 ? "RampDeclarations" : "BandDeclarations");
  dec += this->OutlineMethod == NormalOutline ? section("NormalOutlineDeclarations") : "";
  dec += lit ? section("LitDeclarations") : "";
  dec += lights > 1 ? section("KeyLightDeclarations") : "";
  code.FragmentDeclarations += dec;

  if (this->OutlineMethod == HullOutline && !context.TriangleCopy)
  {
    vtkWarningMacro(<< "toon: the hull outline needs a surface of polygons only (no lines, "
                       "vertices, wireframe or edges shown) with point normals and smooth "
                       "interpolation; this actor is drawn without outlines");
  }
  const bool hull = this->OutlineMethod == HullOutline && context.TriangleCopy;
  if (hull)
  {
    this->AddHullCode(context, code);
  }

  // 2. the key light (every light's direction for the highlights), the band,
  // then the outline and the highlights over it, by priority
  std::string post = section("Begin");
  if (lit)
  {
    std::string vectors, choices;
    for (int i = 0; i < lights; ++i)
    {
      const std::string n = std::to_string(i);
      vectors +=
        vtkFXLightModel::LightVector(context, code, i, "N", context.PositionVC, "L" + n, "a" + n);
      choices += i > 0 ? section("KeyLightChoice", n) : "";
    }
    post += vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXToonTemplate, "KeyLight"),
      { { "Lights", vectors }, { "KeyLights", choices } });
  }
  else
  {
    post += section("NoLight");
  }
  post += section(rampColors > 0 ? "RampBand" : "Band");
  if (!context.ScalarColor.empty())
  {
    post += vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXToonTemplate, "Scalars"),
      { { "Scalars", context.ScalarColor } });
  }
  post += this->OutlineMethod == NormalOutline ? section("NormalOutline") : "";
  for (int i = 0; i < lights; ++i)
  {
    post += section("Highlight", std::to_string(i));
  }
  post += hull ? section("Hull") : "";
  post += context.Edges ? section("Edges") : "";
  code.FragmentPostLight += post + section("End");
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::AddHullCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  // The copy of each triangle is the hull (vtkFXToonTemplate.glsl's Hull sections).
  const std::string& p = context.Prefix;
  auto section = [&p](const char* name) {
    return vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXToonTemplate, name), { { "P", p } });
  };
  code.RequireVertexValues = true;
  code.RequireViewport = true;
  code.RequireModelFromView = true;
  code.AddVarying("vec4", p + "hull");
  code.VertexDeclarations += section("HullVertexDeclarations");
  code.VertexImpl += section("HullVertex");
  code.GeometryDeclarations += section("HullGeometryDeclarations");
  code.GeometryCopyImpl += section("HullGeometry");
  code.FragmentDeclarations += section("HullFragmentDeclarations");
  code.FragmentPreLight += section("HullFragment");
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set3(LitUniform,
    this->UseActorColor && actor ? actor->GetProperty()->GetDiffuseColor() : this->LitColor);
  u.Set3(UnlitUniform, this->UnlitColor);
  u.Set(ThresholdUniform, this->DiffuseThreshold);
  u.Set(BandsUniform, this->NumberOfBands);
  u.Set3(OutlineUniform, this->OutlineColor);
  u.Set(LitThicknessUniform, this->LitOutlineThickness);
  u.Set(UnlitThicknessUniform, this->UnlitOutlineThickness);
  u.Set(ShininessUniform, this->Shininess);
  u.Set(HullWidthUniform, this->OutlineWidth);
  u.Set(HullWorldUniform, this->OutlineWidthInWorldUnits ? 1 : 0);
  u.Set4(SpecularUniform, this->SpecularColor);
  if (!this->Ramp.empty())
  {
    u.Set3v(RampUniform, this->Ramp[0].data(), static_cast<int>(this->Ramp.size()));
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*, vtkRenderer* renderer)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set(KeyLightUniform, vtkFXLightModel::KeyLight(renderer));
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print3 = [&](const char* name, const double* c) {
    os << indent << name << ": " << c[0] << ", " << c[1] << ", " << c[2] << "\n";
  };
  print3("LitColor", this->LitColor);
  os << indent << "UseActorColor: " << (this->UseActorColor ? "On" : "Off") << "\n";
  print3("UnlitColor", this->UnlitColor);
  os << indent << "DiffuseThreshold: " << this->DiffuseThreshold << "\n";
  os << indent << "NumberOfBands: " << this->NumberOfBands << "\n";
  os << indent << "RampColors: " << this->Ramp.size() << "\n";
  for (const auto& c : this->Ramp)
  {
    print3("  RampColor", c.data());
  }
  print3("OutlineColor", this->OutlineColor);
  os << indent << "LitOutlineThickness: " << this->LitOutlineThickness << "\n";
  os << indent << "UnlitOutlineThickness: " << this->UnlitOutlineThickness << "\n";
  os << indent << "SpecularColor: " << this->SpecularColor[0] << ", " << this->SpecularColor[1]
     << ", " << this->SpecularColor[2] << ", " << this->SpecularColor[3] << "\n";
  os << indent << "Shininess: " << this->Shininess << "\n";
  os << indent << "OutlineMethod: " << GetOutlineMethodAsString(this->OutlineMethod) << "\n";
  os << indent << "OutlineWidth: " << this->OutlineWidth << "\n";
  os << indent << "OutlineWidthInWorldUnits: " << (this->OutlineWidthInWorldUnits ? "On" : "Off")
     << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeToon(const NamedParameters& p, vtkProperty*)
{
  auto toon = vtkSmartPointer<vtkFXToonEffect>::New();
  toon->SetDiffuseThreshold(NumberOf(p, "threshold", toon->GetDiffuseThreshold()));
  toon->SetNumberOfBands(static_cast<int>(NumberOf(p, "bands", toon->GetNumberOfBands())));
  if (p.Has("lit"))
  {
    toon->SetLitColor(VectorOf(p, "lit", { 1, 1, 1 }).data());
  }
  toon->SetUnlitColor(VectorOf(p, "unlit", toon->GetUnlitColor()).data());
  if (const std::string* ramp = p.Find("ramp"))
  {
    const std::vector<double> c = ParseNumbers(*ramp, "ramp", -3, 0.0, 1.0);
    for (size_t i = 0; i + 2 < c.size(); i += 3)
    {
      toon->AddRampColor(c[i], c[i + 1], c[i + 2]);
    }
  }
  toon->SetOutlineColor(VectorOf(p, "outline", toon->GetOutlineColor()).data());
  toon->SetLitOutlineThickness(NumberOf(p, "lit-thickness", toon->GetLitOutlineThickness()));
  toon->SetUnlitOutlineThickness(NumberOf(p, "unlit-thickness", toon->GetUnlitOutlineThickness()));
  if (const std::string* specular = p.Find("specular"))
  {
    toon->SetSpecularColor(ParseNumbers(*specular, "specular", 4, 0.0, 1.0).data());
  }
  toon->SetShininess(NumberOf(p, "shininess", toon->GetShininess()));
  const std::string method = ChoiceOf(
    p, "outline-method", vtkFXToonEffect::GetOutlineMethodAsString(toon->GetOutlineMethod()));
  const bool world = ChoiceOf(p, "outline-units",
                       toon->GetOutlineWidthInWorldUnits() ? "world" : "pixels") == "world";
  if (!world && NumberOf(p, "outline-width", toon->GetOutlineWidth()) > 256)
  {
    // the outline pass and the hull in pixels both stop at 256
    throw UsageError("--effect toon:outline-width: " + *p.Find("outline-width") +
      " pixels, at most 256 (or outline-units=world)");
  }
  // "screen": the outline pass on the renderer draws them (the scene installs it)
  toon->SetOutlineMethod(method == "normal" ? vtkFXToonEffect::NormalOutline
      : method == "hull"                    ? vtkFXToonEffect::HullOutline
                                            : vtkFXToonEffect::NoOutline);
  toon->SetOutlineWidth(NumberOf(p, "outline-width", toon->GetOutlineWidth()));
  toon->SetOutlineWidthInWorldUnits(world);
  return toon;
}
}

Description ToonDescription()
{
  return { "toon",
    "toon shading with outlines (book chapter 36): cel bands, stylized highlights, outlines",
    { Number(
        "threshold", "0.1", "the diffuse term below which the unlit colour shows", 0.0, 1.0, 1),
      Integer("bands", "2", "cel bands (2 is the book's lit and unlit colours)", 2, 64, 16),
      Color("lit", "the actor's colour", "the lit colour R,G,B"),
      Color("unlit", "0.5,0.5,0.5", "the unlit colour R,G,B"),
      Numbers("ramp", "none",
        "one colour a band R,G,B,R,G,B,... (band 0 first; replaces bands, lit, unlit; at most "
        "64 colours, vtkFXToonEffect's limit)",
        -3, 0.0, 1.0, 64)
        .Writes("R,G,B,..."),
      Color("outline", "0,0,0", "the outline colour R,G,B"),
      Number(
        "lit-thickness", "0.1", "normal outlines: the V.N threshold where fully lit", 0.0, 1.0, 1),
      Number(
        "unlit-thickness", "0.4", "normal outlines: the V.N threshold where unlit", 0.0, 1.0, 1),
      Numbers("specular", "1,1,1,1", "the highlights' colour R,G,B and coverage A (0: none)", 4,
        0.0, 1.0),
      Number("shininess", "10", "the highlight test's Phong exponent", 0.0, 1e6, 100),
      Choice("outline-method", "normal",
        "normal: V.N per fragment (the book's); hull: the inverted hull; screen: the outline "
        "pass on the renderer; none",
        { "normal", "hull", "screen", "none" }),
      Number("outline-width", "2",
        "hull and screen outlines: the width in pixels, at most 256 (hull: in world units with "
        "outline-units=world)",
        0.0, 1e30, 20),
      Choice("outline-units", "pixels", "what outline-width counts for the hull",
        { "pixels", "world" }) },
    MakeToon };
}
}
