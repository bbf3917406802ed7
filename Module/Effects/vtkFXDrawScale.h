// How an actor is drawn now, read from VTK's state during a draw: the polydata
// a mapper draws, the renderer drawing a prop, the projection and viewport it
// draws with, V from the pixel, and the draw scale (triangles a pixel, the
// normals' and the eye's turn across a triangle) that effects weigh before
// interpolating per vertex. Private to vtkfx::Effects (vtkFXEffectStack uses
// it), beside vtkFXMeshTurns, which measures the mesh's own spans.
#ifndef vtkFXDrawScale_h
#define vtkFXDrawScale_h

#include "vtkFXShaderCode.h" // DrawScale
#include "vtkfxOpenGL.h"     // GLint

class vtkAbstractMapper;
class vtkActor;
class vtkMapper;
class vtkMatrix4x4;
class vtkPolyData;
class vtkProp;
class vtkRenderer;

namespace vtkfx
{
class MeshTurnsCache;

/// The polydata the mapper draws now: VTK's CurrentInput, which composite
/// mappers' helpers (vtkCompositePolyDataMapper2, ParaView's surfaces) set to
/// each block while their own GetInput() is empty; a plain mapper's input
/// otherwise.
vtkPolyData* DrawnPolyData(vtkAbstractMapper* mapper);

/// The renderer drawing `holder` now (see the definition for a prop in
/// several renderers), or null.
vtkRenderer* RendererDrawing(vtkProp* holder);

/// The projection VTK draws `renderer`'s props with (view to clip, VTK's row
/// order) in `projection`, or null.
vtkMatrix4x4* DrawnProjection(vtkRenderer* renderer, vtkMatrix4x4* projection);

/// V from the pixel: `ray` such that the direction to the viewer at window
/// pixel (x, y) is (a x + b, c y + d, 1), or 0 for (0, 0, 1); false where the
/// projection does not allow it.
bool PixelRay(const vtkMatrix4x4* projection, const GLint viewport[4], float ray[4]);

/// The renderer drawing `actor`, the projection it draws with and its
/// viewport (x, y, width, height), or null.
vtkRenderer* DrawnView(vtkActor* actor, vtkMatrix4x4* projection, GLint viewport[4]);

/// Whether V from the pixel pays for `actor` now (`now`: the current choice,
/// for a band; `always`: whenever the projection allows it).
bool ViewFromPixelPays(vtkActor* actor, bool now, bool always);

/// Whether `mapper` colours its input by scalars (which replace the diffuse
/// colour, and whose alpha varies): scalar visibility on and scalars to map.
bool ColoursByScalars(vtkMapper* mapper);

/// vtkFXShaderCode::DrawScale of `actor` now.
vtkFXShaderCode::DrawScale MeasureDrawScale(vtkActor* actor, MeshTurnsCache& cache);
}

#endif
