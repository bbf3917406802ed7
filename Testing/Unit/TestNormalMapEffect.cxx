// vtkFXNormalMapEffect against CPU models (GLM, double precision) at every covered pixel: a
// plane facing the camera whose map holds one tilted normal draws cos t under the headlight
// (the check); on a sphere, the point tangents' frame interpolated, and the triangles'
// cotangent frame, each turning the map's normal, lit by VTK's Phong model; both frames against
// the true sphere's (the methods' own error); a mirrored mapping; the refusals and extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXNormalMapEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkLight.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.85, 1.0), SpecularColour(1.0, 0.9, 0.7);
const double Ka = 0.1, Kd = 0.8, Ks = 0.4, Shininess = 20;

/// A map of one local normal n, rgb = (n + 1) / 2 (or, ag, a = (n_x + 1) / 2, g = (n_y + 1) / 2).
vtkSmartPointer<vtkImageData> ConstantMap(const glm::dvec3& n, bool ag = false)
{
  return MakeImage(
    4, 4, VTK_FLOAT,
    [&](double, double) {
      const glm::dvec3 e = 0.5 * (n + 1.0);
      return ag ? glm::dvec4(0.0, e.y, 0.0, e.x) : glm::dvec4(e, 1.0);
    },
    4);
}

/// Smooth bumps: the local normal tilts by up to about 30 degrees, turning round as u and v
/// change, so that a swapped or mirrored frame axis shows.
glm::dvec3 Bumps(double s, double t)
{
  const glm::dvec3 n = glm::normalize(
    glm::dvec3(0.5 * std::sin(6 * M_PI * s), 0.5 * std::cos(4 * M_PI * t) * std::sin(M_PI * t), 1));
  return 0.5 * (n + 1.0);
}

/// The map's local normal as the effect decodes it from a bilinear texel (rgb), strength s.
glm::dvec3 Decode(const glm::dvec4& texel, double s)
{
  const glm::dvec3 m = 2.0 * glm::dvec3(texel) - 1.0;
  const glm::dvec3 n(s * m.x, s * m.y, m.z);
  return glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
}

/// n_x T + n_y B + n_z N with T and B made orthogonal to N and normalized (the effect's turn).
glm::dvec3 Turn(const glm::dvec3& N, glm::dvec3 T, glm::dvec3 B, const glm::dvec3& n)
{
  T = glm::normalize(T - N * glm::dot(N, T));
  B = glm::normalize(B - N * glm::dot(N, B));
  return glm::normalize(n.x * T + n.y * B + n.z * N);
}

vtkSmartPointer<vtkPolyData> Plane(int resolution, bool mirrored = false)
{
  vtkNew<vtkPlaneSource> plane; // in z = 0, texture coordinates (0, 0) to (1, 1) along x, y
  plane->SetOrigin(-0.5, -0.5, 0);
  plane->SetPoint1(0.5, -0.5, 0);
  plane->SetPoint2(-0.5, 0.5, 0);
  plane->SetResolution(resolution, resolution);
  plane->Update();
  vtkPolyData* mesh = plane->GetOutput();
  if (mirrored) // u grows towards -x: a mirrored mapping
  {
    vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
    for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
    {
      tcoords->SetComponent(i, 0, 1 - tcoords->GetComponent(i, 0));
    }
  }
  return mesh;
}

