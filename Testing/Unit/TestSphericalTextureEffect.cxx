// vtkFXSphericalTextureEffect against a CPU model (GLM, double precision) at every covered
// pixel: the direction from the centre to the point the pixel's ray hits, in the map's frame,
// to the map's coordinates (atan2), then GL's bilinear lookup (repeat across, clamp up and
// down), as the diffuse and ambient colour of VTK's Phong model with the highlight apart
// (chapter 17). Also: the poles and the date line, where VTK's own texturing through
// per-vertex coordinates goes wrong (its error measured here), the mipmapped lookup without a
// seam, the map's precision (16-bit, float), frames and transforms, the extremes, and the
// image reader and the refusals.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXImageReader.h"
#include "vtkFXSphericalTextureEffect.h"
#include "vtkfxParameterDescription.h"
#include "vtkfxParameters.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkTextureObject.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.8, 1.0);
const double Ka = 0.2, Kd = 0.7, Ks = 0.6, Shininess = 20;

struct Scene : MeshScene
{
  vtkNew<vtkFXSphericalTextureEffect> Effect;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->SetColor(Colour.x, Colour.y, Colour.z);
    this->Effect->SetFilterToLinear();
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
    this->Look(glm::dvec3(1.4, -1.6, 0.9));
  }

  void Look(const glm::dvec3& from, const glm::dvec3& up = glm::dvec3(0, 0, 1))
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(from.x, from.y, from.z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(up.x, up.y, up.z);
    this->Renderer->ResetCamera();
  }

  void Lit()
  {
    vtkProperty* p = this->Actor->GetProperty();
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    p->SetSpecularColor(1, 0.9, 0.7);
    vtkNew<vtkLight> point;
    point->SetLightTypeToSceneLight();
    point->SetPositional(true);
    point->SetConeAngle(180);
    point->SetPosition(1.5, -0.5, 1.5);
    point->SetAttenuationValues(0.7, 0.2, 0.05);
    this->Renderer->AddLight(point);
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(-1, -2, 0.5);
    sun->SetFocalPoint(0, 0, 0);
    sun->SetColor(0.8, 0.9, 1.0);
    sun->SetIntensity(0.6);
    this->Renderer->AddLight(sun);
  }

  /// Every covered pixel against the model; the worst channel difference.
  double Compare(const MapModel& map, double tolerance, bool lit = false)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const glm::dmat4 toData = glm::inverse(model);
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    double frame[3][3];
    this->Effect->GetFrame(frame);
    const glm::dmat3 toMap =
      glm::transpose(glm::dmat3(glm::dvec3(frame[0][0], frame[0][1], frame[0][2]),
        glm::dvec3(frame[1][0], frame[1][1], frame[1][2]),
        glm::dvec3(frame[2][0], frame[2][1], frame[2][2])));
    glm::dvec3 centre(
      this->Effect->GetCenter()[0], this->Effect->GetCenter()[1], this->Effect->GetCenter()[2]);
    if (this->Effect->GetAutomaticCenter())
    {
      const double* b = this->Mesh->GetBounds();
      centre = glm::dvec3(b[0] + b[1], b[2] + b[3], b[4] + b[5]) * 0.5;
    }
    const glm::dvec3 ks = glm::dvec3(1, 0.9, 0.7) * Ks;
    double worst = 0;
    int covered = 0, mismatches = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit || rgba[3] == 0.0f)
        {
          // pixel centres on the rim, or on an edge or vertex GL's rule gives to no triangle
          // (plain VTK leaves those too)
          mismatches += !hit ? (rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0) : 1;
          return;
        }
        const glm::dvec3 data(toData * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 texel = map.Bilinear(MapModel::Coordinates(toMap * (data - centre)));
        glm::dvec3 want = Colour * texel;
        if (lit)
        {
          const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
          const glm::dvec3 V = camera.ToViewer(hit->Position);
          const bool front = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
          const glm::dvec3 N = ViewNormal(*hit, model, camera.View) * (front ? 1.0 : -1.0);
          glm::dvec3 d(0.0), s(0.0);
          AddLights(lights, N, V, P, Shininess, d, s);
          want = (Ka + Kd * d) * Colour * texel + s * ks;
        }
        ++covered;
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(rgba[c] - want[c]));
          EXPECT_NEAR(rgba[c], want[c], tolerance) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_GT(covered, this->Width * this->Height / 8);
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim or an edge may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};

