// The texture effects' CPU model for float-readback tests: images made from a function of the
// texel's centre, and GL's bilinear lookup of them (double precision).
#ifndef vtkfxTextureModel_h
#define vtkfxTextureModel_h

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTexturedSphereSource.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace vtkfx
{
namespace test
{
/// The point texture coordinates `tcoords` of a triangle's points `ids`, interpolated with the
/// barycentric weights `w` (a ray hit's: GL's perspective-correct interpolation).
inline glm::dvec2 HitCoordinates(vtkDataArray* tcoords, const vtkIdType ids[3], const glm::dvec3& w)
{
  glm::dvec2 uv(0.0);
  for (int k = 0; k < 3; ++k)
  {
    uv += w[k] * glm::dvec2(tcoords->GetComponent(ids[k], 0), tcoords->GetComponent(ids[k], 1));
  }
  return uv;
}

/// A texel's colour from its centre (s, t) in [0, 1].
using Texels = std::function<glm::dvec3(double s, double t)>;
using TexelsRGBA = std::function<glm::dvec4(double s, double t)>;

/// An image of w x h texels of `type` (VTK_FLOAT, VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT) with
/// `components` (3 or 4) of f's.
inline vtkSmartPointer<vtkImageData> MakeImage(
  int w, int h, int type, const TexelsRGBA& f, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(type, components);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  const double scale = type == VTK_UNSIGNED_CHAR ? 255 : type == VTK_UNSIGNED_SHORT ? 65535 : 1;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const glm::dvec4 c = f((i + 0.5) / w, (j + 0.5) / h);
      for (int k = 0; k < components; ++k)
      {
        a->SetComponent(j * w + i, k, scale == 1 ? c[k] : std::round(scale * c[k]));
      }
    }
  }
  return image;
}

inline vtkSmartPointer<vtkImageData> MakeImage(int w, int h, int type, const Texels& f)
{
  return MakeImage(
    w, h, type, [&](double s, double t) { return glm::dvec4(f(s, t), 1.0); }, 3);
}

/// A smooth map: its colour turns once round the longitudes and once from pole to pole, so a
/// wrong longitude or latitude shows, and its gradient is small enough that the float
/// arithmetic of the direction costs no more than 1e-5 of colour.
inline glm::dvec3 Smooth(double s, double t)
{
  const double a = 2 * M_PI * s;
  return { 0.5 + 0.4 * std::cos(a), 0.5 + 0.4 * std::sin(a) * std::sin(M_PI * t), 0.2 + 0.7 * t };
}

/// vtkTexturedSphereSource's sphere of radius 0.5: texture coordinates at the vertices, the
/// seam's points doubled, a pole point a column.
inline vtkSmartPointer<vtkPolyData> TexturedSphere(int resolution)
{
  vtkNew<vtkTexturedSphereSource> s;
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->SetRadius(0.5);
  s->Update();
  return s->GetOutput();
}

/// The map as GL reads it: bilinear, repeating in s, clamped in t (or repeating: RepeatT),
/// grey components copied, alpha 1 without a fourth component.
struct MapModel
{
  int W = 0, H = 0;
  bool RepeatT = false;
  bool ClampS = false; ///< clamped in s too (ClampToEdge both ways)
  std::vector<glm::dvec4> T;

  explicit MapModel(vtkImageData* image, bool repeatT = false)
    : RepeatT(repeatT)
  {
    const int* d = image->GetDimensions();
    W = d[0];
    H = d[1];
    vtkDataArray* a = image->GetPointData()->GetScalars();
    const double scale = a->GetDataType() == VTK_UNSIGNED_CHAR ? 255
      : a->GetDataType() == VTK_UNSIGNED_SHORT                 ? 65535
                                                               : 1;
    const int n = a->GetNumberOfComponents();
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    {
      glm::dvec4 c(1.0);
      for (int k = 0; k < 3; ++k)
      {
        c[k] = a->GetComponent(t, n >= 3 ? k : 0) / scale;
      }
      if (n == 2 || n == 4)
      {
        c[3] = a->GetComponent(t, n - 1) / scale;
      }
      T.push_back(c);
    }
  }

  glm::dvec4 Texel(int i, int j) const
  {
    i = this->ClampS ? std::min(std::max(i, 0), W - 1) : ((i % W) + W) % W;
    j = this->RepeatT ? ((j % H) + H) % H : std::min(std::max(j, 0), H - 1);
    return T[static_cast<size_t>(j) * W + i];
  }

  glm::dvec4 Bilinear4(const glm::dvec2& uv) const
  {
    const double x = uv.x * W - 0.5, y = uv.y * H - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double a = x - fx, b = y - fy;
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    return (1 - b) * ((1 - a) * Texel(i, j) + a * Texel(i + 1, j)) +
      b * ((1 - a) * Texel(i, j + 1) + a * Texel(i + 1, j + 1));
  }

  glm::dvec3 Bilinear(const glm::dvec2& uv) const { return glm::dvec3(this->Bilinear4(uv)); }

  /// vtkTexturedSphereSource's layout: u = longitude / 2 pi, v = 1/2 + latitude / pi.
  static glm::dvec2 Coordinates(const glm::dvec3& d)
  {
    const double r = std::hypot(d.x, d.y);
    const double longitude = r > 0 ? std::atan2(d.y, d.x) : 0.0;
    const double latitude = r > 0 || d.z != 0 ? std::atan2(d.z, r) : 0.0;
    return { longitude / (2 * M_PI), 0.5 + latitude / M_PI };
  }
};
}
}

#endif
