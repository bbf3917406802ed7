/**
 * @class   vtkFXSphereShadowEffect
 * @brief   Soft shadows of many spheres (atoms, particles drawn by
 *          vtkFXSphereImpostorMapper) on the actor it is attached to, from
 *          spherical lights.
 *
 * Chapter 35 of the Wikibook "GLSL Programming/Unity" ("Soft Shadows of
 * Spheres"), itself after Orion Sky Lawlor's analytic soft shadows of
 * spheres: a point sees a spherical light of radius rl past a sphere of
 * radius r at S by an amount set by the signed distance d between the
 * light's centre and the tangent from the point to the sphere, approximated
 * from two angles (d = |L| (asin(|L x S| / (|L| |S|)) - asin(r / |S|))); the
 * shadow level w = smoothstep(-1, 1, -d / rl), faded out for spheres behind
 * the point and behind a point light, multiplies the light's diffuse and
 * specular terms by 1 - w. Several spheres multiply their 1 - w (the book's
 * combination: overlapping umbrae darken more than the true shadow).
 *
 * Taken from one sphere to many: the spheres of the caster actors go into a
 * uniform grid on the CPU (about one cell per sphere, each sphere listed in
 * the cells within its radius plus the penumbra's reach), in one float buffer
 * texture, rebuilt only when the casters or LightRadius change. A shaded
 * point walks the cells along its ray to each light (a 3D DDA) and weighs the
 * spheres listed there, each once, in the cell nearest to it along the ray:
 * the cost grows with the cells crossed (the cube root of the sphere count),
 * not with the count, and stops in an umbra.
 *
 * Every light of VTK's on the actor is shadowed, through vtkFXLightModel: the
 * effect draws VTK's Phong lighting again with each light's share times what
 * the point sees of it, and effects after it that light the actor (toon,
 * two-sided, ...) are shadowed too. Lights' positions come from VTK; the
 * effect's LightRadius is the radius of every light: an angle in radians for
 * directional lights (the sun: about 0.0047), a length in world units for
 * positional ones. Penumbrae are complete for receivers within the grid's
 * margin (a positional light's radius; for a directional light its angle
 * times the spheres' extent, at most two cells): farther from the spheres a
 * directional light's penumbra is cut at that width.
 *
 * Receivers are the actors the effect is attached to (meshes drawn by VTK's
 * polydata mapper); impostors do not receive yet. Unlit actors, and an effect
 * with no casters or no spheres, are idle (VTK's own shader).
 * @sa vtkFXSphereImpostorMapper vtkFXLightModel vtkFXPlanarShadowPass vtkShadowMapPass
 */
#ifndef vtkFXSphereShadowEffect_h
#define vtkFXSphereShadowEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include "vtkWeakPointer.h" // casters

#include <memory> // the grid
#include <vector> // casters

class vtkActor;
class vtkWindow;

class VTKFXEFFECTS_EXPORT vtkFXSphereShadowEffect : public vtkFXEffect
{
public:
  static vtkFXSphereShadowEffect* New();
  vtkTypeMacro(vtkFXSphereShadowEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  const char* GetEffectName() const override { return "sphere-shadows"; }

  ///@{
  /**
   * The lights' radius: radians for directional lights, world units for
   * positional ones, in [0, 1e30]. 0 gives hard shadows. Default 0.05.
   */
  vtkSetClampMacro(LightRadius, double, 0.0, 1e30);
  vtkGetMacro(LightRadius, double);
  ///@}

  ///@{
  /**
   * The actors whose spheres cast the shadows: actors drawn by
   * vtkFXSphereImpostorMapper (their points, radii and transforms as the
   * mapper draws them). Another mapper is refused with an error naming the
   * actor. Casters are not held: one deleted casts no more.
   */
  void AddCaster(vtkActor* actor);
  void RemoveAllCasters();
  int GetNumberOfCasters() const;
  ///@}

  /**
   * Appends the spheres a caster draws, in world coordinates, as X, Y, Z and
   * radius (four numbers each; spheres with no radius or no finite position
   * are left out), as the grid takes them: for an application that gathers
   * the spheres of several processes into one caster (ParaView's ranks).
   */
  static void AppendWorldSpheres(vtkActor* caster, std::vector<double>& spheres);

  ///@{
  /// The grid of the last draw: spheres, cells and the cells' sphere entries.
  vtkIdType GetNumberOfSpheres() const;
  vtkIdType GetNumberOfCells() const;
  vtkIdType GetNumberOfEntries() const;
  ///@}

  /// Rebuilds the grid now if the casters or LightRadius changed, for
  /// `renderer`'s lights (each draw does it too); returns the sphere count.
  vtkIdType UpdateGrid(vtkRenderer* renderer);

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  const char* GetLightVisibilityFunction() const override;
  const char* GetLightVisibilityCode() const override;
  /// Idle without casters or spheres, or on an unlit actor.
  bool IsIdle(vtkActor* actor) override;

  /// Frees the grid's buffer texture in `window`'s context.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkFXSphereShadowEffect();
  ~vtkFXSphereShadowEffect() override;

  double LightRadius = 0.05;
  std::vector<vtkWeakPointer<vtkActor>> Casters;

private:
  vtkFXSphereShadowEffect(const vtkFXSphereShadowEffect&) = delete;
  void operator=(const vtkFXSphereShadowEffect&) = delete;

  struct Grid;
  std::unique_ptr<Grid> Cells;
};

#endif
