// vtkfx (private): how much a mesh's normals turn within a triangle, and its
// longest edge, for vtkFXShaderCode::DrawScale.
#ifndef vtkFXMeshTurns_h
#define vtkFXMeshTurns_h

#include "vtkType.h" // vtkMTimeType

class vtkPolyData;

namespace vtkfx
{
/// What a mesh's polygons and strips span, in model coordinates.
struct MeshTurns
{
  /// The largest angle (radians) between two point normals of one triangle,
  /// or pi: no point normals, a zero or non-finite normal, a polygon of more
  /// than 64 points, or lines or vertices in the mesh (drawn with the same
  /// effects, their normals bounded by no triangle).
  double NormalTurn = 3.14159265358979323846;
  /// The longest edge of a triangle (the largest distance between two points
  /// of a polygon, which bounds every triangle VTK cuts it into); infinite for a polygon of more
  /// than 64 points.
  double LongestEdge = 0.0;
};

/// MeshTurns of `input`, measured again only when `input` or its points,
/// normals or cells changed since `cache` was filled.
class MeshTurnsCache
{
public:
  const MeshTurns& Get(vtkPolyData* input);

private:
  const vtkPolyData* Input = nullptr;
  vtkMTimeType Time = 0;
  MeshTurns Turns;
};
}

#endif