struct Scene : MeshScene
{
  vtkNew<vtkFXNormalMapEffect> Effect;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Effect->SetFilterToLinear();
  }

  /// The material of the sphere scenes (the plane scenes: diffuse 1, nothing else).
  void Material()
  {
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    p->SetSpecularColor(SpecularColour.x, SpecularColour.y, SpecularColour.z);
  }

  void Diffuse()
  {
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(1, 1, 1);
    p->SetAmbient(0);
    p->SetDiffuse(1);
    p->SetSpecular(0);
  }

  void Look(const glm::dvec3& from, const glm::dvec3& up)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(from.x, from.y, from.z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(up.x, up.y, up.z);
    this->Renderer->ResetCamera();
  }

  void AddLight(const glm::dvec3& position)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetPosition(position.x, position.y, position.z);
    light->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(light);
  }

  void Add()
  {
    ASSERT_EQ(this->Effect->PrepareActor(this->Actor), "");
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
  }

  /// The mesh drawn: the mapper's input (PrepareActor may have replaced it with a copy that
  /// has tangents).
  vtkPolyData* Drawn() { return vtkPolyData::SafeDownCast(this->Mapper->GetInput()); }

  /// Every covered pixel against `want(hit, view-space P, V, N)` (a colour); the worst channel
  /// difference; at most `allowed` pixels beyond `tolerance`.
  template <class Want>
  double Compare(double tolerance, const Want& want, int allowed = 2)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    double worst = 0;
    int covered = 0, mismatches = 0, beyond = 0;
    ForEachPixel(camera, this->Drawn(), model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit || rgba[3] == 0.0f)
        {
          mismatches += !hit ? (rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0) : 1;
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        N = glm::dot(N, V) < 0 ? -N : N; // the side seen
        const glm::dvec3 c = want(*hit, P, V, N);
        ++covered;
        double off = 0;
        for (int k = 0; k < 3; ++k)
        {
          off = std::max(off, std::abs(rgba[k] - c[k]));
        }
        if (off > tolerance)
        {
          ++beyond;
          if (beyond <= 4)
          {
            std::cout << "  pixel " << x << "," << y << " off by " << off << "\n";
          }
          return;
        }
        worst = std::max(worst, off);
      });
    EXPECT_LE(beyond, allowed) << "pixels beyond " << tolerance;
    EXPECT_GT(covered, this->Width * this->Height / 8);
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim or an edge may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }

  /// VTK's Phong model at a pixel with the turned normal Nt.
  glm::dvec3 Phong(const glm::dvec3& P, const glm::dvec3& V, const glm::dvec3& Nt) const
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    glm::dvec3 d(0.0), s(0.0);
    AddLights(ViewLights(this->Renderer, camera.View), Nt, V, P, Shininess, d, s);
    return (Ka + Kd * d) * Colour + Ks * SpecularColour * s;
  }

  /// The texture coordinates at a hit, interpolated.
  glm::dvec2 UV(const Hit& hit)
  {
    return HitCoordinates(this->Drawn()->GetPointData()->GetTCoords(), hit.Ids, hit.Barycentric);
  }
};

/// The frame the effect's Derivatives mode finds on a hit's triangle, from its vertices alone:
/// the in-plane gradients g of u and v, (n_f x g) x N (what the screen derivatives give, up to
/// a positive factor, n_f the face normal towards the viewer).
void TriangleFrame(vtkPolyData* mesh, const Hit& hit, const glm::dmat4& modelView,
  const glm::dvec3& V, const glm::dvec3& N, glm::dvec3& T, glm::dvec3& B)
{
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
  for (int k = 0; k < 3; ++k)
  {
    double x[3];
    mesh->GetPoint(hit.Ids[k], x);
    p[k] = glm::dvec3(modelView * glm::dvec4(x[0], x[1], x[2], 1.0));
    uv[k] = glm::dvec2(tcoords->GetComponent(hit.Ids[k], 0), tcoords->GetComponent(hit.Ids[k], 1));
  }
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  glm::dvec3 nf = glm::normalize(glm::cross(e1, e2));
  nf = glm::dot(nf, V) < 0 ? -nf : nf;
  // the gradient of a linear function f on the plane: f(p_k) = f_0 + g.(p_k - p_0)
  const double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
  const double det = a * c - b * b;
  auto gradient = [&](double f1, double f2) {
    const double x = (c * f1 - b * f2) / det, y = (a * f2 - b * f1) / det;
    return x * e1 + y * e2;
  };
  const glm::dvec3 gu = gradient(uv[1].x - uv[0].x, uv[2].x - uv[0].x);
  const glm::dvec3 gv = gradient(uv[1].y - uv[0].y, uv[2].y - uv[0].y);
  T = glm::cross(glm::cross(nf, gu), N);
  B = glm::cross(glm::cross(nf, gv), N);
}
}

