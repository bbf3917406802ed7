// CPU reference models for float-readback tests (GLM, double precision):
// the camera rebuilt from the scene's parameters, and rays through pixel
// centres intersected with the very triangles the mapper draws.
#ifndef vtkfxReferenceModel_h
#define vtkfxReferenceModel_h

#include "vtkFXShaderCode.h" // DrawScale

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <vector>

namespace vtkfx
{
namespace test
{
/// The camera as the scene defines it: view and projection built by GLM from
/// the camera's position, focal point, view-up, view angle (or parallel
/// scale) and clipping range.
struct CameraModel
{
  glm::dmat4 View, Projection;
  glm::dvec4 Viewport;
  bool Parallel = false;

  CameraModel(vtkCamera* camera, int width, int height)
  {
    const double* p = camera->GetPosition();
    const double* f = camera->GetFocalPoint();
    const double* u = camera->GetViewUp();
    const double* range = camera->GetClippingRange();
    const double aspect = static_cast<double>(width) / height;
    this->View = glm::lookAt(
      glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]), glm::dvec3(u[0], u[1], u[2]));
    this->Parallel = camera->GetParallelProjection() != 0;
    if (this->Parallel)
    {
      const double s = camera->GetParallelScale();
      this->Projection = glm::ortho(-s * aspect, s * aspect, -s, s, range[0], range[1]);
    }
    else
    {
      this->Projection =
        glm::perspective(glm::radians(camera->GetViewAngle()), aspect, range[0], range[1]);
    }
    // VTK's window centre moves the frustum's window (vtkCamera: xmin = (wc - 1) width, ...):
    // the picture shifts by -wc in normalized device coordinates (off-axis)
    const double* wc = camera->GetWindowCenter();
    this->Projection =
      glm::translate(glm::dmat4(1.0), glm::dvec3(-wc[0], -wc[1], 0.0)) * this->Projection;
    this->Viewport = glm::dvec4(0, 0, width, height);
  }

  /// World-space ray through the centre of pixel (x, y).
  void Ray(int x, int y, glm::dvec3& origin, glm::dvec3& direction) const
  {
    const glm::dvec3 nearPoint = glm::unProject(
      glm::dvec3(x + 0.5, y + 0.5, 0.0), this->View, this->Projection, this->Viewport);
    const glm::dvec3 farPoint = glm::unProject(
      glm::dvec3(x + 0.5, y + 0.5, 1.0), this->View, this->Projection, this->Viewport);
    origin = nearPoint;
    direction = glm::normalize(farPoint - nearPoint);
  }

  double WindowDepth(const glm::dvec3& world) const
  {
    const glm::dvec4 clip = this->Projection * this->View * glm::dvec4(world, 1.0);
    return 0.5 * clip.z / clip.w + 0.5;
  }

  /// Unit direction to the viewer in view space at a world position: towards
  /// the eye under perspective, +z under parallel projection.
  glm::dvec3 ToViewer(const glm::dvec3& world) const
  {
    if (this->Parallel)
    {
      return glm::dvec3(0, 0, 1);
    }
    return -glm::normalize(glm::dvec3(this->View * glm::dvec4(world, 1.0)));
  }
};

/// A VTK matrix (row-major) as a GLM one (column-major).
inline glm::dmat4 ToGLM(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

struct Hit
{
  glm::dvec3 Position; ///< world space
  glm::dvec3 Normal;   ///< model-space normal interpolated from the vertex normals (not normalized)
  glm::dvec3 Barycentric; ///< weights of the triangle's three points
  vtkIdType Ids[3];       ///< the triangle's three points
  glm::dvec3 FaceNormal;  ///< model-space normal of the winding, (b - a) x (c - a)
};

/// Calls `f(t, u, v, ids, a, b, c)` for every triangle of the mesh placed by
/// `model` (polygons as fans, as the mapper triangulates) that the
/// world-space ray o + t d (t > 0) crosses (Moller-Trumbore): u, v the
/// barycentric weights of b and c, ids the triangle's three points, a, b, c
/// their world positions.
template <class F>
void ForEachRayHit(
  vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d, const glm::dmat4& model, F&& f)
{
  vtkIdType npts;
  const vtkIdType* ids;
  auto point = [&](vtkIdType id) {
    double x[3];
    mesh->GetPoint(id, x);
    return glm::dvec3(model * glm::dvec4(x[0], x[1], x[2], 1.0));
  };
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    mesh->GetCellPoints(cell, npts, ids);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      const glm::dvec3 a = point(ids[0]), b = point(ids[k]), c = point(ids[k + 1]);
      const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
      const double det = glm::dot(e1, pv);
      if (std::abs(det) < 1e-300)
      {
        continue;
      }
      const glm::dvec3 tv = o - a;
      const double u = glm::dot(tv, pv) / det;
      const glm::dvec3 qv = glm::cross(tv, e1);
      const double v = glm::dot(d, qv) / det;
      const double t = glm::dot(e2, qv) / det;
      if (u < 0 || v < 0 || u + v > 1 || t <= 0)
      {
        continue;
      }
      const vtkIdType triangle[3] = { ids[0], ids[k], ids[k + 1] };
      f(t, u, v, triangle, a, b, c);
    }
  }
}

