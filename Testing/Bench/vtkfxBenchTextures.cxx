// The texture rows of vtkfx-bench (book chapters 16 and 17): the made-up planet's map
// (Data/planet_map.png, 720 x 360, 8-bit) on a vtkTexturedSphereSource of radius 0.5 from
// 16 x 16 to 1000 x 1000, unlit, seen from above its north pole's latitude, drawn by plain VTK
// without the map (the baseline), by VTK's own texture through the source's per-vertex
// coordinates (the cheap way) and by vtkFXSphericalTextureEffect per pixel (linear and
// mipmapped), frames interleaved with plain VTK's. The error of each row is measured against
// the per-pixel mapping of the surface it draws (double precision: the pixel's point from its
// depth, its longitude and latitude, GL's bilinear lookup of the full map), in levels: the
// method's own error, the pinch at the pole and the interpolation across big triangles for
// VTK's per-vertex coordinates, the mipmaps' filtering for the mipmapped row; the facets' error
// against the true sphere, the same for every row, is not in it.
//
// The day and night rows (book chapter 20): the same sphere, 16 x 16 to 256 x 256, under a sun
// from the side, drawn by plain VTK lit without a map (the baseline), by VTK's own texture of
// the day map alone, and by vtkFXTextureLayersEffect with the night map (Data/planet_night.png)
// at the key light's level per pixel and per vertex (the book's). The per-vertex row's error is
// measured against the per-pixel row's picture (float), which the unit tests check against
// their CPU model to 1e-5: the cost of interpolating the level across the triangles.
//
// The bumpy sphere rows (book chapter 21): the same sphere, 16 x 16 to 256 x 256, white, diffuse
// only, under a sun from the side, drawn by plain VTK without a map (the baseline) and with
// vtkFXNormalMapEffect and the planet's relief (Data/planet_normal.png, strength 3) in either
// frame: the point tangents' (interpolated) and the derivatives' (per triangle). The error is
// against the relief on the true sphere: the pixel's point from its depth, its direction d, the
// sphere's frame there (east, north, d), the map's normal bilinear at d's longitude and
// latitude, and max(0, N'.L): the frame's own error, the facets' normal included.
//
// The parallax plane rows (book chapter 22): a plane of two triangles, one tile of cobbles
// (Data/cobbles_height.png, 16-bit, heights spanning 0.06), seen from 45 and 75 degrees off its
// normal, unlit, its colour the height (glossy-texture, bilinear), drawn by plain VTK without a
// map (the baseline), without parallax, and with vtkFXParallaxEffect's methods: the book's
// step, steep parallax with 8 and 32 layers, relief mapping with 8 + 5 and 16 + 8 lookups. The
// error is against the true hit: the pixel's point on the plane from its depth, the view ray
// from the eye marched through the height field in 4000 steps and bisected, the colour there.
#include "vtkfxBenchScenes.h"

#include "vtkFXAttenuationMapEffect.h"
#include "vtkFXCookieEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXGlossyTextureEffect.h"
#include "vtkFXImageReader.h"
#include "vtkFXNormalMapEffect.h"
#include "vtkFXParallaxEffect.h"
#include "vtkFXProjectorPass.h"
#include "vtkFXSphericalTextureEffect.h"
#include "vtkFXTextureLayersEffect.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>     // the rows' settings
#include <functional> // the models