vtkSmartPointer<vtkPolyData> Sphere(int resolution, double radius = 0.5)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->SetRadius(radius);
  s->Update();
  return s->GetOutput();
}

}

//------------------------------------------------------------------------------
TEST(SphericalTextureEffect, UnlitMatchesTheBilinearModel)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  Scene scene(Sphere(48));
  scene.Actor->GetProperty()->LightingOff();
  scene.Effect->SetImage(image);
  scene.Render();
  const double worst = scene.Compare(MapModel(image), 2e-5);
  std::cout << "unlit, float map, linear: worst " << worst << "\n";
}

TEST(SphericalTextureEffect, LitMapIsTheDiffuseColourAndTheHighlightStaysApart)
{
  // chapter 17: (ambient + diffuse) times the texel, plus the highlight in its own colour;
  // VTK's own texture would multiply the highlight too
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  Scene scene(Sphere(48));
  scene.Lit();
  scene.Effect->SetImage(image);
  scene.Render();
  const double worst = scene.Compare(MapModel(image), 4e-5, true);
  std::cout << "lit (2 lights), float map: worst " << worst << "\n";
}

namespace
{
/// The worst colour error of VTK's own texture (bilinear, through the mesh's per-vertex texture
/// coordinates) against the per-pixel model, near the poles (latitude above 60), near the prime
/// meridian (longitude within 30 of 0, where the coordinates of a mesh whose points are shared
/// across it jump from 1 to 0) and elsewhere, seen from `from`.
struct RegionErrors
{
  double Poles = 0, Seam = 0, Elsewhere = 0;
};

RegionErrors VertexCoordinateErrors(vtkPolyData* mesh, vtkImageData* image, const glm::dvec3& from)
{
  const MapModel map(image);
  Scene scene(mesh);
  scene.Actor->GetProperty()->LightingOff();
  vtkFXEffectStack::For(scene.Actor)->RemoveEffect(scene.Effect);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOn();
  scene.Actor->SetTexture(texture);
  scene.Look(from, glm::dvec3(0, 1, 0.3));
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  RegionErrors e;
  ForEachPixel(camera, scene.Mesh, glm::dmat4(1.0), scene.Width, scene.Height, scene.Capture.Get(),
    [&](int, int, const std::optional<Hit>& hit, const float* rgba) {
      if (!hit || rgba[3] == 0.0f)
      {
        return;
      }
      const glm::dvec2 uv = MapModel::Coordinates(hit->Position);
      const glm::dvec3 want = Colour * map.Bilinear(uv);
      double worst = 0;
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(rgba[c] - want[c]));
      }
      double& region = std::abs(uv.y - 0.5) > 1.0 / 3 ? e.Poles
        : std::abs(uv.x) < 1.0 / 12                   ? e.Seam
                                                      : e.Elsewhere;
      region = std::max(region, worst);
    });
  return e;
}
}

