/**
 * @class   vtkFXSphereImpostorMapper
 * @brief   Draws every point of a vtkPolyData as a sphere ray-cast per
 *          pixel inside a screen-aligned quad: an exact outline, a normal
 *          and a depth per pixel, at the cost of one quad per sphere.
 *
 * The billboards of chapter 38 of the Wikibook "GLSL Programming/Unity",
 * taken to spheres. Each point becomes a quad facing the eye (a geometry
 * shader makes it from the point); the fragment shader intersects the
 * pixel's view ray with the sphere, discards the pixels it misses, and
 * writes the crossing's depth (gl_FragDepth), so spheres intersect meshes
 * and one another exactly, and VTK lights the crossing with its own lights,
 * material and colours (point scalars through the lookup table, or the
 * property's colour). Under perspective the quad covers the sphere's true
 * outline: the cone from the eye tangent to a sphere of radius r at
 * distance d meets the plane through its centre in a circle of radius
 * r d / sqrt(d^2 - r^2), wider than r (a quad of side 2r clips the outline).
 * Under parallel projection the outline is the circle of radius r.
 *
 * What it expects: points (any cells are ignored: every point is a sphere).
 * Radii: RadiusArrayName names a point array (its first component: the
 * "radius" array of vtkPDBReader has three equal ones), times RadiusScale;
 * without it, every sphere has Radius. A radius that is 0, negative, NaN or
 * infinite, or a position that is not finite, draws no sphere. The actor's
 * transform places the centres; the radii scale by the cube root of its
 * determinant (a sphere stays a sphere under non-uniform scaling).
 *
 * Extremes: the eye inside a sphere sees its inside (the far crossing, its
 * normal towards the viewer), as VTK draws the inside of a tessellated
 * sphere; so does a sphere the near plane cuts, where the near crossing is
 * clipped; a sphere behind the eye or beyond the far plane draws nothing.
 * Depth clamping keeps the quads from being clipped by the near and far
 * planes (the crossings are, per pixel). The bounds include the radii, so
 * ResetCamera and the clipping range see whole spheres.
 *
 * InterpolateScalarsBeforeMapping is ignored: each sphere has one colour,
 * its point's, mapped per point.
 *
 * Not supported (left out, said here): the mapper's clipping planes (use
 * vtkFXCutawayEffect on a mesh), edge visibility, hardware selection of
 * cells, and vtkFXEffectStack effects on the impostors themselves.
 *
 * @code
 * vtkNew<vtkFXSphereImpostorMapper> mapper;
 * mapper->SetInputConnection(pdbReader->GetOutputPort());
 * mapper->SetRadiusArrayName("radius"); // van der Waals radii
 * actor->SetMapper(mapper);
 * @endcode
 *
 * Ray-cast quadrics in a fragment shader: S. Gumhold, "Splatting Illuminated
 * Ellipsoids with Depth Correction", VMV 2003; C. Sigg, T. Weyrich, M. Botsch,
 * M. Gross, "GPU-Based Ray-Casting of Quadratic Surfaces", SPBG 2006. The
 * outline of a perspective-projected sphere: M. Mara, M. McGuire, "2D
 * Polyhedral Bounds of a Clipped, Perspective-Projected 3D Sphere", JCGT 2013.
 *
 * @sa vtkOpenGLSphereMapper vtkGlyph3D vtkPDBReader
 */
#ifndef vtkFXSphereImpostorMapper_h
#define vtkFXSphereImpostorMapper_h

#include "vtkFXSphereCaster.h"       // the spheres it gives shadows
#include "vtkNew.h"                  // the radii
#include "vtkOpenGLPolyDataMapper.h" // the superclass
#include "vtkTimeStamp.h"            // when the radii were computed
#include "vtkfxEffectsModule.h"      // for the export macro

#include "vtkSmartPointer.h" // the shadows received

#include <string> // the radius array's name

