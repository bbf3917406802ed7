// vtkfx-make-data: makes the small datasets of Data/ that the examples and
// tests read.
//
//   vtkfx-make-data --output DIR   writes the files into DIR
//   vtkfx-make-data --check DIR    exits 1 unless DIR's files match what this
//                                  program makes (point and cell counts, bounds)
//
// nested_isosurfaces.vtp  three nested isosurfaces of a synthetic density (a
//                         sum of Gaussian blobs), scalars "density": the
//                         translucent scene
// cad_part.vtp            a stepped shaft with a flange and a hexagonal nut,
//                         normals split at 30 degrees: sharp creases
// trefoil_tube.vtp        a tube around a trefoil knot: a smooth closed body
// jellyfish.vtp           a jellyfish-like isosurface (bell and tentacles):
//                         the translucent silhouette scene
//
// Every file is a closed, outward-facing surface; --check verifies that too.
#include <vtkAppendPolyData.h>
#include <vtkCleanPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFeatureEdges.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkRotationalExtrusionFilter.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangle.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <cstdint>

#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> NestedIsosurfaces()
{
  const int n = 40;
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(n, n, n);
  grid->SetOrigin(-1, -1, -1);
  grid->SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1));
  vtkNew<vtkDoubleArray> density;
  density->SetName("density");
  density->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  struct Blob
  {
    double x, y, z, sigma, weight;
  };
  const Blob blobs[] = { { -0.25, 0.0, 0.0, 0.35, 1.0 }, { 0.3, 0.15, 0.05, 0.3, 0.8 },
    { 0.0, -0.3, 0.2, 0.25, 0.6 } };
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    double value = 0;
    for (const Blob& b : blobs)
    {
      const double d2 =
        (p[0] - b.x) * (p[0] - b.x) + (p[1] - b.y) * (p[1] - b.y) + (p[2] - b.z) * (p[2] - b.z);
      value += b.weight * std::exp(-d2 / (2 * b.sigma * b.sigma));
    }
    density->SetValue(i, value);
  }
  grid->GetPointData()->SetScalars(density);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetNumberOfContours(3);
  contour->SetValue(0, 0.25);
  contour->SetValue(1, 0.55);
  contour->SetValue(2, 0.85);
  contour->ComputeNormalsOn();
  contour->ComputeScalarsOn();
  contour->Update();
  return contour->GetOutput();
}

// A closed (r, z) profile swept around the z axis.
vtkSmartPointer<vtkPolyData> Revolve(
  const std::vector<std::pair<double, double>>& profile, int resolution, double angleOffset)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(profile.size()));
  for (size_t i = 0; i < profile.size(); ++i)
  {
    points->InsertNextPoint(profile[i].first, 0.0, profile[i].second);
    lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  vtkNew<vtkPolyData> curve;
  curve->SetPoints(points);
  curve->SetLines(lines);
  vtkNew<vtkRotationalExtrusionFilter> sweep;
  sweep->SetInputData(curve);
  sweep->SetResolution(resolution);
  sweep->SetAngle(360.0);
  sweep->CappingOff();
  vtkNew<vtkTransform> turn;
  turn->RotateZ(angleOffset);
  vtkNew<vtkTransformPolyDataFilter> turned;
  turned->SetInputConnection(sweep->GetOutputPort());
  turned->SetTransform(turn);
  turned->Update();
  return turned->GetOutput();
}

// Sweeping a profile point that lies on the axis makes zero-area triangles;
// they carry no normal and break vtkPolyDataNormals' orientation traversal
// (half of each cap came out inward-facing). Keep only real triangles.
vtkSmartPointer<vtkPolyData> DropDegenerateTriangles(vtkPolyData* input)
{
  vtkNew<vtkCellArray> kept;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(n, ids))
  {
    double a[3], b[3], c[3];
    input->GetPoint(ids[0], a);
    input->GetPoint(ids[1], b);
    input->GetPoint(ids[2], c);
    if (n == 3 && vtkTriangle::TriangleArea(a, b, c) > 1e-12)
    {
      kept->InsertNextCell(3, ids);
    }
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(input->GetPoints());
  output->SetPolys(kept);
  vtkNew<vtkCleanPolyData> unused; // drops the points no triangle uses any more
  unused->SetInputData(output);
  unused->Update();
  return unused->GetOutput();
}

