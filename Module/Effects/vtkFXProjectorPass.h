/**
 * @class   vtkFXProjectorPass
 * @brief   Projects an image from a camera pose onto every opaque surface it
 *          reaches: a photograph onto the scan it was taken of, a slide onto
 *          a screen, a shadow's shape onto the floor.
 *
 * Chapter 25 of the Wikibook "GLSL Programming/Unity" ("Projectors"), after
 * projective texture mapping (Segal et al., "Fast Shadows and Lighting
 * Effects Using Texture Mapping", SIGGRAPH 1992; Everitt, "Projective Texture
 * Mapping", NVIDIA 2001). Unity applies a projector's material to every
 * object in its range as another pass; here the pass works on the picture the
 * opaque pass drew, so it needs no shader of any actor: install it around the
 * opaque pass of the steps you already have,
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXProjectorPass> projector;
 * projector->SetOpaquePass(steps->GetOpaquePass());
 * projector->SetImage(photo);
 * projector->SetPosition(2, -3, 1.5);
 * projector->SetFocalPoint(0, 0, 0.5);
 * steps->SetOpaquePass(projector);
 * renderer->SetPass(steps);
 * @endcode
 * After the opaque pass has drawn, two stages:
 * 1. the scene's depth is copied;
 * 2. at every pixel where a surface is drawn its position is rebuilt from the
 *    depth (view coordinates), carried into the projector's clip coordinates
 *    q (the projector is a camera: Position, FocalPoint, ViewUp, ViewAngle the
 *    vertical angle, the image's width / height its aspect) and the image is
 *    read at q.xy / q.w / 2 + 1/2 (bilinear, clamped): where the point is in
 *    front of the projector (q.w > 0), inside its frustum, and its surface
 *    faces the projector (its normal, from the depths of the pixel's
 *    neighbours on the smoother side, towards the projector), the texel t is
 *    blended over the picture: Add (the book's `Blend One One`) adds t.rgb
 *    t.a times Intensity; Modulate (the book's drop shadow, `Blend Zero
 *    OneMinusSrcAlpha`, with colours) multiplies the picture by
 *    mix(1, t.rgb, t.a Intensity).
 *
 * A surface the projector sees only through another is lit too: the pass
 * keeps no depth map from the projector (occlusion is not modelled). The
 * translucent actors, drawn after the opaque pass, are not projected onto.
 * A projector placed at the viewing camera with the view's angle reproduces
 * the image on a plane that fills the view (the tests check it to bilinear
 * sampling). A multisampled framebuffer is refused, said once (as
 * vtkFXPlanarShadowPass). Images as the texture effects take them
 * (vtkFXImageReader: 8-bit, 16-bit and float kept in their precision).
 * @sa vtkFXCookieEffect vtkFXPlanarShadowPass vtkRenderStepsPass
 */
#ifndef vtkFXProjectorPass_h
#define vtkFXProjectorPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <memory> // the image's texture

class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;

namespace vtkfx
{
class EffectTexture;
}

class VTKFXEFFECTS_EXPORT vtkFXProjectorPass : public vtkOpenGLRenderPass
{
public:
  static vtkFXProjectorPass* New();
  vtkTypeMacro(vtkFXProjectorPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The pass that draws the opaque geometry (the steps pass's opaque pass). Default: none,
  /// and nothing is drawn.
  void SetOpaquePass(vtkRenderPass* pass);
  vtkGetObjectMacro(OpaquePass, vtkRenderPass);
  ///@}

  ///@{
  /// The projected image (RGB or RGBA; grey, 16-bit and float kept). Default: none, and the
  /// pass draws the opaque pass alone, said once.
  void SetImage(vtkImageData* image);
  vtkImageData* GetImage();
  ///@}

  ///@{
  /// The projector's pose in world coordinates, as a vtkCamera's. Position and FocalPoint
  /// must differ and ViewUp not be along the line between them (an error says which is
  /// wrong, and no image is projected). Defaults: 0, 0, 1; 0, 0, 0; 0, 1, 0.
  vtkSetVector3Macro(Position, double);
  vtkGetVector3Macro(Position, double);
  vtkSetVector3Macro(FocalPoint, double);
  vtkGetVector3Macro(FocalPoint, double);
  vtkSetVector3Macro(ViewUp, double);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  ///@{
  /// The vertical angle of the projector's frustum in degrees, in [1e-3, 179]; the image's
  /// aspect (width / height) sets the horizontal one. Default 30 (vtkCamera's).
  vtkSetClampMacro(ViewAngle, double, 1e-3, 179.0);
  vtkGetMacro(ViewAngle, double);
  ///@}

  enum Blends
  {
    Add = 0,     ///< the picture plus t.rgb t.a Intensity: light projected
    Modulate = 1 ///< the picture times mix(1, t.rgb, t.a Intensity): a slide's colours, a shadow
  };

  ///@{
  /// How the image meets the picture: Add (default) or Modulate.
  vtkSetClampMacro(Blend, int, Add, Modulate);
  vtkGetMacro(Blend, int);
  void SetBlendToAdd() { this->SetBlend(Add); }
  void SetBlendToModulate() { this->SetBlend(Modulate); }
  static const char* GetBlendAsString(int blend);
  ///@}

  ///@{
  /// The image's strength, in [0, 1e6]. Default 1.
  vtkSetClampMacro(Intensity, double, 0.0, 1e6);
  vtkGetMacro(Intensity, double);
  ///@}

  /**
   * The projector's clip coordinates of a world point, q = P V X (P the perspective of
   * ViewAngle and the image's aspect, V the view of the pose), as the pass uses them; false
   * without an image or with a degenerate pose.
   */
  bool GetProjectorMatrix(vtkMatrix4x4* clipFromWorld);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkFXProjectorPass();
  ~vtkFXProjectorPass() override;

  /// Why the pose is unusable, or empty.
  std::string PoseProblem() const;
  void Composite(
    vtkRenderer* renderer, vtkOpenGLRenderWindow* window, int width, int height, int x0, int y0);

  vtkRenderPass* OpaquePass = nullptr;
  double Position[3] = { 0.0, 0.0, 1.0 };
  double FocalPoint[3] = { 0.0, 0.0, 0.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
  int Blend = Add;
  double Intensity = 1.0;

  std::unique_ptr<vtkfx::EffectTexture> Image;
  vtkTextureObject* DepthTexture = nullptr;
  vtkOpenGLFramebufferObject* DepthFramebuffer = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;
  std::string Said; ///< the last problem said (once while it stays)

private:
  vtkFXProjectorPass(const vtkFXProjectorPass&) = delete;
  void operator=(const vtkFXProjectorPass&) = delete;

  void Say(const std::string& problem, bool error);
};

#endif
