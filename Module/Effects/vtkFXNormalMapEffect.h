/**
 * @class   vtkFXNormalMapEffect
 * @brief   Normal mapping: the normal VTK lights with is turned by a tangent-
 *          space normal map read through the mesh's texture coordinates, so a
 *          coarse mesh shows the lighting of small bumps and dents.
 *
 * Chapter 21 (Lighting of Bumpy Surfaces) of the Wikibook "GLSL
 * Programming/Unity". The map stores, per texel, a unit normal n in the
 * surface's local frame: x along the direction the first texture coordinate
 * u grows in (T), y along the second, v (B), z along the smooth normal (N).
 * Before VTK's per-pixel lighting of every light, the normal becomes
 *
 *     N' = normalize(n_x T + n_y B + n_z N),  n = normalize(S m_x, S m_y, m_z),
 *
 * with m the decoded texel and S the Strength (0: the mesh's own normal, 1:
 * the map as stored, more: steeper bumps). Decoding (Encoding): RGB (default)
 * m = 2 rgb - 1, OpenGL's convention (green up, along v); AG, the book's
 * Unity encoding, m_xy = 2 (a, g) - 1 and m_z = sqrt(1 - m_x^2 - m_y^2).
 *
 * The frame (Frame):
 * - Tangents (default): T from point tangents dP/du, interpolated, made
 *   orthogonal to N (PrepareActor computes them with vtkPolyDataTangents
 *   once per mesh, as brushed-metal's tangent=tcoords), and B = N x T, as
 *   the book builds it (a mirrored texture mapping mirrors the bumps);
 * - Derivatives: per pixel, from the screen-space derivatives of the view
 *   position and the texture coordinates (Schueler's cotangent frame: T and B
 *   the directions in which u and v grow on the pixel's triangle, made
 *   orthogonal to N and normalized): no tangents needed and exact on flat
 *   triangles whatever the mapping, mirrored ones included, but constant
 *   across each triangle on a curved mesh.
 * N is the normal VTK lights with, turned towards the side seen; effects
 * composed after this one light with N' too (the stack's seen normal). Unlit
 * actors are left alone (the effect is idle). The texture repeats both ways;
 * Filter Mipmap (default) or Linear. Images, precision, refusals and GL
 * resources as vtkFXTextureEffect.
 *
 * References: M. J. Kilgard, "A Practical and Robust Bump-mapping Technique
 * for Today's GPUs", GDC 2000 (the book's reference); C. Schueler, "Normal
 * Mapping without Precomputed Tangents", ShaderX5, 2006 (Derivatives).
 *
 * @sa vtkFXBrushedMetalEffect vtkFXTextureEffect vtkFXImageReader vtkPolyDataTangents
 */
#ifndef vtkFXNormalMapEffect_h
#define vtkFXNormalMapEffect_h

#include "vtkFXTextureEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXNormalMapEffect : public vtkFXTextureEffect
{
public:
  static vtkFXNormalMapEffect* New();
  vtkTypeMacro(vtkFXNormalMapEffect, vtkFXTextureEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "normal-map"; }

  ///@{
  /// How much of the map's tilt is applied: 0 (the mesh's normal) to 100. Default 1.
  vtkSetClampMacro(Strength, double, 0.0, 100.0);
  vtkGetMacro(Strength, double);
  ///@}

  enum Encodings
  {
    RGB = 0, ///< m = 2 rgb - 1 (OpenGL's convention, green along v)
    AG = 1   ///< m_xy = 2 (a, g) - 1, m_z from unit length (the book's Unity maps)
  };

  ///@{
  /// How the texel is decoded: RGB (default) or AG. Changing it rebuilds the shader once.
  vtkFXSetCodeClampMacro(Encoding, int, RGB, AG);
  vtkGetMacro(Encoding, int);
  void SetEncodingToRGB() { this->SetEncoding(RGB); }
  void SetEncodingToAG() { this->SetEncoding(AG); }
  static const char* GetEncodingAsString(int encoding);
  ///@}

  enum Frames
  {
    Tangents = 0,   ///< point tangents dP/du (PrepareActor), B = N x T
    Derivatives = 1 ///< per pixel, from the derivatives of position and coordinates
  };

  ///@{
  /// Where the local frame comes from: Tangents (default) or Derivatives. Changing it
  /// rebuilds the shader once; call PrepareActor after choosing Tangents.
  vtkFXSetCodeClampMacro(Frame, int, Tangents, Derivatives);
  vtkGetMacro(Frame, int);
  void SetFrameToTangents() { this->SetFrame(Tangents); }
  void SetFrameToDerivatives() { this->SetFrame(Derivatives); }
  static const char* GetFrameAsString(int frame);
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// Maps the mesh's point texture coordinates to the effect's attribute and, for Frame
  /// Tangents, puts point tangents from them into the mesh of the actor's polydata mapper (its
  /// input replaced by a shallow copy with them, once per mesh); refuses a mesh without
  /// texture coordinates. Call it again after the mesh changes.
  std::string PrepareActor(vtkActor* actor) override;
  /// It reads the texture coordinates (a parallax effect moves them).
  bool ReadsTextureCoordinates() const override { return true; }
  /// Idle without a usable map, or for an unlit actor (nothing lights the normal).
  bool IsIdle(vtkActor* actor) override;
  std::string GetIdleReason(vtkActor* actor) override;

protected:
  vtkFXNormalMapEffect();
  ~vtkFXNormalMapEffect() override;

  double Strength = 1.0;
  int Encoding = RGB;
  int Frame = Tangents;
  bool ReportedNoTangents = false;

private:
  vtkFXNormalMapEffect(const vtkFXNormalMapEffect&) = delete;
  void operator=(const vtkFXNormalMapEffect&) = delete;
};

#endif