namespace vtkfx
{
namespace bench
{
namespace
{
vtkImageData* ReadMap(const char* name, vtkSmartPointer<vtkImageData>& map)
{
  if (!map)
  {
    vtkNew<vtkFXImageReader> reader;
    reader->SetFileName((DataDir() + "/" + name).c_str());
    reader->Update();
    map = reader->GetOutput();
  }
  return map;
}

vtkImageData* PlanetMap()
{
  static vtkSmartPointer<vtkImageData> map;
  return ReadMap("planet_map.png", map);
}

vtkImageData* NightMap()
{
  static vtkSmartPointer<vtkImageData> map;
  return ReadMap("planet_night.png", map);
}

vtkImageData* ReliefMap()
{
  static vtkSmartPointer<vtkImageData> map;
  return ReadMap("planet_normal.png", map);
}

const double Relief = 3.0;                  // the bumpy sphere's strength
const double Sun[3] = { -0.8, 0.55, -0.2 }; // the bumpy sphere's light direction (not unit)

bool Bumpy(const Case& c)
{
  return c.Texture.rfind("bumps-", 0) == 0;
}

vtkImageData* CobbleHeights()
{
  static vtkSmartPointer<vtkImageData> map;
  return ReadMap("cobbles_height.png", map);
}

const double CobbleScale = 0.06; // the parallax plane's height range

bool Parallax(const Case& c)
{
  return c.Texture.rfind("parallax-", 0) == 0;
}

vtkImageData* CookieWindow()
{
  static vtkSmartPointer<vtkImageData> map;
  return ReadMap("cookie_window.png", map);
}

// The light textures' scenes (book chapters 23 and 24): a plane lit by a lamp or a spot.
bool LightTextured(const Case& c)
{
  return c.Texture.rfind("lamp-", 0) == 0 || c.Texture.rfind("cookie-", 0) == 0 ||
    c.Texture.rfind("projector-", 0) == 0;
}

// The lamp's VTK attenuation 1 / (1 + d + d^2), and the maps sampled from it over 4 units
const double LampRange = 4.0;
double LampAttenuation(double d)
{
  return 1 / (1 + d + d * d);
}

vtkSmartPointer<vtkImageData> LampMap(int texels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(texels, 1, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int i = 0; i < texels; ++i)
  {
    image->GetPointData()->GetScalars()->SetComponent(
      i, 0, LampAttenuation((i + 0.5) / texels * LampRange));
  }
  return image;
}

// GL's bilinear lookup of the first channel of a 16-bit grey map, repeating both ways
double Grey(vtkImageData* map, double u, double v)
{
  const int* d = map->GetDimensions();
  vtkDataArray* texels = map->GetPointData()->GetScalars();
  const double x = u * d[0] - 0.5, y = v * d[1] - 0.5;
  const double fx = std::floor(x), fy = std::floor(y), a = x - fx, b = y - fy;
  auto texel = [&](int i, int j) {
    i = ((i % d[0]) + d[0]) % d[0];
    j = ((j % d[1]) + d[1]) % d[1];
    return texels->GetComponent(static_cast<vtkIdType>(j) * d[0] + i, 0) / 65535.0;
  };
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  return (1 - b) * ((1 - a) * texel(i, j) + a * texel(i + 1, j)) +
    b * ((1 - a) * texel(i, j + 1) + a * texel(i + 1, j + 1));
}

// Calls f(p, rgba) for every pixel of the capture the surface covers: p its world point (from
// the pixel's depth), rgba what was drawn; the errors f returns (levels 0..1 per channel) are
// summed into the case's RMS and max (in 8-bit levels).
void MeasureSurface(Case& c, vtkRenderer* renderer, vtkFXFloatCapturePass* capture, int width,
  int height, const std::function<void(const double p[3], double want[3])>& model)
{
  double sum = 0, worst = 0;
  int covered = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      const float depth = capture->GetDepth(x, y);
      if (rgba[3] == 0.0f || depth < 0.0f || depth >= 1.0f)
      {
        continue; // the background
      }
      renderer->SetDisplayPoint(x + 0.5, y + 0.5, depth);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      const double p[3] = { w[0] / w[3], w[1] / w[3], w[2] / w[3] };
      double want[3] = { -1, -1, -1 };
      model(p, want);
      if (want[0] < 0)
      {
        continue; // left out by the model
      }
      for (int k = 0; k < 3; ++k)
      {
        const double error = std::abs(static_cast<double>(rgba[k]) - want[k]);
        sum += error * error;
        worst = std::max(worst, error);
      }
      ++covered;
    }
  }
  c.ErrorRms = covered ? std::sqrt(sum / (3 * covered)) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
}

bool DayAndNight(const Case& c)
{
  return c.Texture == "plain-lit" || c.Texture == "day" || c.Texture.rfind("layers-", 0) == 0;
}

// GL's bilinear lookup of the 8-bit map at (u, v): repeat in u, clamp in v
void Bilinear(vtkImageData* map, double u, double v, double rgb[3])
{
  const int* d = map->GetDimensions();
  vtkDataArray* texels = map->GetPointData()->GetScalars();
  const double x = u * d[0] - 0.5, y = v * d[1] - 0.5;
  const double fx = std::floor(x), fy = std::floor(y), a = x - fx, b = y - fy;
  auto texel = [&](int i, int j, int k) {
    i = ((i % d[0]) + d[0]) % d[0];
    j = std::min(std::max(j, 0), d[1] - 1);
    return texels->GetComponent(static_cast<vtkIdType>(j) * d[0] + i, k) / 255.0;
  };
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = (1 - b) * ((1 - a) * texel(i, j, k) + a * texel(i + 1, j, k)) +
      b * ((1 - a) * texel(i, j + 1, k) + a * texel(i + 1, j + 1, k));
  }
}
}

