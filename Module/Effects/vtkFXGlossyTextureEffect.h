/**
 * @class   vtkFXGlossyTextureEffect
 * @brief   Glossy textures: an RGBA image through the mesh's texture
 *          coordinates, its RGB the diffuse colour and its alpha the strength
 *          of the specular highlight (a gloss map).
 *
 * Chapter 18 (Glossy Textures) of the Wikibook "GLSL Programming/Unity". One
 * texture carries both: the texel T multiplies the actor's diffuse and ambient
 * colours (the property's colour filters it, as chapter 17), and the specular
 * colour is multiplied by the gloss g, before VTK's per-pixel lighting:
 *
 *     colour = (Ka + Kd sum_i a_i max(0, N.L_i)) C T.rgb
 *            + Ks Cs g sum_i a_i max(0, R_i.V)^shininess,
 *     g = T.a (Gloss Alpha, the usual gloss map) or 1 - T.a (OneMinusAlpha:
 *     the book's Earth, whose alpha is 1 on land and 0 on the glossy water).
 *
 * The coordinates are the mesh's point texture coordinates, interpolated, as
 * the book reads gl_MultiTexCoord0 and VTK's own vtkTexture does; the texture
 * repeats in both directions. PrepareActor maps them to the effect's vertex
 * attribute (a mesh without them is refused). An image without alpha is all
 * gloss (alpha 1). Filter Mipmap (default) reads the image through mipmaps,
 * Linear bilinearly from the full image (the tests' CPU model). Unlit actors
 * show T times their colour; a highlight needs the property's Specular.
 * Images, precision, refusals and GL resources as vtkFXSphericalTextureEffect.
 *
 * @sa vtkFXSphericalTextureEffect vtkFXImageReader vtkTexture vtkFXEffect
 */
#ifndef vtkFXGlossyTextureEffect_h
#define vtkFXGlossyTextureEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXGlossyTextureEffect : public vtkFXTextureEffect
{
public:
  static vtkFXGlossyTextureEffect* New();
  vtkTypeMacro(vtkFXGlossyTextureEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "glossy-texture"; }

  enum Glosses
  {
    Alpha = 0,        ///< g = alpha: the usual gloss map
    OneMinusAlpha = 1 ///< g = 1 - alpha: the book's Earth (alpha 1 on land, water glossy)
  };

  ///@{
  /// Where the gloss comes from: Alpha (default) or OneMinusAlpha. Changing it rebuilds the
  /// shader once.
  vtkFXSetCodeClampMacro(Gloss, int, Alpha, OneMinusAlpha);
  vtkGetMacro(Gloss, int);
  void SetGlossToAlpha() { this->SetGloss(Alpha); }
  void SetGlossToOneMinusAlpha() { this->SetGloss(OneMinusAlpha); }
  static const char* GetGlossAsString(int gloss);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Maps the mesh's point texture coordinates to the effect's attribute; refuses a mesh
  /// without them. Call it again after the mesh changes.
  std::string PrepareActor(vtkActor* actor) override;
  /// It reads the texture coordinates (a parallax effect moves them).
  bool ReadsTextureCoordinates() const override { return true; }

protected:
  vtkFXGlossyTextureEffect();
  ~vtkFXGlossyTextureEffect() override;

  int Gloss = Alpha;

private:
  vtkFXGlossyTextureEffect(const vtkFXGlossyTextureEffect&) = delete;
  void operator=(const vtkFXGlossyTextureEffect&) = delete;
};

#endif
