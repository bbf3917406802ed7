/**
 * @class   vtkFXSilhouetteEffect
 * @brief   Silhouette enhancement: translucent surfaces grow more opaque
 *          where they turn away from the viewer.
 *
 * The opacity alpha of each fragment becomes
 *
 *     alpha' = min(1, alpha / |V.N|^p)
 *
 * with V the unit direction to the viewer, N the unit surface normal, both in
 * view coordinates, and p the Exponent. p = 1 is the physical model: a thin
 * translucent layer seen at an angle is traversed over a length 1/|V.N|
 * (Kraus, "Scale-Invariant Volume Rendering", IEEE Visualization 2005,
 * section 5.1; chapter 9 of the Wikibook "GLSL Programming/Unity"). Larger p
 * widens the opaque rim, smaller p narrows it, p = 0 switches the effect off
 * (alpha' = alpha).
 *
 * - Mode Fragment (default): N and V are interpolated and renormalised per
 *   fragment, as the book does. Vertex: alpha' is computed per vertex from
 *   the vertex's opacity and interpolated: cheaper, coarser on coarse meshes.
 *   Auto: per vertex where a bound on what that changes in alpha' is within
 *   the accuracy budget (VertexInterpolationError, vtkFXFrameReport), as
 *   Fragment elsewhere; the choice is recorded in the renderer's
 *   vtkFXFrameReport every frame, in every mode.
 * - In Fragment and Auto modes, on meshes of about one triangle a pixel (1 to 4 over
 *   the pixels the actor's bounds cover), V.N is computed per vertex and
 *   interpolated, and only min(1, alpha / |V.N|^p) per fragment, where a
 *   bound on what that changes in alpha' is at most CosineTolerance (by
 *   default the accuracy budget, 1/255): there
 *   the normals turn little across a triangle and its interpolated V.N
 *   differs from the renormalised vectors' by a second-order term. The bound,
 *   for normals turning by at most tN within a triangle that subtends at most
 *   tV at the eye (vtkFXShaderCode::DrawScale), opacity a and exponent p:
 *       p (1 - sqrt(cos tN cos tV)) + p (tN tV / 3 + tV^2) / a^(1/p).
 *   The choice is made before each draw (a band keeps it near the
 *   thresholds); not with scalar colours, whose alpha the bound cannot know,
 *   nor on lit actors, whose shaders interpolate N and the position anyway.
 *   Where V could come from the pixel the stack takes it on finer meshes
 *   (vtkFXEffectStack::SetViewVectorSource).
 * - N is the view-space normal: VTK's normal matrix, the inverse transpose of
 *   the model-view matrix, so non-uniform scaling is handled. Without point
 *   normals (or with flat interpolation) the face normal is used, and vertex
 *   mode behaves like fragment mode.
 * - V is the direction to the camera under perspective projection and the
 *   view direction (+z in view space) under parallel projection.
 * - Extremes: alpha = 0 stays 0; |V.N| = 0 gives 1; p = 0 gives alpha; a
 *   zero, infinite or NaN normal leaves alpha unchanged. No division by zero
 *   happens in the shader, so no NaN or Inf reaches the framebuffer.
 *
 * Works with lighting on or off, edges shown or not, and VTK's translucent
 * passes (default OIT and depth peeling).
 *
 * @sa vtkFXEffect vtkFXEffectStack
 */
#ifndef vtkFXSilhouetteEffect_h
#define vtkFXSilhouetteEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXSilhouetteEffect : public vtkFXEffect
{
public:
  static vtkFXSilhouetteEffect* New();
  vtkTypeMacro(vtkFXSilhouetteEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "silhouette"; }

  ///@{
  /**
   * The exponent p of |V.N|, in [0, 10000]. Default: 1 (the physical model).
   * A uniform, with two exceptions: at p = 0 the effect is idle (no code:
   * alpha' = alpha), and per fragment p = 1 has code of its own without pow
   * (llvmpipe evaluates pow on every fragment even where a uniform selects it
   * away), so p becoming or ceasing to be 0 or 1 rebuilds the shader once.
   */
  virtual void SetExponent(double p);
  vtkGetMacro(Exponent, double);
  ///@}

  enum Modes
  {
    Fragment = 0, ///< per fragment, as the book does
    Vertex = 1,   ///< per vertex, interpolated
    Auto = 2      ///< per vertex where that is within the tolerance, else as Fragment
  };

  ///@{
  /**
   * Where alpha' is computed: Fragment (default), Vertex, or Auto: per
   * vertex where VertexInterpolationError is within the tolerance and the
   * mesh has fewer than about 4 triangles a pixel (per vertex is then no more
   * work), otherwise as Fragment, decided before each draw. Changing it
   * rebuilds the shader once.
   */
  vtkFXSetCodeClampMacro(Mode, int, Fragment, Auto);
  vtkGetMacro(Mode, int);
  void SetModeToFragment() { this->SetMode(Fragment); }
  void SetModeToVertex() { this->SetMode(Vertex); }
  void SetModeToAuto() { this->SetMode(Auto); }
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /**
   * In Fragment and Auto modes, the largest change in alpha' allowed from
   * computing V.N or alpha' per vertex on fine meshes (see the class
   * description), in [0, 1]; 0: always per fragment. Default: -1, which
   * means the accuracy budget (vtkFXFrameReport::SetTolerance, or the
   * stack's, 1/255 unless set): a change in alpha' changes the blended
   * colour by at most as much.
   */
  vtkSetClampMacro(CosineTolerance, double, -1.0, 1.0);
  vtkGetMacro(CosineTolerance, double);
  ///@}

  /// The bound on what interpolating V.N per vertex changes in alpha' for
  /// `actor` at `scale` (see the class description); infinite where unknown.
  double CosineInterpolationError(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const;

  /**
   * The bound on what computing alpha' per vertex (Vertex mode) changes in
   * it for `actor` at `scale`, infinite where unknown: with f(t) = min(1,
   * a / cos(t)^p) of the angle t between N and V, the interpolated value
   * differs from f at the fragment's angle by at most the rise of f over
   * tN + tV, at most (tN + tV) p tan(tc) with cos(tc) = a^(1/p), where f
   * reaches 1; and never more than 1 - a.
   */
  double VertexInterpolationError(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const;

  /// The code variants ChooseVariant picks from.
  enum Variants
  {
    ExactPerFragment = 0, ///< N and V per fragment
    CosinePerVertex = 1,  ///< V.N interpolated, alpha' per fragment
    AlphaPerVertex = 2    ///< alpha' interpolated
  };

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  /// The stack measures the actor's scale on screen before each draw.
  bool UsesDrawScale() const override { return true; }
  /// Auto: alpha' per vertex where its bound is within the tolerance; Fragment
  /// and Auto: V.N per vertex where the mesh is fine and the bound within it.
  Choice ChooseVariant(
    vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// Idle (no code) at exponent 0, where alpha' = alpha.
  bool IsIdle(vtkActor* actor) override;

protected:
  vtkFXSilhouetteEffect();
  ~vtkFXSilhouetteEffect() override;

  double Exponent = 1.0;
  int Mode = Fragment;
  double CosineTolerance = -1.0;

private:
  vtkFXSilhouetteEffect(const vtkFXSilhouetteEffect&) = delete;
  void operator=(const vtkFXSilhouetteEffect&) = delete;
};

#endif
