/**
 * @class   vtkFXPlanarShadowPass
 * @brief   Hard shadows of the opaque actors projected onto a plane (a ground
 *          plane), for a directional or a point light.
 *
 * Chapter 40 of the Wikibook "GLSL Programming/Unity" ("Shadows on Planes"):
 * each vertex of a shadow caster is moved along the light's direction onto
 * the receiving plane, and the flattened object is drawn in the shadow's
 * colour. The projection is the planar shadow matrix of Blinn ("Me and My
 * (Fake) Shadow", IEEE CG&A 8(1), 1988), S = (pi . l) I - l pi^T for the
 * plane pi and the homogeneous light l, applied in view coordinates so that
 * points above a point light's height are clipped by the GPU, not wrapped
 * through infinity. Install it around the opaque pass of the steps you
 * already have:
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXPlanarShadowPass> shadow;
 * shadow->SetOpaquePass(steps->GetOpaquePass());
 * shadow->SetPlane(0, 0, 1, 0); // z = 0
 * steps->SetOpaquePass(shadow);
 * renderer->SetPass(steps);
 * @endcode
 * After the opaque pass has drawn, three stages:
 * 1. the scene's depth is copied;
 * 2. every opaque actor drawn by a polydata mapper is drawn again, projected
 *    onto the plane, into a one-channel mask (GL clip distances keep only what
 *    lies above the plane, by Tolerance, and below a point light), so that
 *    overlapping shadows mark a pixel once: no double darkening, without
 *    needing a stencil buffer the window may not have;
 * 3. where the mask is set and the scene's visible surface lies on the plane
 *    (its height, rebuilt from the depth, within Tolerance), the shadow's
 *    Color is blended over the image with Opacity.
 * So shadows fall only on what is drawn on the plane (a ground mesh, a
 * floor), never in the air beside it, and are hidden by whatever stands in
 * front of them. They are seen from the plane's lit side only (the side its
 * normal points to, where the light must be). Casters: actors drawn by a
 * polydata mapper, vtkGlyph3DMapper's instances and the parts of a
 * vtkAssembly. Translucent actors cast none (the book's model); VTK's sphere
 * and stick mappers, vtkPointGaussianMapper and vtkFXSphereImpostorMapper
 * cast none either (a projected billboard is not a sphere's shadow), and the
 * pass says so once for each such opaque actor. A multisampled framebuffer is
 * refused, said once: the pass draws no shadow there (VTK 9.1 and 9.3 with
 * Mesa measured; give the window SetMultiSamples(0)). The light is Light, or the renderer's first
 * switched-on light; a headlight's shadow lies behind the objects as seen.
 * @sa vtkShadowMapPass vtkRenderStepsPass vtkFXOutlinePass
 */
#ifndef vtkFXPlanarShadowPass_h
#define vtkFXPlanarShadowPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <set> // the actors said to cast none

class vtkLight;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXPlanarShadowPass : public vtkOpenGLRenderPass
{
public:
  static vtkFXPlanarShadowPass* New();
  vtkTypeMacro(vtkFXPlanarShadowPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pass that draws the opaque geometry (the steps pass's opaque pass).
   * Default: none, and nothing is drawn.
   */
  void SetOpaquePass(vtkRenderPass* pass);
  vtkGetObjectMacro(OpaquePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * The receiving plane NX x + NY y + NZ z + D = 0 in world coordinates; its
   * normal (NX, NY, NZ) points to the lit side. A zero or non-finite normal,
   * or a non-finite D, is refused with an error. Default 0, 1, 0, 0 (y = 0,
   * seen from above).
   */
  void SetPlane(double nx, double ny, double nz, double d);
  void SetPlane(const double plane[4]) { this->SetPlane(plane[0], plane[1], plane[2], plane[3]); }
  vtkGetVector4Macro(Plane, double);
  ///@}

  ///@{
  /** The shadow's colour. Default 0, 0, 0. */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /**
   * How much of the shadow's colour replaces the receiver's, in [0, 1]
   * (1: the book's opaque shadow). Default 0.5.
   */
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  ///@}

  ///@{
  /**
   * How near the plane a point counts as on it, relative to its distance
   * from the camera, in [0, 1]: visible surfaces that close receive shadows,
   * caster geometry that close casts none (a ground mesh does not shadow
   * itself). Default 1e-3.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The light that casts the shadows: directional or positional (its cone is
   * ignored). Default: none, the renderer's first switched-on light.
   */
  void SetLight(vtkLight* light);
  vtkGetObjectMacro(Light, vtkLight);
  ///@}

  /// The number of actors drawn into the last frame's shadow mask.
  vtkGetMacro(NumberOfCasters, int);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /// The projection of the casters, while the pass draws them.
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  ///@}

  /// Whether this pass can project `prop`'s geometry (an actor whose mapper
  /// is VTK's OpenGL polydata mapper or a subclass that keeps its vertex
  /// shader, or vtkGlyph3DMapper; an assembly with such a part; not the
  /// sphere, stick, point-Gaussian or impostor mappers).
  static bool CanCast(vtkProp* prop);

protected:
  vtkFXPlanarShadowPass();
  ~vtkFXPlanarShadowPass() override;

  /// Stage 0: the plane and the light in view coordinates, and the shadow
  /// matrix; false when no shadow can be seen (no light, a light on or below
  /// the plane, the camera below it).
  bool ComputeProjection(vtkRenderer* renderer);
  void MakeTargets(vtkOpenGLRenderWindow* window, int width, int height);
  void DrawMask(const vtkRenderState* s, vtkOpenGLRenderWindow* window, int width, int height);
  void Composite(
    vtkRenderer* renderer, vtkOpenGLRenderWindow* window, int width, int height, int x0, int y0);

  vtkRenderPass* OpaquePass = nullptr;
  vtkLight* Light = nullptr;
  double Plane[4] = { 0.0, 1.0, 0.0, 0.0 };
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Opacity = 0.5;
  double Tolerance = 1e-3;
  int NumberOfCasters = 0;
  bool ReportedMultisampled = false;
  std::set<const void*> ReportedNonCasters; ///< the actors said to cast none

  float PlaneVC[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; ///< unit normal and offset
  float ShadowVC[16] = {};                       ///< S in view coordinates (columns)
  float ProjectionShadowVC[16] = {};             ///< the projection times S (columns)

  vtkTextureObject* DepthTexture = nullptr;
  vtkTextureObject* MaskTexture = nullptr;
  vtkOpenGLFramebufferObject* DepthFramebuffer = nullptr;
  vtkOpenGLFramebufferObject* MaskFramebuffer = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;

private:
  vtkFXPlanarShadowPass(const vtkFXPlanarShadowPass&) = delete;
  void operator=(const vtkFXPlanarShadowPass&) = delete;
};

#endif