vtkSmartPointer<vtkPolyData> CadPart()
{
  // shaft: flange, body, neck, tip; the profile starts and ends on the axis
  const auto shaft = Revolve({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.2 }, { 0.45, 0.2 },
                               { 0.45, 1.1 }, { 0.3, 1.1 }, { 0.3, 1.5 }, { 0.0, 1.5 } },
    72, 0.0);
  // hexagonal nut with a hole, threaded on the body
  const auto nut = Revolve(
    { { 0.45, 0.45 }, { 0.75, 0.45 }, { 0.75, 0.75 }, { 0.45, 0.75 }, { 0.45, 0.45 } }, 6, 30.0);
  vtkNew<vtkAppendPolyData> parts;
  parts->AddInputData(shaft);
  parts->AddInputData(nut);
  // The sweep's last copy of the profile lands 1e-16 off its first: merge
  // them, or the seam is a crack and the part is not watertight.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(parts->GetOutputPort());
  clean->ToleranceIsAbsoluteOn();
  clean->SetAbsoluteTolerance(1e-9);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassLinesOff(); // triangles that collapsed on the axis became lines: drop them
  triangles->PassVertsOff();
  triangles->Update();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(DropDegenerateTriangles(triangles->GetOutput()));
  normals->SetFeatureAngle(30.0);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn(); // outward, for closed surfaces
  normals->Update();
  return normals->GetOutput();
}

// A tube of radius 0.45 around the trefoil knot c(t) = (sin t + 2 sin 2t,
// cos t - 2 cos 2t, -sin 3t), built on its Frenet frame, which is periodic, so
// that the last ring is the first: the surface is closed, with exact normals.
vtkSmartPointer<vtkPolyData> TrefoilTube()
{
  const int along = 240, around = 24;
  const double radius = 0.45;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int i = 0; i < along; ++i)
  {
    const double t = 2.0 * M_PI * i / along;
    const double c[3] = { std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t),
      -std::sin(3 * t) };
    const double d1[3] = { std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t),
      -3 * std::cos(3 * t) };
    const double d2[3] = { -std::sin(t) - 8 * std::sin(2 * t), -std::cos(t) + 8 * std::cos(2 * t),
      9 * std::sin(3 * t) };
    double tangent[3] = { d1[0], d1[1], d1[2] }, binormal[3], normal[3];
    vtkMath::Normalize(tangent);
    vtkMath::Cross(d1, d2, binormal);
    vtkMath::Normalize(binormal);
    vtkMath::Cross(binormal, tangent, normal);
    for (int j = 0; j < around; ++j)
    {
      const double phi = 2.0 * M_PI * j / around;
      double n[3];
      for (int k = 0; k < 3; ++k)
      {
        n[k] = std::cos(phi) * normal[k] + std::sin(phi) * binormal[k];
      }
      points->InsertNextPoint(c[0] + radius * n[0], c[1] + radius * n[1], c[2] + radius * n[2]);
      normals->InsertNextTuple(n);
    }
  }
  vtkNew<vtkCellArray> triangles;
  auto id = [&](int i, int j) -> vtkIdType { return (i % along) * around + (j % around); };
  for (int i = 0; i < along; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      // wound so that the normals above point out of the tube
      const vtkIdType a[3] = { id(i, j), id(i, j + 1), id(i + 1, j + 1) };
      const vtkIdType b[3] = { id(i, j), id(i + 1, j + 1), id(i + 1, j) };
      triangles->InsertNextCell(3, a);
      triangles->InsertNextCell(3, b);
    }
  }
  auto tube = vtkSmartPointer<vtkPolyData>::New();
  tube->SetPoints(points);
  tube->SetPolys(triangles);
  tube->GetPointData()->SetNormals(normals);
  return tube;
}