namespace
{
// One size of a family: its baseline (drawn as `plain`), the rows (texture, method, measured
// against the reference or not), and the harness check (the baseline drawn again).
struct Row
{
  const char* Texture;
  const char* Method;
  bool Approximate;
};

void AddFamily(std::vector<Case>& cases, const std::string& scene, const char* baseline,
  const char* plain, int resolution, int triangles, const std::vector<Row>& rows)
{
  Case base;
  base.Scene = scene;
  base.Method = base.Baseline = baseline;
  base.Resolution = resolution;
  base.Triangles = triangles;
  base.Texture = plain;
  cases.push_back(base);
  for (const Row& row : rows)
  {
    Case c = base;
    c.Texture = row.Texture;
    c.Method = row.Method;
    c.Approximate = row.Approximate;
    cases.push_back(c);
  }
  Case twin = HarnessCheck(base);
  twin.Texture = plain;
  cases.push_back(twin);
}
}

std::vector<Case> TextureCases()
{
  std::vector<Case> cases;
  for (int n : { 16, 64, 256, 1000 })
  {
    AddFamily(cases, "textured sphere", "plain VTK unlit (no map)", "none", n, 2 * n * n,
      { { "vtk", "VTK texture (per-vertex coordinates)", true },
        { "linear", "spherical-texture linear", true },
        { "mipmap", "spherical-texture mipmap", true } });
  }
  for (int n : { 16, 64, 256 })
  {
    AddFamily(cases, "day and night sphere", "plain VTK lit (no map)", "plain-lit", n, 2 * n * n,
      { { "day", "VTK texture (the day map alone)", false },
        { "layers-pixel", "texture-layers pixel", false },
        { "layers-vertex", "texture-layers vertex", true } });
  }
  for (int n : { 16, 64, 256 })
  {
    AddFamily(cases, "bumpy sphere", "plain VTK lit (no map)", "bumps-none", n, 2 * n * n,
      { { "bumps-tangents", "normal-map tangents", true },
        { "bumps-derivatives", "normal-map derivatives", true } });
  }
  for (int degrees : { 45, 75 })
  {
    // Resolution: the view's angle off the normal, for the scene
    AddFamily(cases, "parallax plane " + std::to_string(degrees) + " degrees", "plain VTK (no map)",
      "parallax-plain", degrees, 2,
      { { "parallax-none", "no parallax", true },
        { "parallax-book", "parallax book (1 lookup)", true },
        { "parallax-steep-8", "parallax steep 8 (9)", true },
        { "parallax-steep-32", "parallax steep 32 (33)", true },
        { "parallax-relief-8-5", "parallax relief 8+5 (14)", true },
        { "parallax-relief-16-8", "parallax relief 16+8 (25)", true } });
  }
  for (int n : { 16, 64, 256 })
  {
    // chapter 24: VTK's formula as a table, its resolution against its error
    AddFamily(cases, "lamp over a plane", "plain VTK lamp 1/(1+d+d^2)", "lamp-vtk", n, 2 * n * n,
      { { "lamp-map-16", "attenuation map 16 texels", true },
        { "lamp-map-64", "attenuation map 64 texels", true },
        { "lamp-map-256", "attenuation map 256 texels", true } });
    // chapter 23: a spot light's cookie, bilinear (exact against its model) and mipmapped
    AddFamily(cases, "spot through a window", "plain VTK spot (no cookie)", "cookie-none", n,
      2 * n * n,
      { { "cookie-linear", "cookie linear", false }, { "cookie-mipmap", "cookie mipmap", true } });
    // chapter 25: a pass over the picture, its cost against the mesh's
    AddFamily(cases, "projector over a plane", "plain VTK (no projector)", "projector-none", n,
      2 * n * n,
      { { "projector-add", "projector add", false },
        { "projector-modulate", "projector modulate", false } });
  }
  return cases;
}

