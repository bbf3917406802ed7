#include "vtkfxDescriptions.h"

#include "vtkFXBrushedMetalEffect.h"
#include "vtkFXCutawayEffect.h"
#include "vtkFXFresnelEffect.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkFXSkylightEffect.h"
#include "vtkFXSphereShadowEffect.h"
#include "vtkFXToonEffect.h"
#include "vtkFXTranslucentBodyEffect.h"
#include "vtkFXTranslucentSurfaceEffect.h"
#include "vtkFXTwoSidedLightingEffect.h"

#include <vtkProperty.h>

#include <algorithm> // std::find
#include <sstream>

namespace vtkfx
{
namespace
{
using P = ParameterDescription;
using T = ParameterType;

// Shorthands for the tables below.
P Number(const char* key, const char* def, const char* help, double min, double max, double slider)
{
  return { key, T::Number, def, help, min, max, slider, {}, 1 };
}
P Integer(const char* key, const char* def, const char* help, double min, double max, double slider)
{
  return { key, T::Integer, def, help, min, max, slider, {}, 1 };
}
P Flag(const char* key, const char* def, const char* help)
{
  return { key, T::Flag, def, help, 0, 1, 1, {}, 1 };
}
P Choice(const char* key, const char* def, const char* help, std::vector<std::string> choices)
{
  return { key, T::Choice, def, help, 0, 0, 0, std::move(choices), 1 };
}
P Color(const char* key, const char* def, const char* help)
{
  return { key, T::Color, def, help, 0, 1, 1, {}, 3 };
}
P Numbers(const char* key, const char* def, const char* help, int components, double min,
  double max, int maxGroups = 0)
{
  return { key, T::Numbers, def, help, min, max, max, {}, components, maxGroups };
}

// Cutters: each one costs every fragment of the actor (measured: 50 planes 9 s, 200 planes
// 55 s a frame at 512x512 on llvmpipe); past this many a cutaway stops being interactive.
constexpr int MaximumCutters = 16;

std::string Join(const std::vector<std::string>& items, const char* separator = ", ")
{
  std::string out;
  for (const std::string& item : items)
  {
    out += (out.empty() ? "" : separator) + item;
  }
  return out;
}

// The chosen value of a Choice parameter, or its default.
std::string ChoiceOf(const NamedParameters& p, const std::string& key, const std::string& fallback)
{
  const std::string* v = p.Find(key);
  return v ? *v : fallback;
}

// ---- the effects' factories ----------------------------------------------
vtkSmartPointer<vtkFXEffect> MakeSilhouette(const NamedParameters& p, vtkProperty*)
{
  auto silhouette = vtkSmartPointer<vtkFXSilhouetteEffect>::New();
  silhouette->SetExponent(NumberOf(p, "exponent", 1.0));
  silhouette->SetMode(ChoiceOf(p, "mode", "fragment") == "vertex"
      ? vtkFXSilhouetteEffect::Vertex
      : vtkFXSilhouetteEffect::Fragment);
  silhouette->SetCosineTolerance(NumberOf(p, "cosine-tolerance", 9e-4));
  return silhouette;
}

vtkSmartPointer<vtkFXEffect> MakeSkylight(const NamedParameters& p, vtkProperty*)
{
  auto skylight = vtkSmartPointer<vtkFXSkylightEffect>::New();
  skylight->SetUpperColor(VectorOf(p, "upper", { 1, 1, 1 }).data());
  skylight->SetLowerColor(VectorOf(p, "lower", { 0, 0, 0 }).data());
  const std::array<double, 3> up = VectorOf(p, "up", { 0, 1, 0 });
  if (!(up[0] * up[0] + up[1] * up[1] + up[2] * up[2] > 0))
  {
    throw UsageError("--effect skylight:up: " + *p.Find("up") + " is not a direction");
  }
  skylight->SetUp(up.data());
  skylight->SetMode(ChoiceOf(p, "mode", "pixel") == "vertex" ? vtkFXSkylightEffect::Vertex
                                                             : vtkFXSkylightEffect::Pixel);
  return skylight;
}

vtkSmartPointer<vtkFXEffect> MakeFresnel(const NamedParameters& p, vtkProperty*)
{
  auto fresnel = vtkSmartPointer<vtkFXFresnelEffect>::New();
  fresnel->SetMode(ChoiceOf(p, "mode", "schlick") == "exact" ? vtkFXFresnelEffect::Exact
                                                             : vtkFXFresnelEffect::Schlick);
  fresnel->SetRefractiveIndex(NumberOf(p, "index", 1.5));
  fresnel->SetAffectsOpacity(NumberOf(p, "opacity", 0) != 0);
  return fresnel;
}

vtkSmartPointer<vtkFXEffect> MakeTranslucentSurface(const NamedParameters& p, vtkProperty*)
{
  auto translucent = vtkSmartPointer<vtkFXTranslucentSurfaceEffect>::New();
  translucent->SetDiffuseTranslucentColor(VectorOf(p, "diffuse", { 1, 1, 1 }).data());
  translucent->SetForwardTranslucentColor(VectorOf(p, "forward", { 1, 1, 1 }).data());
  translucent->SetSharpness(NumberOf(p, "sharpness", 10));
  return translucent;
}

vtkSmartPointer<vtkFXEffect> MakeBrushedMetal(const NamedParameters& p, vtkProperty*)
{
  auto metal = vtkSmartPointer<vtkFXBrushedMetalEffect>::New();
  metal->SetRoughnessX(NumberOf(p, "roughness-x", 0.1));
  metal->SetRoughnessY(NumberOf(p, "roughness-y", 0.5));
  const std::string tangent = ChoiceOf(p, "tangent", "axis");
  // tcoords: point tangents the command layer made from the texture coordinates
  metal->SetTangentSource(tangent == "tangents" || tangent == "tcoords"
      ? vtkFXBrushedMetalEffect::FromPointTangents
      : vtkFXBrushedMetalEffect::FromAxis);
  const std::array<double, 3> axis = VectorOf(p, "axis", { 1, 0, 0 });
  if (!(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2] > 0))
  {
    throw UsageError("--effect brushed-metal:axis: " + *p.Find("axis") + " is not a direction");
  }
  metal->SetAxis(axis.data());
  return metal;
}

// The casters (the scene's sphere impostors) and the lights' radius are set
// once the scene is built (BuildScene).
vtkSmartPointer<vtkFXEffect> MakeSphereShadows(const NamedParameters&, vtkProperty*)
{
  return vtkSmartPointer<vtkFXSphereShadowEffect>::New();
}

vtkSmartPointer<vtkFXEffect> MakeTranslucentBody(const NamedParameters& p, vtkProperty*)
{
  auto body = vtkSmartPointer<vtkFXTranslucentBodyEffect>::New();
  const std::string mode = ChoiceOf(p, "mode", "exact");
  body->SetMode(mode == "book" ? vtkFXTranslucentBodyEffect::Book
      : mode == "depth"        ? vtkFXTranslucentBodyEffect::Depth
                               : vtkFXTranslucentBodyEffect::Exact);
  body->SetSigma(NumberOf(p, "sigma", 1));
  body->SetWaxiness(NumberOf(p, "waxiness", 0));
  body->SetTranslucentColor(VectorOf(p, "translucent", { 1, 0.8, 0.6 }).data());
  return body;
}

int BackColoring(const std::string& name)
{
  return name == "material" ? vtkFXTwoSidedLightingEffect::MaterialColors
    : name == "tinted"      ? vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial
                            : vtkFXTwoSidedLightingEffect::ScalarColors;
}

vtkSmartPointer<vtkFXEffect> MakeTwoSided(const NamedParameters& p, vtkProperty* front)
{
  auto twoSided = vtkSmartPointer<vtkFXTwoSidedLightingEffect>::New();
  twoSided->SetMode(ChoiceOf(p, "mode", "pixel") == "vertex" ? vtkFXTwoSidedLightingEffect::Vertex
                                                             : vtkFXTwoSidedLightingEffect::Pixel);
  twoSided->SetBackColoring(BackColoring(ChoiceOf(p, "back-coloring", "scalars")));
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

vtkSmartPointer<vtkFXEffect> MakeToon(const NamedParameters& p, vtkProperty*)
{
  auto toon = vtkSmartPointer<vtkFXToonEffect>::New();
  toon->SetDiffuseThreshold(NumberOf(p, "threshold", 0.1));
  toon->SetNumberOfBands(static_cast<int>(NumberOf(p, "bands", 2)));
  if (p.Has("lit"))
  {
    toon->SetLitColor(VectorOf(p, "lit", { 1, 1, 1 }).data());
  }
  toon->SetUnlitColor(VectorOf(p, "unlit", { 0.5, 0.5, 0.5 }).data());
  if (const std::string* ramp = p.Find("ramp"))
  {
    const std::vector<double> c = ParseNumbers(*ramp, "ramp", -3, 0.0, 1.0);
    for (size_t i = 0; i + 2 < c.size(); i += 3)
    {
      toon->AddRampColor(c[i], c[i + 1], c[i + 2]);
    }
  }
  toon->SetOutlineColor(VectorOf(p, "outline", { 0, 0, 0 }).data());
  toon->SetLitOutlineThickness(NumberOf(p, "lit-thickness", 0.1));
  toon->SetUnlitOutlineThickness(NumberOf(p, "unlit-thickness", 0.4));
  if (const std::string* specular = p.Find("specular"))
  {
    toon->SetSpecularColor(ParseNumbers(*specular, "specular", 4, 0.0, 1.0).data());
  }
  toon->SetShininess(NumberOf(p, "shininess", 10));
  const std::string method = ChoiceOf(p, "outline-method", "normal");
  const bool world = ChoiceOf(p, "outline-units", "pixels") == "world";
  if (!world && NumberOf(p, "outline-width", 2) > 256)
  {
    // the outline pass and the hull in pixels both stop at 256
    throw UsageError("--effect toon:outline-width: " + *p.Find("outline-width") +
      " pixels, at most 256 (or outline-units=world)");
  }
  // "screen": the outline pass on the renderer draws them (the scene installs it)
  toon->SetOutlineMethod(method == "normal" ? vtkFXToonEffect::NormalOutline
      : method == "hull"                    ? vtkFXToonEffect::HullOutline
                                            : vtkFXToonEffect::NoOutline);
  toon->SetOutlineWidth(NumberOf(p, "outline-width", 2));
  toon->SetOutlineWidthInWorldUnits(ChoiceOf(p, "outline-units", "pixels") == "world");
  return toon;
}

vtkSmartPointer<vtkFXEffect> MakeCutaway(const NamedParameters& p, vtkProperty* front)
{
  auto cutaway = vtkSmartPointer<vtkFXCutawayEffect>::New();
  const int where = ChoiceOf(p, "space", "object") == "world" ? vtkFXCutawayEffect::WorldSpace
                                                              : vtkFXCutawayEffect::ObjectSpace;
  auto numbers = [&](const char* key, int group) {
    const std::string* v = p.Find(key);
    return v ? ParseNumbers(*v, key, -group, -1e30, 1e30) : std::vector<double>();
  };
  const std::vector<double> planes = numbers("plane", 4), spheres = numbers("sphere", 4),
                            boxes = numbers("box", 6);
  const size_t cutters = planes.size() / 4 + spheres.size() / 4 + boxes.size() / 6;
  if (cutters > static_cast<size_t>(MaximumCutters))
  {
    throw UsageError("--effect cutaway: " + std::to_string(cutters) + " cutters, at most " +
      std::to_string(MaximumCutters) + " (each costs every fragment)");
  }
  for (size_t i = 0; i + 3 < planes.size(); i += 4)
  {
    if (planes[i] == 0 && planes[i + 1] == 0 && planes[i + 2] == 0)
    {
      throw UsageError("--effect cutaway:plane: the normal must not be 0,0,0");
    }
    cutaway->AddPlane(planes[i], planes[i + 1], planes[i + 2], planes[i + 3], where);
  }
  for (size_t i = 0; i + 3 < spheres.size(); i += 4)
  {
    if (spheres[i + 3] < 0)
    {
      throw UsageError("--effect cutaway:sphere: the radius must be 0 or more");
    }
    cutaway->AddSphere(spheres[i], spheres[i + 1], spheres[i + 2], spheres[i + 3], where);
  }
  for (size_t i = 0; i + 5 < boxes.size(); i += 6)
  {
    if (boxes[i] > boxes[i + 1] || boxes[i + 2] > boxes[i + 3] || boxes[i + 4] > boxes[i + 5])
    {
      throw UsageError("--effect cutaway:box: each minimum must not exceed its maximum");
    }
    cutaway->AddBox(
      boxes[i], boxes[i + 1], boxes[i + 2], boxes[i + 3], boxes[i + 4], boxes[i + 5], where);
  }
  cutaway->SetCombination(ChoiceOf(p, "combine", "union") == "intersection"
      ? vtkFXCutawayEffect::Intersection
      : vtkFXCutawayEffect::Union);
  cutaway->SetInvert(NumberOf(p, "invert", 0) == 1);
  if (p.Has("back-color"))
  {
    auto back = vtkSmartPointer<vtkProperty>::New();
    back->DeepCopy(front);
    back->SetColor(VectorOf(p, "back-color", { 1, 1, 1 }).data());
    cutaway->SetBackProperty(back);
  }
  if (p.Has("back-coloring"))
  {
    cutaway->SetBackColoring(BackColoring(*p.Find("back-coloring")));
  }
  if (p.Has("cap"))
  {
    cutaway->CappingOn();
    cutaway->SetCapColor(VectorOf(p, "cap", { 1, 1, 1 }).data());
  }
  cutaway->SetCapHatching(NumberOf(p, "hatch", 0));
  const std::string culling = ChoiceOf(p, "culling", "none");
  cutaway->SetCulling(culling == "none" ? vtkFXCutawayEffect::NoCulling
      : culling == "back"               ? vtkFXCutawayEffect::BackCulling
                                        : vtkFXCutawayEffect::FrontCulling);
  return cutaway;
}
}

//------------------------------------------------------------------------------
bool ParameterDescription::HasValueDefault() const
{
  if (this->Type == ParameterType::Choice)
  {
    return true;
  }
  if (this->Type == ParameterType::Numbers || this->Default.empty())
  {
    return false;
  }
  try
  {
    if (this->Type == ParameterType::Color)
    {
      ParseVector3(this->Default, this->Key);
    }
    else
    {
      ParseNumber(this->Default, this->Key, -1e300, 1e300);
    }
    return true;
  }
  catch (const UsageError&)
  {
    return false; // words, such as "the actor's colour"
  }
}

const ParameterDescription* Description::Find(const std::string& key) const
{
  for (const ParameterDescription& p : this->Parameters)
  {
    if (p.Key == key)
    {
      return &p;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
const std::vector<Description>& EffectDescriptions()
{
  static const std::vector<Description> effects = {
    { "silhouette",
      "silhouette enhancement (book chapter 9): opacity' = min(1, opacity / |V.N|^exponent)",
      { Number("exponent", "1", "the exponent p; 1 is the physical model, 0 turns the effect off",
          0.0, 1e4, 8),
        Choice("mode", "fragment", "where opacity' is computed", { "fragment", "vertex" }),
        Number("cosine-tolerance", "9e-4",
          "fragment mode: the largest change in opacity' allowed from interpolating V.N per "
          "vertex on meshes of about a triangle a pixel; 0: always per fragment",
          0.0, 1.0, 0.01) },
      MakeSilhouette },
    { "two-sided",
      "two-sided lighting (book chapters 12 and 14): the back faces in their own material",
      { Choice("mode", "pixel", "where the lighting is computed", { "pixel", "vertex" }),
        Color("back-diffuse", "the actor's colour", "the back's diffuse colour R,G,B"),
        Color("back-specular", "the actor's", "the back's specular colour R,G,B"),
        Number("back-shininess", "the actor's", "the back's specular power", 0.0, 1e4, 100),
        Number("back-ambient", "the actor's", "the back's ambient coefficient", 0.0, 1.0, 1),
        Choice("back-coloring", "scalars", "what the back of a scalar-coloured actor shows",
          { "scalars", "material", "tinted" }) },
      MakeTwoSided },
    { "toon",
      "toon shading with outlines (book chapter 36): cel bands, stylized highlights, outlines",
      { Number(
          "threshold", "0.1", "the diffuse term below which the unlit colour shows", 0.0, 1.0, 1),
        Integer("bands", "2", "cel bands (2 is the book's lit and unlit colours)", 2, 64, 16),
        Color("lit", "the actor's colour", "the lit colour R,G,B"),
        Color("unlit", "0.5,0.5,0.5", "the unlit colour R,G,B"),
        Numbers("ramp", "none",
          "one colour a band R,G,B,R,G,B,... (band 0 first; replaces bands, lit, unlit; at most "
          "64 colours, vtkFXToonEffect's limit)",
          -3, 0.0, 1.0, 64),
        Color("outline", "0,0,0", "the outline colour R,G,B"),
        Number("lit-thickness", "0.1", "normal outlines: the V.N threshold where fully lit", 0.0,
          1.0, 1),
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
      MakeToon },
    { "cutaway", "cutaways (book chapter 6): planes, spheres and boxes discard what they cut; caps",
      { Numbers("plane", "none",
          "NX,NY,NZ,D: cuts N.x > D (several: 4 numbers each; 16 cutters in all at most)", -4,
          -1e30, 1e30, MaximumCutters),
        Numbers("sphere", "none", "X,Y,Z,R: cuts the inside (several: 4 numbers each)", -4, -1e30,
          1e30, MaximumCutters),
        Numbers("box", "none", "XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX: cuts the inside (several: 6 each)",
          -6, -1e30, 1e30, MaximumCutters),
        Choice("space", "object", "where the cutters live", { "object", "world" }),
        Choice("combine", "union", "what several cutters cut", { "union", "intersection" }),
        Flag("invert", "0", "1: keep what the cutters hold, cut the rest"),
        Color("back-color", "as VTK draws them", "the back faces' diffuse colour R,G,B"),
        Choice("back-coloring", "material",
          "with back-color, what the back of a scalar-coloured actor shows",
          { "material", "scalars", "tinted" }),
        Color("cap", "none", "caps on cut closed surfaces, in this colour R,G,B"),
        Number(
          "hatch", "0", "caps: a hatching line every this many pixels (0: none)", 0.0, 1000.0, 32),
        Choice("culling", "none", "which faces to discard (the mesh's front and back)",
          { "none", "back", "front" }) },
      MakeCutaway },
    { "skylight",
      "diffuse reflection of skylight (book chapter 32): hemisphere lighting, "
      "(w upper + (1 - w) lower) x diffuse colour with w = (1 + up.N) / 2",
      { Color("upper", "1,1,1", "the sky's colour R,G,B (the upper hemisphere)"),
        Color("lower", "0,0,0", "the ground's colour R,G,B (the lower hemisphere)"),
        Numbers("up", "0,1,0", "the up direction X,Y,Z in world coordinates", 3, -1e6, 1e6),
        Choice("mode", "pixel", "where w is computed (vertex: the book's shader)",
          { "pixel", "vertex" }) },
      MakeSkylight },
    { "fresnel",
      "specular highlights at silhouettes (book chapter 31): each light's highlight times the "
      "Fresnel reflectance F(V.H) of a dielectric",
      { Choice("mode", "schlick", "Schlick's approximation (the book) or the Fresnel equations",
          { "schlick", "exact" }),
        Number("index", "1.5", "the refractive index n (1: no interface)", 1.0, 100.0, 3),
        Flag("opacity", "0", "the opacity grows with F(N.V): 1 - (1 - opacity)(1 - F)") },
      MakeFresnel },
    { "translucent-surface",
      "translucent surfaces (book chapter 33): thin surfaces show the light from behind, "
      "diffusely and forward-scattered",
      { Color("diffuse", "1,1,1", "the diffusely transmitted light's colour R,G,B"),
        Color("forward", "1,1,1", "the forward-scattered light's colour R,G,B"),
        Number("sharpness", "10", "the forward scattering's exponent", 0.0, 1e4, 100) },
      MakeTranslucentSurface },
    { "brushed-metal",
      "brushed metal (book chapter 30): Ward's anisotropic highlights, stretched across the "
      "brush direction",
      { Number("roughness-x", "0.1", "the roughness along the brush direction", 0.001, 10.0, 1),
        Number("roughness-y", "0.5", "the roughness across it", 0.001, 10.0, 1),
        Choice("tangent", "axis",
          "the brush direction: the axis, the mesh's point tangents, or the direction its first "
          "texture coordinate grows in",
          { "axis", "tangents", "tcoords" }),
        Numbers("axis", "1,0,0", "the brush direction X,Y,Z in model coordinates", 3, -1e6, 1e6) },
      MakeBrushedMetal },
    { "translucent-body",
      "translucent bodies (book chapter 34): the book's waxiness and backlight, or the opacity "
      "1 - exp(-sigma t) of the path length t through the body along each pixel's ray",
      { Choice("mode", "exact",
          "book: the book's fakes; depth: nearest entry to farthest exit; exact: every "
          "entry/exit pair",
          { "book", "depth", "exact" }),
        Number(
          "sigma", "1", "the extinction coefficient per world unit (depth, exact)", 0.0, 1e30, 10),
        Number("waxiness", "0", "the diffuse term w + (1 - w) max(0, N.L)", 0.0, 1.0, 1),
        Color("translucent", "1,0.8,0.6", "book: the backlight's colour R,G,B") },
      MakeTranslucentBody },
    { "sphere-shadows",
      "soft shadows of the scene's sphere impostors (--input FILE.pdb, --source spheres) on "
      "this actor (book chapter 35), from every light, of the radius --light radius=R gives",
      {}, MakeSphereShadows },
  };
  return effects;
}

const std::vector<Description>& PassDescriptions()
{
  static const std::vector<Description> passes = {
    { "depth-peeling", "VTK's dual depth peeling for the translucent step",
      { Integer("peels", "4", "maximum number of peels", 1, 1000, 64),
        Number("occlusion", "0", "stop when fewer than this fraction of the pixels change", 0.0,
          1.0, 1) },
      nullptr },
    { "oit", "vtkfx's order-independent translucency (vtkFXOrderIndependentPass)",
      { Choice("method", "weighted",
          "how translucent layers combine (lists: per-pixel lists, sorted; exact: its former name)",
          { "additive", "multiplicative", "book", "weighted", "peeling", "lists", "exact" }),
        Choice("weight", "7", "weighted: McGuire and Bavoil 2013's weight equation, 0 for w = 1",
          { "0", "7", "8", "9", "10" }),
        Integer("peels", "16", "peeling: maximum number of peels", 1, 10000, 64) },
      nullptr },
    { "outline", "screen-space outlines from the depth buffer (vtkFXOutlinePass)",
      { Number("width", "2", "outline width in pixels", 0.0, 256.0, 20),
        Color("color", "0,0,0", "outline colour R,G,B"),
        Number("opacity", "1", "outline opacity", 0.0, 1.0, 1),
        Number("depth-threshold", "0.02", "relative depth jump that is an edge", 1e-6, 1e6, 0.2),
        Number("crease-angle", "40", "normal change in degrees that is a crease (180: none)", 0.0,
          180.0, 180) },
      nullptr },
    { "planar-shadow",
      "hard shadows of the opaque actors projected onto a plane, from the first --light "
      "(book chapter 40, vtkFXPlanarShadowPass)",
      { Numbers("plane", "0,1,0,0",
          "the receiving plane NX,NY,NZ,D (NX x + NY y + NZ z + D = 0, normal to the lit side)", 4,
          -1e30, 1e30),
        Color("color", "0,0,0", "the shadow's colour R,G,B"),
        Number(
          "opacity", "0.5", "how much of the shadow's colour covers the receiver", 0.0, 1.0, 1),
        Number("tolerance", "0.001",
          "how near the plane a point is on it, relative to its distance from the camera", 0.0, 1.0,
          0.1) },
      nullptr },
  };
  return passes;
}

//------------------------------------------------------------------------------
const Description& FindDescription(const std::string& option, const std::string& name)
{
  const bool effect = option == "--effect";
  const std::vector<Description>& all = effect ? EffectDescriptions() : PassDescriptions();
  std::vector<std::string> names;
  for (const Description& d : all)
  {
    if (d.Name == name)
    {
      return d;
    }
    names.push_back(d.Name);
  }
  throw UsageError(option + ": unknown " + (effect ? "effect" : "pass") + " '" + name +
    "' (valid: " + Join(names) + ")");
}

void CheckParameters(
  const Description& description, const NamedParameters& given, const std::string& option)
{
  std::vector<std::string> keys;
  for (const ParameterDescription& p : description.Parameters)
  {
    keys.push_back(p.Key);
  }
  given.CheckKeys(keys, option + " " + description.Name);
  for (const ParameterDescription& p : description.Parameters)
  {
    const std::string* value = given.Find(p.Key);
    if (!value)
    {
      continue;
    }
    const std::string what = option + " " + description.Name + ":" + p.Key;
    switch (p.Type)
    {
      case ParameterType::Number:
        ParseNumber(*value, what, p.Min, p.Max);
        break;
      case ParameterType::Integer:
        ParseInteger(*value, what, static_cast<int>(p.Min), static_cast<int>(p.Max));
        break;
      case ParameterType::Flag:
        if (*value != "0" && *value != "1")
        {
          throw UsageError(what + ": '" + *value + "' (valid: 0, 1)");
        }
        break;
      case ParameterType::Choice:
        if (std::find(p.Choices.begin(), p.Choices.end(), *value) == p.Choices.end())
        {
          throw UsageError(what + ": '" + *value + "' (valid: " + Join(p.Choices) + ")");
        }
        break;
      case ParameterType::Color:
        ParseVector3(*value, what, 0.0, 1.0);
        break;
      case ParameterType::Numbers:
      {
        const std::vector<double> numbers = ParseNumbers(*value, what, p.Components, p.Min, p.Max);
        const size_t groups = p.Components < 0 ? numbers.size() / -p.Components : 1;
        if (p.MaxGroups > 0 && groups > static_cast<size_t>(p.MaxGroups))
        {
          throw UsageError(what + ": " + std::to_string(groups) + " given, at most " +
            std::to_string(p.MaxGroups));
        }
        break;
      }
    }
  }
}

//------------------------------------------------------------------------------
std::string ListDescriptions()
{
  std::ostringstream out;
  auto list = [&out](const std::vector<Description>& all) {
    for (const Description& d : all)
    {
      out << "  " << d.Name << "    " << d.Summary << "\n";
      for (const ParameterDescription& p : d.Parameters)
      {
        out << "    " << p.Key << "=";
        switch (p.Type)
        {
          case ParameterType::Number:
            out << "X in [" << p.Min << ", " << p.Max << "]";
            break;
          case ParameterType::Integer:
            out << "N in [" << p.Min << ", " << p.Max << "]";
            break;
          case ParameterType::Flag:
            out << "0|1";
            break;
          case ParameterType::Choice:
            out << Join(p.Choices, "|");
            break;
          case ParameterType::Color:
            out << "R,G,B in [0, 1]";
            break;
          case ParameterType::Numbers:
            out << (p.Components < 0 ? "a multiple of " + std::to_string(-p.Components)
                                     : std::to_string(p.Components))
                << " numbers in [" << p.Min << ", " << p.Max << "]";
            if (p.MaxGroups > 0)
            {
              out << ", at most " << p.MaxGroups << " groups";
            }
            break;
        }
        out << " (default " << p.Default << "): " << p.Help << "\n";
      }
    }
  };
  out << "Effects (--effect NAME[:k=v,...], repeatable; applied in the order given):\n";
  list(EffectDescriptions());
  out << "Passes (--pass NAME[:k=v,...]):\n";
  list(PassDescriptions());
  out << "  (without --pass, translucent geometry goes through VTK's default\n"
         "   vtkOrderIndependentTranslucentPass)\n";
  return out.str();
}

//------------------------------------------------------------------------------
double NumberOf(const NamedParameters& p, const std::string& key, double fallback)
{
  const std::string* v = p.Find(key);
  return v ? ParseNumber(*v, key, -1e300, 1e300) : fallback;
}

std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, std::array<double, 3> fallback)
{
  const std::string* v = p.Find(key);
  return v ? ParseVector3(*v, key) : fallback;
}
}
