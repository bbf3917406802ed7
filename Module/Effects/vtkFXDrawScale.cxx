#include "vtkFXDrawScale.h"

#include "vtkActor.h"                // bounds, transform, property
#include "vtkCamera.h"               // the view transform, the eye
#include "vtkCellArray.h"            // the triangles in strips
#include "vtkCellData.h"             // scalars
#include "vtkFXMeshTurns.h"          // the mesh's spans
#include "vtkMath.h"                 // AreBoundsInitialized
#include "vtkMatrix3x3.h"            // GetKeyMatrices
#include "vtkMatrix4x4.h"            // projections
#include "vtkNew.h"                  // matrices
#include "vtkOpenGLCamera.h"         // the projection VTK draws with
#include "vtkOpenGLPolyDataMapper.h" // the polydata drawn now (CurrentInput)
#include "vtkPointData.h"            // scalars
#include "vtkPolyData.h"             // the mapper's input
#include "vtkPolyDataMapper.h"       // the mapper's input
#include "vtkProperty.h"             // flat interpolation drops normals
#include "vtkRenderWindow.h"         // whose context is current
#include "vtkRenderer.h"             // the renderer drawing the actor

#include <algorithm> // std::min, std::max
#include <cmath>     // std::asin
#include <vector>    // renderers

namespace
{
// The actor's triangles over the pixels its bounds cover on screen, or 0
// (no triangles, no bounds, a corner behind the eye).
double TrianglesPerPixel(
  vtkActor* actor, vtkRenderer* renderer, vtkMatrix4x4* projection, const GLint viewport[4])
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkPolyData* input = mapper ? mapper->GetInput() : nullptr;
  if (!input)
  {
    return 0.0;
  }
  vtkCellArray* strips = input->GetStrips();
  const double triangles = static_cast<double>(input->GetNumberOfPolys()) +
    static_cast<double>(strips->GetNumberOfConnectivityIds() - 2 * strips->GetNumberOfCells());
  const double* b = actor->GetBounds();
  if (triangles <= 0 || !b || !vtkMath::AreBoundsInitialized(b))
  {
    return 0.0;
  }
  vtkNew<vtkMatrix4x4> worldToClip;
  vtkMatrix4x4::Multiply4x4(
    projection, renderer->GetActiveCamera()->GetViewTransformMatrix(), worldToClip);
  double lo[2] = { static_cast<double>(viewport[2]), static_cast<double>(viewport[3]) };
  double hi[2] = { 0.0, 0.0 };
  for (int k = 0; k < 8; ++k)
  {
    const double corner[4] = { b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)], 1.0 };
    double clip[4];
    worldToClip->MultiplyPoint(corner, clip);
    if (!(clip[3] > 0.0))
    {
      return 0.0;
    }
    for (int i = 0; i < 2; ++i)
    {
      const double pixel = (clip[i] / clip[3] + 1.0) * 0.5 * viewport[2 + i];
      lo[i] = std::min(lo[i], std::max(pixel, 0.0));
      hi[i] = std::max(hi[i], std::min(pixel, static_cast<double>(viewport[2 + i])));
    }
  }
  return triangles / std::max(1.0, (hi[0] - lo[0]) * (hi[1] - lo[1]));
}

// The actor's transform as a similarity (rotation, mirror, uniform scale):
// its scale, or 0 if it is none (angles between normals then change).
double SimilarityScale(vtkActor* actor)
{
  vtkMatrix4x4* m = actor->GetMatrix();
  double c[3][3];
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      c[j][i] = m->GetElement(i, j);
    }
  }
  const double s2 = vtkMath::Dot(c[0], c[0]);
  const double tolerance = 1e-9 * s2;
  for (int j = 0; j < 3; ++j)
  {
    for (int k = j; k < 3; ++k)
    {
      const double expected = j == k ? s2 : 0.0;
      if (!(std::abs(vtkMath::Dot(c[j], c[k]) - expected) <= tolerance))
      {
        return 0.0;
      }
    }
  }
  return std::sqrt(s2);
}
}