void Bench::AddLightTextureScene(const Case& c, vtkRenderer* renderer)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, -2, 0);
  plane->SetPoint1(2, -2, 0);
  plane->SetPoint2(-2, 2, 0);
  plane->SetResolution(c.Resolution, c.Resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.85, 0.8);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetFocalPoint(0, 0, 0);
  if (c.Texture.rfind("projector-", 0) == 0)
  {
    light->SetPosition(0.5, -1, 3); // a spot, as the cookie rows', without one
    light->SetConeAngle(50);
  }
  else if (c.Texture.rfind("lamp-", 0) == 0)
  {
    light->SetPosition(0.3, -0.2, 0.8);
    if (c.Texture == "lamp-vtk")
    {
      light->SetAttenuationValues(1, 1, 1);
    }
    else
    {
      vtkNew<vtkFXAttenuationMapEffect> map;
      map->SetLight(light);
      map->SetImage(LampMap(std::stoi(c.Texture.substr(std::string("lamp-map-").size()))));
      map->SetRange(LampRange);
      vtkFXEffectStack::For(actor)->AddEffect(map);
    }
  }
  else
  {
    light->SetPosition(0.2, -0.1, 3);
    light->SetConeAngle(35);
    light->SetExponent(0.5);
    if (c.Texture != "cookie-none")
    {
      vtkNew<vtkFXCookieEffect> cookie;
      cookie->SetLight(light);
      cookie->SetImage(CookieWindow());
      cookie->SetFilter(
        c.Texture == "cookie-linear" ? vtkFXCookieEffect::Linear : vtkFXCookieEffect::Mipmap);
      vtkFXEffectStack::For(actor)->AddEffect(cookie);
    }
  }
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -3, 3.5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
}

void Bench::AddProjector(const Case& c, vtkRenderStepsPass* steps)
{
  if (c.Texture != "projector-add" && c.Texture != "projector-modulate")
  {
    return;
  }
  vtkNew<vtkFXProjectorPass> projector;
  projector->SetOpaquePass(steps->GetOpaquePass());
  projector->SetImage(PlanetMap());
  projector->SetPosition(-1.5, -2, 3);
  projector->SetFocalPoint(0, 0, 0);
  projector->SetViewUp(0, 0, 1);
  projector->SetViewAngle(40);
  projector->SetBlend(
    c.Texture == "projector-add" ? vtkFXProjectorPass::Add : vtkFXProjectorPass::Modulate);
  steps->SetOpaquePass(projector);
}

void Bench::AddParallaxScene(const Case& c, vtkRenderer* renderer)
{
  vtkNew<vtkPlaneSource> plane; // z = 0, u = x + 1/2, v = y + 1/2
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  if (c.Texture != "parallax-plain")
  {
    vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
    if (c.Texture != "parallax-none")
    {
      vtkNew<vtkFXParallaxEffect> parallax;
      parallax->SetImage(CobbleHeights());
      parallax->SetScale(CobbleScale);
      parallax->SetMaxOffset(1.0); // the book's step unclamped: its own error
      if (c.Texture == "parallax-book")
      {
        parallax->SetMethodToBook();
      }
      else
      {
        int steps = 0, refine = 0;
        const bool relief = c.Texture.rfind("parallax-relief-", 0) == 0;
        std::sscanf(c.Texture.c_str() + (relief ? 16 : 15), "%d-%d", &steps, &refine);
        parallax->SetMethod(relief ? vtkFXParallaxEffect::Relief : vtkFXParallaxEffect::Steep);
        parallax->SetNumberOfSteps(steps);
        parallax->SetNumberOfRefinements(refine);
      }
      parallax->PrepareActor(actor);
      stack->AddEffect(parallax);
    }
    vtkNew<vtkFXGlossyTextureEffect> colour; // the height as the colour
    colour->SetImage(CobbleHeights());
    colour->SetFilterToLinear();
    colour->PrepareActor(actor);
    stack->AddEffect(colour);
  }
  const double a = vtkMath::RadiansFromDegrees(static_cast<double>(c.Resolution));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -2.0 * std::sin(a), 2.0 * std::cos(a));
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(22);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCameraClippingRange();
}

