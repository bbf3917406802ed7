/**
 * @class   vtkFXSphereImpostorRepresentation
 * @brief   A ParaView representation that draws every point as a sphere
 *          impostor (vtkFXSphereImpostorMapper): exact spheres of a radius in
 *          world units, one quad each.
 *
 * ParaView's Surface representation (vtkGeometryRepresentationWithFaces: its colouring,
 * material, opacity and delivery to the ranks) whose actor draws with
 * vtkFXSphereImpostorMapper instead of ParaView's mapper: each point of the
 * delivered data is a sphere of radius Radius, or of the point array
 * RadiusArray times RadiusScale (the "radius" array of ParaView's PDB reader:
 * van der Waals radii). Cells are ignored. The mapper's colouring (the array,
 * the lookup table, direct colours) is ParaView's own, copied from its
 * mapper each render. Every rank draws its own points; the spheres write
 * their depth per pixel, so IceT composites them exactly. They are the
 * casters of the vtkfx Sphere Shadows representation in the same view.
 *
 * Opaque spheres stay on the rank that holds them (they composite by depth);
 * translucent ones (Opacity below 1) are redistributed between the ranks by
 * ParaView, which keeps only the points that cells use: give each point a
 * vertex (Mask Points with Generate Vertices) for translucent spheres on
 * several ranks.
 *
 * Not supported: level-of-detail rendering (the spheres are drawn while
 * interacting too), selection of the spheres, and vtkfx effects on them.
 *
 * @sa vtkFXSphereImpostorMapper vtkFXSphereShadowEffect vtkFXGeometryRepresentation
 */
#ifndef vtkFXSphereImpostorRepresentation_h
#define vtkFXSphereImpostorRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h"                             // the mapper
#include "vtkfxParaViewRepresentationsModule.h" // for the export macro

#include <string> // the radius array's name

class vtkFXSphereImpostorMapper;
class vtkPolyData;

class VTKFXPARAVIEWREPRESENTATIONS_EXPORT vtkFXSphereImpostorRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkFXSphereImpostorRepresentation* New();
  vtkTypeMacro(vtkFXSphereImpostorRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Every sphere's radius when RadiusArray is not given or absent, in world units. Default 0.1. */
  void SetRadius(double radius);
  double GetRadius() const;
  ///@}

  ///@{
  /** A point array of radii (its first component); "" (default): Radius for all. */
  void SetRadiusArray(const char* name);
  const char* GetRadiusArray() const { return this->RadiusArray.c_str(); }
  ///@}

  ///@{
  /** The radius array's values are multiplied by this. Default 1. */
  void SetRadiusScale(double scale);
  double GetRadiusScale() const;
  ///@}

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkFXSphereImpostorRepresentation();
  ~vtkFXSphereImpostorRepresentation() override;

  /// Only translucent spheres are composited in visibility order (opaque ones by depth).
  bool NeedsOrderedCompositing() override;
  /// The delivered piece as one polydata (the leaves of a composite appended).
  void UpdateImpostorInput(vtkDataObject* delivered);

  vtkNew<vtkFXSphereImpostorMapper> Impostors;
  std::string RadiusArray;

private:
  vtkFXSphereImpostorRepresentation(const vtkFXSphereImpostorRepresentation&) = delete;
  void operator=(const vtkFXSphereImpostorRepresentation&) = delete;
};

#endif
