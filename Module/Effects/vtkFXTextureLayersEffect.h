/**
 * @class   vtkFXTextureLayersEffect
 * @brief   Layers of textures: a day map lit by VTK's lights and a night map
 *          that shows where the key light does not reach, blended by the key
 *          light's N.L, through the mesh's texture coordinates.
 *
 * Chapter 20 (Layers of Textures) of the Wikibook "GLSL Programming/Unity":
 * the book's Earth, whose unlit side shows the lights of its cities instead of
 * black. The book's fragment colour is mix(night * _Color, day * _LightColor0,
 * max(0, N.L)) for its one directional light. Here the day texel D is the
 * material's diffuse and ambient colour before VTK's lighting (as chapter 17),
 * so every light, the ambient term and the highlights light it as VTK lights a
 * textured actor, and the night texel M, filtered by NightColor (the book's
 * _Color), is added where the key light k does not reach:
 *
 *     colour = VTK's Phong of (C D) + (1 - l) NightColor M,
 *     l = min(1, a_k max(0, N.L_k))   (a_k: the light's attenuation and cone),
 *
 * which under the book's light (one directional light, diffuse 1, no ambient
 * or specular) is the book's mix exactly. The key light is the brightest
 * switched-on light (vtkFXLightModel::KeyLight), so a light kit's key light,
 * not its dim headlight, draws the terminator. N is the normal VTK lights
 * with, turned towards the side seen.
 *
 * Level Pixel (default) computes l per pixel; Vertex computes it per vertex
 * and interpolates it, as the book does (its levelOfLighting varying): on a
 * coarse mesh the terminator then follows the triangles. Unlit actors (no
 * light, or lighting off) show the day map alone (l = 1). Both maps are read
 * through the mesh's point texture coordinates, repeating both ways, through
 * mipmaps (Filter Mipmap, default) or bilinearly (Linear, the tests' CPU
 * model); an image without alpha is fine (alpha is not read). The effect is
 * idle until both maps are set; images, precision, refusals and GL resources
 * as vtkFXTextureEffect.
 *
 * @sa vtkFXGlossyTextureEffect vtkFXSphericalTextureEffect vtkFXImageReader vtkFXEffect
 */
#ifndef vtkFXTextureLayersEffect_h
#define vtkFXTextureLayersEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXTextureLayersEffect : public vtkFXTextureEffect
{
public:
  static vtkFXTextureLayersEffect* New();
  vtkTypeMacro(vtkFXTextureLayersEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "texture-layers"; }
  /// The first image is the day map.
  const char* GetImageKey() const override { return "day"; }

  ///@{
  /// The day map (the first image: SetImage and SetTexture set it too). Default: none.
  void SetDayImage(vtkImageData* image) { this->SetImage(image); }
  vtkImageData* GetDayImage() { return this->GetImage(); }
  void SetDayTexture(vtkTexture* texture) { this->SetTexture(texture); }
  vtkTexture* GetDayTexture() { return this->GetTexture(); }
  ///@}

  ///@{
  /// The night map, as an image or a vtkTexture's input (setting one clears the other).
  /// Default: none.
  void SetNightImage(vtkImageData* image);
  vtkImageData* GetNightImage();
  void SetNightTexture(vtkTexture* texture);
  vtkTexture* GetNightTexture();
  ///@}

  ///@{
  /// The night map's colour filter (the book's _Color), each component at least 0.
  /// Default 1, 1, 1.
  void SetNightColor(double r, double g, double b);
  void SetNightColor(const double c[3]) { this->SetNightColor(c[0], c[1], c[2]); }
  vtkGetVector3Macro(NightColor, double);
  ///@}

  enum Levels
  {
    Pixel = 0, ///< the key light's N.L at every pixel
    Vertex = 1 ///< at the vertices, interpolated (the book's levelOfLighting)
  };

  ///@{
  /// Where the blend's level is computed: Pixel (default) or Vertex. Changing it rebuilds the
  /// shader once.
  vtkFXSetCodeClampMacro(Level, int, Pixel, Vertex);
  vtkGetMacro(Level, int);
  void SetLevelToPixel() { this->SetLevel(Pixel); }
  void SetLevelToVertex() { this->SetLevel(Vertex); }
  static const char* GetLevelAsString(int level);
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
  vtkFXTextureLayersEffect();
  ~vtkFXTextureLayersEffect() override;

  double NightColor[3] = { 1.0, 1.0, 1.0 };
  int Level = Pixel;
  int Night = 0; ///< the night map's index (vtkFXTextureEffect::AddImage)

private:
  vtkFXTextureLayersEffect(const vtkFXTextureLayersEffect&) = delete;
  void operator=(const vtkFXTextureLayersEffect&) = delete;
};

#endif
