/**
 * @class   vtkFXBodyThicknessPass
 * @brief   Measures every translucent body (vtkFXTranslucentBodyEffect)
 *          before the translucent step draws it: the path length along each
 *          pixel's ray inside it, or the book's backlight.
 *
 * Install it as the translucent step of a vtkRenderStepsPass, with the
 * translucent technique as its delegate (VTK's own translucent pass,
 * vtkFXOrderIndependentPass, vtkDualDepthPeelingPass):
 *
 * @code
 * vtkNew<vtkFXBodyThicknessPass> thickness;
 * thickness->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(thickness);
 * @endcode
 *
 * Each frame, for every translucent actor with an active effect that
 * measures paths (vtkFXEffect::MeasuresPaths: vtkFXTranslucentBodyEffect;
 * on the actor or on its vtkFXPolyDataMapper), through vtkFXEffect's
 * path-measurement interface (the pass names no effect), in numbered stages:
 * 1. MeasureBody: the actor is drawn once more, both faces, depth-tested
 *    against the opaque scene without writing depth, into 32-bit float
 *    targets: its fragments blend their crossings (the effect's GLSL,
 *    vtkfxBodyCrossing: added for the exact mode, kept by maximum for the
 *    two-depth mode, the backlight added for the book's) and their count
 *    (front and back apart);
 * 2. ResolveBody: a full-screen pass turns that into the body's own
 *    texture: the path length t (paths open at the opaque scene end there,
 *    paths open at the near plane start there) and the counts, or the
 *    backlight;
 * 3. Draw: the delegate draws the translucent geometry, each body's effect
 *    reading its texture (the opacity 1 - exp(-sigma t) shared by the
 *    body's front fragments on the pixel).
 * Stages 1 and 2 cover the part of the area the body's bounds project to.
 * A body cut by an effect that removes parts of it (vtkFXEffect::
 * GetCutFractionCode not empty: vtkFXCutawayEffect; on the actor too) is
 * measured as what the cut keeps: its cut fragments still bound the path
 * but are not counted as drawn, and every distance along a ray counts only
 * the share the cut keeps (the same code in the resolve for the paths' open
 * ends), so the thickness is the kept part's.
 * Several cutaways on one body add their cut shares (exact when their
 * regions do not overlap along a ray).
 * A frame without bodies is the delegate's alone. GL objects are made
 * lazily at the size of the renderer's area and freed in
 * ReleaseGraphicsResources: 24 bytes a pixel shared, 16 per body.
 *
 * @sa vtkFXTranslucentBodyEffect vtkFXTranslucentPass vtkRenderStepsPass
 */
#ifndef vtkFXBodyThicknessPass_h
#define vtkFXBodyThicknessPass_h

#include "vtkFXTranslucentPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <map>    // the resolve programs
#include <memory> // the targets
#include <string> // ... by their source
#include <vector> // the bodies' textures

class vtkActor;
class vtkFXEffect;
class vtkFXTranslucentTargets;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXBodyThicknessPass : public vtkFXTranslucentPass
{
public:
  static vtkFXBodyThicknessPass* New();
  vtkTypeMacro(vtkFXBodyThicknessPass, vtkFXTranslucentPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;

  /// How many bodies the last frame measured.
  int GetNumberOfMeasuredBodies() const { return this->NumberOfMeasuredBodies; }

protected:
  vtkFXBodyThicknessPass();
  ~vtkFXBodyThicknessPass() override;

  void ReleaseOwnResources(vtkWindow* w) override;

private:
  vtkFXBodyThicknessPass(const vtkFXBodyThicknessPass&) = delete;
  void operator=(const vtkFXBodyThicknessPass&) = delete;

  struct Body
  {
    vtkActor* Actor;
    vtkFXEffect* Effect;               // measures paths (vtkFXEffect::MeasuresPaths)
    std::vector<vtkFXEffect*> Cutters; // active on the same actor, removing parts of rays
  };
  std::vector<Body> FindBodies(const vtkRenderState* s) const;
  /// The part of the area the body's bounds project to (x, y, width, height).
  void BodyRectangle(const vtkRenderState* s, const Body& body, int rect[4]);
  void MeasureBody(const vtkRenderState* s, const Body& body, int x0, int y0, const int rect[4]);
  void ResolveBody(
    const vtkRenderState* s, const Body& body, vtkTextureObject* target, const int rect[4]);

  std::unique_ptr<vtkFXTranslucentTargets> Targets;
  std::vector<vtkTextureObject*> Measurements;       // one per body, owned
  vtkOpenGLFramebufferObject* Framebuffer = nullptr; // to draw a measurement
  std::map<std::string, vtkOpenGLQuadHelper*> Quads; // the resolve, by its cutters' code
  int Width = 0, Height = 0;
  int NumberOfMeasuredBodies = 0;
};

#endif
