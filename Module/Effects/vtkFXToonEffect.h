/**
 * @class   vtkFXToonEffect
 * @brief   Toon (cel) shading with outlines: the book's shader with every one
 *          of VTK's lights, cel bands or a colour ramp, and two outline methods.
 *
 * Chapter 36 ("Toon Shading") of the Wikibook "GLSL Programming/Unity". Per
 * fragment, in the book's order of priority (each layer over the last):
 *
 * 1. Stylized diffuse: the diffuse term d = attenuation * max(0, N.L) of the
 *    key light picks a band. Band 0 (d below DiffuseThreshold) shows the
 *    UnlitColor; with NumberOfBands = 2 (default) every other fragment shows
 *    LitColor times the light's colour, the book's two colours. More bands
 *    split [threshold, 1] evenly and blend from the unlit to the lit colour;
 *    a colour ramp (AddRampColor) gives each band its own colour instead.
 * 2. Outline (OutlineMethod Normal, the book's): where V.N is below
 *    mix(UnlitOutlineThickness, LitOutlineThickness, max(0, N.L)) the fragment
 *    shows OutlineColor times the light's colour. Thicker where unlit, of
 *    varying width, and only on smooth surfaces: a flat-shaded mesh has one
 *    V.N per face, so whole faces turn to outline or none do.
 *    OutlineMethod Hull draws the inverted hull instead (Unity's standard toon
 *    shader, which the book mentions): the mesh's back faces pushed out along
 *    the normals by OutlineWidth (pixels on screen, or world units), in the
 *    outline colour, behind the front faces. It needs a geometry shader,
 *    which emits the pushed copy of each triangle in the same draw.
 *    Screen-space outlines are a render pass: vtkFXOutlinePass.
 * 3. Highlights: for every light, where N.L > 0 and attenuation *
 *    (max(0, R.V))^Shininess > 0.5, SpecularColor times the light's colour is
 *    blended over the colour by SpecularColor's alpha (alpha 0 switches the
 *    highlights off without black spots). The book draws the highlights of
 *    the second and later lights in an additive pass (ForwardAdd) with alpha
 *    blending; here one shader does it, in the lights' order.
 *
 * Lights are VTK's: the headlight (along the view axis), directional lights,
 * positional lights with VTK's attenuation 1/(a0 + a1 d + a2 d^2) and spot
 * cones with their exponent; code is generated for the lights of the scene
 * and nothing more. The key light is the brightest switched-on light
 * (vtkFXLightModel::KeyLight: intensity times the mean of its colour, the
 * first of equals), chosen on every draw: the book's one light when there is
 * one, and the key light of a light kit (ParaView's default lights), not the
 * dimmer headlight VTK lists before it. With
 * lighting off (or no light) every fragment counts as lit (d = 1), outlines
 * use the lit thickness and there are no highlights. The book leaves out
 * ambient light, and so does the effect.
 *
 * Colours: LitColor defaults to the actor's diffuse colour (UseActorColor).
 * Scalar colours (point or cell scalars, a colour texture) multiply the band
 * colours, so a scalar-coloured actor keeps its colours, darker in the unlit
 * band. The opacity is VTK's (the actor's, times scalar alpha, after any
 * earlier effect), so that toon-shaded actors work in translucent passes.
 *
 * Extremes: threshold 0 makes everything lit that faces the light at all
 * (and d = 0 too), threshold 1 only d >= 1; thickness 0 outlines only where
 * interpolated normals face away, thickness 1 nearly everything; shininess 0
 * highlights every fragment facing a light (0^0 taken as 1), 1e4 a pinpoint;
 * a zero, infinite or NaN normal counts as facing the viewer. No NaN or Inf
 * reaches the framebuffer. Mirrored actors (negative determinant) are shaded
 * by the mesh's outward normals.
 *
 * @code
 * vtkNew<vtkFXToonEffect> toon;
 * toon->SetUnlitColor(0.3, 0.2, 0.1);
 * vtkFXEffectStack::For(actor)->AddEffect(toon);
 * @endcode
 *
 * @sa vtkFXOutlinePass vtkFXSilhouetteEffect vtkFXEffectStack
 */
#ifndef vtkFXToonEffect_h
#define vtkFXToonEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <array>  // ramp colours
#include <vector> // the ramp

class VTKFXEFFECTS_EXPORT vtkFXToonEffect : public vtkFXEffect
{
public:
  static vtkFXToonEffect* New();
  vtkTypeMacro(vtkFXToonEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "toon"; }

  ///@{
  /**
   * The lit band's colour (the book's _Color), times the key light's
   * colour. Default: the actor's diffuse colour (UseActorColor on); setting a
   * colour turns UseActorColor off.
   */
  virtual void SetLitColor(double r, double g, double b);
  void SetLitColor(const double rgb[3]) { this->SetLitColor(rgb[0], rgb[1], rgb[2]); }
  vtkGetVector3Macro(LitColor, double);
  vtkSetMacro(UseActorColor, bool);
  vtkGetMacro(UseActorColor, bool);
  vtkBooleanMacro(UseActorColor, bool);
  ///@}

  ///@{
  /** The unlit band's colour (the book's _UnlitColor). Default 0.5, 0.5, 0.5. */
  vtkSetVector3Macro(UnlitColor, double);
  vtkGetVector3Macro(UnlitColor, double);
  ///@}