TEST(SphericalTextureEffect, PolesAndTheDateLineAreExactWhereVertexCoordinatesAreNot)
{
  // the per-pixel direction reads the map right at the north pole and across the date line,
  // on a coarse mesh (12 x 12) whose fan of pole triangles pinches per-vertex coordinates
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  const MapModel map(image);
  const glm::dvec3 pole(0.3, -0.2, 2.0), dateLine(-2.0, 0.1, 0.3);
  for (const glm::dvec3& from : { pole, dateLine })
  {
    Scene scene(TexturedSphere(12));
    scene.Actor->GetProperty()->LightingOff();
    scene.Effect->SetImage(image);
    scene.Look(from, glm::dvec3(0, 1, 0.3));
    scene.Render();
    const double worst = scene.Compare(map, 2e-5);
    std::cout << (from.z > 1 ? "north pole" : "date line") << ", 12 x 12 mesh: worst " << worst
              << "\n";
  }

  // VTK's own texture, the cheap way, against the same model: vtkTexturedSphereSource's
  // coordinates (its seam's points doubled) pinch at the poles; coordinates computed at the
  // points of vtkSphereSource's mesh, whose points are shared across longitude 0, squeeze the
  // whole map into the triangles across it
  // (8-bit: vtkTexture maps the scalars of other types through a lookup table)
  vtkSmartPointer<vtkImageData> bytes = MakeImage(64, 32, VTK_UNSIGNED_CHAR, Smooth);
  const RegionErrors textured = VertexCoordinateErrors(TexturedSphere(12), bytes, pole);
  vtkSmartPointer<vtkPolyData> naive = Sphere(12);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  for (vtkIdType i = 0; i < naive->GetNumberOfPoints(); ++i)
  {
    double p[3];
    naive->GetPoint(i, p);
    glm::dvec2 uv = MapModel::Coordinates(glm::dvec3(p[0], p[1], p[2]));
    tcoords->InsertNextTuple2(uv.x < 0 ? uv.x + 1 : uv.x, uv.y);
  }
  naive->GetPointData()->SetTCoords(tcoords);
  const RegionErrors seam = VertexCoordinateErrors(naive, bytes, glm::dvec3(2.0, -0.1, 0.3));
  std::cout << "VTK's texture through vtkTexturedSphereSource's coordinates (12 x 12), worst: "
            << "poles " << textured.Poles << ", elsewhere " << textured.Elsewhere << "\n"
            << "VTK's texture through coordinates at shared seam points (12 x 12), worst: "
            << "longitude 0 " << seam.Seam << ", elsewhere " << seam.Elsewhere << "\n";
  EXPECT_GT(textured.Poles, 0.05) << "the pinch the effect removes";
  EXPECT_GT(seam.Seam, 0.3) << "the seam the effect removes";
  EXPECT_LT(textured.Elsewhere, textured.Poles);
}

TEST(SphericalTextureEffect, MipmapsShowNoSeamAtTheDateLineOrThePrimeMeridian)
{
  // a map large against the sphere on screen, so that mipmaps are read: red smooth, its mean
  // (0.5) far from its value at longitudes 0 (0.95) and 180 (0.05), where a lookup whose
  // gradient saw the jump of u would read the coarsest level, the mean, in a column of
  // pixels; green a checker of single texels, which only the mipmaps average away; blue the
  // latitude, 1 at the north pole, where a filter sized by the longitudes' convergence would
  // blur in the lower latitudes (a spot of the mean)
  vtkSmartPointer<vtkImageData> image =
    MakeImage(1024, 512, VTK_UNSIGNED_CHAR, [](double s, double t) {
      const int i = static_cast<int>(s * 1024), j = static_cast<int>(t * 512);
      return glm::dvec3(0.5 + 0.45 * std::cos(2 * M_PI * s), (i + j) % 2, t);
    });
  for (const glm::dvec3& from :
    { glm::dvec3(2.5, 0.3, 0.4), glm::dvec3(-2.5, -0.3, 0.4), glm::dvec3(0.3, -0.2, 2.5) })
  {
    Scene scene(Sphere(64));
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(1, 1, 1);
    scene.Effect->SetImage(image);
    scene.Look(from);
    scene.Render();
    const std::vector<float> linear = scene.Capture->GetRGBA();
    scene.Effect->SetFilterToMipmap();
    scene.Render();
    const std::vector<float> mipmapped = scene.Capture->GetRGBA();
    // away from the limb (N.V above 0.5): at grazing angles the isotropic filter rightly
    // averages many longitudes, seam or not
    double red = 0, green = 0, blue = 0;
    const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
    const double* eye = scene.Renderer->GetActiveCamera()->GetPosition();
    ForEachPixel(camera, scene.Mesh, glm::dmat4(1.0), scene.Width, scene.Height,
      scene.Capture.Get(), [&](int x, int y, const std::optional<Hit>& hit, const float*) {
        if (!hit ||
          glm::dot(glm::normalize(hit->Normal),
            glm::normalize(glm::dvec3(eye[0], eye[1], eye[2]) - hit->Position)) < 0.5)
        {
          return;
        }
        const size_t i = 4 * (static_cast<size_t>(y) * scene.Width + x);
        red = std::max(red, std::abs(static_cast<double>(linear[i]) - mipmapped[i]));
        green = std::max(green, std::abs(static_cast<double>(linear[i + 1]) - mipmapped[i + 1]));
        blue = std::max(blue, std::abs(static_cast<double>(linear[i + 2]) - mipmapped[i + 2]));
      });
    const bool pole = from.z > 1;
    std::cout << "mipmapped against linear, facing "
              << (pole            ? "the north pole"
                     : from.x > 0 ? "longitude 0"
                                  : "longitude 180")
              << ": red (smooth) worst " << red << ", green (texel checker) worst " << green
              << ", blue (latitude) worst " << blue << "\n";
    // the levels of detail of a smooth map differ little; the mean would differ by 0.45
    if (!pole) // (at the pole every longitude meets: red there is the pixel centre's)
    {
      EXPECT_LT(red, 0.02);
    }
    EXPECT_LT(blue, 0.02);
    EXPECT_GT(green, 0.2) << "the mipmaps were read";
  }
}

