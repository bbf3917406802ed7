/**
 * @class   vtkFXOutlinePass
 * @brief   Screen-space outlines: edges found in the depth buffer and its
 *          normals (silhouettes, object boundaries, intersections, creases),
 *          drawn over the image with a width in pixels.
 *
 * The third outline technique of toon shading (chapter 36 of the Wikibook
 * "GLSL Programming/Unity" uses the silhouette test; vtkFXToonEffect also
 * has the inverted hull): a post-process that works on any geometry, smooth
 * or faceted, lit or not, at a full-screen cost independent of the mesh.
 * Install it around the passes that draw the scene:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXOutlinePass> outline;
 * outline->SetDelegatePass(steps);
 * renderer->SetPass(outline);
 * @endcode
 *
 * After the delegate has drawn, the pass copies the depth buffer and runs
 * four full-screen steps:
 * 1. the normal buffer: each pixel's geometric normal, rebuilt from the
 *    depths of its neighbours, and its 1/distance;
 * 2. edge pixels: a pixel in front of a depth discontinuity (the second
 *    difference of 1/distance, which is zero on any plane however slanted,
 *    above DepthThreshold relative to the pixel's own), or whose normal
 *    differs from its right or upper neighbour's by more than CreaseAngle on
 *    one surface;
 * 3. and 4. a separable Euclidean distance to the nearest edge pixel, row
 *    then column, within Width / 2 + 1 pixels, and the outline colour
 *    blended over the image where that distance is below Width / 2 (one
 *    pixel of antialiasing).
 * Normals come from the depth buffer, not from the mesh: they are the
 * surfaces' true (faceted) normals, so creases show whatever normals the
 * mesh carries, and unlit actors and actors without normals work the same;
 * a coarsely tessellated smooth surface shows its facets as creases where
 * neighbouring facets differ by more than CreaseAngle. Translucent geometry
 * that writes no depth gets no outline. Edges lie on the nearer side of a
 * depth jump, so an outline hugs the object it belongs to. Width 0 costs
 * nothing beyond the delegate.
 *
 * @sa vtkFXToonEffect vtkImageProcessingPass vtkRenderStepsPass
 */
#ifndef vtkFXOutlinePass_h
#define vtkFXOutlinePass_h

#include "vtkImageProcessingPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXOutlinePass : public vtkImageProcessingPass
{
public:
  static vtkFXOutlinePass* New();
  vtkTypeMacro(vtkFXOutlinePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The outline's width in pixels, in [0, 256]. Default 2. 0: no outlines. */
  vtkSetClampMacro(Width, double, 0.0, 256.0);
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /** The outline's colour. Default 0, 0, 0. */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /** The outline's opacity, in [0, 1]. Default 1. */
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  ///@}

  ///@{
  /**
   * The smallest depth discontinuity that is an edge, relative to the
   * pixel's distance (0.02: a gap of 2 % of the distance), in [1e-6, 1e6].
   * Default 0.02.
   */
  vtkSetClampMacro(DepthThreshold, double, 1e-6, 1e6);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /**
   * The smallest angle between neighbouring pixels' surface normals that is
   * a crease, in degrees, in [0, 180]; 180 finds no creases. Default 40.
   */
  vtkSetClampMacro(CreaseAngle, double, 0.0, 180.0);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkFXOutlinePass();
  ~vtkFXOutlinePass() override;

  void MakeTargets(vtkOpenGLRenderWindow* window, int width, int height);

  double Width = 2.0;
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Opacity = 1.0;
  double DepthThreshold = 0.02;
  double CreaseAngle = 40.0;

  vtkTextureObject* DepthTexture = nullptr;
  vtkTextureObject* SurfaceTexture = nullptr; ///< the normal buffer: normal and nearness
  vtkTextureObject* EdgeTexture = nullptr;
  vtkTextureObject* RowTexture = nullptr;
  vtkOpenGLFramebufferObject* DepthFramebuffer = nullptr;
  vtkOpenGLFramebufferObject* SurfaceFramebuffer = nullptr;
  vtkOpenGLFramebufferObject* EdgeFramebuffer = nullptr;
  vtkOpenGLFramebufferObject* RowFramebuffer = nullptr;
  vtkOpenGLQuadHelper* SurfaceQuad = nullptr;
  vtkOpenGLQuadHelper* EdgeQuad = nullptr;
  vtkOpenGLQuadHelper* RowQuad = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;

private:
  vtkFXOutlinePass(const vtkFXOutlinePass&) = delete;
  void operator=(const vtkFXOutlinePass&) = delete;
};

#endif