// A jellyfish-like body: the isosurface 0.5 of a synthetic density made of a
// bell (a thick spherical cap) and six wavy tentacles hanging from its rim,
// decimated to keep the file small. The translucent silhouette scene.
vtkSmartPointer<vtkPolyData> Jellyfish()
{
  const int nx = 56, ny = 56, nz = 64;
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(nx, ny, nz);
  grid->SetOrigin(-1.1, -1.1, -1.7);
  grid->SetSpacing(2.2 / (nx - 1), 2.2 / (ny - 1), 2.6 / (nz - 1));
  vtkNew<vtkDoubleArray> density;
  density->SetName("density");
  density->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    // bell: a shell of radius 0.7 around (0, 0, -0.2), upper part only
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + (p[2] + 0.2) * (p[2] + 0.2));
    const double upper = 1.0 / (1.0 + std::exp(-(p[2] + 0.15) / 0.04));
    double value = upper * std::exp(-std::pow((r - 0.62) / 0.13, 2));
    // tentacles: wavy lines below the rim, thinning downwards
    for (int k = 0; k < 6; ++k)
    {
      const double a = 2.0 * M_PI * k / 6.0;
      const double cx = 0.42 * std::cos(a) + 0.07 * std::sin(5.0 * p[2] + k);
      const double cy = 0.42 * std::sin(a) + 0.07 * std::cos(4.0 * p[2] + 2.0 * k);
      const double d2 = (p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy);
      const double width = 0.05 * (1.0 + 0.4 * (p[2] + 1.5));
      const double along = p[2] < -0.05 && p[2] > -1.5 ? 1.0 : 0.0;
      value = std::max(value, along * std::exp(-d2 / (width * width)));
    }
    density->SetValue(i, value);
  }
  grid->GetPointData()->SetScalars(density);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputConnection(contour->GetOutputPort());
  decimate->SetTargetReduction(0.6);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(decimate->GetOutputPort());
  normals->SplittingOff(); // smooth: the silhouette effect needs continuous normals
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->Update();
  return normals->GetOutput();
}

// Closed and outward: no boundary or non-manifold edges, and a positive
// volume by the divergence theorem (sum of p0 . (p1 x p2) / 6).
bool ClosedAndOutward(vtkPolyData* input, std::string& why)
{
  vtkNew<vtkCleanPolyData> merged; // normals split at creases duplicate the points there
  merged->SetInputData(input);
  merged->Update();
  vtkPolyData* mesh = merged->GetOutput();
  vtkNew<vtkFeatureEdges> open;
  open->SetInputData(mesh);
  open->BoundaryEdgesOn();
  open->NonManifoldEdgesOn();
  open->FeatureEdgesOff();
  open->ManifoldEdgesOff();
  open->Update();
  if (open->GetOutput()->GetNumberOfCells() > 0)
  {
    why = std::to_string(open->GetOutput()->GetNumberOfCells()) + " open or non-manifold edges";
    return false;
  }
  double volume = 0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(n, ids))
  {
    double p[3][3], cross[3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
    }
    vtkMath::Cross(p[1], p[2], cross);
    volume += vtkMath::Dot(p[0], cross) / 6.0;
  }
  if (volume <= 0)
  {
    why = "faces point inwards (signed volume " + std::to_string(volume) + ")";
    return false;
  }
  return true;
}

// A made-up planet as an equirectangular map (720 x 360, like the book's Earth map, chapter
// 16): oceans and continents from fractal noise evaluated on the unit sphere (so the map has no
// seam at the date line and is one colour along each pole's row), ice caps, a graticule every 30
// degrees, a red prime meridian and a yellow date line: the texture effects' test picture,
// where a seam, a pinch or a shifted longitude shows.
double Hash(int x, int y, int z)
{
  uint32_t h = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u ^
    static_cast<uint32_t>(z) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffff) / static_cast<double>(0xffffff);
}