TEST(SphericalTextureEffect, SixteenBitAndFloatMapsKeepTheirPrecision)
{
  // one texel value between two 8-bit levels, read back in float
  const double grey = 30001.0 / 65535.0;
  for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT })
  {
    vtkSmartPointer<vtkImageData> image =
      MakeImage(4, 2, type, [&](double, double) { return glm::dvec3(grey); });
    Scene scene(Sphere(24));
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(1, 1, 1);
    scene.Effect->SetImage(image);
    scene.Render();
    float rgba[4];
    scene.Capture->GetPixel(scene.Width / 2, scene.Height / 2, rgba);
    // 8 bits would be 1/510 away at worst; 16-bit normalized and float within 1e-5
    EXPECT_NEAR(rgba[0], grey, 1e-5) << (type == VTK_FLOAT ? "float" : "16-bit");
  }
}

TEST(SphericalTextureEffect, GreyMapsAndTexturesGiveTheSamePicture)
{
  // one component: a grey colour (swizzled); through a vtkTexture's input: the same picture
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 16, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int i = 0; i < 32 * 16; ++i)
  {
    image->GetPointData()->GetScalars()->SetComponent(i, 0, Smooth((i % 32 + 0.5) / 32, 0.5).x);
  }
  Scene scene(Sphere(32));
  scene.Actor->GetProperty()->LightingOff();
  scene.Effect->SetImage(image);
  scene.Render();
  scene.Compare(MapModel(image), 2e-5);
  const std::vector<float> direct = scene.Capture->GetRGBA();
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  scene.Effect->SetTexture(texture);
  EXPECT_EQ(scene.Effect->GetImage(), nullptr);
  scene.Render();
  EXPECT_EQ(scene.Capture->GetRGBA(), direct);
}

TEST(SphericalTextureEffect, FramesCentresAndTransformsMoveTheMapWithTheData)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  const MapModel map(image);
  // the pole along (1, 1, 0), longitude 0 along z, an off-centre sphere, an actor turned,
  // moved and scaled: the map stays on the data
  vtkSmartPointer<vtkPolyData> mesh = Sphere(40, 0.4);
  vtkNew<vtkTransform> move;
  move->Translate(0.3, -0.2, 0.1);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    mesh->GetPoints()->SetPoint(i, p[0] + 0.3, p[1] - 0.2, p[2] + 0.1);
  }
  Scene scene(mesh);
  scene.Actor->GetProperty()->LightingOff();
  scene.Effect->SetImage(image);
  scene.Effect->SetPole(1, 1, 0);
  scene.Effect->SetPrime(0, 0.2, 1); // made perpendicular to the pole
  scene.Actor->SetOrientation(20, -35, 60);
  scene.Actor->SetPosition(-0.2, 0.1, 0.3);
  scene.Actor->SetScale(1.3);
  scene.Render();
  // the turned, scaled view in float: 1e-4 of direction, times the map's gradient
  const double automatic = scene.Compare(map, 3e-4);
  scene.Effect->SetCenter(0.35, -0.2, 0.1); // off the centre: another map
  EXPECT_FALSE(scene.Effect->GetAutomaticCenter());
  scene.Render();
  const double given = scene.Compare(map, 3e-4);
  std::cout << "frame, transform: worst " << automatic << " (bounds' centre), " << given
            << " (a centre given)\n";
}