//------------------------------------------------------------------------------
TEST(NormalMapEffect, AConstantTiltDrawsCosTExactlyUnderTheHeadlight)
{
  // the plane faces the camera, the headlight shines along the view axis, diffuse 1: the map's
  // one normal tilted by t (along u, along v, diagonally; RGB and AG; both frames) draws cos t
  for (int frame : { vtkFXNormalMapEffect::Tangents, vtkFXNormalMapEffect::Derivatives })
  {
    for (double degrees : { 0.0, 30.0, 60.0, 85.0 })
    {
      const double t = glm::radians(degrees);
      for (const glm::dvec3& axis :
        { glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, -1, 0)) })
      {
        for (bool ag : { false, true })
        {
          Scene scene(Plane(3), 48, 40);
          scene.Diffuse();
          scene.Look({ 0, 0, 3 }, { 0, 1, 0 });
          scene.Effect->SetFrame(frame);
          scene.Effect->SetImage(
            ConstantMap(std::sin(t) * axis + glm::dvec3(0, 0, std::cos(t)), ag));
          scene.Effect->SetEncoding(ag ? vtkFXNormalMapEffect::AG : vtkFXNormalMapEffect::RGB);
          scene.Add();
          scene.Render();
          const double worst = scene.Compare(
            2e-6,
            [&](const Hit&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
              return glm::dvec3(std::cos(t));
            },
            0);
          EXPECT_LE(worst, 2e-6) << degrees << " degrees";
        }
      }
    }
  }
}

TEST(NormalMapEffect, StrengthScalesTheTilt)
{
  // n = normalize(S sin t, 0, cos t): cos t / sqrt(S^2 sin^2 t + cos^2 t); 0 is the plane's own
  const double t = glm::radians(40.0);
  for (double s : { 0.0, 0.5, 2.0, 100.0 })
  {
    Scene scene(Plane(2), 48, 40);
    scene.Diffuse();
    scene.Look({ 0, 0, 3 }, { 0, 1, 0 });
    scene.Effect->SetImage(ConstantMap({ std::sin(t), 0, std::cos(t) }));
    scene.Effect->SetStrength(s);
    scene.Add();
    scene.Render();
    const double want =
      std::cos(t) / std::sqrt(s * s * std::sin(t) * std::sin(t) + std::cos(t) * std::cos(t));
    scene.Compare(
      2e-6,
      [&](const Hit&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
        return glm::dvec3(want);
      },
      0);
  }
}

TEST(NormalMapEffect, TangentsFrameMatchesTheInterpolatedPointTangents)
{
  // the point tangents PrepareActor made (vtkPolyDataTangents), interpolated, through VTK's
  // normal matrix; B = N x T; Phong with the turned normal; a turned, scaled actor
  vtkSmartPointer<vtkImageData> map = MakeImage(64, 32, VTK_FLOAT, Bumps);
  const MapModel texels(map, true);
  Scene scene(TexturedSphere(32));
  scene.Material();
  scene.Actor->RotateZ(30);
  scene.Actor->SetScale(1.5);
  scene.Look({ 1.4, -1.6, 0.9 }, { 0, 0, 1 });
  scene.AddLight({ 2, -0.5, 1.5 });
  scene.Effect->SetImage(map);
  scene.Add();
  scene.Render();
  ASSERT_NE(scene.Drawn()->GetPointData()->GetTangents(), nullptr);
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const glm::dmat4 model = ToGLM(scene.Actor->GetMatrix());
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(camera.View * model)));
  vtkDataArray* tangents = scene.Drawn()->GetPointData()->GetTangents();
  const double worst = scene.Compare(
    3e-5, [&](const Hit& hit, const glm::dvec3& P, const glm::dvec3& V, const glm::dvec3& N) {
      glm::dvec3 T(0.0);
      for (int k = 0; k < 3; ++k)
      {
        double t[3];
        tangents->GetTuple(hit.Ids[k], t);
        T += hit.Barycentric[k] * glm::dvec3(t[0], t[1], t[2]);
      }
      T = normalMatrix * T;
      const glm::dvec3 n = Decode(texels.Bilinear4(scene.UV(hit)), 1.0);
      return scene.Phong(P, V, Turn(N, T, glm::cross(N, T), n));
    });
  std::cout << "point tangents: worst " << worst << "\n";
}

