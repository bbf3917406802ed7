/**
 * @class   vtkFXTranslucentSurfaceEffect
 * @brief   Translucent surfaces: thin surfaces (leaves, paper, fabric, films)
 *          show the light that reaches them from behind.
 *
 * Chapter 33 of the Wikibook "GLSL Programming/Unity". Phong's model lights a
 * surface only from the side it faces; a thin translucent surface also
 * transmits light from its other side. For each of VTK's lights behind the
 * surface seen (L.N <= 0, N the normal of the side seen, L the direction to
 * the light, a its attenuation, C its colour), the effect adds to VTK's lit
 * colour
 *
 *     diffuse translucency  DiffuseTranslucentColor x a C max(0, L.(-N))
 *     forward scattering    ForwardTranslucentColor x a C max(0, -L.V)^Sharpness
 *
 * the first the transmitted analogue of diffuse reflection, the second of a
 * highlight: light shining through the surface towards the viewer, blurred
 * (the book: "not accurate at all", a fake to tune). Both sides of a surface
 * work the same way, the normal turned towards the side seen, so the effect
 * composes with vtkFXTwoSidedLightingEffect placed before it (the sides'
 * materials, then the light from behind).
 *
 * VTK's headlight is at the viewer: it transmits only where an interpolated
 * normal turns away from the viewer (near the silhouettes of coarse meshes).
 * An unlit actor is left as VTK draws it (the effect is idle). Colours are
 * finite and >= 0 (errors keep the previous value); Sharpness 0 spreads the
 * forward scattering over the whole back hemisphere (0^0 = 1).
 *
 * @sa vtkFXTwoSidedLightingEffect vtkFXLightModel vtkFXEffect
 */
#ifndef vtkFXTranslucentSurfaceEffect_h
#define vtkFXTranslucentSurfaceEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXTranslucentSurfaceEffect : public vtkFXEffect
{
public:
  static vtkFXTranslucentSurfaceEffect* New();
  vtkTypeMacro(vtkFXTranslucentSurfaceEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "translucent-surface"; }

  ///@{
  /// The colour of the diffusely transmitted light (R, G, B >= 0). Default: 1, 1, 1.
  virtual void SetDiffuseTranslucentColor(double r, double g, double b);
  virtual void SetDiffuseTranslucentColor(const double c[3])
  {
    this->SetDiffuseTranslucentColor(c[0], c[1], c[2]);
  }
  vtkGetVector3Macro(DiffuseTranslucentColor, double);
  ///@}

  ///@{
  /// The colour of the forward-scattered light (R, G, B >= 0). Default: 1, 1, 1.
  virtual void SetForwardTranslucentColor(double r, double g, double b);
  virtual void SetForwardTranslucentColor(const double c[3])
  {
    this->SetForwardTranslucentColor(c[0], c[1], c[2]);
  }
  vtkGetVector3Macro(ForwardTranslucentColor, double);
  ///@}

  ///@{
  /// The exponent of the forward scattering, in [0, 10000]. Default: 10.
  vtkSetClampMacro(Sharpness, double, 0.0, 10000.0);
  vtkGetMacro(Sharpness, double);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// Idle for an unlit actor (no light to transmit).
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

protected:
  vtkFXTranslucentSurfaceEffect();
  ~vtkFXTranslucentSurfaceEffect() override;

  double DiffuseTranslucentColor[3] = { 1.0, 1.0, 1.0 };
  double ForwardTranslucentColor[3] = { 1.0, 1.0, 1.0 };
  double Sharpness = 10.0;

private:
  vtkFXTranslucentSurfaceEffect(const vtkFXTranslucentSurfaceEffect&) = delete;
  void operator=(const vtkFXTranslucentSurfaceEffect&) = delete;
};

#endif
