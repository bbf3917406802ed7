/**
 * @class   vtkFXSphereCaster
 * @brief   What a mapper that draws spheres tells the effects that use its
 *          spheres (vtkFXSphereShadowEffect's casters): the spheres in world
 *          coordinates, and when they last changed.
 *
 * An interface, not a vtkObject: a mapper implements it beside its VTK
 * superclass (vtkFXSphereImpostorMapper does), and an effect finds it with
 * vtkFXSphereCaster::Of(actor), so that the effect needs no mapper's class
 * and the mapper no effect's.
 *
 * @sa vtkFXSphereImpostorMapper vtkFXSphereShadowEffect
 */
#ifndef vtkFXSphereCaster_h
#define vtkFXSphereCaster_h

#include "vtkType.h"            // vtkMTimeType
#include "vtkfxEffectsModule.h" // for the export macro

#include <vector> // the spheres

class vtkActor;

class VTKFXEFFECTS_EXPORT vtkFXSphereCaster
{
public:
  virtual ~vtkFXSphereCaster();

  /// The caster that draws actor (its mapper, when the mapper is one), or null.
  static vtkFXSphereCaster* Of(vtkActor* actor);

  /// Brings the spheres up to date (the mapper's input) and returns when they
  /// last changed (the mapper's, its input's or its parameters' time).
  virtual vtkMTimeType UpdateSpheres() = 0;

  /// Appends the spheres drawn for actor, in world coordinates (actor's
  /// matrix applied; radii scaled by the cube root of its determinant), as X,
  /// Y, Z and radius: four numbers each. Spheres with no radius or no finite
  /// position are left out.
  virtual void AppendWorldSpheres(vtkActor* actor, std::vector<double>& spheres) = 0;

protected:
  vtkFXSphereCaster() = default;
  vtkFXSphereCaster(const vtkFXSphereCaster&) = default;
  vtkFXSphereCaster& operator=(const vtkFXSphereCaster&) = default;
};

#endif
