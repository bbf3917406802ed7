#include "vtkFXMeshTurns.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace
{
const double Pi = 3.14159265358979323846;

// Folds the points `ids` of one polygon (or strip triangle) into `turns`:
// the smallest cosine between two unit normals, the largest squared distance.
// False where a normal is unusable or the polygon too large to weigh.
bool AddCell(vtkIdType n, const vtkIdType* ids, vtkPoints* points, vtkDataArray* normals,
  double& minCosine, double& longest2)
{
  if (n > 64)
  {
    longest2 = HUGE_VAL; // not weighed: no bound on its triangles
    return false;
  }
  double p[64][3], m[64][3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(ids[i], p[i]);
    if (normals)
    {
      normals->GetTuple(ids[i], m[i]);
      const double length = std::sqrt(m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2]);
      if (!(length > 0.0) || !std::isfinite(length))
      {
        return false; // the shader's normal is not usable there: no bound
      }
      for (double& c : m[i])
      {
        c /= length;
      }
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType j = i + 1; j < n; ++j)
    {
      const double d[3] = { p[i][0] - p[j][0], p[i][1] - p[j][1], p[i][2] - p[j][2] };
      longest2 = std::max(longest2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (normals)
      {
        minCosine = std::min(minCosine, m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2]);
      }
    }
  }
  return true;
}

vtkfx::MeshTurns Measure(vtkPolyData* input)
{
  vtkfx::MeshTurns turns;
  vtkPoints* points = input->GetPoints();
  if (!points)
  {
    return turns;
  }
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  double minCosine = 1.0, longest2 = 0.0;
  // lines and vertices draw the same effects with normals no triangle bounds
  bool usable = normals && input->GetNumberOfLines() == 0 && input->GetNumberOfVerts() == 0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    usable = AddCell(n, ids, points, usable ? normals : nullptr, minCosine, longest2) && usable;
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      usable =
        AddCell(3, ids + k, points, usable ? normals : nullptr, minCosine, longest2) && usable;
    }
  }
  turns.LongestEdge = std::sqrt(longest2);
  turns.NormalTurn = usable ? std::acos(std::max(-1.0, std::min(1.0, minCosine))) : Pi;
  return turns;
}
}

const vtkfx::MeshTurns& vtkfx::MeshTurnsCache::Get(vtkPolyData* input)
{
  if (!input)
  {
    this->Input = nullptr;
    this->Turns = MeshTurns();
    return this->Turns;
  }
  // the polydata's MTime covers its points and cells; the normals are data
  // of their own
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  vtkMTimeType time = input->GetMTime();
  time = std::max(time, normals ? normals->GetMTime() : 0);
  time = std::max(time, input->GetPoints() ? input->GetPoints()->GetMTime() : 0);
  if (input != this->Input || time != this->Time)
  {
    this->Input = input;
    this->Time = time;
    this->Turns = Measure(input);
  }
  return this->Turns;
}