/// Nearest hit of a world-space ray with the mesh placed by `model`, with the
/// model-space vertex normals interpolated barycentrically: what GL's
/// perspective-correct interpolation computes for a varying.
inline std::optional<Hit> Intersect(vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d,
  const glm::dmat4& model = glm::dmat4(1.0))
{
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  auto normal = [&](vtkIdType id) {
    double n[3] = { 0, 0, 0 };
    if (normals)
    {
      normals->GetTuple(id, n);
    }
    return glm::dvec3(n[0], n[1], n[2]);
  };
  double best = 1e300;
  std::optional<Hit> hit;
  ForEachRayHit(mesh, o, d, model,
    [&](double t, double u, double v, const vtkIdType ids[3], const glm::dvec3&, const glm::dvec3&,
      const glm::dvec3&) {
      if (t >= best)
      {
        return;
      }
      best = t;
      const glm::dvec3 w(1 - u - v, u, v);
      double pa[3], pb[3], pc[3];
      mesh->GetPoint(ids[0], pa);
      mesh->GetPoint(ids[1], pb);
      mesh->GetPoint(ids[2], pc);
      const glm::dvec3 ma(pa[0], pa[1], pa[2]), mb(pb[0], pb[1], pb[2]), mc(pc[0], pc[1], pc[2]);
      hit = Hit{ o + t * d, w.x * normal(ids[0]) + w.y * normal(ids[1]) + w.z * normal(ids[2]), w,
        { ids[0], ids[1], ids[2] }, glm::cross(mb - ma, mc - ma) };
    });
  return hit;
}

/// Calls `f(x, y, hit, rgba)` for every pixel of a width x height capture:
/// `hit` is the nearest hit of the ray through the pixel's centre with the
/// mesh placed by `model` (empty where the ray misses), `rgba` the captured
/// value (any object with GetPixel(x, y, float[4]), e.g. vtkFXFloatCapturePass).
template <class Capture, class F>
void ForEachPixel(const CameraModel& camera, vtkPolyData* mesh, const glm::dmat4& model, int width,
  int height, const Capture* capture, F&& f)
{
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      float rgba[4] = { 0, 0, 0, 0 };
      capture->GetPixel(x, y, rgba);
      f(x, y, Intersect(mesh, o, d, model), rgba);
    }
  }
}

/// View-space unit normal of a hit: the interpolated model-space normal
/// through the inverse transpose of the model-view matrix.
inline glm::dvec3 ViewNormal(const Hit& hit, const glm::dmat4& model, const glm::dmat4& view)
{
  const glm::dmat3 modelView(view * model);
  return glm::normalize(glm::transpose(glm::inverse(modelView)) * hit.Normal);
}

/// A model-space direction normal to the surface, to view space (the inverse
/// transpose of the model-view matrix), not normalized.
inline glm::dvec3 ToViewNormal(const glm::dvec3& n, const glm::dmat4& model, const glm::dmat4& view)
{
  return glm::transpose(glm::inverse(glm::dmat3(view * model))) * n;
}

/// A random unit vector (uniform: rejection sampling in the unit ball).
inline glm::dvec3 RandomUnit(std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  glm::dvec3 v;
  do
  {
    v = glm::dvec3(unit(random), unit(random), unit(random));
  } while (glm::length(v) < 0.1 || glm::length(v) > 1.0);
  return glm::normalize(v);
}

/// A random triangle for the bound tests: vertices `size` (at most) about `centre`, unit
/// normals within `spread` of `base`, and barycentric weights `w` of a point in it.
inline void RandomTriangle(std::mt19937& random, const glm::dvec3& centre, double size,
  const glm::dvec3& base, double spread, glm::dvec3 P[3], glm::dvec3 N[3], glm::dvec3& w)
{
  for (int i = 0; i < 3; ++i)
  {
    P[i] = centre + size * RandomUnit(random);
    N[i] = glm::normalize(base + spread * RandomUnit(random));
  }
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  w = glm::dvec3(fraction(random), fraction(random), fraction(random));
  w /= w.x + w.y + w.z;
}

/// The draw scale of one triangle with vertices P (view space, the eye at
/// the origin) and unit normals N, as the stack measures it for a mesh: the
/// largest angle between two of its normals and the angle its longest edge
/// subtends from the nearest point of its bounds (vtkFXShaderCode::DrawScale).
inline vtkFXShaderCode::DrawScale TriangleScale(const glm::dvec3 P[3], const glm::dvec3 N[3])
{
  double minCos = 1.0, longest = 0.0;
  const glm::dvec3 lo = glm::min(glm::min(P[0], P[1]), P[2]),
                   hi = glm::max(glm::max(P[0], P[1]), P[2]);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = i + 1; j < 3; ++j)
    {
      minCos = std::min(minCos, glm::dot(N[i], N[j]));
      longest = std::max(longest, glm::distance(P[i], P[j]));
    }
  }
  const double boxDistance = glm::length(glm::max(glm::max(lo, -hi), glm::dvec3(0.0)));
  vtkFXShaderCode::DrawScale scale;
  scale.NormalTurn = std::acos(std::min(1.0, minCos));
  scale.ViewTurn = 2.0 * std::asin(std::min(1.0, longest / (2.0 * boxDistance)));
  return scale;
}