namespace vtkfx
{
// The polydata the mapper draws now: VTK's CurrentInput, which composite mappers' helpers
// (vtkCompositePolyDataMapper2, ParaView's surfaces) set to each block while their own
// GetInput() is empty; a plain mapper's input otherwise.
vtkPolyData* DrawnPolyData(vtkAbstractMapper* mapper)
{
  if (auto* opengl = vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    if (opengl->CurrentInput)
    {
      return opengl->CurrentInput;
    }
  }
  auto* polyMapper = vtkPolyDataMapper::SafeDownCast(mapper);
  return polyMapper ? polyMapper->GetInput() : nullptr;
}

// The renderer drawing `holder` now. VTK's render-pass hook does not pass it,
// but a renderer is a consumer of the props it holds (vtkViewport::
// AddViewProp). A prop in several renderers: one of the window whose context
// is current, whose viewport is GL's now (by size alone inside a framebuffer
// pass, which draws at its own origin).
vtkRenderer* RendererDrawing(vtkProp* holder)
{
  // the renderers holding the prop, or the assemblies holding it (a part's renderers are
  // its assembly's)
  std::vector<vtkRenderer*> renderers, all;
  std::vector<vtkProp*> props{ holder }, seen;
  while (!props.empty() && seen.size() < 64) // 64: a bound against a cycle
  {
    vtkProp* p = props.back();
    props.pop_back();
    seen.push_back(p);
    for (int c = 0; p && c < p->GetNumberOfConsumers(); ++c)
    {
      vtkObject* consumer = p->GetConsumer(c);
      if (auto* r = vtkRenderer::SafeDownCast(consumer))
      {
        all.push_back(r);
        if (r->GetRenderWindow() && r->GetRenderWindow()->IsCurrent())
        {
          renderers.push_back(r);
        }
      }
      else if (auto* parent = vtkProp::SafeDownCast(consumer))
      {
        if (std::find(seen.begin(), seen.end(), parent) == seen.end())
        {
          props.push_back(parent);
        }
      }
    }
  }
  if (renderers.empty())
  {
    renderers = all;
  }
  if (renderers.size() <= 1)
  {
    return renderers.empty() ? nullptr : renderers[0];
  }
  GLint viewport[4] = { 0, 0, 0, 0 };
  glGetIntegerv(GL_VIEWPORT, viewport);
  int bySize = -1;
  for (size_t k = 0; k < renderers.size(); ++k)
  {
    int w, h, x, y;
    renderers[k]->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    if (w == viewport[2] && h == viewport[3])
    {
      if (x == viewport[0] && y == viewport[1])
      {
        return renderers[k];
      }
      bySize = bySize == -1 ? static_cast<int>(k) : bySize;
    }
  }
  return renderers[bySize >= 0 ? bySize : 0];
}

// The projection VTK draws `renderer`'s props with (view to clip, VTK's row
// order), or null.
vtkMatrix4x4* DrawnProjection(vtkRenderer* renderer, vtkMatrix4x4* projection)
{
  auto* camera = renderer ? vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera()) : nullptr;
  if (!camera)
  {
    return nullptr;
  }
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* normals;
  camera->GetKeyMatrices(renderer, wcvc, normals, vcdc, wcdc); // transposed, for GL
  vtkMatrix4x4::Transpose(vcdc, projection);
  return projection;
}

// V from the pixel: under a projection whose view rays all pass through the
// eye at the view-space origin (VTK's perspective camera, window centre and
// off-axis frustum included) or are all parallel to z, the direction to the
// viewer at window pixel (x, y) is (a x + b, c y + d, 1), or (0, 0, 1). False
// for other projections (view shear, stereo, an explicit matrix that mixes x
// and y): there V needs the position.
bool PixelRay(const vtkMatrix4x4* p, const GLint viewport[4], float ray[4])
{
  auto e = [p](int i, int j) { return p->GetElement(i, j); };
  if (e(0, 1) != 0.0 || e(1, 0) != 0.0 || e(3, 0) != 0.0 || e(3, 1) != 0.0)
  {
    return false;
  }
  if (e(3, 2) == 0.0 && e(3, 3) != 0.0)
  {
    ray[0] = ray[1] = ray[2] = ray[3] = 0.0f; // parallel: the view direction
    return true;
  }
  if (e(3, 2) >= 0.0 || e(3, 3) != 0.0 || e(0, 3) != 0.0 || e(1, 3) != 0.0 || e(0, 0) == 0.0 ||
    e(1, 1) == 0.0 || viewport[2] <= 0 || viewport[3] <= 0)
  {
    return false;
  }
  // clip w = -w z (VTK: w = 1), so x_ndc = -(p00 x / z + p02) with p = P / w, and
  // V ~ -(x, y, z) ~ (x / z, y / z, 1) = (-(x_ndc + p02) / p00, -(y_ndc + p12) / p11, 1)
  const double w = -e(3, 2);
  const double p00 = e(0, 0) / w, p02 = e(0, 2) / w, p11 = e(1, 1) / w, p12 = e(1, 2) / w;
  // xn = 2 (x - x0) / width - 1
  ray[0] = static_cast<float>(-2.0 / (viewport[2] * p00));
  ray[1] = static_cast<float>((2.0 * viewport[0] / viewport[2] + 1.0 - p02) / p00);
  ray[2] = static_cast<float>(-2.0 / (viewport[3] * p11));
  ray[3] = static_cast<float>((2.0 * viewport[1] / viewport[3] + 1.0 - p12) / p11);
  return true;
}

