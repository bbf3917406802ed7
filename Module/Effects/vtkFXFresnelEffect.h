/**
 * @class   vtkFXFresnelEffect
 * @brief   Specular highlights at silhouettes: every light's highlight
 *          weighted by the Fresnel reflectance of a dielectric, from
 *          Schlick's approximation or the exact Fresnel equations.
 *
 * Chapter 31 of the Wikibook "GLSL Programming/Unity". A dielectric (glass,
 * water, plastic, a varnish) reflects little light head-on and nearly all of
 * it at grazing angles, so backlit surfaces show bright rims. Each light's
 * specular term of VTK's Phong model is multiplied by the reflectance F for
 * the angle between the view direction V and the half vector H of that light
 * (H = (L + V) / |L + V|, L the direction to the light):
 *
 *     specular_i = a_i lightColor_i Ks specularColor max(0, R.V)^shininess F(V.H)
 *
 * Modes:
 * - Schlick (default, as the book): F = f0 + (1 - f0) (1 - V.H)^5 with
 *   f0 = ((n - 1) / (n + 1))^2 (Schlick, "An Inexpensive BRDF Model for
 *   Physically-based Rendering", Computer Graphics Forum 13(3), 1994);
 * - Exact: the Fresnel equations for unpolarized light, the mean of the s and
 *   p reflectances of a dielectric of relative refractive index n (Cook and
 *   Torrance, ACM TOG 1(1), 1982).
 * F is 1 at grazing incidence in both; head-on it is f0 (0.04 for n = 1.5),
 * so the property's Specular times its SpecularColor is the surface's
 * specular albedo: 1 for a clean dielectric. At n = 1 there is no interface:
 * the exact equations give F = 0 everywhere, Schlick's approximation still
 * (1 - V.H)^5 (its known error; the docs show both over the angle range).
 *
 * AffectsOpacity (off by default) is the book's consequence for
 * semitransparent surfaces: light that is reflected is not transmitted, so
 * the opacity becomes alpha' = 1 - (1 - alpha)(1 - F(N.V)) with N the normal
 * of the side seen, and the colour is written so that, blended with alpha',
 * the surface adds alpha (ambient + diffuse) + specular: the body attenuated
 * by its own opacity, the highlight (already weighted by F) not attenuated
 * at all. Without it VTK's blending multiplies the highlight by alpha.
 *
 * The ambient and diffuse terms are VTK's; the normal is the one of the side
 * seen. An unlit actor, or one without specular, is left as VTK draws it
 * (the effect is idle) unless AffectsOpacity is on. The effect recomputes
 * VTK's lighting: of the effects that do (two-sided lighting, toon shading),
 * the last in the stack decides the colour.
 *
 * @sa vtkFXEffect vtkFXLightModel vtkFXSilhouetteEffect
 */
#ifndef vtkFXFresnelEffect_h
#define vtkFXFresnelEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXFresnelEffect : public vtkFXEffect
{
public:
  static vtkFXFresnelEffect* New();
  vtkTypeMacro(vtkFXFresnelEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "fresnel"; }

  enum Modes
  {
    Schlick = 0, ///< Schlick's approximation, as the book
    Exact = 1    ///< the Fresnel equations
  };

  ///@{
  /// How F is computed: Schlick (default) or Exact. Changing it rebuilds the shader once.
  vtkFXSetCodeClampMacro(Mode, int, Schlick, Exact);
  vtkGetMacro(Mode, int);
  void SetModeToSchlick() { this->SetMode(Schlick); }
  void SetModeToExact() { this->SetMode(Exact); }
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /// The relative refractive index n of the dielectric, in [1, 100]. Default: 1.5 (glass).
  vtkSetClampMacro(RefractiveIndex, double, 1.0, 100.0);
  vtkGetMacro(RefractiveIndex, double);
  ///@}

  ///@{
  /// The opacity grows with the reflectance at N.V (the book's semitransparent
  /// surfaces). Default: off. Changing it rebuilds the shader once.
  vtkFXSetCodeMacro(AffectsOpacity, bool);
  vtkGetMacro(AffectsOpacity, bool);
  vtkBooleanMacro(AffectsOpacity, bool);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// Idle for an unlit actor or one without specular, unless AffectsOpacity.
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

protected:
  vtkFXFresnelEffect();
  ~vtkFXFresnelEffect() override;

  int Mode = Schlick;
  double RefractiveIndex = 1.5;
  bool AffectsOpacity = false;

private:
  vtkFXFresnelEffect(const vtkFXFresnelEffect&) = delete;
  void operator=(const vtkFXFresnelEffect&) = delete;
};

#endif
