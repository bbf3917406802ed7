/**
 * @class   vtkFXTranslucentBodyEffect
 * @brief   Translucent bodies: wax, jade, tissue; the book's waxiness and
 *          backlight, and an opacity that follows the path length through
 *          the body (Beer-Lambert), measured exactly.
 *
 * Chapter 34 of the Wikibook "GLSL Programming/Unity", and beyond it. Three
 * modes (SetMode):
 *
 * - Book: the book's two fakes of subsurface scattering. Waxiness w softens
 *   the diffuse term, max(0, N.L) becoming w + (1 - w) max(0, N.L) (also in
 *   the other modes). Backlight: the back faces are lit with their outward
 *   normal in TranslucentColor and weighted by their silhouetteness
 *   1 - |N.V|; the front face adds that light times its own silhouetteness,
 *   so light shines through where the body is thin (at its silhouettes).
 *   The book keeps the nearest back face; here the back faces a ray crosses
 *   are summed (one for a convex body: the same). The actor keeps its
 *   opacity.
 * - Depth: the two-depth method: the body's opacity is 1 - exp(-Sigma t)
 *   with t the distance from its nearest entry (front face) to its farthest
 *   exit (back face) along the pixel's ray: exact for a convex body, too
 *   thick where a ray leaves and re-enters (a torus seen from the side).
 * - Exact: t is the path length inside the body, every entry/exit pair
 *   along the ray summed (non-convex and nested bodies, a hollow shell):
 *   t = sum(exit distances) - sum(entry distances), one additive pass, no
 *   sorting; a path that goes on behind opaque geometry ends there, one that
 *   began before the near plane starts there.
 *
 * In the Depth and Exact modes the body's front fragments on a pixel share
 * the opacity 1 - exp(-Sigma t): each takes 1 - exp(-Sigma t / n), n of
 * them, so that together they let exp(-Sigma t) through whatever order the
 * translucent technique blends them in (its back fragments do where none is
 * in front: the camera inside); they keep the colour and lighting VTK gives
 * them, and the back fragments are not drawn. The Book mode draws the front
 * faces only. With lighting off, a black body colour and an
 * opaque background, the picture is the background times exp(-Sigma t):
 * the thickness reads back from an image as t = -ln(value) / Sigma.
 * Distances are in world units, as the camera sees them (an actor's scale
 * included).
 *
 * What it needs: the body measured in the frame, by a
 * vtkFXBodyThicknessPass installed as the translucent step of the
 * renderer's vtkRenderStepsPass (its delegate the translucent technique:
 * VTK's, vtkFXOrderIndependentPass, depth peeling); and the actor drawn in
 * that step, so translucent (opacity below 1, or ForceTranslucentOn). A
 * closed surface (watertight, consistently wound: outward normals) for the
 * Depth and Exact modes, both faces drawn (no culling in the property).
 * Without a measurement the actor is drawn with its own opacity and one
 * error says why. The measurement costs one more draw of the body and
 * 16 bytes a pixel of the renderer's area per body (plus 24 shared).
 *
 * Extremes: Sigma 0 draws nothing (a clear medium), a huge Sigma an opaque
 * body; no NaN or Inf for t from 0 to 1e30; waxiness 0 is VTK's diffuse
 * term, 1 none of N.L.
 *
 * @code
 * vtkNew<vtkFXTranslucentBodyEffect> body;
 * body->SetSigma(2.0);                 // per world unit
 * vtkFXEffectStack::For(actor)->AddEffect(body);
 * actor->ForceTranslucentOn();
 * vtkNew<vtkFXBodyThicknessPass> thickness;
 * thickness->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(thickness);
 * @endcode
 *
 * Thickness from depths for translucency: S. Green, "Real-Time
 * Approximations to Subsurface Scattering", GPU Gems (2004), chapter 16 (a
 * depth map from the light); C. Everitt, "Interactive Order-Independent
 * Transparency" (NVIDIA, 2001) for the layers a two-depth method misses.
 * The sum of signed crossing distances needs no order: each entry/exit pair
 * contributes exit - entry whatever the order of the additions.
 *
 * @sa vtkFXBodyThicknessPass vtkFXTranslucentSurfaceEffect vtkFXOrderIndependentPass
 */
