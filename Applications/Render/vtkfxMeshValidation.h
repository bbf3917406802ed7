// Hostile mesh files stop at vtkfx-render's edge with one line, before VTK's
// readers, filters or camera touch what would crash them (Documentation/reliability.md).
//
// Before reading (CheckMeshFile): what VTK 9.1's readers trust and then
// crash on or loop over: PLY element counts against the file's size and
// ASCII face lists against their lines, OBJ face indices (zero, negative or
// past the last vertex: vtkOBJReader frees twice), binary STL triangle counts
// against the file's size. After reading (CheckMesh): every cell's point ids
// in range, every coordinate finite.
#ifndef vtkfxMeshValidation_h
#define vtkfxMeshValidation_h

#include <string>

class vtkDataSet;
class vtkPolyData;

namespace vtkfx
{
/// Throws UsageError naming `what` (the option and file) and the problem.
void CheckMeshFile(const std::string& path, const std::string& extension, const std::string& what);

/// Throws UsageError when an unstructured grid's cell refers to a point that
/// does not exist, has an unknown type, or has not the points its type needs
/// (what vtkDataSetSurfaceFilter would crash on). Other data sets pass.
void CheckCells(vtkDataSet* data, const std::string& what);

/// Throws UsageError when a cell refers to a point that does not exist or a
/// coordinate is NaN or infinite.
void CheckMesh(vtkPolyData* mesh, const std::string& what);
}

#endif