TEST(NormalMapEffect, DerivativesFrameIsTheTrianglesCotangentFrame)
{
  vtkSmartPointer<vtkImageData> map = MakeImage(64, 32, VTK_FLOAT, Bumps);
  const MapModel texels(map, true);
  Scene scene(TexturedSphere(32));
  scene.Material();
  scene.Actor->RotateZ(30);
  scene.Look({ 1.4, -1.6, 0.9 }, { 0, 0, 1 });
  scene.AddLight({ 2, -0.5, 1.5 });
  scene.Effect->SetImage(map);
  scene.Effect->SetFrameToDerivatives();
  scene.Add();
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const glm::dmat4 modelView = camera.View * ToGLM(scene.Actor->GetMatrix());
  // the frame is the triangle's own: a pixel centre on an edge that the ray gives to one
  // triangle and GL to its neighbour takes the neighbour's frame (0.0003 to 0.02 measured), and
  // across the pole's fan the coordinates jump (0.2 to 0.4): 6 such pixels allowed (4 seen)
  const double worst = scene.Compare(
    3e-5,
    [&](const Hit& hit, const glm::dvec3& P, const glm::dvec3& V, const glm::dvec3& N) {
      glm::dvec3 T, B;
      TriangleFrame(scene.Drawn(), hit, modelView, V, N, T, B);
      const glm::dvec3 n = Decode(texels.Bilinear4(scene.UV(hit)), 1.0);
      return scene.Phong(P, V, Turn(N, T, B, n));
    },
    6);
  std::cout << "cotangent frame: worst " << worst << "\n";
}

TEST(NormalMapEffect, BothFramesAgainstTheTrueSphere)
{
  // the methods' own error: against the true sphere's frame at the hit's direction (east,
  // north, radial), Phong with that turned normal; it shrinks as the mesh gets finer
  vtkSmartPointer<vtkImageData> map = MakeImage(64, 32, VTK_FLOAT, Bumps);
  const MapModel texels(map, true);
  for (int frame : { vtkFXNormalMapEffect::Tangents, vtkFXNormalMapEffect::Derivatives })
  {
    double previous = 1e9;
    for (int resolution : { 12, 24, 96 })
    {
      Scene scene(TexturedSphere(resolution));
      scene.Material();
      scene.Look({ 1.4, -1.6, 0.9 }, { 0, 0, 1 });
      scene.AddLight({ 2, -0.5, 1.5 });
      scene.Effect->SetImage(map);
      scene.Effect->SetFrame(frame);
      scene.Add();
      scene.Render();
      const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
      const glm::dmat3 view(camera.View);
      double worst = 0, sum = 0;
      int n = 0;
      // the worst and RMS difference away from the poles
      ForEachPixel(camera, scene.Drawn(), ToGLM(scene.Actor->GetMatrix()), scene.Width,
        scene.Height, scene.Capture.Get(),
        [&](int, int, const std::optional<Hit>& hit, const float* rgba) {
          if (!hit || rgba[3] == 0.0f)
          {
            return;
          }
          const glm::dvec3 d = glm::normalize(hit->Position);
          if (std::abs(d.z) > 0.97)
          {
            return; // the poles: the east direction turns round, and the map's pinch
          }
          const glm::dvec3 east = glm::normalize(glm::dvec3(-d.y, d.x, 0));
          const glm::dvec3 north = glm::cross(d, east);
          const glm::dvec3 nt = Decode(texels.Bilinear4(MapModel::Coordinates(d)), 1.0);
          const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
          const glm::dvec3 c = scene.Phong(P, camera.ToViewer(hit->Position),
            glm::normalize(view * (nt.x * east + nt.y * north + nt.z * d)));
          for (int k = 0; k < 3; ++k)
          {
            const double e = std::abs(rgba[k] - c[k]);
            worst = std::max(worst, e);
            sum += e * e;
            ++n;
          }
        });
      const double rms = std::sqrt(sum / n);
      std::cout << vtkFXNormalMapEffect::GetFrameAsString(frame) << ", " << resolution << " x "
                << resolution << ": against the true sphere RMS " << rms << ", worst " << worst
                << "\n";
      EXPECT_GT(n, 3 * scene.Width * scene.Height / 8);
      EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
      EXPECT_LT(rms, previous) << "a finer mesh is closer to the sphere";
      EXPECT_LT(worst, 0.35);
      previous = rms;
    }
  }
}