double ValueNoise(double x, double y, double z)
{
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y)),
            iz = static_cast<int>(std::floor(z));
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const double fx = smooth(x - ix), fy = smooth(y - iy), fz = smooth(z - iz);
  double v = 0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    v += Hash(ix + dx, iy + dy, iz + dz) * (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) *
      (dz ? fz : 1 - fz);
  }
  return v;
}

// The planet's fractal noise at unit direction d: water below 0.5, land above.
double PlanetNoise(const double d[3])
{
  double n = 0, amplitude = 0.5, frequency = 1.7;
  for (int octave = 0; octave < 5; ++octave)
  {
    n += amplitude * ValueNoise(frequency * d[0] + 11, frequency * d[1] + 23, frequency * d[2] + 5);
    amplitude *= 0.5;
    frequency *= 2.1;
  }
  return n;
}

// LandAlpha: a fourth channel as the book's Earth for glossy textures (chapter 18) has it: 1
// on land and ice, 0 on the water. Night: the same planet unlit (chapter 20's second layer):
// black water and ice, dark land with the warm lights of towns (finer noise above a
// threshold), the graticule and the two meridians dim, so that the layers' alignment shows.
enum class Planet
{
  Day,
  LandAlpha,
  Night
};

vtkSmartPointer<vtkImageData> PlanetMap(Planet kind)
{
  const bool alpha = kind == Planet::LandAlpha, night = kind == Planet::Night;
  const int w = 720, h = 360, channels = alpha ? 4 : 3;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, channels);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < h; ++j)
  {
    const double latitude = ((j + 0.5) / h - 0.5) * vtkMath::Pi(); // row 0: the south
    for (int i = 0; i < w; ++i)
    {
      const double longitude = (i + 0.5) / w * 2 * vtkMath::Pi(); // column 0: longitude 0
      const double d[3] = { std::cos(latitude) * std::cos(longitude),
        std::cos(latitude) * std::sin(longitude), std::sin(latitude) };
      const double n = PlanetNoise(d);
      double c[3];
      const bool water = n < 0.5;
      if (n < 0.5)
      {
        const double depth = std::min(1.0, (0.5 - n) * 5);
        c[0] = 0.05;
        c[1] = 0.25 - 0.15 * depth;
        c[2] = 0.65 - 0.3 * depth;
      }
      else
      {
        const double height = std::min(1.0, (n - 0.5) * 4);
        c[0] = 0.2 + 0.45 * height;
        c[1] = 0.5 - 0.1 * height;
        c[2] = 0.15 + 0.1 * height;
      }
      const bool ice = std::abs(latitude) > vtkMath::RadiansFromDegrees(68.0) + 0.15 * (n - 0.5);
      if (ice)
      {
        c[0] = c[1] = c[2] = 0.93; // ice
      }
      if (night)
      {
        // towns on land: finer noise above a threshold, brightest at their centres
        const double towns = ValueNoise(45 * d[0] + 3, 45 * d[1] + 7, 45 * d[2] + 13);
        const double light = water || ice ? 0.0 : std::max(0.0, (towns - 0.72) / 0.28);
        const double ground = water || ice ? 0.0 : 0.03;
        c[0] = ground + 1.0 * std::sqrt(light);
        c[1] = ground + 0.8 * std::sqrt(light);
        c[2] = ground + 0.35 * std::sqrt(light);
      }
      const double degLat = vtkMath::DegreesFromRadians(latitude);
      const double degLon = vtkMath::DegreesFromRadians(longitude);
      const double pixel = 180.0 / h; // degrees a pixel
      auto near = [pixel](double deg, double step) {
        const double r = std::fmod(deg + 3600.0, step);
        return std::min(r, step - r) < 0.6 * pixel;
      };
      const double lines = night ? 0.3 : 1.0; // dim on the night side
      if (near(degLat, 30.0) || near(degLon, 30.0))
      {
        for (double& x : c)
        {
          x = night ? std::max(x, 0.12) : 0.45 * x; // the graticule
        }
      }
      if (near(degLon, 360.0) && std::abs(degLat) < 80)
      {
        c[0] = 0.9 * lines; // the prime meridian
        c[1] = c[2] = 0.1 * lines;
      }
      if (near(degLon - 180.0, 360.0) && std::abs(degLat) < 80)
      {
        c[0] = c[1] = 0.9 * lines; // the date line
        c[2] = 0.1 * lines;
      }
      unsigned char* p = rgb + channels * (static_cast<size_t>(j) * w + i);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = static_cast<unsigned char>(std::lround(255 * std::min(1.0, std::max(0.0, c[k]))));
      }
      if (alpha)
      {
        p[3] = water && !ice ? 0 : 255;
      }
    }
  }
  return image;
}