TEST(SphericalTextureEffect, TinyAndHugeCoordinates)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  for (double scale : { 1e-6, 1e6 })
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere(32, 0.5 * scale);
    Scene scene(mesh);
    scene.Actor->GetProperty()->LightingOff();
    scene.Effect->SetImage(image);
    scene.Look(glm::dvec3(1.4, -1.6, 0.9) * scale);
    scene.Render();
    const double worst = scene.Compare(MapModel(image), 2e-4);
    std::cout << "radius " << 0.5 * scale << ": worst " << worst << "\n";
  }
}

TEST(SphericalTextureEffect, OneTexelOnePixelAndALargeViewport)
{
  // a 1 x 1 map is one colour everywhere, poles and seam included
  vtkSmartPointer<vtkImageData> one =
    MakeImage(1, 1, VTK_FLOAT, [](double, double) { return glm::dvec3(0.25, 0.5, 0.75); });
  {
    Scene scene(Sphere(24));
    scene.Actor->GetProperty()->LightingOff();
    scene.Effect->SetImage(one);
    scene.Render();
    scene.Compare(MapModel(one), 1e-6);
  }
  // a 1 x 1 viewport and a 4096 x 4096 one (the centre and the corner pixels)
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  for (int size : { 1, 4096 })
  {
    Scene scene(Sphere(24), size, size);
    scene.Actor->GetProperty()->LightingOff();
    scene.Effect->SetImage(image);
    scene.Look(glm::dvec3(0, -2, 0));
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    float rgba[4];
    scene.Capture->GetPixel(size / 2, size / 2, rgba);
    // the pixel looks at the sphere's point nearest the camera: longitude -90, latitude 0
    const glm::dvec3 want = Colour * MapModel(image).Bilinear(MapModel::Coordinates({ 0, -1, 0 }));
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(rgba[c], want[c], 2e-3) << size << " x " << size; // a facet, not the sphere
    }
  }
}

TEST(SphericalTextureEffect, AChangedImageIsUploadedAgain)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(8, 4, VTK_FLOAT, Smooth);
  Scene scene(Sphere(24));
  scene.Actor->GetProperty()->LightingOff();
  scene.Effect->SetImage(image);
  scene.Render();
  vtkDataArray* texels = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < texels->GetNumberOfTuples(); ++i)
  {
    texels->SetTuple3(i, 0.1, 0.6, 0.3);
  }
  texels->Modified();
  scene.Render();
  scene.Compare(MapModel(image), 1e-6);
}

TEST(SphericalTextureEffect, WithoutAUsableMapItIsIdleAndSaysWhy)
{
  struct Bad
  {
    vtkSmartPointer<vtkImageData> Image;
    const char* Says;
  };
  auto empty = vtkSmartPointer<vtkImageData>::New();
  auto integers = vtkSmartPointer<vtkImageData>::New();
  integers->SetDimensions(4, 4, 1);
  integers->AllocateScalars(VTK_INT, 3);
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(4, 4, 3);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (const Bad& bad : { Bad{ nullptr, "it has no map (map=FILE, or SetImage / SetTexture)" },
         Bad{ empty, "its map is unusable: an empty image" },
         Bad{ integers,
           "its map is unusable: 3 components of type int (vtkfx takes 1 to 4 of unsigned char, "
           "unsigned short or float)" },
         Bad{ volume, "its map is unusable: a volume (3 slices), not an image" } })
  {
    Scene scene(Sphere(24));
    scene.Effect->SetImage(bad.Image);
    CapturedMessages messages;
    scene.Render();
    const std::vector<float> withBadMap = scene.Capture->GetRGBA();
    scene.Render(); // said once
    EXPECT_EQ(messages.Errors(), 0);
    EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
    EXPECT_NE(
      messages.Text().find(std::string("spherical-texture on vtkOpenGLActor")), std::string::npos)
      << messages.Text();
    EXPECT_NE(messages.Text().find(std::string("changes nothing: ") + bad.Says), std::string::npos)
      << messages.Text();
    // drawn as plain VTK draws it
    vtkFXEffectStack::For(scene.Actor)->RemoveEffect(scene.Effect);
    scene.Render();
    EXPECT_EQ(scene.Capture->GetRGBA(), withBadMap);
  }
}