class vtkDoubleArray;
class vtkFloatArray;
class vtkFXEffect;

class VTKFXEFFECTS_EXPORT vtkFXSphereImpostorMapper
  : public vtkOpenGLPolyDataMapper
  , public vtkFXSphereCaster
{
public:
  static vtkFXSphereImpostorMapper* New();
  vtkTypeMacro(vtkFXSphereImpostorMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The radius of every sphere when there is no radius array, in model
  /// units, in [0, 1e30]. Default: 1.
  vtkSetClampMacro(Radius, double, 0.0, 1e30);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// The point array holding each sphere's radius (its first component), or
  /// empty (default): Radius for all. A name the input lacks is an error
  /// (once per name) and Radius is used.
  virtual void SetRadiusArrayName(const std::string& name);
  const std::string& GetRadiusArrayName() const { return this->RadiusArrayName; }
  ///@}

  ///@{
  /// The factor on the radius array's values, in [0, 1e30]. Default: 1.
  vtkSetClampMacro(RadiusScale, double, 0.0, 1e30);
  vtkGetMacro(RadiusScale, double);
  ///@}

  /// The number of spheres the last draw sent (points with a radius above 0
  /// and a finite position are drawn).
  vtkIdType GetNumberOfSpheres() const { return this->NumberOfSpheres; }

  ///@{
  /**
   * Soft shadows of spheres received by these impostors (the effect's
   * casters, which may include this mapper's own actor: a sphere does not
   * shadow its own lit side), every light's share times what each pixel's
   * point sees of it. Default: none. Any effect that shadows lights
   * (vtkFXEffect::GetLightVisibilityFunction, vtkFXSphereShadowEffect);
   * another one is an error and the impostors stay unshadowed.
   */
  void SetShadows(vtkFXEffect* shadows);
  vtkFXEffect* GetShadows() const;
  ///@}

  ///@{
  /// vtkFXSphereCaster: the spheres this mapper draws, for the effects that
  /// shadow with them.
  vtkMTimeType UpdateSpheres() override;
  void AppendWorldSpheres(vtkActor* actor, std::vector<double>& spheres) override;
  ///@}

  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

protected:
  vtkFXSphereImpostorMapper();
  ~vtkFXSphereImpostorMapper() override;

  /// The spheres' bounds: each drawn point grown by its radius.
  void ComputeBounds() override;

  ///@{
  /// The shaders: this class's vertex and geometry shaders, VTK's fragment
  /// shader with the ray cast in place of its position, normal and depth.
  void GetShaderTemplate(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  ///@}
  /// VTK's camera uniforms, then the projection and the radius scale.
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  /// The centres, the radii and the colours, one vertex per sphere.
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// Never: one colour a sphere, mapped per point (InterpolateScalarsBeforeMapping, which
  /// colours through a texture VTK's shaders read per fragment, is ignored).
  int CanUseTextureMapForColoring(vtkDataObject* input) override;

  /// Each point's radius in model units (0: no sphere), into Radii, and the
  /// spheres' bounds; again only when the input or a parameter changed.
  void ComputeRadii(vtkPolyData* input);

  double Radius = 1.0;
  std::string RadiusArrayName;
  double RadiusScale = 1.0;
  vtkNew<vtkFloatArray> Radii;
  vtkNew<vtkDoubleArray> Positions; // the input's, where some are not finite
  double SphereBounds[6] = { 1, -1, 1, -1, 1, -1 };
  vtkPolyData* RadiiInput = nullptr; // what Radii and SphereBounds were computed for, and when
  vtkTimeStamp RadiiTime;
  std::string ReportedMissing; // the missing array's name, reported once
  vtkIdType NumberOfSpheres = 0;
  vtkSmartPointer<vtkFXEffect> Shadows;

private:
  vtkFXSphereImpostorMapper(const vtkFXSphereImpostorMapper&) = delete;
  void operator=(const vtkFXSphereImpostorMapper&) = delete;
};

#endif