void Bench::MeasureParallaxError(Case& c)
{
  vtkNew<vtkRenderer> renderer;
  this->AddParallaxScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);
  const double* eye = renderer->GetActiveCamera()->GetPosition();
  auto field = [](double u, double v) { return CobbleScale * (Grey(CobbleHeights(), u, v) - 0.5); };
  MeasureSurface(
    c, renderer, capture, this->Width, this->Height, [&](const double p[3], double want[3]) {
      double V[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] }; // p on the plane z = 0
      vtkMath::Normalize(V);
      const double u0 = p[0] + 0.5, v0 = p[1] + 0.5;
      const double wu = V[0] / V[2], wv = V[1] / V[2];
      // the true first hit: a march from the top down, then bisection
      const int n = 4000;
      double above = 0.5 * CobbleScale, z = above;
      for (int i = 0; i <= n; ++i)
      {
        z = 0.5 * CobbleScale - CobbleScale * i / n;
        if (z <= field(u0 + z * wu, v0 + z * wv))
        {
          break;
        }
        above = z;
      }
      double below = z;
      for (int k = 0; k < 40 && above > below; ++k)
      {
        const double mid = 0.5 * (above + below);
        (mid <= field(u0 + mid * wu, v0 + mid * wv) ? below : above) = mid;
      }
      z = 0.5 * (above + below);
      want[0] = want[1] = want[2] = Grey(CobbleHeights(), u0 + z * wu, v0 + z * wv);
    });
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}

