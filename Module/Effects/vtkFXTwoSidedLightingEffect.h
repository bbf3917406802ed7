/**
 * @class   vtkFXTwoSidedLightingEffect
 * @brief   Two-sided lighting: the front and the back of a surface in their
 *          own materials, lit per pixel or per vertex, scalar colours kept.
 *
 * Chapters 12 ("Two-Sided Surfaces", per vertex) and 14 ("Two-Sided Smooth
 * Surfaces", per pixel) of the Wikibook "GLSL Programming/Unity". The front
 * material is the actor's vtkProperty; the back material is BackProperty if
 * set, else the actor's BackfaceProperty if it has one, else the front one.
 * From each material the effect takes the ambient, diffuse and specular
 * colours (each times its coefficient), the specular power (the shininess)
 * and the opacity.
 *
 * - Mode Pixel (default, chapter 14): Phong's model per fragment, the normal
 *   negated on back faces. Mode Vertex (chapter 12): the vertex shader
 *   computes the light's diffuse and specular factors for the front and for
 *   the back, the fragment shader picks one pair by the side of the fragment
 *   ("fragments are either front-facing or back-facing, vertices are bi") and
 *   applies the side's colours. This is per-vertex (Gouraud) lighting, which
 *   VTK 9.1's own shaders no longer offer: cheaper, coarser where the
 *   highlights are smaller than the triangles. Without point normals (or with
 *   flat interpolation) both modes light with the face normal per fragment.
 *   Mode Auto: per vertex where a proved bound on what that changes
 *   (GouraudError) is within the accuracy budget (vtkFXFrameReport): flat
 *   faces with split normals, matte surfaces turning little within a
 *   triangle; per pixel elsewhere.
 * - Lights: all of the renderer's lights as VTK 9.1 models them (its light
 *   complexity): the headlight, directional lights, positional lights with
 *   attenuation 1/(a0 + a1 d + a2 d^2) and spot cones with their exponent.
 *   Code is generated for the lights present. With lighting off the sides
 *   show their ambient + diffuse colours unlit.
 * - Sides: the front is the side the mesh's winding makes front, whatever
 *   the actor's transform: a mirroring matrix (negative determinant) turns
 *   gl_FrontFacing around, and the effect turns it back, so that front and
 *   back follow the mesh's normals (VTK's sources and vtkPolyDataNormals make
 *   normals and winding agree). VTK 9.1 itself does not: a mirrored actor is
 *   lit with its normals reversed.
 * - Scalar colours (point or cell scalars, a colour texture): BackColoring
 *   chooses what the back shows: the scalars too (ScalarColors, default), the
 *   back material's colours (MaterialColors), or the scalars times the back
 *   material's colours (ScalarsTimesMaterial). The scalars stand for the
 *   ambient and diffuse colours, as in VTK's default scalar material mode.
 *   An actor texture modulates both sides (VTK applies it after lighting).
 * - Extremes: shininess 0 gives a highlight factor of 1 wherever the light
 *   is in front of the surface (0^0 taken as 1, never pow(0, 0)), 1e4 a
 *   pinpoint; a light behind the surface or grazing it adds nothing; a zero,
 *   infinite or NaN normal is lit as if it faced the viewer; a positional
 *   light with zero attenuation coefficients is not attenuated. No NaN or
 *   Inf reaches the framebuffer.
 *
 * @code
 * vtkNew<vtkFXTwoSidedLightingEffect> twoSided;
 * vtkNew<vtkProperty> back;
 * back->SetDiffuseColor(0.9, 0.3, 0.1);
 * twoSided->SetBackProperty(back);
 * vtkFXEffectStack::For(actor)->AddEffect(twoSided);
 * @endcode
 *
 * The shader code and uniforms are vtkFXSideMaterials's, which the
 * cutaway's back style (vtkFXCutawayEffect::SetBackProperty) shares.
 *
 * @sa vtkFXEffect vtkFXEffectStack vtkFXSideMaterials vtkActor::SetBackfaceProperty
 */
#ifndef vtkFXTwoSidedLightingEffect_h
#define vtkFXTwoSidedLightingEffect_h

#include "vtkFXEffect.h"
#include "vtkFXSideMaterials.h" // the sides' code and uniforms
#include "vtkSmartPointer.h"    // the back material
#include "vtkfxEffectsModule.h" // for the export macro

#include <vector> // GouraudError's terms

class vtkProperty;

class VTKFXEFFECTS_EXPORT vtkFXTwoSidedLightingEffect : public vtkFXEffect
{
public:
  static vtkFXTwoSidedLightingEffect* New();
  vtkTypeMacro(vtkFXTwoSidedLightingEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "two-sided"; }

  enum Modes
  {
    Pixel = 0,  ///< per fragment (Phong shading), chapter 14
    Vertex = 1, ///< per vertex (Gouraud shading), chapter 12
    Auto = 2    ///< per vertex where GouraudError is within the tolerance, else per pixel
  };

