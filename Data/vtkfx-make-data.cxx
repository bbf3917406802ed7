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
#include <vtkAppendPolyData.h>
#include <vtkCleanPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricSpline.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyLine.h>
#include <vtkRotationalExtrusionFilter.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>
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
      const double d2 = (p[0] - b.x) * (p[0] - b.x) + (p[1] - b.y) * (p[1] - b.y) +
        (p[2] - b.z) * (p[2] - b.z);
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

vtkSmartPointer<vtkPolyData> CadPart()
{
  // shaft: flange, body, neck, tip; the profile starts and ends on the axis
  const auto shaft = Revolve({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.2 }, { 0.45, 0.2 },
                               { 0.45, 1.1 }, { 0.3, 1.1 }, { 0.3, 1.5 }, { 0.0, 1.5 } },
    72, 0.0);
  // hexagonal nut with a hole, threaded on the body
  const auto nut = Revolve({ { 0.45, 0.45 }, { 0.75, 0.45 }, { 0.75, 0.75 }, { 0.45, 0.75 },
                             { 0.45, 0.45 } },
    6, 30.0);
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
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SetFeatureAngle(30.0);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn(); // outward, for closed surfaces
  normals->Update();
  return normals->GetOutput();
}

vtkSmartPointer<vtkPolyData> TrefoilTube()
{
  vtkNew<vtkPoints> knot;
  const int samples = 60;
  for (int i = 0; i < samples; ++i)
  {
    const double t = 2.0 * M_PI * i / samples;
    knot->InsertNextPoint(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t),
      -std::sin(3 * t));
  }
  vtkNew<vtkParametricSpline> spline;
  spline->SetPoints(knot);
  spline->ClosedOn();
  vtkNew<vtkParametricFunctionSource> curve;
  curve->SetParametricFunction(spline);
  curve->SetUResolution(240);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(curve->GetOutputPort());
  tube->SetRadius(0.45);
  tube->SetNumberOfSides(24);
  tube->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(tube->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

const std::map<std::string, std::function<vtkSmartPointer<vtkPolyData>()>>& Datasets()
{
  static const std::map<std::string, std::function<vtkSmartPointer<vtkPolyData>()>> sets = {
    { "nested_isosurfaces.vtp", NestedIsosurfaces },
    { "cad_part.vtp", CadPart },
    { "trefoil_tube.vtp", TrefoilTube },
  };
  return sets;
}

bool Same(vtkPolyData* a, vtkPolyData* b, std::string& why)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    why = "counts " + std::to_string(a->GetNumberOfPoints()) + "/" +
      std::to_string(a->GetNumberOfCells()) + " against " +
      std::to_string(b->GetNumberOfPoints()) + "/" + std::to_string(b->GetNumberOfCells());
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
    if (!Same(reader->GetOutput(), data, why))
    {
      std::cerr << path << " does not match its generator (" << why
                << "): run vtkfx-make-data --output Data\n";
      ++failures;
    }
    else
    {
      std::cout << path << " matches its generator\n";
    }
  }
  return failures ? 1 : 0;
}
