/**
 * @class   vtkFXAlphaCutoutEffect
 * @brief   Transparent textures: an RGBA image through the mesh's texture
 *          coordinates whose alpha cuts the surface away below a threshold
 *          (depth written, no sorting), or, blended, is its opacity.
 *
 * Chapter 19 (Transparent Textures) of the Wikibook "GLSL Programming/Unity".
 * The texel T (bilinear, repeating as vtkTexture) multiplies the actor's
 * diffuse and ambient colours (the property's colour filters it), and:
 *
 * - Blend off (default, the book's alpha discard): a fragment whose T.a is
 *   below Threshold is discarded before anything else (at the start of the
 *   fragment shader, so that no depth-peeling or clipping stage sees it), the
 *   others are drawn opaque and write depth: leaves, fences, grilles and
 *   masks drawn in VTK's opaque step with no sorting and no translucency
 *   pass. Both sides are drawn (the book's Cull Off), so the inside shows
 *   through the holes of a closed surface.
 * - Blend on (the book's alpha blending): the opacity is multiplied by T.a,
 *   and PrepareActor makes the actor translucent (vtkActor::ForceTranslucent),
 *   so that VTK draws it in its translucent step: exactly, whatever the
 *   layers, through vtkFXOrderIndependentPass's per-pixel lists; fragments
 *   below Threshold (0 draws them all) are still discarded.
 *
 * The texture coordinates are the mesh's point TCoords, mapped by
 * PrepareActor (a mesh without them is refused). Images, filtering, refusals
 * and GL resources are vtkFXTextureEffect's; an image without alpha is
 * opaque (alpha 1).
 *
 * @sa vtkFXTextureEffect vtkFXGlossyTextureEffect vtkFXOrderIndependentPass
 */
#ifndef vtkFXAlphaCutoutEffect_h
#define vtkFXAlphaCutoutEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXAlphaCutoutEffect : public vtkFXTextureEffect
{
public:
  static vtkFXAlphaCutoutEffect* New();
  vtkTypeMacro(vtkFXAlphaCutoutEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "alpha-cutout"; }

  ///@{
  /// Fragments whose texel alpha is below it are discarded, in [0, 1]: 0 keeps them all, 1
  /// keeps only alpha 1. Default: 0.5 (the book's _Cutoff).
  vtkSetClampMacro(Threshold, double, 0.0, 1.0);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// The texel alpha is the opacity, blended in VTK's translucent step (PrepareActor makes the
  /// actor translucent). Default: off. Changing it rebuilds the shader once (and needs
  /// PrepareActor again).
  vtkFXSetCodeMacro(Blend, bool);
  vtkGetMacro(Blend, bool);
  vtkBooleanMacro(Blend, bool);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Maps the mesh's point texture coordinates to the effect's attribute (refuses a mesh
  /// without them); with Blend, makes the actor translucent.
  std::string PrepareActor(vtkActor* actor) override;
  /// It reads the texture coordinates (a parallax effect moves them).
  bool ReadsTextureCoordinates() const override { return true; }

protected:
  vtkFXAlphaCutoutEffect();
  ~vtkFXAlphaCutoutEffect() override;

  double Threshold = 0.5;
  bool Blend = false;

private:
  vtkFXAlphaCutoutEffect(const vtkFXAlphaCutoutEffect&) = delete;
  void operator=(const vtkFXAlphaCutoutEffect&) = delete;
};

#endif
