// vtkFXAlphaCutoutEffect against a CPU model (GLM, double precision) at every covered pixel: a
// textured plane in front of an opaque one; the front plane's texture coordinates interpolated
// at the ray's hit, GL's bilinear lookup, and then either the texel's colour (alpha at or above
// the threshold: depth written) or what lies behind (below it: discarded), or, blended through
// the per-pixel lists, alpha over what lies behind; the thresholds' extremes and the refusals.
#include "vtkFXAlphaCutoutEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkPlaneSource.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.8, 1.0), Behind(0.2, 0.9, 0.3);

/// RGB smooth, alpha a ramp across s and a wave along t: every alpha from 0 to 1.
glm::dvec4 Ramp(double s, double t)
{
  return glm::dvec4(Smooth(s, t), std::min(1.0, std::max(0.0, s + 0.15 * std::sin(6 * t))));
}

vtkSmartPointer<vtkPolyData> Plane(double z, int resolution)
{
  vtkNew<vtkPlaneSource> plane; // texture coordinates (0, 0) to (1, 1)
  plane->SetOrigin(-0.5, -0.5, z);
  plane->SetPoint1(0.5, -0.5, z);
  plane->SetPoint2(-0.5, 0.5, z);
  plane->SetResolution(resolution, resolution);
  plane->Update();
  return plane->GetOutput();
}

struct Scene : MeshScene
{
  vtkNew<vtkFXAlphaCutoutEffect> Effect;
  vtkSmartPointer<vtkPolyData> Back = Plane(-0.4, 1);
  vtkNew<vtkPolyDataMapper> BackMapper;
  vtkNew<vtkActor> BackActor;

  explicit Scene(bool blend)
    : MeshScene(Plane(0.0, 6), 96, 80)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->SetColor(Colour.x, Colour.y, Colour.z);
    this->Actor->GetProperty()->LightingOff();
    this->BackMapper->SetInputData(this->Back);
    this->BackActor->SetMapper(this->BackMapper);
    this->BackActor->GetProperty()->SetColor(Behind.x, Behind.y, Behind.z);
    this->BackActor->GetProperty()->LightingOff();
    this->Renderer->AddActor(this->BackActor);
    this->Effect->SetFilterToLinear();
    this->Effect->SetBlend(blend);
    if (blend)
    {
      // exact translucency: the per-pixel lists in the translucent step
      vtkNew<vtkFXOrderIndependentPass> oit;
      oit->SetMethodToPerPixelLists();
      oit->SetTranslucentPass(this->Steps->GetTranslucentPass());
      this->Steps->SetTranslucentPass(oit);
    }
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.3, -0.4, 2.2);
    camera->SetFocalPoint(0, 0, -0.1);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
  }

  void Add()
  {
    ASSERT_EQ(this->Effect->PrepareActor(this->Actor), "");
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
  }

  /// Every pixel against the model; the worst channel difference, and how many pixels were cut.
  double Compare(const MapModel& map, double threshold, bool blend, double tolerance, int& cut)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    vtkDataArray* tcoords = this->Mesh->GetPointData()->GetTCoords();
    double worst = 0;
    int beyond = 0;
    cut = 0;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        glm::dvec3 o, d;
        camera.Ray(x, y, o, d);
        const std::optional<Hit> front = Intersect(this->Mesh, o, d);
        const std::optional<Hit> back = Intersect(this->Back, o, d);
        glm::dvec3 want = back ? Behind : glm::dvec3(0.0);
        double depth = back ? camera.WindowDepth(back->Position) : 1.0;
        if (front)
        {
          const glm::dvec4 texel =
            map.Bilinear4(HitCoordinates(tcoords, front->Ids, front->Barycentric));
          if (texel.a >= threshold)
          {
            const glm::dvec3 colour = Colour * glm::dvec3(texel);
            want = blend ? texel.a * colour + (1 - texel.a) * want : colour;
            depth = blend ? depth : camera.WindowDepth(front->Position);
          }
          else
          {
            ++cut;
          }
          // at the threshold a texel's float alpha decides: skip the pixels within 1e-4 of it
          if (std::abs(texel.a - threshold) < 1e-4)
          {
            continue;
          }
        }
        float rgba[4];
        this->Capture->GetPixel(x, y, rgba);
        double off = 0;
        for (int c = 0; c < 3; ++c)
        {
          off = std::max(off, std::abs(rgba[c] - want[c]));
        }
        const double depthOff = std::abs(this->Capture->GetDepth(x, y) - depth);
        if (off > tolerance || depthOff > 1e-5)
        {
          ++beyond; // the planes' rims: pixel centres on an edge
          continue;
        }
        worst = std::max(worst, off);
      }
    }
    EXPECT_LE(beyond, 4) << "pixels beyond " << tolerance << " (or depth beyond 1e-5)";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};
}

//------------------------------------------------------------------------------
TEST(AlphaCutoutEffect, BelowTheThresholdWhatIsBehindShowsAndDepthIsWrittenElsewhere)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(32, 32, VTK_FLOAT, Ramp, 4);
  const MapModel map(image, true);
  for (double threshold : { 0.5, 0.0, 1.0, 0.25 })
  {
    Scene scene(false);
    scene.Effect->SetImage(image);
    scene.Effect->SetThreshold(threshold);
    scene.Add();
    scene.Render();
    int cut = 0;
    const double worst = scene.Compare(map, threshold, false, 2e-5, cut);
    std::cout << "threshold " << threshold << ": worst " << worst << ", " << cut << " pixels cut\n";
    if (threshold == 0.0)
    {
      EXPECT_EQ(cut, 0);
    }
    else
    {
      EXPECT_GT(cut, 100);
    }
  }
}

TEST(AlphaCutoutEffect, BlendedTheAlphaIsTheOpacityThroughThePerPixelLists)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(32, 32, VTK_FLOAT, Ramp, 4);
  Scene scene(true);
  scene.Effect->SetImage(image);
  scene.Effect->SetThreshold(0.0);
  scene.Add();
  EXPECT_TRUE(scene.Actor->GetForceTranslucent());
  scene.Render();
  int cut = 0;
  const double worst = scene.Compare(MapModel(image, true), 0.0, true, 1e-4, cut);
  std::cout << "blended through the per-pixel lists: worst " << worst << "\n";
}

TEST(AlphaCutoutEffect, AMeshWithoutTextureCoordinatesIsRefused)
{
  vtkNew<vtkSphereSource> plain;
  plain->Update();
  MeshScene scene(plain->GetOutput(), 8, 8);
  vtkNew<vtkFXAlphaCutoutEffect> effect;
  effect->BlendOn();
  EXPECT_EQ(effect->PrepareActor(scene.Actor), "the mesh has no point texture coordinates");
  EXPECT_FALSE(scene.Actor->GetForceTranslucent()) << "a refused actor is left as it was";
}