TEST(NormalMapEffect, DerivativesFollowAMirroredMappingAndTangentsMirrorTheBumps)
{
  // u grows towards -x: v still along +y. A normal tilted along +v lit from +y: the
  // derivatives' frame finds B = +y (right); the tangents' B = N x T = -y (the book's frame,
  // which needs the mapping's handedness it does not have)
  const double t = glm::radians(35.0);
  for (int frame : { vtkFXNormalMapEffect::Derivatives, vtkFXNormalMapEffect::Tangents })
  {
    Scene scene(Plane(2, true), 48, 40);
    scene.Diffuse();
    scene.Look({ 0, 0, 3 }, { 0, 1, 0 });
    scene.AddLight({ 0, 3, 3 }); // from +y and the front: L = (0, 1, 1) / sqrt 2
    scene.Effect->SetImage(ConstantMap({ 0, std::sin(t), std::cos(t) }));
    scene.Effect->SetFrame(frame);
    scene.Add();
    scene.Render();
    const double sign = frame == vtkFXNormalMapEffect::Derivatives ? 1 : -1;
    const double want = (sign * std::sin(t) + std::cos(t)) / std::sqrt(2.0);
    scene.Compare(
      2e-6,
      [&](const Hit&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
        return glm::dvec3(want);
      },
      0);
  }
}

TEST(NormalMapEffect, ExtremesStayFinite)
{
  // a grey map (m = 0: no direction), a normal pointing into the surface, strength 100, a
  // grazing light, tiny and huge coordinates, a 1 x 1 viewport
  for (const glm::dvec3& n : { glm::dvec3(0, 0, 0), glm::dvec3(0.6, 0, -0.8), glm::dvec3(1, 0, 0) })
  {
    for (double scale : { 1e-6, 1.0, 1e6 })
    {
      for (int frame : { vtkFXNormalMapEffect::Tangents, vtkFXNormalMapEffect::Derivatives })
      {
        Scene scene(TexturedSphere(16), 32, 32);
        scene.Material();
        scene.Actor->SetScale(scale);
        scene.Look({ 1.4, -1.6, 0.9 }, { 0, 0, 1 });
        scene.AddLight({ 0, 0, 1 }); // along the pole: grazing at the equator
        scene.Effect->SetImage(ConstantMap(n));
        scene.Effect->SetStrength(100);
        scene.Effect->SetFrame(frame);
        scene.Add();
        scene.Render();
        EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u)
          << n.x << "," << n.y << "," << n.z << " at scale " << scale;
      }
    }
  }
  Scene one(TexturedSphere(16), 1, 1);
  one.Effect->SetImage(MakeImage(8, 4, VTK_FLOAT, Bumps));
  one.Add();
  one.Render();
  EXPECT_EQ(one.Capture->CountNonFiniteValues(), 0u);
}

