/**
 * @class   vtkFXSkylightEffect
 * @brief   Diffuse reflection of skylight: hemisphere lighting from an upper
 *          and a lower colour around an up direction in world space.
 *
 * Chapter 32 of the Wikibook "GLSL Programming/Unity" (after Rost et al.,
 * "OpenGL Shading Language", 3rd ed., section 12.1): the sky is a uniform
 * hemisphere of UpperColor above the plane normal to Up, the ground one of
 * LowerColor below it. A surface point of unit normal N receives the
 * fraction w = (1 + U.N) / 2 of the upper hemisphere's irradiance and 1 - w
 * of the lower one's (U the unit up direction; exact for uniform hemispheres:
 * the sky view factor of a tilted plane), and reflects it diffusely:
 *
 *     sky = (w UpperColor + (1 - w) LowerColor) x diffuse colour
 *
 * with the diffuse colour as VTK shades it (the property's Diffuse times its
 * DiffuseColor, or the scalar colours). Like an ambient light that depends on
 * the normal:
 * - lit actors (VTK's lights on): sky is added to VTK's ambient, diffuse and
 *   specular terms;
 * - unlit actors (Lighting off): the result is the ambient term plus sky
 *   alone, the book's shader, instead of VTK's ambient + diffuse.
 * The normal is the one of the side that is seen (reversed on back faces, as
 * VTK lights them). The colours may exceed 1 (a bright sky).
 *
 * Modes: Pixel (default) computes w per fragment from the interpolated
 * normal; Vertex computes it per vertex and interpolates it (the book's
 * shader; cheaper, coarser on coarse meshes; without point normals it is
 * Pixel); Auto takes Vertex where a proved bound on what that changes is
 * within the accuracy budget (VertexInterpolationError, vtkFXFrameReport).
 *
 * Extremes: U = N gives UpperColor, U = -N LowerColor; a zero or NaN normal
 * faces the viewer; Up is normalized, and a zero, infinite or NaN Up or a
 * negative or non-finite colour is an error that keeps the previous value,
 * so no NaN or Inf reaches the framebuffer.
 *
 * @sa vtkFXEffect vtkFXEffectStack vtkFXLightModel
 */
#ifndef vtkFXSkylightEffect_h
#define vtkFXSkylightEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXSkylightEffect : public vtkFXEffect
{
public:
  static vtkFXSkylightEffect* New();
  vtkTypeMacro(vtkFXSkylightEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "skylight"; }

  ///@{
  /// The sky's colour (the upper hemisphere's radiance, R, G, B >= 0). Default: 1, 1, 1.
  virtual void SetUpperColor(double r, double g, double b);
  virtual void SetUpperColor(const double c[3]) { this->SetUpperColor(c[0], c[1], c[2]); }
  vtkGetVector3Macro(UpperColor, double);
  ///@}

  ///@{
  /// The ground's colour (the lower hemisphere's, R, G, B >= 0). Default: 0, 0, 0.
  virtual void SetLowerColor(double r, double g, double b);
  virtual void SetLowerColor(const double c[3]) { this->SetLowerColor(c[0], c[1], c[2]); }
  vtkGetVector3Macro(LowerColor, double);
  ///@}

  ///@{
  /// The up direction in world coordinates (any length but 0). Default: 0, 1, 0.
  virtual void SetUp(double x, double y, double z);
  virtual void SetUp(const double u[3]) { this->SetUp(u[0], u[1], u[2]); }
  vtkGetVector3Macro(Up, double);
  ///@}

  enum Modes
  {
    Pixel = 0,  ///< w per fragment
    Vertex = 1, ///< w per vertex, interpolated (the book's shader)
    Auto = 2    ///< per vertex where VertexInterpolationError is within the tolerance
  };

  ///@{
  /**
   * Where w is computed: Pixel (default), Vertex, or Auto: per vertex where
   * VertexInterpolationError is within the accuracy budget (vtkFXFrameReport;
   * per vertex is never more work: one varying instead of the normal's
   * three), per pixel elsewhere, decided before each draw and recorded in the
   * frame report.
   * Changing it rebuilds the shader once.
   */
  vtkFXSetCodeClampMacro(Mode, int, Pixel, Auto);
  vtkGetMacro(Mode, int);
  void SetModeToPixel() { this->SetMode(Pixel); }
  void SetModeToVertex() { this->SetMode(Vertex); }
  void SetModeToAuto() { this->SetMode(Auto); }
  static const char* GetModeAsString(int mode);
  ///@}

  /**
   * The bound on what computing w per vertex changes in a pixel's colour, for
   * normals turning by at most tN within a triangle (vtkFXShaderCode::
   * DrawScale), infinite where unknown: w is linear in the normal, so per
   * vertex gives (1 + U.n) / 2 for the interpolated normal n before it is
   * normalised, and U.(n/|n| - n) = U.(n/|n|) (1 - |n|) with |n|^2 >= cos tN
   * (every pair of unit vertex normals within tN). The sky's colour then
   * changes by at most
   *     (1 - sqrt(cos tN)) / 2 |UpperColor - LowerColor| kd Cd
   * in each channel (Cd at most 1 where scalars colour the actor): second
   * order in tN.
   */
  double VertexInterpolationError(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const;
  /// Auto and Vertex: the stack measures the actor's scale on screen before each draw.
  bool UsesDrawScale() const override { return this->Mode != Pixel; }
  /// Auto: w per vertex where VertexInterpolationError is within the tolerance.
  Choice ChooseVariant(
    vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now) override;

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// The up direction in view coordinates (the camera's rotation of Up).
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;

protected:
  vtkFXSkylightEffect();
  ~vtkFXSkylightEffect() override;

  double UpperColor[3] = { 1.0, 1.0, 1.0 };
  double LowerColor[3] = { 0.0, 0.0, 0.0 };
  double Up[3] = { 0.0, 1.0, 0.0 };
  int Mode = Pixel;

private:
  vtkFXSkylightEffect(const vtkFXSkylightEffect&) = delete;
  void operator=(const vtkFXSkylightEffect&) = delete;
};

#endif
