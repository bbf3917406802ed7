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
 *   the actor's opacity and interpolated: cheaper, coarser on coarse meshes,
 *   and it ignores per-vertex alpha from scalars.
 * - In Fragment mode, on meshes of about one triangle a pixel (1 to 4 over
 *   the pixels the actor's bounds cover), V.N is computed per vertex and
 *   interpolated, and only min(1, alpha / |V.N|^p) per fragment, where a
 *   bound on what that changes in alpha' is at most CosineTolerance: there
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
    Vertex = 1    ///< per vertex, interpolated
  };

  ///@{
  /**
   * Where alpha' is computed: Fragment (default) or Vertex. Changing it
   * rebuilds the shader once.
   */
  vtkFXSetCodeClampMacro(Mode, int, Fragment, Vertex);
  vtkGetMacro(Mode, int);
  void SetModeToFragment() { this->SetMode(Fragment); }
  void SetModeToVertex() { this->SetMode(Vertex); }
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /**
   * In Fragment mode, the largest change in alpha' allowed from computing
   * V.N per vertex on fine meshes (see the class description), in [0, 1]; 0:
   * always per fragment. Default: 9e-4, the accuracy the effect is held to
   * (1e-3 of the CPU model at every pixel) less a margin for float rounding.
   */
  vtkSetClampMacro(CosineTolerance, double, 0.0, 1.0);
  vtkGetMacro(CosineTolerance, double);
  ///@}

  /// The bound on what interpolating V.N per vertex changes in alpha' for
  /// `actor` at `scale` (see the class description); infinite where unknown.
  double CosineInterpolationError(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const;

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  /// In Fragment mode: the stack measures the actor's scale on screen.
  bool UsesDrawScale() const override { return this->Mode == Fragment; }
  /// V.N per vertex where the mesh is fine and the bound within CosineTolerance.
  bool InterpolatesPerVertex(
    vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, bool now) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// Idle (no code) at exponent 0, where alpha' = alpha.
  bool IsIdle(vtkActor* actor) override;

protected:
  vtkFXSilhouetteEffect();
  ~vtkFXSilhouetteEffect() override;

  double Exponent = 1.0;
  int Mode = Fragment;
  double CosineTolerance = 9e-4;

private:
  vtkFXSilhouetteEffect(const vtkFXSilhouetteEffect&) = delete;
  void operator=(const vtkFXSilhouetteEffect&) = delete;
};

#endif
