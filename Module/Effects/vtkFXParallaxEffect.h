/**
 * @class   vtkFXParallaxEffect
 * @brief   Parallax mapping: the texture coordinates the actor's texture effects
 *          read are moved to where the view ray meets a height field above and
 *          below the surface, so bumps stand out and dents recede as the view
 *          turns, without more triangles.
 *
 * Chapter 22 (Projection of Bumpy Surfaces) of the Wikibook "GLSL
 * Programming/Unity". The height field is Scale (h - 1/2) along the surface's
 * normal, h the height map's first channel (grey: its value) read through the
 * mesh's texture coordinates, so heights span -Scale/2 to +Scale/2 in world
 * units, as the book's _Parallax. With V the unit direction to the viewer, n
 * the triangle's normal towards it, and w the change of the coordinates per
 * unit of height along the ray (the tangential part of V over V.n, through
 * the coordinates' in-plane gradients), the coordinates become uv + z w:
 *
 * - Method Book: z = the height at uv, the offset clamped to +-MaxOffset (the
 *   book's _MaxTexCoordOffset): one lookup, right for gentle heights seen
 *   from near the normal, wrong at grazing angles and for large Scale;
 * - Steep: the view ray marched down from the top in NumberOfSteps layers, z
 *   the first layer below the field;
 * - Relief (default): Steep, then NumberOfRefinements bisections between the
 *   last layer above and the first below.
 *
 * The frame comes per pixel from the screen-space derivatives of the position
 * and the coordinates (the triangle's plane, any mapping), n is the
 * triangle's own normal. The moved coordinates are the variable every vtkfx
 * texture effect of the actor reads (vtkFXTextureEffect's `vtkfxTCoord`):
 * glossy-texture for the colours, normal-map for the lighting, texture-layers,
 * alpha-cutout composed after this effect. VTK's own texture (the actor's
 * vtkTexture) reads its coordinates unmoved. The height map repeats both ways
 * and is read bilinearly from the full image (the reads are in a loop:
 * Filter is not used). Images, precision, refusals and GL resources as
 * vtkFXTextureEffect; without texture coordinates the mesh is refused.
 *
 * References: T. Kaneko et al., "Detailed shape representation with parallax
 * mapping", ICAT 2001 (the book's); M. McGuire and M. McGuire, "Steep
 * parallax mapping", I3D 2005 poster; F. Policarpo, M. M. Oliveira and J. L.
 * D. Comba, "Real-time relief mapping on arbitrary polygonal surfaces", I3D
 * 2005.
 *
 * @sa vtkFXNormalMapEffect vtkFXGlossyTextureEffect vtkFXTextureEffect
 */
#ifndef vtkFXParallaxEffect_h
#define vtkFXParallaxEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXParallaxEffect : public vtkFXTextureEffect
{
public:
  static vtkFXParallaxEffect* New();
  vtkTypeMacro(vtkFXParallaxEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "parallax"; }
  /// The image is the height map.
  const char* GetImageKey() const override { return "height"; }

  ///@{
  /// The height field's range in world units: heights from -Scale/2 to +Scale/2 (0: no
  /// parallax). Default 0.05.
  vtkSetClampMacro(Scale, double, 0.0, 1e30);
  vtkGetMacro(Scale, double);
  ///@}

  enum Methods
  {
    Book = 0,  ///< one step (Kaneko et al.), the offset clamped
    Steep = 1, ///< the first of NumberOfSteps layers below the field
    Relief = 2 ///< Steep, then NumberOfRefinements bisections
  };

  ///@{
  /// How the ray meets the field: Book, Steep or Relief (default). Changing it rebuilds the
  /// shader once.
  vtkFXSetCodeClampMacro(Method, int, Book, Relief);
  vtkGetMacro(Method, int);
  void SetMethodToBook() { this->SetMethod(Book); }
  void SetMethodToSteep() { this->SetMethod(Steep); }
  void SetMethodToRelief() { this->SetMethod(Relief); }
  static const char* GetMethodAsString(int method);
  ///@}

  ///@{
  /// Steep and Relief: the layers the ray is marched through, 1 to 256. Default 16.
  vtkSetClampMacro(NumberOfSteps, int, 1, 256);
  vtkGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /// Relief: the bisections after the layers, 0 to 32. Default 5.
  vtkSetClampMacro(NumberOfRefinements, int, 0, 32);
  vtkGetMacro(NumberOfRefinements, int);
  ///@}

  ///@{
  /// Book: the largest offset of each texture coordinate (the book's _MaxTexCoordOffset),
  /// 0 to 1. Default 0.05.
  vtkSetClampMacro(MaxOffset, double, 0.0, 1.0);
  vtkGetMacro(MaxOffset, double);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Maps the mesh's point texture coordinates to the texture effects' attribute; refuses a
  /// mesh without them. Call it again after the mesh changes.
  std::string PrepareActor(vtkActor* actor) override;
  /// Idle without a usable height map, or where no effect of the actor reads the coordinates
  /// it moves (vtkFXTextureEffect::ReadsTextureCoordinates).
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

protected:
  vtkFXParallaxEffect();
  ~vtkFXParallaxEffect() override;

  double Scale = 0.05;
  int Method = Relief;
  int NumberOfSteps = 16;
  int NumberOfRefinements = 5;
  double MaxOffset = 0.05;

private:
  vtkFXParallaxEffect(const vtkFXParallaxEffect&) = delete;
  void operator=(const vtkFXParallaxEffect&) = delete;
};

#endif
