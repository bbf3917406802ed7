#include "vtkFXToonEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"           // the diffuse colour, the transform
#include "vtkFXLightModel.h"    // VTK's lights
#include "vtkFXToonFunctions.h" // GLSL: vtkfxToonBand, vtkfxToonHighlight
#include "vtkObjectFactory.h"   // for vtkStandardNewMacro
#include "vtkPointData.h"       // the hull needs point normals
#include "vtkPolyData.h"        // the hull needs point normals
#include "vtkProperty.h"        // the diffuse colour

#include <algorithm> // std::min
#include <sstream>   // generated code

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

  std::ostringstream dec;
  dec << "uniform vec3 " << p << "lit;\nuniform vec3 " << p << "unlit;\n"
      << "uniform float " << p << "threshold;\n";
  if (rampColors > 0)
  {
    dec << "uniform vec3 " << p << "ramp[" << rampColors << "];\n";
  }
  else
  {
    dec << "uniform int " << p << "bands;\n";
  }
  dec << "uniform vec3 " << p << "outline;\n";
  if (this->OutlineMethod == NormalOutline)
  {
    dec << "uniform float " << p << "litThickness;\nuniform float " << p << "unlitThickness;\n";
  }
  if (lit)
  {
    dec << "uniform vec4 " << p << "specular;\nuniform float " << p << "shininess;\n";
  }
  const int lights = lit ? context.NumberOfLights : 0;
  if (lights > 1)
  {
    dec << "uniform int " << p << "keyLight; // the light that picks the band\n";
  }
  code.FragmentDeclarations += dec.str();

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

  std::ostringstream post;
  post << "  { // toon shading (book chapter 36)\n"
       << "    vec3 N = vtkfxNSeen;\n    vec3 V = vtkfxV;\n";
  if (lit)
  {
    // every light's direction (the highlights), then the key light's for the band
    for (int i = 0; i < lights; ++i)
    {
      const std::string n = std::to_string(i);
      post << vtkFXLightModel::LightVector(
        context, code, i, "N", context.PositionVC, "L" + n, "a" + n);
    }
    post << "    vec3 Lk = L0;\n    float ak = a0;\n    vec3 light0 = lightColor0;\n";
    for (int i = 1; i < lights; ++i)
    {
      const std::string n = std::to_string(i);
      post << "    if (" << p << "keyLight == " << n << ") { Lk = L" << n << "; ak = a" << n
           << "; light0 = lightColor" << n << "; }\n";
    }
    post << "    float nl = max(0.0, dot(N, Lk));\n"
         << "    float d = ak * nl;\n";
  }
  else
  {
    post << "    float nl = 1.0, d = 1.0; // no light: everything lit\n"
         << "    vec3 light0 = vec3(1.0);\n";
  }
  // low priority: the diffuse band
  if (rampColors > 0)
  {
    post << "    vec3 c = " << p << "ramp[vtkfxToonBand(d, " << p << "threshold, " << rampColors
         << ")];\n";
  }
  else
  {
    post << "    int band = vtkfxToonBand(d, " << p << "threshold, " << p << "bands);\n"
         << "    vec3 c = mix(" << p << "unlit, light0 * " << p << "lit, float(band) / float(" << p
         << "bands - 1));\n";
  }
  if (!context.ScalarColor.empty())
  {
    post << "    c *= " << context.ScalarColor << ".rgb; // scalar colours kept\n";
  }
  // higher priority: the outline
  if (this->OutlineMethod == NormalOutline)
  {
    post << "    if (dot(V, N) < mix(" << p << "unlitThickness, " << p << "litThickness, nl))\n"
         << "      c = light0 * " << p << "outline;\n";
  }
  // highest priority: every light's highlight, blended by the specular alpha
  for (int i = 0; i < lights; ++i)
  {
    const std::string n = std::to_string(i);
    post << "    if (vtkfxToonHighlight(N, V, L" << n << ", a" << n << ", " << p << "shininess))\n"
         << "      c = mix(c, lightColor" << n << " * " << p << "specular.rgb, " << p
         << "specular.a);\n";
  }
  if (hull)
  {
    post << "    if (vtkfxCopyVSOutput != 0) c = light0 * " << p << "outline; // the hull\n";
  }
  if (context.Edges)
  {
    post << "    c = mix(c, edgeColor, emix); // VTK's edges on top\n";
  }
  post << "    gl_FragData[0] = vec4(c, opacity);\n  }\n";
  code.FragmentPostLight += post.str();
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::AddHullCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  // The copy of each triangle is the hull: each vertex pushed out along its
  // normal, by pixels on screen or by world units (VC is world units: VTK's
  // view transform is rigid).
  const std::string& p = context.Prefix;
  code.RequireVertexValues = true;
  code.RequireViewport = true;
  code.RequireModelFromView = true;
  code.AddVarying("vec4", p + "hull");
  code.VertexDeclarations += "uniform float " + p + "hullWidth;\nuniform int " + p + "hullWorld;\n";
  std::ostringstream vimpl;
  vimpl << "  { // toon: the inverted hull's vertex\n"
        << "    vec4 c = gl_Position;\n"
        << "    vec3 dMC = vtkfxMCFromVC * vtkfxN; // the unit normal as a model displacement\n"
        << "    vec4 e = MCDCMatrix * vec4(dMC, 0.0);\n"
        << "    vec4 h = c;\n"
        << "    if (" << p << "hullWorld != 0)\n"
        << "      h = c + " << p << "hullWidth * e;\n"
        << "    else\n    {\n"
        << "      // the normal's direction on screen, in pixels\n"
        << "      vec2 s = (e.xy * c.w - c.xy * e.w) * vtkfxViewport;\n"
        << "      float l = length(s);\n"
        << "      if (l > 0.0 && !isinf(l) && c.w > 0.0)\n"
        << "        h.xy += s / l * (2.0 * " << p << "hullWidth / vtkfxViewport) * c.w;\n"
        << "    }\n"
        << "    bool finite = !any(isnan(h)) && !any(isinf(h));\n"
        << "    " << p << "hullVSOutput = (vtkfxHasN && finite) ? h : c;\n"
        << "  }\n";
  code.VertexImpl += vimpl.str();
  // Only the copies whose faces are back faces (by the mesh's winding) show:
  // the others are not emitted at all, which spares their rasterisation.
  code.GeometryDeclarations += "uniform float " + p + "hullWidth;\n";
  code.GeometryCopyImpl += "      if (j == 3)\n      {\n"
                           "        vec4 h0 = " +
    p + "hullVSOutput[0], h1 = " + p + "hullVSOutput[1], h2 = " + p +
    "hullVSOutput[2];\n"
    "        bool ahead = h0.w > 0.0 && h1.w > 0.0 && h2.w > 0.0; // else: let GL clip it\n"
    "        vec2 a = h0.xy / h0.w, b = h1.xy / h1.w, c = h2.xy / h2.w;\n"
    "        bool ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;\n"
    "        if (!(" +
    p +
    "hullWidth > 0.0) || (ahead && ccw != (vtkfxMirrored != 0)))\n"
    "          break; // a front face of the hull: hidden, never drawn\n"
    "      }\n"
    "      gl_Position = " +
    p + "hullVSOutput[i];\n";
  code.FragmentDeclarations += "uniform float " + p + "hullWidth;\n";
  // only the hull's back faces, and none at width 0 (it would fight the mesh)
  code.FragmentPreLight += "  if (vtkfxCopyVSOutput != 0 && (vtkfxFront || !(" + p +
    "hullWidth > 0.0))) discard; // toon: hull back faces only\n";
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