// The planet's relief as a tangent-space normal map (chapter 21), in the map's layout: x east
// (u), y north (v), z out, encoded as rgb = (n + 1) / 2. The height is the noise above the sea
// level (the water flat at 0.5; ice lies on the land), its slopes taken by central differences a texel apart on the
// unit sphere (east over cos(latitude) of arc), exaggerated 0.08 times the planet's radius.
vtkSmartPointer<vtkImageData> PlanetNormalMap()
{
  const int w = 720, h = 360;
  const double step = vtkMath::Pi() / h, relief = 0.08;
  auto height = [](double latitude, double longitude) {
    const double d[3] = { std::cos(latitude) * std::cos(longitude),
      std::cos(latitude) * std::sin(longitude), std::sin(latitude) };
    return std::max(PlanetNoise(d), 0.5); // the sea level
  };
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < h; ++j)
  {
    const double latitude = ((j + 0.5) / h - 0.5) * vtkMath::Pi();
    for (int i = 0; i < w; ++i)
    {
      const double longitude = (i + 0.5) / w * 2 * vtkMath::Pi();
      const double east =
        (height(latitude, longitude + step) - height(latitude, longitude - step)) /
        (2 * step * std::max(std::cos(latitude), 1e-3));
      const double north =
        (height(latitude + step, longitude) - height(latitude - step, longitude)) / (2 * step);
      double n[3] = { -relief * east, -relief * north, 1.0 };
      vtkMath::Normalize(n);
      unsigned char* p = rgb + 3 * (static_cast<size_t>(j) * w + i);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = static_cast<unsigned char>(std::lround(255 * (0.5 + 0.5 * n[k])));
      }
    }
  }
  return image;
}

// Cobblestones for parallax and normal maps (chapters 21 and 22), a tile that repeats both ways:
// stones around jittered points of an 8 x 8 grid (Worley's cellular noise on the torus), each a
// rounded dome rising from the mortar at its edge, where the distances
// to the nearest and the second-nearest point are equal; a third of a cell from it, the top.
double CobbleHeight(double s, double t)
{
  const int cells = 8;
  double f1 = 1e9, f2 = 1e9;
  const int ci = static_cast<int>(std::floor(s * cells)),
            cj = static_cast<int>(std::floor(t * cells));
  for (int dj = -2; dj <= 2; ++dj)
  {
    for (int di = -2; di <= 2; ++di)
    {
      const int i = ci + di, j = cj + dj;
      const int wi = ((i % cells) + cells) % cells, wj = ((j % cells) + cells) % cells;
      const double x = (i + 0.15 + 0.7 * Hash(wi, wj, 1)) / cells;
      const double y = (j + 0.15 + 0.7 * Hash(wi, wj, 2)) / cells;
      const double d = std::hypot(s - x, t - y);
      if (d < f1)
      {
        f2 = f1;
        f1 = d;
      }
      else if (d < f2)
      {
        f2 = d;
      }
    }
  }
  const double e = std::min(1.0, (f2 - f1) / (0.3 * 2.0 / cells)); // 0 at the edge, 1 inside
  return 0.15 + 0.85 * std::sqrt(e * (2 - e));
}

