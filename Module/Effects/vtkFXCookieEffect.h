/**
 * @class   vtkFXCookieEffect
 * @brief   A cookie on one of VTK's lights: the light's colour times an image
 *          projected along the light (a gobo, a window's pattern, a canopy's
 *          shade), on the actors the effect is attached to.
 *
 * Chapter 23 (Cookies) of the Wikibook "GLSL Programming/Unity": projective
 * texture mapping in light space (after Segal et al., "Fast Shadows and
 * Lighting Effects Using Texture Mapping", SIGGRAPH 1992, and Everitt,
 * "Projective Texture Mapping", NVIDIA 2001). A point P is carried into the
 * light's frame (u, v across the light, w along it) by one 4x4 matrix per
 * draw, q = M P, and the map is read at q.xy / q.w + 0.5:
 *
 * - a directional light (or the headlight): q = ((P - F).u / Size,
 *   (P - F).v / Size, (P - F).w, 1), F the light's focal point: the map, Size
 *   world units wide, centred on F, repeats across the light (the book's
 *   directional cookie);
 * - a spot light (positional, cone angle below 90 degrees): q = ((P - L).u /
 *   (2 tan c), (P - L).v / (2 tan c), ., (P - L).w), L the light's position,
 *   c its cone angle: the map's square spans the cone (the book's `+ 0.5`
 *   after the division), nothing outside it or behind the light.
 *
 * v is Up made perpendicular to the light's direction (for a light whose
 * direction is along Up, the first of the x, y and z axes that is not); for
 * a light that moves with the camera (the headlight, camera lights) Up moves
 * with it. The texel t gives the factor t.rgb * t.a (vtkFXLightTextureEffect):
 * the book's alpha cookie, or a coloured one (stained glass). A point light
 * (cone 90 degrees or more) would need a cube map: it is refused. Filter
 * Mipmap (default) reads the image through mipmaps (a cookie seen from afar
 * does not shimmer), Linear bilinearly (the tests' CPU model).
 *
 * @sa vtkFXLightTextureEffect vtkFXAttenuationMapEffect vtkLight
 */
#ifndef vtkFXCookieEffect_h
#define vtkFXCookieEffect_h

#include "vtkFXLightTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXCookieEffect : public vtkFXLightTextureEffect
{
public:
  static vtkFXCookieEffect* New();
  vtkTypeMacro(vtkFXCookieEffect, vtkFXLightTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "cookie"; }

  ///@{
  /**
   * For a directional light: the width (and height) of the map in world units, in
   * [1e-30, 1e30]; it repeats across the light. Default 1. Not read for a spot light, whose
   * map spans its cone.
   */
  vtkSetClampMacro(Size, double, 1e-30, 1e30);
  vtkGetMacro(Size, double);
  ///@}

  ///@{
  /// The direction of the map's +v (its rows upwards), made perpendicular to the light. Must
  /// be finite and not 0 (an error names the parameter). Default 0, 1, 0.
  void SetUp(double x, double y, double z);
  void SetUp(const double up[3]) { this->SetUp(up[0], up[1], up[2]); }
  vtkGetVector3Macro(Up, double);
  ///@}

  /**
   * The matrix from world coordinates to the light's frame this effect uses for `light` (q =
   * M P above; P as a column vector), as a CPU model or an application reads it; false for a
   * light it refuses.
   */
  bool GetLightFrame(vtkLight* light, vtkMatrix4x4* frame) const;

protected:
  vtkFXCookieEffect();
  ~vtkFXCookieEffect() override;

  std::string RefuseLight(vtkLight* light) const override;
  std::string FactorCode(const std::string& prefix, std::string& declarations) const override;
  bool SetLightUniforms(
    vtkActor* actor, vtkRenderer* renderer, vtkLight* light, vtkMatrix4x4* viewFromWorld) override;

  double Size = 1.0;
  double Up[3] = { 0.0, 1.0, 0.0 };

private:
  vtkFXCookieEffect(const vtkFXCookieEffect&) = delete;
  void operator=(const vtkFXCookieEffect&) = delete;
};

#endif