#ifndef vtkFXTranslucentBodyEffect_h
#define vtkFXTranslucentBodyEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <map> // the measurements by actor
#include <set> // the renderers reported

class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXTranslucentBodyEffect : public vtkFXEffect
{
public:
  static vtkFXTranslucentBodyEffect* New();
  vtkTypeMacro(vtkFXTranslucentBodyEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "translucent-body"; }

  enum Modes
  {
    Book = 0,
    Depth = 1,
    Exact = 2
  };

  ///@{
  /// How the body is seen through (see the class description). Default: Exact.
  vtkFXSetCodeClampMacro(Mode, int, Book, Exact);
  vtkGetMacro(Mode, int);
  void SetModeToBook() { this->SetMode(Book); }
  void SetModeToDepth() { this->SetMode(Depth); }
  void SetModeToExact() { this->SetMode(Exact); }
  /// "book", "depth" or "exact".
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /// The extinction coefficient per world unit of path (Depth and Exact), in
  /// [0, 1e30]: a path of length t lets exp(-Sigma t) through. Default: 1.
  vtkSetClampMacro(Sigma, double, 0.0, 1e30);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /// The book's waxiness w in [0, 1]: the diffuse term is
  /// w + (1 - w) max(0, N.L). Default: 0 (VTK's).
  vtkSetClampMacro(Waxiness, double, 0.0, 1.0);
  vtkGetMacro(Waxiness, double);
  ///@}

  ///@{
  /// The book's translucent colour, of the light through the back faces
  /// (Book; R, G, B >= 0). Default: 1, 0.8, 0.6.
  virtual void SetTranslucentColor(double r, double g, double b);
  virtual void SetTranslucentColor(const double c[3])
  {
    this->SetTranslucentColor(c[0], c[1], c[2]);
  }
  vtkGetVector3Macro(TranslucentColor, double);
  ///@}

  ///@{
  /**
   * For vtkFXBodyThicknessPass (vtkFXEffect's path-measurement interface).
   * Begin/EndMeasurement bracket the draw of `actor` that measures it: its
   * fragments then write their crossings (vtkfxBodyCrossing) to output 0 and
   * their count (front 1, back 1024, blended additively) to output 1,
   * nothing else. SetMeasurement hands the resolved measurement of `actor`
   * (a texture of the renderer's area, active on a texture unit) to the
   * draws that follow; nullptr takes it back. GetPathMeasurement: the book's
   * mode sums the backlight, depth keeps two depths, exact every crossing.
   */
  void BeginMeasurement(vtkActor* actor) override;
  void EndMeasurement() override;
  void SetMeasurement(vtkActor* actor, vtkTextureObject* measurement) override;
  int GetPathMeasurement() const override;
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Idle in the book's mode on an unlit actor (no light, no backlight).
  bool IsIdle(vtkActor* actor) override;
  /// Forces the actor translucent (the body is measured and drawn in the
  /// translucent step); fails on an actor that culls faces.
  std::string PrepareActor(vtkActor* actor) override;
  /// Yes: a cutaway on the actor tells the measurement what it cuts.
  bool MeasuresPaths() const override { return true; }

protected:
  vtkFXTranslucentBodyEffect();
  ~vtkFXTranslucentBodyEffect() override;

  int Mode = Exact;
  double Sigma = 1.0;
  double Waxiness = 0.0;
  double TranslucentColor[3] = { 1.0, 0.8, 0.6 };

private:
  vtkFXTranslucentBodyEffect(const vtkFXTranslucentBodyEffect&) = delete;
  void operator=(const vtkFXTranslucentBodyEffect&) = delete;

  vtkActor* Measuring = nullptr;                       // the actor being measured
  std::map<vtkActor*, vtkTextureObject*> Measurements; // this frame's, by actor
  std::set<const void*> ReportedRenderers; // unmeasured there: said once (never dereferenced)
};

#endif