void Bench::AddTextureScene(const Case& c, vtkRenderer* renderer)
{
  if (Parallax(c))
  {
    this->AddParallaxScene(c, renderer);
    return;
  }
  if (LightTextured(c))
  {
    this->AddLightTextureScene(c, renderer);
    return;
  }
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(c.Resolution);
  sphere->SetPhiResolution(c.Resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(DayAndNight(c) || Bumpy(c));
  if (c.Texture == "vtk")
  {
    vtkNew<vtkTexture> texture;
    texture->SetInputData(PlanetMap());
    texture->InterpolateOn();
    actor->SetTexture(texture);
  }
  else if (c.Texture == "linear" || c.Texture == "mipmap")
  {
    vtkNew<vtkFXSphericalTextureEffect> globe;
    globe->SetImage(PlanetMap());
    globe->SetFilter(c.Texture == "linear" ? vtkFXSphericalTextureEffect::Linear
                                           : vtkFXSphericalTextureEffect::Mipmap);
    vtkFXEffectStack::For(actor)->AddEffect(globe);
  }
  else if (c.Texture == "day")
  {
    vtkNew<vtkTexture> texture;
    texture->SetInputData(PlanetMap());
    texture->InterpolateOn();
    actor->SetTexture(texture);
  }
  else if (c.Texture == "layers-pixel" || c.Texture == "layers-vertex")
  {
    vtkNew<vtkFXTextureLayersEffect> layers;
    layers->SetDayImage(PlanetMap());
    layers->SetNightImage(NightMap());
    layers->SetFilterToLinear(); // as VTK's texture reads the day map
    layers->SetLevel(c.Texture == "layers-pixel" ? vtkFXTextureLayersEffect::Pixel
                                                 : vtkFXTextureLayersEffect::Vertex);
    mapper->Update(); // the coordinates to map
    layers->PrepareActor(actor);
    vtkFXEffectStack::For(actor)->AddEffect(layers);
  }
  else if (c.Texture == "bumps-tangents" || c.Texture == "bumps-derivatives")
  {
    vtkNew<vtkFXNormalMapEffect> bumps;
    bumps->SetImage(ReliefMap());
    bumps->SetStrength(Relief);
    bumps->SetFilterToLinear(); // the error's model reads the full map
    bumps->SetFrame(c.Texture == "bumps-tangents" ? vtkFXNormalMapEffect::Tangents
                                                  : vtkFXNormalMapEffect::Derivatives);
    bumps->PrepareActor(actor);
    vtkFXEffectStack::For(actor)->AddEffect(bumps);
  }
  if (Bumpy(c))
  {
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->SetPositional(false);
    sun->SetPosition(-Sun[0], -Sun[1], -Sun[2]);
    sun->SetFocalPoint(0, 0, 0);
    renderer->AddLight(sun);
  }
  if (DayAndNight(c))
  {
    vtkNew<vtkLight> sun; // from the side: the terminator across the visible side
    sun->SetLightTypeToSceneLight();
    sun->SetPositional(false);
    sun->SetPosition(2.4, 0.2, 1.0);
    sun->SetFocalPoint(0, 0, 0);
    renderer->AddLight(sun);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.2, -2.2, 2.4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
}

void Bench::MeasureTextureError(Case& c)
{
  if (DayAndNight(c) || LightTextured(c))
  {
    this->MeasureLayersError(c); // the picture against its exact twin's
    return;
  }
  if (Parallax(c))
  {
    this->MeasureParallaxError(c);
    return;
  }
  const bool bumpy = Bumpy(c);
  vtkNew<vtkRenderer> renderer;
  this->AddTextureScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);
  MeasureSurface(
    c, renderer, capture, this->Width, this->Height, [&](const double p[3], double want[3]) {
      const double r = std::hypot(p[0], p[1]);
      const double u = std::atan2(p[1], p[0]) / (2 * vtkMath::Pi());
      const double v = 0.5 + std::atan2(p[2], r) / vtkMath::Pi();
      const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (!bumpy)
      {
        Bilinear(PlanetMap(), u, v, want);
        return;
      }
      if (r < 0.25 * length)
      {
        return; // near the poles the east direction turns round (and the map pinches)
      }
      // the relief on the true sphere: its frame at d, the map's normal, diffuse white
      double n[3];
      Bilinear(ReliefMap(), u, v, n);
      double m[3] = { Relief * (2 * n[0] - 1), Relief * (2 * n[1] - 1), 2 * n[2] - 1 };
      vtkMath::Normalize(m);
      const double d[3] = { p[0] / length, p[1] / length, p[2] / length };
      const double east[3] = { -p[1] / r, p[0] / r, 0 };
      double north[3];
      vtkMath::Cross(d, east, north);
      double N[3];
      for (int k = 0; k < 3; ++k)
      {
        N[k] = m[0] * east[k] + m[1] * north[k] + m[2] * d[k];
      }
      vtkMath::Normalize(N);
      double sun[3] = { Sun[0], Sun[1], Sun[2] };
      vtkMath::Normalize(sun);
      want[0] = want[1] = want[2] = std::max(0.0, -vtkMath::Dot(N, sun));
    });
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}
void Bench::MeasureLayersError(Case& c)
{
  // the per-vertex level's picture against the per-pixel one's, both in float; a table of
  // VTK's attenuation against VTK's formula; a mipmapped cookie against the bilinear one
  const std::string exact = c.Texture.rfind("lamp-", 0) == 0 ? "lamp-vtk"
    : c.Texture.rfind("cookie-", 0) == 0                     ? "cookie-linear"
                                                             : "layers-pixel";
  std::vector<float> pictures[2];
  for (int i = 0; i < 2; ++i)
  {
    Case drawn = c;
    drawn.Texture = i == 0 ? exact : c.Texture;
    vtkNew<vtkRenderer> renderer;
    this->AddTextureScene(drawn, renderer);
    vtkNew<vtkRenderStepsPass> steps;
    vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        float rgba[4];
        capture->GetPixel(x, y, rgba);
        pictures[i].insert(pictures[i].end(), rgba, rgba + 4);
      }
    }
    renderer->ReleaseGraphicsResources(this->Window);
    this->Window->GetRenderers()->RemoveAllItems();
  }
  double sum = 0, worst = 0;
  int covered = 0;
  for (size_t p = 0; p + 3 < pictures[0].size(); p += 4)
  {
    if (pictures[0][p + 3] == 0.0f && pictures[1][p + 3] == 0.0f)
    {
      continue; // the background in both
    }
    for (size_t k = 0; k < 3; ++k)
    {
      const double error = std::abs(static_cast<double>(pictures[1][p + k]) - pictures[0][p + k]);
      sum += error * error;
      worst = std::max(worst, error);
    }
    ++covered;
  }
  c.ErrorRms = covered ? std::sqrt(sum / (3 * covered)) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
}
}
}
