#include "vtkFXTwoSidedLightingEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"           // the materials the bound weighs
#include "vtkCamera.h"          // the view the lights are in
#include "vtkCellData.h"        // scalars
#include "vtkFXDrawScale.h"     // the renderer drawing the actor, ColoursByScalars
#include "vtkLight.h"           // the lights the bound weighs
#include "vtkLightCollection.h" // the renderer's lights
#include "vtkMapper.h"          // scalar colours
#include "vtkMath.h"            // angles
#include "vtkMatrix4x4.h"       // the view transform
#include "vtkObjectFactory.h"   // for vtkStandardNewMacro
#include "vtkPointData.h"       // scalars
#include "vtkProperty.h"        // the back material
#include "vtkRenderer.h"        // its lights and camera

#include <algorithm> // std::max
#include <cmath>     // the bound

vtkStandardNewMacro(vtkFXTwoSidedLightingEffect);

//------------------------------------------------------------------------------
vtkFXTwoSidedLightingEffect::vtkFXTwoSidedLightingEffect() = default;
vtkFXTwoSidedLightingEffect::~vtkFXTwoSidedLightingEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : (mode == Auto ? "auto" : "pixel");
}

//------------------------------------------------------------------------------
double vtkFXTwoSidedLightingEffect::GouraudError(double tN, double tV,
  const std::vector<SideTerms>& sides, const std::vector<LightTerms>& lights,
  const double viewCentre[3], double viewSpread)
{
  if (!(tN >= 0.0 && tN < 1.0 && tV >= 0.0 && tV < 1.0))
  {
    return HUGE_VAL;
  }
  const double turn = 2.0 * tN + tV; // of Phong's reflected direction against V
  double worst = 0.0;
  for (const SideTerms& side : sides)
  {
    const double s = side.Shininess;
    // how much the highlight factor max(0, cos)^s changes over `turn`
    double slope = 0.0;
    if (s >= 1.0)
    {
      slope = std::min(1.0, std::sqrt(s) * std::pow((s - 1.0) / s, (s - 1.0) / 2.0) * turn);
    }
    else if (s > 0.0)
    {
      slope = std::min(1.0, std::pow(turn, s)); // |a^s - b^s| <= |a - b|^s
    }
    double channel[3] = { 0, 0, 0 };
    for (const LightTerms& light : lights)
    {
      // the highlight's jump where N.L crosses 0 (no highlight from a light behind): there
      // R = -L, so the factor is max(0, -L.V)^s, largest for the V nearest -L
      double jump = 1.0;
      if (s > 0.0)
      {
        const double c = -(light.ToLight[0] * viewCentre[0] + light.ToLight[1] * viewCentre[1] +
          light.ToLight[2] * viewCentre[2]);
        const double angle =
          std::max(0.0, std::acos(std::max(-1.0, std::min(1.0, c))) - viewSpread);
        jump = angle >= vtkMath::Pi() / 2.0 ? 0.0 : std::pow(std::cos(angle), s);
      }
      for (int k = 0; k < 3; ++k)
      {
        const double most = light.Color[k] * (side.Diffuse[k] + side.Specular[k]);
        channel[k] += std::min(most,
          light.Color[k] * (side.Diffuse[k] * tN + side.Specular[k] * std::min(1.0, slope + jump)));
      }
    }
    worst = std::max({ worst, channel[0], channel[1], channel[2] });
  }
  return worst;
}

