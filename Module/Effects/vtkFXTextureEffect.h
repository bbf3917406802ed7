/**
 * @class   vtkFXTextureEffect
 * @brief   Base class of the effects that read an image (book chapters 16 to
 *          25): the image, how it is read, and its GL texture.
 *
 * The image comes as vtkImageData (SetImage; vtkFXImageReader reads PNG, JPEG,
 * OpenEXR and TIFF files) or as the input of a vtkTexture (SetTexture), kept
 * in its precision (8-bit, 16-bit normalized, float; grey and grey-alpha read
 * as grey colours). Without a usable one the effect is idle and the actor's
 * stack warns once saying why; an image larger than GL_MAX_TEXTURE_SIZE is
 * refused before the first draw with a vtkErrorMacro naming the limit. The
 * texture is made lazily in the window that draws, uploaded again when the
 * image changes, bound to a texture unit for the frame only, and freed by
 * ReleaseGraphicsResources or with the effect.
 *
 * A subclass names its image parameter (GetImageKey, `map`), declares
 * `uniform sampler2D <prefix><key>` in its code and calls BindImage from
 * SetRendererUniforms. One that reads more images (day and night layers)
 * adds each under its own key (AddImage) and passes its index to the
 * protected calls; the effect is idle while any of them is missing.
 *
 * @sa vtkFXSphericalTextureEffect vtkFXGlossyTextureEffect vtkFXImageReader
 */
#ifndef vtkFXTextureEffect_h
#define vtkFXTextureEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <memory> // the texture
#include <string> // the keys
#include <vector> // more images

class vtkImageData;
class vtkTexture;
namespace vtkfx
{
class EffectTexture;
}

class VTKFXEFFECTS_EXPORT vtkFXTextureEffect : public vtkFXEffect
{
public:
  vtkTypeMacro(vtkFXTextureEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The image: 1 to 4 components (grey, grey and alpha, RGB, RGBA) of unsigned char, unsigned
  /// short or float, rows bottom to top. Default: none (the effect is idle).
  void SetImage(vtkImageData* image);
  vtkImageData* GetImage();
  ///@}

  ///@{
  /// The image as the input of a vtkTexture (its pipeline is updated before each draw; its own
  /// settings, interpolation and wrapping, are not read). Setting one clears the other.
  void SetTexture(vtkTexture* texture);
  vtkTexture* GetTexture();
  ///@}

  /// The image parameter's name in the descriptions ("map").
  virtual const char* GetImageKey() const { return "map"; }

  /// GetImageKey(), or the key of an image a subclass added: SetImage.
  bool SetImageParameter(const char* key, vtkImageData* image) override;

  enum Filters
  {
    Linear = 0, ///< bilinear from the full image, as GL samples it
    Mipmap = 1  ///< trilinear through mipmaps
  };

  ///@{
  /// How the image is read: Mipmap (default) or Linear. Changing it rebuilds the shader once.
  vtkFXSetCodeClampMacro(Filter, int, Linear, Mipmap);
  vtkGetMacro(Filter, int);
  void SetFilterToLinear() { this->SetFilter(Linear); }
  void SetFilterToMipmap() { this->SetFilter(Mipmap); }
  static const char* GetFilterAsString(int filter);
  ///@}

  /// Whether the effect reads the mesh's texture coordinates (vtkfxTCoord), which a parallax
  /// effect moves: false here, true for glossy-texture, alpha-cutout, texture-layers and
  /// normal-map.
  virtual bool ReadsTextureCoordinates() const { return false; }

  /// Idle without a usable image (each of them), or after GL refused one (until it changes).
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

  /// Frees the textures (in the window that holds them).
  void ReleaseGraphicsResources();

protected:
  vtkFXTextureEffect();
  ~vtkFXTextureEffect() override;

  /**
   * Binds the image for this draw in `renderer`'s window, repeating or clamped (vtkTextureObject's
   * wrap modes) and through mipmaps with Filter Mipmap, and sets the sampler uniform at index
   * `uniform` of this->Uniforms (bound to the program already). Returns false, the refusal said
   * once, where GL refused it.
   */
  bool BindImage(vtkActor* actor, vtkRenderer* renderer, int wrapS, int wrapT, int uniform)
  {
    return this->BindImage(0, actor, renderer, wrapS, wrapT, uniform);
  }

  ///@{
  /**
   * More images than the first: AddImage (from the subclass's constructor) adds one under
   * `key` and returns its index (1, 2, ...); index 0 is the first (GetImageKey). The calls
   * taking an index do for that image what those without one do for the first.
   */
  int AddImage(const char* key);
  void SetImage(int index, vtkImageData* image);
  vtkImageData* GetImage(int index);
  void SetTexture(int index, vtkTexture* texture);
  vtkTexture* GetTexture(int index);
  bool BindImage(
    int index, vtkActor* actor, vtkRenderer* renderer, int wrapS, int wrapT, int uniform);
  std::string Lookup(int index, const std::string& prefix, const std::string& uv) const;
  ///@}

  ///@{
  /**
   * For a subclass that reads its image through the mesh's texture coordinates (glossy
   * textures, cut-outs): MapTextureCoordinates (from PrepareActor) maps a copy of the mesh's
   * point TCoords to the vertex attribute `vtkfxTCoordMC`, or says why not ("the mesh has no
   * point texture coordinates"); AddTextureCoordinates gives the fragment shader `vec2
   * vtkfxTCoord`, interpolated, from the early code on. Every such effect of an actor shares
   * the attribute and the variable, so a parallax effect (vtkFXParallaxEffect) that moves
   * vtkfxTCoord in its early code moves it for the texture effects composed after it.
   */
  std::string MapTextureCoordinates(vtkActor* actor);
  static void AddTextureCoordinates(vtkFXShaderCode& code, const std::string& prefix);
  ///@}

  /// The GLSL that reads the image at `uv` (a vec2) as Filter says: `texture(<prefix><key>,
  /// uv)`, or `textureLod(..., 0.0)` for Linear.
  std::string Lookup(const std::string& prefix, const std::string& uv) const
  {
    return this->Lookup(0, prefix, uv);
  }

  int Filter = Mipmap;

private:
  vtkFXTextureEffect(const vtkFXTextureEffect&) = delete;
  void operator=(const vtkFXTextureEffect&) = delete;

  /// The image at `index` (0: the first) and its key; null and "" past the last.
  vtkfx::EffectTexture* ImageAt(int index) const;
  const char* KeyAt(int index) const;

  std::unique_ptr<vtkfx::EffectTexture> Map;
  struct Extra;
  std::vector<Extra> Extras; ///< the images AddImage added
};

#endif
