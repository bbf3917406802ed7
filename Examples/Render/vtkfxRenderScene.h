// Builds and renders the scene vtkfx-render's options describe.
#ifndef vtkfxRenderScene_h
#define vtkfxRenderScene_h

#include "vtkfxRenderOptions.h" // RenderOptions

#include <iosfwd> // std::ostream

class vtkPolyData;

namespace vtkfx
{
/// Reads a mesh file (.vtp .vtu .vtk .stl .ply .obj) as polydata; throws
/// UsageError when it is missing, unreadable, of an unknown type, or empty.
void ReadMesh(const std::string& path, vtkPolyData* output);

/// Makes the polydata of a --source; throws UsageError on an empty result.
void MakeSource(const NamedParameters& source, vtkPolyData* output);

/// Renders and writes the outputs. Returns the exit status: 0 when rendered,
/// 1 when VTK reported an error (GL, shader), with the log on `log`. Throws
/// UsageError on bad input.
int RenderScene(const RenderOptions& options, std::ostream& log);

/// The effects and passes vtkfx-render knows, with parameters, defaults and ranges.
std::string ListEffects();
}

#endif