  ///@{
  /**
   * Where the lighting is computed: Pixel (default), Vertex, or Auto: per
   * vertex where GouraudError is within the accuracy budget (vtkFXFrameReport)
   * and the mesh has fewer than about 4 triangles a pixel, per pixel
   * elsewhere, decided before each draw and recorded in the frame report.
   * Changing it rebuilds the shader once.
   */
  vtkFXSetCodeClampMacro(Mode, int, Pixel, Auto);
  vtkGetMacro(Mode, int);
  void SetModeToPixel() { this->SetMode(Pixel); }
  void SetModeToVertex() { this->SetMode(Vertex); }
  void SetModeToAuto() { this->SetMode(Auto); }
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /**
   * The bound on what lighting per vertex (Gouraud) changes in a pixel's
   * colour against per pixel (Phong), for normals turning by at most tN
   * within a triangle that subtends at most tV at the eye
   * (vtkFXShaderCode::DrawScale). For each side's material (kd Cd: the
   * diffuse colour times its coefficient, at least kd where scalars colour
   * the actor; ks Cs; shininess s) and each light of colour I that is not
   * positional, in each channel:
   *     I kd Cd tN + I ks Cs (min(1, M(s) (2 tN + tV)) + J),
   * M(s) = sqrt(s) ((s - 1) / s)^((s - 1) / 2) the steepest slope of cos^s
   * (s >= 1; below 1, (2 tN + tV)^s; 0 at s = 0), J the jump of the
   * highlight where N.L crosses 0: (-L.V)^s at most over the directions V to
   * the actor (1 at s = 0). The diffuse factor max(0, N.L) moves by at most
   * the normal's turn; Phong's reflected direction by twice it and V by tV.
   * Summed over the lights; the largest channel of the larger side. A
   * positional light (its direction, attenuation and cone vary across a
   * triangle), an unknown scale or no renderer: infinite. Unlit: 0.
   */
  struct SideTerms
  {
    double Diffuse[3] = { 0, 0, 0 };  ///< kd Cd (or kd where scalars colour the side)
    double Specular[3] = { 0, 0, 0 }; ///< ks Cs
    double Shininess = 1.0;
  };
  struct LightTerms
  {
    double Color[3] = { 1, 1, 1 };   ///< colour times intensity
    double ToLight[3] = { 0, 0, 1 }; ///< the unit direction to the light, view coordinates
  };
  static double GouraudError(double tN, double tV, const std::vector<SideTerms>& sides,
    const std::vector<LightTerms>& lights, const double viewCentre[3], double viewSpread);
  double GouraudError(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const;
  ///@}

  ///@{
  /**
   * The back faces' material. Default: none, which means the actor's
   * BackfaceProperty if it has one, else the actor's own property. Only its
   * values are read, on every draw: changing it rebuilds nothing.
   */
  virtual void SetBackProperty(vtkProperty* property);
  vtkProperty* GetBackProperty() const; // in the .cxx: vtkProperty is only declared here
  ///@}

  enum BackColorings
  {
    ScalarColors = vtkFXSideMaterials::ScalarColors,     ///< the back shows the scalar colours too
    MaterialColors = vtkFXSideMaterials::MaterialColors, ///< the back shows its material's colours
    /// the scalar colours tinted by the back material's
    ScalarsTimesMaterial = vtkFXSideMaterials::ScalarsTimesMaterial
  };

  ///@{
  /**
   * What the back faces of a scalar-coloured actor show: ScalarColors
   * (default), MaterialColors or ScalarsTimesMaterial. Without scalar
   * colouring the back always shows its material. Changing it rebuilds the
   * shader once.
   */
  vtkFXSetCodeClampMacro(BackColoring, int, ScalarColors, ScalarsTimesMaterial);
  vtkGetMacro(BackColoring, int);
  static const char* GetBackColoringAsString(int coloring);
  /// The BackColoring GetBackColoringAsString names "scalars", "material" or
  /// "tinted" (anything else: ScalarColors).
  static int GetBackColoringFromString(const std::string& name);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// Auto and Vertex: the stack measures the actor's scale on screen before each draw.
  bool UsesDrawScale() const override { return this->Mode != Pixel; }
  /// Auto: per vertex where GouraudError is within the tolerance.
  Choice ChooseVariant(
    vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now) override;

protected:
  vtkFXTwoSidedLightingEffect();
  ~vtkFXTwoSidedLightingEffect() override;

  int Mode = Pixel;
  int BackColoring = ScalarColors;
  vtkSmartPointer<vtkProperty> BackProperty;
  vtkFXSideMaterials Sides;

private:
  vtkFXTwoSidedLightingEffect(const vtkFXTwoSidedLightingEffect&) = delete;
  void operator=(const vtkFXTwoSidedLightingEffect&) = delete;
};

#endif