/// x^p on [0, 1] with 0^0 = 1, as the effects document it.
inline double SpecularFactor(double x, double p)
{
  if (!(p > 0))
  {
    return 1;
  }
  return x > 0 ? std::pow(std::min(x, 1.0), p) : 0;
}

/// One of the renderer's lights in view space, as VTK 9.1 hands it to its
/// shaders: Direction is the way the light travels.
struct LightModel
{
  bool Headlight = false, Positional = false;
  glm::dvec3 Color, Direction, Position, Attenuation;
  double Cone = 180, Exponent = 0;

  /// The unit direction from view-space point P to the light and the
  /// light's attenuation there (cone included).
  double Towards(const glm::dvec3& P, glm::dvec3& L) const
  {
    if (this->Headlight)
    {
      L = glm::dvec3(0, 0, 1);
      return 1;
    }
    if (!this->Positional)
    {
      L = -this->Direction;
      return 1;
    }
    const double dist = glm::length(P - this->Position);
    const glm::dvec3 toFragment = (P - this->Position) / dist;
    L = -toFragment;
    double a =
      1 / (this->Attenuation.x + this->Attenuation.y * dist + this->Attenuation.z * dist * dist);
    if (this->Cone < 90)
    {
      const double c = glm::dot(toFragment, this->Direction);
      a = c >= std::cos(glm::radians(this->Cone)) ? a * SpecularFactor(c, this->Exponent) : 0;
    }
    return a;
  }
};

/// Phong's model as vtkFXLightModel documents it (VTK's): the diffuse and
/// specular factors of all lights added to `d` and `s` for unit normal N,
/// unit direction to the viewer V and view-space position P. `weight`, if
/// given, scales each light's specular factor; it gets the unit direction to
/// the light (the headlight's is +z).
inline void AddLights(const std::vector<LightModel>& lights, const glm::dvec3& N,
  const glm::dvec3& V, const glm::dvec3& P, double shininess, glm::dvec3& d, glm::dvec3& s,
  const std::function<double(const glm::dvec3& toLight)>& weight = nullptr)
{
  for (const LightModel& l : lights)
  {
    if (l.Headlight)
    {
      const double nl = std::max(0.0, N.z);
      d += nl * l.Color;
      const double w = weight ? weight(glm::dvec3(0, 0, 1)) : 1.0;
      s += w * (nl > 0 ? SpecularFactor(nl, shininess) : 0.0) * l.Color;
      continue;
    }
    glm::dvec3 toLight;
    const double a = l.Towards(P, toLight);
    const double nl = a * glm::dot(N, toLight);
    if (nl > 0)
    {
      d += nl * l.Color;
      const double w = weight ? weight(toLight) : 1.0;
      s += w * a * SpecularFactor(glm::dot(glm::reflect(-toLight, N), V), shininess) * l.Color;
    }
  }
}

/// The renderer's switched-on lights (after a render) in the camera's view
/// space; a lone headlight is VTK's light complexity 1.
inline std::vector<LightModel> ViewLights(vtkRenderer* renderer, const glm::dmat4& view)
{
  std::vector<LightModel> lights;
  vtkLightCollection* collection = renderer->GetLights();
  collection->InitTraversal();
  const bool headlightOnly = collection->GetNumberOfItems() == 1 &&
    static_cast<vtkLight*>(collection->GetItemAsObject(0))->LightTypeIsHeadlight();
  for (vtkLight* l = collection->GetNextItem(); l; l = collection->GetNextItem())
  {
    if (!l->GetSwitch())
    {
      continue;
    }
    LightModel m;
    m.Headlight = headlightOnly;
    const double* c = l->GetDiffuseColor();
    m.Color = l->GetIntensity() * glm::dvec3(c[0], c[1], c[2]);
    double p[3], f[3];
    l->GetTransformedPosition(p);
    l->GetTransformedFocalPoint(f);
    const glm::dvec3 position(p[0], p[1], p[2]), focal(f[0], f[1], f[2]);
    m.Direction = glm::normalize(glm::dmat3(view) * (focal - position));
    m.Position = glm::dvec3(view * glm::dvec4(position, 1.0));
    m.Positional = l->GetPositional() != 0;
    const double* a = l->GetAttenuationValues();
    m.Attenuation = glm::dvec3(a[0], a[1], a[2]);
    m.Cone = l->GetConeAngle();
    m.Exponent = l->GetExponent();
    lights.push_back(m);
  }
  return lights;
}
}
}

#endif
