/**
 * @class   vtkFXAttenuationMapEffect
 * @brief   A positional light's attenuation over distance from a lookup
 *          image, on the actors the effect is attached to.
 *
 * Chapter 24 (Light Attenuation) of the Wikibook "GLSL Programming/Unity":
 * textures as lookup tables. The light's colour at a point at distance d
 * from it (view coordinates, as VTK measures its own attenuation) is
 * multiplied by the map read at (d / Range, 1/2): its first column at the
 * light, its last from Range on (clamped), bilinear between (Filter Linear,
 * the default: mipmaps would blur a table). The texel t gives the factor
 * t.rgb * t.a (vtkFXLightTextureEffect): a grey ramp, or a colour that
 * changes with distance.
 *
 * The map multiplies the light as VTK draws it, VTK's own attenuation
 * 1 / (a + b d + c d^2) (vtkLight::SetAttenuationValues) included: for the
 * map alone leave the light's attenuation at VTK's default (1, 0, 0);
 * vtkfx-render refuses both on one light. A map of N texels sampled from
 * VTK's formula reproduces it to the error of linear interpolation, which
 * the bench measures against the texel count (the book's trade: a lookup
 * for a formula, its resolution for its accuracy). Directional lights are
 * refused: they have no distance.
 *
 * @sa vtkFXLightTextureEffect vtkFXCookieEffect vtkLight
 */
#ifndef vtkFXAttenuationMapEffect_h
#define vtkFXAttenuationMapEffect_h

#include "vtkFXLightTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXAttenuationMapEffect : public vtkFXLightTextureEffect
{
public:
  static vtkFXAttenuationMapEffect* New();
  vtkTypeMacro(vtkFXAttenuationMapEffect, vtkFXLightTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "attenuation-map"; }

  ///@{
  /// The distance from the light the map's right edge stands for, in [1e-30, 1e30] (view
  /// coordinates: world units under VTK's usual camera). Default 1.
  vtkSetClampMacro(Range, double, 1e-30, 1e30);
  vtkGetMacro(Range, double);
  ///@}

protected:
  vtkFXAttenuationMapEffect();
  ~vtkFXAttenuationMapEffect() override;

  std::string RefuseLight(vtkLight* light) const override;
  std::string FactorCode(const std::string& prefix, std::string& declarations) const override;
  bool SetLightUniforms(
    vtkActor* actor, vtkRenderer* renderer, vtkLight* light, vtkMatrix4x4* viewFromWorld) override;

  double Range = 1.0;

private:
  vtkFXAttenuationMapEffect(const vtkFXAttenuationMapEffect&) = delete;
  void operator=(const vtkFXAttenuationMapEffect&) = delete;
};

#endif
