/**
 * @class   vtkFXLightTextureEffect
 * @brief   Base class of the effects that shape one of VTK's lights by an
 *          image: a cookie (vtkFXCookieEffect), an attenuation map
 *          (vtkFXAttenuationMapEffect).
 *
 * Chapters 23 and 24 of the Wikibook "GLSL Programming/Unity" attenuate one
 * light source's light by a texture lookup in the lighting computation of
 * every lit surface. VTK's lights have no textures, so the effect is attached
 * to the actors the light should shape (vtkfx-render attaches one to every
 * actor for `--light ...,cookie=FILE`): on such an actor the light's colour
 * at each point is multiplied by a factor f (a colour) the subclass computes
 * from the point's view-space position, and VTK's Phong lighting is drawn
 * again with it (vtkFXLightModel::RedrawPhong, as vtkFXSphereShadowEffect
 * does). The factor multiplies the light in every lighting effect composed
 * after it on the actor (toon, two-sided, ...) and combines with sphere
 * shadows and other light textures by product.
 *
 * The light: SetLight (a light of the renderer), or LightIndex, its place in
 * the renderer's light collection (-1, the default: the key light, the
 * brightest; vtkFXLightModel::KeyLight). It is found again on every draw. A
 * light of a kind the subclass cannot shape (a directional light for an
 * attenuation map), or a LightIndex past the renderer's lights, is refused
 * with one error naming the effect, the actor and the light; a light that is
 * switched off gets one warning. Either way the actor is drawn as VTK draws
 * it. Unlit actors are idle (VTK's own shader), and say so.
 *
 * A texel t (RGBA) gives f = t.rgb * t.a: an alpha map (the book's, RGB
 * white) attenuates by its alpha, a grey or colour image without alpha by its
 * colour.
 *
 * @sa vtkFXCookieEffect vtkFXAttenuationMapEffect vtkFXLightModel vtkFXSphereShadowEffect
 */
#ifndef vtkFXLightTextureEffect_h
#define vtkFXLightTextureEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include "vtkWeakPointer.h" // the light

#include <set>    // what was said
#include <string> // refusals

class vtkLight;
class vtkMatrix4x4;

class VTKFXEFFECTS_EXPORT vtkFXLightTextureEffect : public vtkFXTextureEffect
{
public:
  vtkTypeMacro(vtkFXLightTextureEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The light shaped: a light of the renderers that draw the actors (not
   * held: one deleted is no longer shaped). Null (default): the light at
   * LightIndex.
   */
  void SetLight(vtkLight* light);
  vtkLight* GetLight() const;
  ///@}

  ///@{
  /**
   * Without SetLight, the light's place in the renderer's light collection
   * (vtkRenderer::GetLights, from 0), or -1 (default): the key light, the
   * brightest switched-on light (vtkFXLightModel::KeyLight).
   */
  vtkSetClampMacro(LightIndex, int, -1, 1000000);
  vtkGetMacro(LightIndex, int);
  ///@}

  /// The light this effect shapes in `renderer` now (SetLight's, or the one at LightIndex), or
  /// null.
  vtkLight* FindLight(vtkRenderer* renderer) const;

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  std::string GetLightFactorFunction(const std::string& prefix) const override;
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

protected:
  vtkFXLightTextureEffect();
  ~vtkFXLightTextureEffect() override;

  /// Why this effect cannot shape `light` (its kind), or empty.
  virtual std::string RefuseLight(vtkLight* light) const = 0;

  /**
   * GLSL statements that declare `vec3 f`, the factor of the light at the
   * view-space point `vec3 P`, with the uniform names starting with `prefix`
   * (the image's sampler is `<prefix>map`), and the declarations of the
   * uniforms they read (beyond the sampler and `int <prefix>light`).
   */
  virtual std::string FactorCode(const std::string& prefix, std::string& declarations) const = 0;

  /**
   * Sets the subclass's uniforms for `light` in `renderer` (this->Uniforms are bound), with
   * `viewFromWorld` the camera's view transform VTK's shaders use (WCVC), and binds the image;
   * returns false where it could not bind it.
   */
  virtual bool SetLightUniforms(
    vtkActor* actor, vtkRenderer* renderer, vtkLight* light, vtkMatrix4x4* viewFromWorld) = 0;

  /// The number of the subclass's uniforms: its suffixes follow the base's (light, map).
  static constexpr int FirstSubclassUniform = 2;
  enum BaseUniform
  {
    LightUniform = 0,
    MapUniform = 1
  };

  vtkWeakPointer<vtkLight> Light;
  int LightIndex = -1;

private:
  vtkFXLightTextureEffect(const vtkFXLightTextureEffect&) = delete;
  void operator=(const vtkFXLightTextureEffect&) = delete;

  /// Says `message` (an error, or a warning) the first time only.
  void Say(const std::string& message, bool error);
  std::set<std::string> Said;
};

#endif