TEST(NormalMapEffect, StrengthZeroIsVTKsOwnPicture)
{
  vtkSmartPointer<vtkPolyData> mesh = TexturedSphere(24);
  std::vector<float> pictures[2];
  for (int i = 0; i < 2; ++i)
  {
    Scene scene(mesh);
    scene.Material();
    scene.Look({ 1.4, -1.6, 0.9 }, { 0, 0, 1 });
    scene.AddLight({ 2, -0.5, 1.5 });
    if (i == 1)
    {
      scene.Effect->SetImage(MakeImage(64, 32, VTK_FLOAT, Bumps));
      scene.Effect->SetStrength(0);
      scene.Add();
    }
    scene.Render();
    for (int y = 0; y < scene.Height; ++y)
    {
      for (int x = 0; x < scene.Width; ++x)
      {
        float rgba[4];
        scene.Capture->GetPixel(x, y, rgba);
        pictures[i].insert(pictures[i].end(), rgba, rgba + 4);
      }
    }
  }
  double worst = 0;
  for (size_t k = 0; k < pictures[0].size(); ++k)
  {
    worst = std::max(worst, static_cast<double>(std::abs(pictures[0][k] - pictures[1][k])));
  }
  // the same normal, normalized once more (float rounding: 5.5e-6 measured)
  EXPECT_LE(worst, 1e-5) << "strength 0 turns no normal";
}

TEST(NormalMapEffect, RefusalsAndIdleReasons)
{
  vtkNew<vtkSphereSource> plain;
  plain->Update();
  Scene bare(plain->GetOutput());
  EXPECT_EQ(bare.Effect->PrepareActor(bare.Actor), "the mesh has no point texture coordinates");
  bare.Effect->SetFrameToDerivatives();
  EXPECT_EQ(bare.Effect->PrepareActor(bare.Actor), "the mesh has no point texture coordinates");
  vtkNew<vtkActor> noMapper;
  EXPECT_EQ(bare.Effect->PrepareActor(noMapper), "the actor has no polydata mapper");

  Scene scene(TexturedSphere(24));
  scene.Add();
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("normal-map on vtkOpenGLActor"), std::string::npos);
  EXPECT_NE(
    messages.Text().find("it has no map (map=FILE, or SetImage / SetTexture)"), std::string::npos)
    << messages.Text();
  scene.Effect->SetImage(ConstantMap({ 0, 0, 1 }));
  scene.Actor->GetProperty()->LightingOff();
  EXPECT_TRUE(scene.Effect->IsIdle(scene.Actor));
  EXPECT_EQ(scene.Effect->GetIdleReason(scene.Actor),
    "the actor's lighting is off (vtkProperty::LightingOff), and normal-map turns the normal VTK "
    "lights with");
}

TEST(NormalMapEffect, TangentsMissingAreReportedOnceAndTheDerivativesUsed)
{
  // Frame Tangents without PrepareActor: one error, the derivatives' frame drawn (cos t still)
  const double t = glm::radians(30.0);
  Scene scene(Plane(2), 48, 40);
  scene.Diffuse();
  scene.Look({ 0, 0, 3 }, { 0, 1, 0 });
  scene.Effect->SetImage(ConstantMap({ std::sin(t), 0, std::cos(t) }));
  scene.Effect->SetFrameToDerivatives(); // PrepareActor maps the coordinates, adds no tangents
  ASSERT_EQ(scene.Effect->PrepareActor(scene.Actor), "");
  scene.Effect->SetFrameToTangents();
  vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Effect);
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("normal-map: Frame is the point tangents, but the mesh has no"),
    std::string::npos)
    << messages.Text();
  scene.Compare(
    2e-6,
    [&](const Hit&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
      return glm::dvec3(std::cos(t));
    },
    0);
}