// The renderer drawing `actor`, the projection it draws with and its
// viewport (x, y, width, height), or null.
vtkRenderer* DrawnView(vtkActor* actor, vtkMatrix4x4* projection, GLint viewport[4])
{
  vtkRenderer* renderer = RendererDrawing(actor);
  if (!renderer || !DrawnProjection(renderer, projection))
  {
    return nullptr;
  }
  renderer->GetTiledSizeAndOrigin(&viewport[2], &viewport[3], &viewport[0], &viewport[1]);
  return renderer;
}

// Whether the stack should compute V from the pixel for `actor` now (when
// the effects need no position: PlanSharedValues decides); `always`: if the
// projection allows it. On llvmpipe that costs more per fragment than
// interpolating the view-space position, and saves the position's three
// varyings a triangle: it pays where triangles are smaller than pixels (bench
// rows "silhouette sphere", issue 14). The density is the actor's triangles
// over the pixels its bounds cover; `now`, the current choice, gives a band
// (2 to 4 triangles a pixel) in which a mesh near the threshold keeps its
// shader.
bool ViewFromPixelPays(vtkActor* actor, bool now, bool always)
{
  vtkNew<vtkMatrix4x4> projection;
  GLint viewport[4] = { 0, 0, 0, 0 };
  float ray[4];
  vtkRenderer* renderer = DrawnView(actor, projection, viewport);
  if (!renderer || !PixelRay(projection, viewport, ray))
  {
    return false;
  }
  return always || TrianglesPerPixel(actor, renderer, projection, viewport) >= (now ? 2.0 : 4.0);
}

bool ColoursByScalars(vtkMapper* mapper)
{
  vtkDataSet* input = mapper ? mapper->GetInput() : nullptr;
  return input && mapper->GetScalarVisibility() &&
    (input->GetPointData()->GetScalars() || input->GetCellData()->GetScalars() ||
      mapper->GetScalarMode() != VTK_SCALAR_MODE_DEFAULT);
}

// vtkFXShaderCode::DrawScale of `actor` now. The normals' and the edges'
// spans are measured once per mesh (cached on its times), on coarse meshes
// too: Gouraud's bound pays most on large flat faces.
vtkFXShaderCode::DrawScale MeasureDrawScale(vtkActor* actor, MeshTurnsCache& cache)
{
  vtkFXShaderCode::DrawScale scale;
  vtkNew<vtkMatrix4x4> projection;
  GLint viewport[4] = { 0, 0, 0, 0 };
  vtkRenderer* renderer = DrawnView(actor, projection, viewport);
  if (!renderer)
  {
    return scale;
  }
  scale.TrianglesPerPixel = TrianglesPerPixel(actor, renderer, projection, viewport);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  const double similarity = SimilarityScale(actor);
  if (!mapper || similarity <= 0.0)
  {
    return scale;
  }
  const MeshTurns& turns = cache.Get(mapper->GetInput());
  if (actor->GetProperty()->GetInterpolation() != VTK_FLAT)
  {
    scale.NormalTurn = turns.NormalTurn;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    scale.ViewTurn = 0.0;
    return scale;
  }
  // the eye's distance to the bounds bounds its distance to every triangle
  const double* b = actor->GetBounds();
  const double* eye = camera->GetPosition();
  double distance2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double outside = std::max({ b[2 * i] - eye[i], 0.0, eye[i] - b[2 * i + 1] });
    distance2 += outside * outside;
  }
  const double chord = turns.LongestEdge * similarity / (2.0 * std::sqrt(distance2));
  if (chord < 1.0) // else the eye is in the bounds or next to a triangle: pi
  {
    scale.ViewTurn = 2.0 * std::asin(chord);
  }
  return scale;
}
}
