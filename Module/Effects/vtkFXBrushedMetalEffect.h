/**
 * @class   vtkFXBrushedMetalEffect
 * @brief   Brushed metal: anisotropic highlights, stretched across the
 *          direction the surface was brushed in (Ward's model).
 *
 * Chapter 30 of the Wikibook "GLSL Programming/Unity", after Ward,
 * "Measuring and Modeling Anisotropic Reflection", SIGGRAPH 1992 (equation
 * 5b in the book's form). Phong's round highlights become, for every light
 * (L the unit direction to it, a its attenuation, C its colour; N the normal
 * of the side seen, V the direction to the viewer, H the half vector, T the
 * brush direction in the tangent plane and B = N x T):
 *
 *     specular = a C Ks specularColor sqrt(N.L / N.V)
 *                exp(-2 ((H.T / RoughnessX)^2 + (H.B / RoughnessY)^2) / (1 + H.N))
 *
 * where N.L > 0 and N.V > 0; the ambient and diffuse terms are VTK's. The
 * constants of Ward's BRDF are folded into the specular colour, as the book
 * does. RoughnessX is the roughness along the brush, RoughnessY across it: a
 * surface brushed along T is smooth along T and rough across, so its
 * highlights stretch across T.
 *
 * The brush direction (TangentSource):
 * - FromAxis (default): the direction Axis in the actor's model coordinates,
 *   projected onto each fragment's tangent plane (a lathe's or a sander's
 *   direction);
 * - FromPointTangents: the mesh's point tangents (a float Tangents array of three
 *   components, e.g. from vtkPolyDataTangents), interpolated and projected.
 *   Without such an array the effect reports it once and uses Axis.
 * - FromTextureCoordinates: the direction the first texture coordinate grows
 *   in, drawn as FromPointTangents from tangents PrepareActor computes into
 *   the actor's mesh (vtkPolyDataTangents, once per mesh).
 * Where the direction has no part in the tangent plane (within a thousandth
 * of its length: along the normal, or a zero tangent) the highlight is isotropic with RoughnessX RoughnessY as
 * the squared roughness. With RoughnessX = RoughnessY the model is isotropic
 * everywhere, whatever the direction.
 *
 * Extremes: roughness down to 1e-3 (a mirror-like line), up to 10; grazing
 * views (N.V toward 0) grow the highlight as sqrt(1 / N.V) but stay finite;
 * zero or NaN normals face the viewer. An unlit actor is left as VTK draws
 * it (the effect is idle). The effect recomputes VTK's lighting: of the
 * effects that do (two-sided, toon, Fresnel), the last in the stack decides.
 *
 * @sa vtkFXFresnelEffect vtkFXLightModel vtkFXEffect
 */
#ifndef vtkFXBrushedMetalEffect_h
#define vtkFXBrushedMetalEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXBrushedMetalEffect : public vtkFXEffect
{
public:
  static vtkFXBrushedMetalEffect* New();
  vtkTypeMacro(vtkFXBrushedMetalEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "brushed-metal"; }

  ///@{
  /// The roughness along the brush direction, in [0.001, 10]. Default: 0.1.
  vtkSetClampMacro(RoughnessX, double, 0.001, 10.0);
  vtkGetMacro(RoughnessX, double);
  ///@}

  ///@{
  /// The roughness across the brush direction, in [0.001, 10]. Default: 0.5.
  vtkSetClampMacro(RoughnessY, double, 0.001, 10.0);
  vtkGetMacro(RoughnessY, double);
  ///@}

  enum TangentSources
  {
    FromAxis = 0,              ///< the Axis direction, in model coordinates
    FromPointTangents = 1,     ///< the mesh's point tangents
    FromTextureCoordinates = 2 ///< tangents PrepareActor makes from the texture coordinates
  };

  ///@{
  /// Where the brush direction comes from. Default: FromAxis. Changing it rebuilds the shader once.
  vtkFXSetCodeClampMacro(TangentSource, int, FromAxis, FromTextureCoordinates);
  vtkGetMacro(TangentSource, int);
  void SetTangentSourceToAxis() { this->SetTangentSource(FromAxis); }
  void SetTangentSourceToPointTangents() { this->SetTangentSource(FromPointTangents); }
  void SetTangentSourceToTextureCoordinates() { this->SetTangentSource(FromTextureCoordinates); }
  static const char* GetTangentSourceAsString(int source);
  ///@}

  ///@{
  /// The brush direction for TangentSource FromAxis, in the actor's model
  /// coordinates (any length but 0). Default: 1, 0, 0.
  virtual void SetAxis(double x, double y, double z);
  virtual void SetAxis(const double a[3]) { this->SetAxis(a[0], a[1], a[2]); }
  vtkGetVector3Macro(Axis, double);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  /// The axis in view coordinates (the actor's and the camera's transforms).
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Idle for an unlit actor.
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;
  /// FromTextureCoordinates: point tangents dP/du from vtkPolyDataTangents put
  /// into the mesh of the actor's polydata mapper (its input replaced by a
  /// shallow copy with them), once per mesh; fails without texture coordinates.
  std::string PrepareActor(vtkActor* actor) override;

protected:
  vtkFXBrushedMetalEffect();
  ~vtkFXBrushedMetalEffect() override;

  double RoughnessX = 0.1;
  double RoughnessY = 0.5;
  int TangentSource = FromAxis;
  double Axis[3] = { 1.0, 0.0, 0.0 };

private:
  vtkFXBrushedMetalEffect(const vtkFXBrushedMetalEffect&) = delete;
  void operator=(const vtkFXBrushedMetalEffect&) = delete;

  bool ReportedNoTangents = false;
};

#endif