TEST(SphericalTextureEffect, AMapLargerThanGLTakesIsRefusedNamingTheLimit)
{
  Scene scene(Sphere(24));
  scene.Render(); // a context to ask
  const int limit = vtkTextureObject::GetMaximumTextureSize(
    vtkOpenGLRenderWindow::SafeDownCast(scene.Window.Get()));
  ASSERT_GT(limit, 0);
  auto wide = vtkSmartPointer<vtkImageData>::New();
  wide->SetDimensions(limit + 1, 1, 1);
  wide->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  scene.Effect->SetImage(wide);
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("its map is " + std::to_string(limit + 1) +
              " x 1 pixels, more than this GL's texture limit of " + std::to_string(limit) +
              " a side (GL_MAX_TEXTURE_SIZE)"),
    std::string::npos)
    << messages.Text();
}

TEST(SphericalTextureEffect, SettersRefuseWhatIsNotADirection)
{
  vtkNew<vtkFXSphericalTextureEffect> effect;
  CapturedMessages messages;
  effect->SetPole(0, 0, 0);
  effect->SetPrime(NAN, 0, 1);
  effect->SetCenter(INFINITY, 0, 0);
  EXPECT_EQ(messages.Errors(), 3);
  EXPECT_NE(messages.Text().find("spherical-texture: Pole (0, 0, 0) must be a finite direction, "
                                 "not zero; it stays (0, 0, 1)"),
    std::string::npos)
    << messages.Text();
  EXPECT_TRUE(effect->GetAutomaticCenter());
  // a prime along the pole: longitude 0 towards the data axis least along it
  effect->SetPrime(0, 0, 5);
  double frame[3][3];
  effect->GetFrame(frame);
  EXPECT_DOUBLE_EQ(frame[0][0], 1.0);
  EXPECT_DOUBLE_EQ(frame[2][2], 1.0);
}

//------------------------------------------------------------------------------
namespace
{
std::string TemporaryFile(const std::string& name)
{
  return std::string(VTKFX_TEST_OUTPUT_DIR) + "/spherical_texture_" + name;
}

// Writes w x h pixels of `channels` of `type` (top row first, as files hold them) with OIIO.
void WriteFile(const std::string& path, int w, int h, int channels, const OIIO::TypeDesc& type,
  const std::function<double(int x, int y, int c)>& value)
{
  std::vector<float> pixels;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        pixels.push_back(static_cast<float>(value(x, y, c)));
      }
    }
  }
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1); // the values stored as given, alpha or not
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  out->close();
}
}