// The cobbles' height (16-bit grey: a smooth field) or their normal map for a tile one unit
// across whose heights span 0.06 (x along s, y along t, rgb = (n + 1) / 2, 8-bit).
vtkSmartPointer<vtkImageData> CobbleMap(bool normals)
{
  const int w = 256;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, w, 1);
  image->AllocateScalars(normals ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT, normals ? 3 : 1);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  const double step = 1.0 / w, relief = 0.06;
  for (int j = 0; j < w; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double s = (i + 0.5) / w, t = (j + 0.5) / w;
      const vtkIdType id = static_cast<vtkIdType>(j) * w + i;
      if (!normals)
      {
        a->SetComponent(id, 0, std::lround(65535 * CobbleHeight(s, t)));
        continue;
      }
      double n[3] = { -relief * (CobbleHeight(s + step, t) - CobbleHeight(s - step, t)) /
          (2 * step),
        -relief * (CobbleHeight(s, t + step) - CobbleHeight(s, t - step)) / (2 * step), 1.0 };
      vtkMath::Normalize(n);
      for (int k = 0; k < 3; ++k)
      {
        a->SetComponent(id, k, std::lround(255 * (0.5 + 0.5 * n[k])));
      }
    }
  }
  return image;
}

// A cookie (book chapter 23): a window of 4 x 4 panes, white, its alpha 1 in the panes and 0
// on the bars between them, with edges one texel soft; the tile's edges are half bars, so
// that the map repeats without a seam (a directional light's cookie). 8-bit RGBA.
vtkSmartPointer<vtkImageData> CookieWindow()
{
  const int w = 256;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, w, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  const double bar = 1.0 / 24; // the bars' width, a fraction of the tile
  // how far inside a pane a coordinate is, in texels, from the nearest bar's edge
  auto inside = [&](double s) {
    const double pane = 0.25, x = std::fmod(s, pane);
    return (std::min(x, pane - x) - bar / 2) * w;
  };
  for (int j = 0; j < w; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double s = (i + 0.5) / w, t = (j + 0.5) / w;
      const double e = std::min(inside(s), inside(t));
      const double alpha = std::min(1.0, std::max(0.0, 0.5 + e));
      const vtkIdType id = static_cast<vtkIdType>(j) * w + i;
      for (int k = 0; k < 3; ++k)
      {
        a->SetComponent(id, k, 255);
      }
      a->SetComponent(id, 3, std::lround(255 * alpha));
    }
  }
  return image;
}

// An attenuation map (book chapter 24): 256 x 1, 16-bit grey, x = d / range in the texels'
// centres: (1 - x^2)^2 / (1 + 25 x^2), an inverse square that is 1 at the light and reaches 0
// at the range with a zero slope (no edge where the light ends).
vtkSmartPointer<vtkImageData> AttenuationSmooth()
{
  const int w = 256;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, 1, 1);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  for (int i = 0; i < w; ++i)
  {
    const double x = (i + 0.5) / w, window = 1 - x * x;
    a->SetComponent(i, 0, std::lround(65535 * window * window / (1 + 25 * x * x)));
  }
  return image;
}