  ///@{
  /** Where band 0 ends: the diffuse term's threshold, in [0, 1]. Default 0.1 (the book's). */
  vtkSetClampMacro(DiffuseThreshold, double, 0.0, 1.0);
  vtkGetMacro(DiffuseThreshold, double);
  ///@}

  ///@{
  /**
   * Number of cel bands without a ramp, in [2, 64]. Default 2: the book's
   * unlit and lit colours. Changing it compiles nothing.
   */
  vtkSetClampMacro(NumberOfBands, int, 2, 64);
  vtkGetMacro(NumberOfBands, int);
  ///@}

  ///@{
  /**
   * A colour ramp: one colour a band, band 0 first (below the threshold),
   * at most 64. It replaces NumberOfBands, LitColor and UnlitColor while it
   * has colours. Default: empty. Changing the number of colours rebuilds the
   * shader once; changing a colour does not.
   */
  void AddRampColor(double r, double g, double b);
  void RemoveAllRampColors();
  int GetNumberOfRampColors() const { return static_cast<int>(this->Ramp.size()); }
  void GetRampColor(int i, double rgb[3]) const;
  ///@}

  ///@{
  /** The outline colour, times the key light's colour. Default 0, 0, 0. */
  vtkSetVector3Macro(OutlineColor, double);
  vtkGetVector3Macro(OutlineColor, double);
  ///@}

  ///@{
  /**
   * Normal method: the outline's V.N threshold where the key light lights
   * the surface fully (lit, default 0.1) and where it does not (unlit,
   * default 0.4), each in [0, 1] (the book's defaults).
   */
  vtkSetClampMacro(LitOutlineThickness, double, 0.0, 1.0);
  vtkGetMacro(LitOutlineThickness, double);
  vtkSetClampMacro(UnlitOutlineThickness, double, 0.0, 1.0);
  vtkGetMacro(UnlitOutlineThickness, double);
  ///@}

  ///@{
  /**
   * The highlights' colour and, in alpha, how much of it covers the colour
   * below (0: no highlights). Default 1, 1, 1, 1 (the book's).
   */
  vtkSetVector4Macro(SpecularColor, double);
  vtkGetVector4Macro(SpecularColor, double);
  ///@}

  ///@{
  /** The Phong exponent of the highlight test, in [0, 1e6]. Default 10 (the book's). */
  vtkSetClampMacro(Shininess, double, 0.0, 1e6);
  vtkGetMacro(Shininess, double);
  ///@}

  enum OutlineMethods
  {
    NoOutline = 0,     ///< no outline from the effect (for instance with vtkFXOutlinePass)
    NormalOutline = 1, ///< the book's V.N test per fragment
    HullOutline = 2    ///< the inverted hull, drawn by a geometry shader
  };

  ///@{
  /** How the effect draws outlines. Default NormalOutline. Changing it rebuilds the shader once. */
  vtkFXSetCodeClampMacro(OutlineMethod, int, NoOutline, HullOutline);
  vtkGetMacro(OutlineMethod, int);
  void SetOutlineMethodToNone() { this->SetOutlineMethod(NoOutline); }
  void SetOutlineMethodToNormal() { this->SetOutlineMethod(NormalOutline); }
  void SetOutlineMethodToHull() { this->SetOutlineMethod(HullOutline); }
  static const char* GetOutlineMethodAsString(int method);
  ///@}

  ///@{
  /**
   * Hull method: how far the hull is pushed out along the normals, in pixels
   * on screen (default) or in world units (OutlineWidthInWorldUnits), in
   * [0, 1e30]. Default 2. Width 0 draws no hull.
   */
  vtkSetClampMacro(OutlineWidth, double, 0.0, 1e30);
  vtkGetMacro(OutlineWidth, double);
  vtkSetMacro(OutlineWidthInWorldUnits, bool);
  vtkGetMacro(OutlineWidthInWorldUnits, bool);
  vtkBooleanMacro(OutlineWidthInWorldUnits, bool);
  ///@}

  bool GetDrawsTriangleCopy(vtkActor* actor, vtkPolyData* input) override;
  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;

protected:
  /// The inverted hull's code (OutlineMethod Hull, the triangle copy present).
  void AddHullCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code);

  vtkFXToonEffect();
  ~vtkFXToonEffect() override;

  double LitColor[3] = { 1.0, 1.0, 1.0 };
  bool UseActorColor = true;
  double UnlitColor[3] = { 0.5, 0.5, 0.5 };
  double DiffuseThreshold = 0.1;
  int NumberOfBands = 2;
  std::vector<std::array<double, 3>> Ramp;
  double OutlineColor[3] = { 0.0, 0.0, 0.0 };
  double LitOutlineThickness = 0.1;
  double UnlitOutlineThickness = 0.4;
  double SpecularColor[4] = { 1.0, 1.0, 1.0, 1.0 };
  double Shininess = 10.0;
  int OutlineMethod = NormalOutline;
  double OutlineWidth = 2.0;
  bool OutlineWidthInWorldUnits = false;

private:
  vtkFXToonEffect(const vtkFXToonEffect&) = delete;
  void operator=(const vtkFXToonEffect&) = delete;
};

#endif
