/**
 * @class   vtkFXSphericalTextureEffect
 * @brief   Textured spheres, lit: an equirectangular image (longitude across,
 *          latitude up) mapped by the direction from the actor's centre,
 *          computed per pixel, as the diffuse and ambient colour of VTK's
 *          lighting.
 *
 * Chapters 16 (Textured Spheres) and 17 (Lighting Textured Surfaces) of the
 * Wikibook "GLSL Programming/Unity". The book reads the map through texture
 * coordinates given at the vertices and interpolated, which
 * vtkTexturedSphereSource and VTK's vtkTexture do too: that is the cheap way,
 * and it has two errors this effect does not. Across the triangles that
 * straddle the date line the coordinates of their vertices differ by almost
 * 1, so unless the mesh repeats its points there (vtkTexturedSphereSource
 * does) the whole map is squeezed into one column of triangles; and at the
 * poles a fan of triangles interpolates longitudes that meet in one point, so
 * the map's polar rows are drawn as triangles pinched to the pole. This
 * effect computes, for every pixel, the direction d from the centre to the
 * point drawn, in the map's frame (x along Prime, z along Pole), and reads
 *
 *     u = atan2(d_y, d_x) / 2 pi,   v = 1/2 + atan2(d_z, |d_xy|) / pi
 *
 * (vtkTexturedSphereSource's layout: u = 0 at longitude 0, v = 0 at the
 * south pole), so any mesh about the centre (a sphere of any tessellation, an
 * ellipsoid, a scanned head, a planet with terrain) gets the map with no seam
 * and no pinch. The texture repeats in u and is clamped in v.
 *
 * With Filter Mipmap (the default) the map is read through mipmaps with the
 * gradients of u taken without the date line's jump (Tarini, "Cylindrical and
 * Toroidal Parameterizations Without Vertex Seams", JGT 16(3), 2012), so a
 * large map on a small sphere neither aliases nor shows a seam of its
 * coarsest level; with Linear it is read bilinearly from the full image
 * alone, as GL samples it (what the tests compare with their CPU model).
 *
 * Chapter 17: the texel's colour multiplies the actor's diffuse and ambient
 * colours (the property's colour filters it, the book's _Color), before
 * VTK's lighting, so the specular highlight keeps its own colour (the book's
 * "separate specular color"): VTK's own texture instead multiplies the lit
 * colour, highlight included. Unlit actors show the texel times their colour.
 * The image's alpha is not read (chapter 18 reads it as gloss, chapter 19 as
 * coverage). Values are used as stored, as vtkTexture uses them (no sRGB
 * decoding); 8-bit, 16-bit and float images keep their precision.
 *
 * The image comes as vtkImageData (SetImage; vtkFXImageReader reads PNG,
 * JPEG, OpenEXR and TIFF files) or as the input of a vtkTexture (SetTexture).
 * Without one the effect is idle, and the actor's stack warns once saying so.
 * An image larger than GL_MAX_TEXTURE_SIZE is refused with a vtkErrorMacro
 * naming the limit, and the actor is then drawn without the effect.
 *
 * @sa vtkFXImageReader vtkTexturedSphereSource vtkTexture vtkFXEffect
 */
#ifndef vtkFXSphericalTextureEffect_h
#define vtkFXSphericalTextureEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXSphericalTextureEffect : public vtkFXTextureEffect
{
public:
  static vtkFXSphericalTextureEffect* New();
  vtkTypeMacro(vtkFXSphericalTextureEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "spherical-texture"; }

  ///@{
  /// The centre the directions are taken from, in the actor's data coordinates; setting it
  /// turns AutomaticCenter off. Default: (0, 0, 0), unused while AutomaticCenter is on.
  void SetCenter(double x, double y, double z);
  void SetCenter(const double c[3]) { this->SetCenter(c[0], c[1], c[2]); }
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /// The centre is that of the mapper's input bounds, followed as the input changes.
  /// Default: on.
  vtkSetMacro(AutomaticCenter, bool);
  vtkGetMacro(AutomaticCenter, bool);
  vtkBooleanMacro(AutomaticCenter, bool);
  ///@}

  ///@{
  /// The direction of the north pole (the map's top row), in the actor's data coordinates;
  /// finite and not zero, else a vtkErrorMacro and the previous value is kept. Default:
  /// (0, 0, 1), as vtkTexturedSphereSource.
  void SetPole(double x, double y, double z);
  void SetPole(const double p[3]) { this->SetPole(p[0], p[1], p[2]); }
  vtkGetVector3Macro(Pole, double);
  ///@}

  ///@{
  /// The direction of longitude 0 (the map's left edge), made perpendicular to Pole; finite
  /// and not parallel to Pole, else a vtkErrorMacro and the previous value is kept (Pole then
  /// takes the perpendicular of the pair). Default: (1, 0, 0), as vtkTexturedSphereSource.
  void SetPrime(double x, double y, double z);
  void SetPrime(const double p[3]) { this->SetPrime(p[0], p[1], p[2]); }
  vtkGetVector3Macro(Prime, double);
  ///@}

  /// The map's frame in the actor's data coordinates: rows x (longitude 0), y (longitude 90)
  /// and z (the north pole), unit and orthogonal.
  void GetFrame(double frame[3][3]) const;

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;

protected:
  vtkFXSphericalTextureEffect();
  ~vtkFXSphericalTextureEffect() override;

  double Center[3] = { 0.0, 0.0, 0.0 };
  bool AutomaticCenter = true;
  double Pole[3] = { 0.0, 0.0, 1.0 };
  double Prime[3] = { 1.0, 0.0, 0.0 };

private:
  vtkFXSphericalTextureEffect(const vtkFXSphericalTextureEffect&) = delete;
  void operator=(const vtkFXSphericalTextureEffect&) = delete;
};

#endif