//------------------------------------------------------------------------------
double vtkFXTwoSidedLightingEffect::GouraudError(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const
{
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  vtkRenderer* renderer = actor ? vtkfx::RendererDrawing(actor) : nullptr;
  if (!mapper || !renderer || !renderer->GetActiveCamera())
  {
    return HUGE_VAL;
  }
  if (!actor->GetProperty()->GetLighting())
  {
    return 0.0; // unlit: each side shows its colours, per vertex as per pixel
  }
  const bool scalars = vtkfx::ColoursByScalars(mapper);
  vtkProperty* back = this->BackProperty
    ? this->BackProperty.Get()
    : (actor->GetBackfaceProperty() ? actor->GetBackfaceProperty() : actor->GetProperty());
  std::vector<SideTerms> sides;
  for (vtkProperty* p : { actor->GetProperty(), back })
  {
    SideTerms side;
    for (int k = 0; k < 3; ++k)
    {
      // scalar colours stand for the ambient and diffuse colours (at most 1)
      side.Diffuse[k] = p->GetDiffuse() * std::max(p->GetDiffuseColor()[k], scalars ? 1.0 : 0.0);
      side.Specular[k] = p->GetSpecular() * p->GetSpecularColor()[k];
    }
    side.Shininess = p->GetSpecularPower();
    sides.push_back(side);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  std::vector<LightTerms> lights;
  vtkLightCollection* collection = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    if (light->GetPositional())
    {
      return HUGE_VAL; // its direction, attenuation and cone vary across a triangle
    }
    LightTerms terms;
    double p[3], f[3], d[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    for (int k = 0; k < 3; ++k)
    {
      terms.Color[k] = light->GetIntensity() * light->GetDiffuseColor()[k];
      d[k] = p[k] - f[k]; // towards the light
    }
    for (int r = 0; r < 3; ++r)
    {
      terms.ToLight[r] = view->GetElement(r, 0) * d[0] + view->GetElement(r, 1) * d[1] +
        view->GetElement(r, 2) * d[2];
    }
    if (light->LightTypeIsHeadlight() || vtkMath::Normalize(terms.ToLight) == 0.0)
    {
      terms.ToLight[0] = terms.ToLight[1] = 0.0;
      terms.ToLight[2] = 1.0;
    }
    lights.push_back(terms);
  }
  // the directions V to the actor: a cone around its bounds' centre (parallel: +z)
  double centre[3] = { 0, 0, 1 }, spread = 0.0;
  if (!camera->GetParallelProjection())
  {
    double bounds[6];
    actor->GetBounds(bounds);
    if (!(bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5]))
    {
      return HUGE_VAL; // no bounds
    }
    double c[4] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2, 1.0 };
    const double radius = 0.5 *
      std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
        (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
        (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    double cv[4];
    view->MultiplyPoint(c, cv);
    const double distance = std::sqrt(cv[0] * cv[0] + cv[1] * cv[1] + cv[2] * cv[2]);
    if (!(distance > radius))
    {
      spread = vtkMath::Pi(); // the eye in the bounds: every direction
    }
    else
    {
      for (int k = 0; k < 3; ++k)
      {
        centre[k] = -cv[k] / distance;
      }
      spread = std::asin(radius / distance);
    }
  }
  return GouraudError(scale.NormalTurn, scale.ViewTurn, sides, lights, centre, spread);
}

//------------------------------------------------------------------------------
vtkFXEffect::Choice vtkFXTwoSidedLightingEffect::ChooseVariant(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now)
{
  // both sides lit at every vertex: more work than per pixel beyond about 4 triangles a pixel
  // (bench rows "two-sided half sphere": 1.24x against 1.08x at 2M triangles)
  return ChoosePerVertex(this->Mode == Vertex, this->GouraudError(actor, scale), tolerance, scale,
    now, 4.0, "pixel", "Gouraud within the tolerance",
    "no bound (positional lights, or the scale unknown)", "Gouraud's bound is over the tolerance");
}

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetBackColoringAsString(int coloring)
{
  return vtkFXSideMaterials::GetColoringAsString(coloring);
}

int vtkFXTwoSidedLightingEffect::GetBackColoringFromString(const std::string& name)
{
  return vtkFXSideMaterials::GetColoringFromString(name);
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
  this->Sides.GetShaderCode(
    context, code, this->Mode == Vertex || context.Variant == 1, this->BackColoring);
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  this->Sides.SetUniforms(program, prefix, actor, this->BackProperty);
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
  const std::string mode =
    ChoiceOf(p, "mode", vtkFXTwoSidedLightingEffect::GetModeAsString(twoSided->GetMode()));
  twoSided->SetMode(mode == "vertex"
      ? vtkFXTwoSidedLightingEffect::Vertex
      : (mode == "auto" ? vtkFXTwoSidedLightingEffect::Auto : vtkFXTwoSidedLightingEffect::Pixel));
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
    { Choice("mode", "pixel",
        "where the lighting is computed; auto: per vertex where that is within the tolerance",
        { "pixel", "vertex", "auto" }),
      Color("back-diffuse", "the actor's colour", "the back's diffuse colour R,G,B"),
      Color("back-specular", "the actor's", "the back's specular colour R,G,B"),
      Number("back-shininess", "the actor's",
        "the back's specular power (at most 128, as vtkProperty keeps it)", 0.0, 128.0, 100),
      Number("back-ambient", "the actor's", "the back's ambient coefficient", 0.0, 1.0, 1),
      Choice("back-coloring", "scalars", "what the back of a scalar-coloured actor shows",
        { "scalars", "material", "tinted" }) },
    MakeTwoSided,
    // the defaults give the back the front's material: a red back shows it (tinted: on a
    // scalar-coloured actor too)
    { "--source", "mobius:resolution=48", "--effect",
      "two-sided:back-diffuse=1,0,0,back-coloring=tinted", "--camera-position", "1,2,3" } };
}
}