TEST(ImageReader, FilesKeepTheirPrecisionAndRowsRunBottomToTop)
{
  struct File
  {
    std::string Name;
    OIIO::TypeDesc Type;
    int Channels, ScalarType;
    double Step; ///< the smallest value the file holds apart from 0
  };
  for (const File& f : { File{ "rgb8.png", OIIO::TypeDesc::UINT8, 3, VTK_UNSIGNED_CHAR, 1 / 255.0 },
         File{ "rgba16.png", OIIO::TypeDesc::UINT16, 4, VTK_UNSIGNED_SHORT, 1 / 65535.0 },
         File{ "grey16.tif", OIIO::TypeDesc::UINT16, 1, VTK_UNSIGNED_SHORT, 1 / 65535.0 },
         File{ "rgb.exr", OIIO::TypeDesc::HALF, 3, VTK_FLOAT, 1 / 1024.0 },
         File{ "rgb32.tif", OIIO::TypeDesc::FLOAT, 3, VTK_FLOAT, 1e-7 },
         File{ "rgb.jpg", OIIO::TypeDesc::UINT8, 3, VTK_UNSIGNED_CHAR, 1 / 255.0 } })
  {
    const std::string path = TemporaryFile(f.Name);
    // the top row bright (1 in every channel), the others a ramp of the smallest steps
    WriteFile(path, 5, 3, f.Channels, f.Type,
      [&](int x, int y, int) { return y == 0 ? 1.0 : f.Step * (x + 1); });
    vtkNew<vtkFXImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    EXPECT_STREQ(reader->GetErrorText(), "") << f.Name;
    const int* d = image->GetDimensions();
    EXPECT_EQ(d[0], 5);
    EXPECT_EQ(d[1], 3);
    vtkDataArray* a = image->GetPointData()->GetScalars();
    ASSERT_TRUE(a) << f.Name;
    EXPECT_EQ(a->GetDataType(), f.ScalarType) << f.Name;
    EXPECT_EQ(a->GetNumberOfComponents(), f.Channels) << f.Name;
    const double scale = f.ScalarType == VTK_UNSIGNED_CHAR ? 255
      : f.ScalarType == VTK_UNSIGNED_SHORT                 ? 65535
                                                           : 1;
    const bool lossy = f.Name == "rgb.jpg";
    // VTK's row 2 is the file's top row
    EXPECT_NEAR(a->GetComponent(2 * 5 + 3, 0) / scale, 1.0, lossy ? 0.05 : 1e-7) << f.Name;
    if (!lossy)
    {
      EXPECT_NEAR(a->GetComponent(0 * 5 + 0, 0) / scale, f.Step, f.Step * 1e-3) << f.Name;
      EXPECT_NEAR(a->GetComponent(1 * 5 + 4, 0) / scale, 5 * f.Step, f.Step * 1e-3) << f.Name;
    }
  }
}

TEST(ImageReader, BadFilesNameTheProblem)
{
  const std::string text = TemporaryFile("not_an_image.png");
  std::ofstream(text) << "this is not a PNG\n";
  const std::string empty = TemporaryFile("empty.png");
  std::ofstream(empty).close();
  struct Bad
  {
    std::string Path, Says;
  };
  for (const Bad& bad : { Bad{ TemporaryFile("missing.png"), "no such file" },
         Bad{ VTKFX_TEST_OUTPUT_DIR, "not a regular file" }, Bad{ text, "" }, Bad{ empty, "" } })
  {
    vtkNew<vtkFXImageReader> reader;
    reader->SetFileName(bad.Path.c_str());
    CapturedMessages messages;
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << bad.Path;
    EXPECT_STRNE(reader->GetErrorText(), "") << bad.Path;
    if (!bad.Says.empty())
    {
      EXPECT_STREQ(reader->GetErrorText(), bad.Says.c_str());
    }
    EXPECT_GE(messages.Errors(), 1) << bad.Path;
    EXPECT_NE(
      messages.Text().find("'" + bad.Path + "': " + reader->GetErrorText()), std::string::npos)
      << messages.Text();
    // the factories' one line, as vtkfx-render exits 2 with it
    try
    {
      vtkfx::ReadImageParameter(bad.Path, "--effect spherical-texture:map");
      ADD_FAILURE() << "no error for " << bad.Path;
    }
    catch (const vtkfx::UsageError& error)
    {
      EXPECT_EQ(std::string(error.what()),
        "--effect spherical-texture:map: '" + bad.Path + "': " + reader->GetErrorText());
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
    }
  }
}

TEST(ImageReader, AbsurdlyLargeImagesAreRefusedBeforeTheirPixelsAreRead)
{
  // a header saying 70000 x 2 pixels: refused from the header, no 1 GiB allocated
  const std::string path = TemporaryFile("too_wide.tif");
  WriteFile(path, 70000, 2, 1, OIIO::TypeDesc::UINT8, [](int, int, int) { return 0.5; });
  vtkNew<vtkFXImageReader> reader;
  reader->SetFileName(path.c_str());
  CapturedMessages messages;
  reader->Update();
  EXPECT_STREQ(reader->GetErrorText(),
    "70000 x 2 pixels, more than vtkfx reads (at most 65536 a side and 1 GiB of pixels)");
  std::remove(path.c_str());
}