// The images' check and output: each file decodes to the generator's pixels exactly.
int Images(const std::string& mode, const std::string& dir)
{
  int failures = 0;
  for (int kind = 0; kind < 8; ++kind)
  {
    const char* const names[] = { "/planet_map.png", "/planet_land_alpha.png", "/planet_night.png",
      "/planet_normal.png", "/cobbles_height.png", "/cobbles_normal.png", "/cookie_window.png",
      "/attenuation_smooth.png" };
    const std::string path = dir + names[kind];
    vtkSmartPointer<vtkImageData> image = kind == 7 ? AttenuationSmooth()
      : kind == 6                                   ? CookieWindow()
      : kind == 5                                   ? CobbleMap(true)
      : kind == 4                                   ? CobbleMap(false)
      : kind == 3                                   ? PlanetNormalMap()
                                                    : PlanetMap(static_cast<Planet>(kind));
    if (mode == "--output")
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(path.c_str());
      writer->SetInputData(image);
      writer->Write();
      if (writer->GetErrorCode() != 0)
      {
        std::cerr << "vtkfx-make-data: cannot write " << path << "\n";
        ++failures;
        continue;
      }
      const int* d = image->GetDimensions();
      std::cout << path << ": " << d[0] << " x " << d[1] << " pixels\n";
      continue;
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkDataArray* read = reader->GetOutput()->GetPointData()->GetScalars();
    vtkDataArray* made = image->GetPointData()->GetScalars();
    const int n = made->GetNumberOfComponents();
    bool same = read && read->GetNumberOfTuples() == made->GetNumberOfTuples() &&
      read->GetNumberOfComponents() == n;
    for (vtkIdType t = 0; same && t < made->GetNumberOfTuples() * n; ++t)
    {
      const int c = static_cast<int>(t % n);
      same = read->GetComponent(t / n, c) == made->GetComponent(t / n, c);
    }
    if (!same)
    {
      std::cerr << path
                << ": differs from its generator (regenerate with vtkfx-make-data --output Data)\n";
      ++failures;
      continue;
    }
    std::cout << path << " matches its generator\n";
  }
  return failures;
}

const std::map<std::string, std::function<vtkSmartPointer<vtkPolyData>()>>& Datasets()
{
  static const std::map<std::string, std::function<vtkSmartPointer<vtkPolyData>()>> sets = {
    { "nested_isosurfaces.vtp", NestedIsosurfaces },
    { "cad_part.vtp", CadPart },
    { "trefoil_tube.vtp", TrefoilTube },
    { "jellyfish.vtp", Jellyfish },
  };
  return sets;
}

bool Same(vtkPolyData* a, vtkPolyData* b, std::string& why)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    why = "counts " + std::to_string(a->GetNumberOfPoints()) + "/" +
      std::to_string(a->GetNumberOfCells()) + " against " + std::to_string(b->GetNumberOfPoints()) +
      "/" + std::to_string(b->GetNumberOfCells());
    return false;
  }
  double ba[6], bb[6];
  a->GetBounds(ba);
  b->GetBounds(bb);
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(ba[i] - bb[i]) > 1e-6)
    {
      why = "bounds differ";
      return false;
    }
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  const std::string mode = argc == 3 ? argv[1] : "";
  if (mode != "--output" && mode != "--check")
  {
    std::cerr << "usage: vtkfx-make-data --output DIR | --check DIR\n";
    return 2;
  }
  const std::string dir = argv[2];
  int failures = Images(mode, dir);
  for (const auto& entry : Datasets())
  {
    const std::string path = dir + "/" + entry.first;
    vtkSmartPointer<vtkPolyData> data = entry.second();
    if (mode == "--output")
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetFileName(path.c_str());
      writer->SetInputData(data);
      writer->SetDataModeToBinary();
      writer->SetCompressorTypeToZLib();
      if (!writer->Write() || writer->GetErrorCode() != 0)
      {
        std::cerr << "vtkfx-make-data: cannot write " << path << "\n";
        return 1;
      }
      std::cout << path << ": " << data->GetNumberOfPoints() << " points, "
                << data->GetNumberOfCells() << " cells\n";
      continue;
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    std::string why;
    if (!Same(reader->GetOutput(), data, why) || !ClosedAndOutward(reader->GetOutput(), why))
    {
      std::cerr << path << ": " << why << " (regenerate with vtkfx-make-data --output Data)\n";
      ++failures;
    }
    else
    {
      std::cout << path << " matches its generator, closed and outward-facing\n";
    }
  }
  return failures ? 1 : 0;
}
