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
  int failures = 0;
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
      if (!writer->Write())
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
