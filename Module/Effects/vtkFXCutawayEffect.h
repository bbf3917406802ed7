/**
 * @class   vtkFXCutawayEffect
 * @brief   Cutaways: any number of planes, spheres and boxes discard what they
 *          cut, in object or world space or carried by another prop; back
 *          faces styled apart, culling, and caps on cut closed surfaces.
 *
 * Chapter 6 ("Cutaways") of the Wikibook "GLSL Programming/Unity", beyond it:
 *
 * - Cutters: a half-space (AddPlane: cuts away the points x with N.x > D,
 *   the side N points to; the book's y > threshold is N = 0, 1, 0 and
 *   D = threshold), a sphere (AddSphere: cuts its inside) and an axis-aligned
 *   box (AddBox: cuts its inside; SetCutterMatrix orients it). Each lives in
 *   object coordinates (it moves with the actor, section 6.0.36), in world
 *   coordinates, or on another vtkProp3D whose matrix places it
 *   (SetCutterProp: the book's cutting sphere, section 6.0.37). The shape is
 *   given in the cutter's own frame: SetCutterMatrix maps that frame into
 *   the cutter's space (object, world, or the prop's).
 * - Several cutters cut the union of their regions (default) or their
 *   intersection (SetCombination); Invert keeps what the region holds and
 *   cuts the rest. Unlike VTK's clipping planes (6 at most, planes, world
 *   space) there is no limit, and the shader carries the cutters in use and
 *   nothing more. The discard comes first in the fragment shader, before
 *   VTK's depth-peeling code, so that every peeling stage sees the cut.
 * - Front and back (section 6.0.38): front is the side the mesh's winding
 *   (and so its outward normals) makes front, whatever the actor's
 *   transform (a mirroring one included). BackProperty gives the back faces
 *   seen through the cut their own material, lit as two-sided lighting
 *   lights them (vtkFXSideMaterials, which vtkFXTwoSidedLightingEffect
 *   shares); a scalar-coloured actor keeps its scalars on the front, and on
 *   the back if BackColoring says so.
 * - Culling (section 6.0.39): NoCulling (default), BackCulling or
 *   FrontCulling, by that same front, in the shader (VTK's property culling
 *   goes by the winding on screen, which a mirroring transform turns over).
 * - Caps (Capping): where a closed surface is cut, the cut face is drawn
 *   in CapColor, lit by the scene's lights with the cutter's normal at the
 *   cut, optionally hatched. The method is the back faces' (an equivalent of
 *   stencil parity in one pass): the back face of a closed surface is the
 *   nearest thing on its pixel only where the view ray entered the solid
 *   through the cut, so each back-face fragment is shaded as the cap point
 *   where the ray last crossed into the kept part (exact for any cutter and
 *   combination). The depth stays the back face's, so the depth test leaves
 *   the caps behind every kept front face, and a solid nested inside another
 *   shows its own cap; the depth buffer holds the far wall's depth at a cap,
 *   which matters only to a translucent or overlapping object inside the
 *   solid itself. Closed means watertight: no boundary and no non-manifold
 *   edges once coincident points are merged (checked on the CPU once per
 *   input). An open mesh gets no caps: its back faces show as back faces.
 * - Extremes: a cutter coinciding with a face keeps the face (a margin of
 *   1e-6 of the cutter's size), cutters from 1e-6 to 1e6 in size work the
 *   same, everything cut leaves nothing drawn and no error; a cutter whose
 *   placement is singular (a zero scale) is reported with vtkErrorMacro and
 *   the actor is drawn uncut.
 *
 * @code
 * vtkNew<vtkFXCutawayEffect> cutaway;
 * cutaway->AddPlane(0, 1, 0, 0.2);          // cuts y > 0.2, in object coordinates
 * cutaway->CappingOn();
 * vtkFXEffectStack::For(actor)->AddEffect(cutaway);
 * @endcode
 *
 * @sa vtkFXEffect vtkFXTwoSidedLightingEffect vtkFXSideMaterials vtkMapper::AddClippingPlane vtkClipClosedSurface
 */
#ifndef vtkFXCutawayEffect_h
#define vtkFXCutawayEffect_h

#include "vtkFXEffect.h"
#include "vtkFXSideMaterials.h" // the back faces' style
#include "vtkNew.h"             // the back faces' style
#include "vtkSmartPointer.h"    // ... its material
#include "vtkSmartPointer.h"    // cutter matrices
#include "vtkWeakPointer.h"     // cutter props
#include "vtkfxEffectsModule.h" // for the export macro

#include <string>  // the uniform prefixes
#include <utility> // template values
#include <vector>  // the cutters

class vtkMatrix4x4;
class vtkPolyData;
class vtkProp3D;
class vtkProperty;

class VTKFXEFFECTS_EXPORT vtkFXCutawayEffect : public vtkFXEffect
{
public:
  static vtkFXCutawayEffect* New();
  vtkTypeMacro(vtkFXCutawayEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "cutaway"; }

  enum Shapes
  {
    Plane = 0,
    Sphere = 1,
    Box = 2
  };
  enum Spaces
  {
    ObjectSpace = 0, ///< the actor's model coordinates: the cut moves with the actor
    WorldSpace = 1   ///< world coordinates: the actor moves through the cut
  };

  ///@{
  /**
   * Adds a cutter and returns its index. Plane: cuts the points x with
   * N.x > D. Sphere: cuts its inside. Box: cuts its inside. In `space`
   * (default ObjectSpace). Each adds code: one rebuild at the next render.
   */
  int AddPlane(double nx, double ny, double nz, double d, int space = ObjectSpace);
  int AddSphere(double cx, double cy, double cz, double radius, int space = ObjectSpace);
  int AddBox(double xmin, double xmax, double ymin, double ymax, double zmin, double zmax,
    int space = ObjectSpace);
  void RemoveAllCutters();
  int GetNumberOfCutters() const { return static_cast<int>(this->Cutters.size()); }
  int GetCutterShape(int i) const;
  int GetCutterSpace(int i) const;
  /// The shape's numbers: plane N, D; sphere centre, radius; box bounds.
  void GetCutterParameters(int i, double parameters[6]) const;
  /// Changes them (same count as the Add call), without a rebuild.
  void SetCutterParameters(int i, const double* parameters);
  ///@}

  ///@{
  /**
   * Places cutter i: its shape is given in this matrix's local frame, which
   * the matrix maps into the cutter's space (an oriented box, a tilted
   * plane). Default: none (identity). Read on every draw.
   */
  void SetCutterMatrix(int i, vtkMatrix4x4* matrix);
  vtkMatrix4x4* GetCutterMatrix(int i) const;
  ///@}

  ///@{
  /**
   * Carries cutter i on a prop: the prop's matrix places the cutter's frame
   * in world space, so the cutter follows the prop (the book's cutting
   * sphere). The prop is not drawn by this effect. Default: none.
   */
  void SetCutterProp(int i, vtkProp3D* prop);
  vtkProp3D* GetCutterProp(int i) const;
  ///@}

  enum Combinations
  {
    Union = 0,       ///< cut what any cutter cuts
    Intersection = 1 ///< cut what every cutter cuts
  };

  ///@{
  /** How the cutters combine: Union (default) or Intersection. One rebuild. */
  vtkFXSetCodeClampMacro(Combination, int, Union, Intersection);
  vtkGetMacro(Combination, int);
  static const char* GetCombinationAsString(int combination);
  ///@}

  ///@{
  /** Keep what the cutters' region holds and cut the rest. Default off. One rebuild. */
  vtkFXSetCodeMacro(Invert, bool);
  vtkGetMacro(Invert, bool);
  vtkBooleanMacro(Invert, bool);
  ///@}

  ///@{
  /**
   * The back faces' material (scalar colouring kept), or none (default): back
   * faces as VTK draws them. Setting or clearing it rebuilds once; its values
   * are read on every draw.
   */
  virtual void SetBackProperty(vtkProperty* property);
  vtkProperty* GetBackProperty() const;
  ///@}

  ///@{
  /**
   * What the back faces of a scalar-coloured actor show, with a
   * BackProperty: its colours (vtkFXSideMaterials::MaterialColors,
   * default: the inside in its own colour, the outside keeps the scalars),
   * the scalars too (ScalarColors) or the scalars tinted by it
   * (ScalarsTimesMaterial). One rebuild.
   */
  virtual void SetBackColoring(int coloring);
  int GetBackColoring() const;
  ///@}

  enum CullingModes
  {
    NoCulling = 0,
    BackCulling = 1, ///< discard back faces (the mesh's back, whatever the transform)
    FrontCulling = 2 ///< discard front faces
  };

  ///@{
  /** Which faces to discard: NoCulling (default), BackCulling, FrontCulling. No rebuild. */
  vtkSetClampMacro(Culling, int, NoCulling, FrontCulling);
  vtkGetMacro(Culling, int);
  static const char* GetCullingAsString(int culling);
  ///@}

  ///@{
  /** Caps on cut closed surfaces. Default off. One rebuild. */
  vtkFXSetCodeMacro(Capping, bool);
  vtkGetMacro(Capping, bool);
  vtkBooleanMacro(Capping, bool);
  ///@}

  ///@{
  /** The caps' colour (their diffuse and ambient colour). Default 0.9, 0.75, 0.3. */
  vtkSetVector3Macro(CapColor, double);
  vtkGetVector3Macro(CapColor, double);
  ///@}

  ///@{
  /**
   * Hatching on the caps: a dark diagonal line every CapHatching pixels, in
   * [0, 1000]; 0 (default) for none.
   */
  vtkSetClampMacro(CapHatching, double, 0.0, 1000.0);
  vtkGetMacro(CapHatching, double);
  ///@}

  /// Whether `mesh` is closed (watertight once coincident points are merged).
  static bool IsClosed(vtkPolyData* mesh);

  /**
   * GLSL for a stage that measures along view rays and cannot discard (the
   * resolve of vtkFXBodyThicknessPass): the cutters' uniforms, their names
   * starting with `prefix`, and `float <prefix>cutFraction(vec3 O, vec3 D)`,
   * the fraction of the segment O + t D, t in [0, 1], in view coordinates,
   * that the cutaway removes (0 while a cutter is singular). Its uniforms
   * are set by SetUniforms and SetRendererUniforms with the same prefix. The
   * effect's own shader has the function when an effect on the actor
   * measures paths (vtkFXShaderCode::Context::PathMeasurement): then, while
   * measured, it keeps the fragments it would discard, marked, and adds the
   * fraction it removes of the ray to each fragment.
   */
  std::string GetCutFractionCode(const std::string& prefix) const override;

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  ///@{
  /**
   * Idle (no code) when, judged from the mesh's bounds and the cutters'
   * placement, the cutters cut nothing and there is no culling, back
   * material or capping; hiding the actor (not rasterized) when they cut all
   * of it.
   */
  bool IsIdle(vtkActor* actor) override;
  bool HidesActor(vtkActor* actor) override;
  ///@}
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;

protected:
  vtkFXCutawayEffect();
  ~vtkFXCutawayEffect() override;

  struct Cutter
  {
    int Shape = Plane;
    int Space = ObjectSpace;
    double Parameters[6] = { 0, 0, 0, 0, 0, 0 };
    vtkSmartPointer<vtkMatrix4x4> Matrix;
    vtkWeakPointer<vtkProp3D> Prop;
  };
  int AddCutter(int shape, int space, const double* parameters, int count);
  bool CheckIndex(int i) const;
  /// The list of cutters changed: new uniform names, new code.
  void CuttersChanged();
  /// What the cutters do to `actor`'s mesh, from its bounds: CutsNothing and
  /// CutsAll only when certain (the bounds' hull against each convex region).
  enum CutStates
  {
    CutsSome,
    CutsNothing,
    CutsAll
  };
  int CutState(vtkActor* actor) const;
  ///@{
  /// Code stages: the cutters' uniforms; the ray's interval in each cutter's
  /// region (vec2 I<k>, from O and D in view coordinates); the cut fraction.
  /// Section `name` of vtkFXCutawayTemplate.glsl, filled with `values` and the prefix `p`.
  std::string Section(const char* name, const std::string& p,
    std::vector<std::pair<std::string, std::string>> values = {}) const;
  std::string CutterDeclarations(const std::string& p) const;
  std::string IntervalCode(const std::string& p) const;
  std::string CutFractionFunction(const std::string& p) const;
  ///@}
  /// The cutter's frame in world coordinates into `place`; false when it is singular.
  static bool PlaceCutter(
    const Cutter& c, vtkActor* actor, vtkMatrix4x4* place, double& determinant);

  std::vector<Cutter> Cutters;
  int Combination = Union;
  bool Invert = false;
  int Culling = NoCulling;
  bool Capping = false;
  double CapColor[3] = { 0.9, 0.75, 0.3 };
  double CapHatching = 0.0;
  vtkFXSideMaterials BackStyle;
  vtkSmartPointer<vtkProperty> BackProperty;
  int BackColoring = vtkFXSideMaterials::MaterialColors;
  std::string Prefix, BackPrefix; // the back style's uniform prefix, made once per prefix

  // the closedness of the last input, by pointer and modification time
  vtkPolyData* ClosedInput = nullptr;
  vtkMTimeType ClosedTime = 0;
  bool ClosedResult = false;
  bool ReportedSingular = false; // a singular cutter is reported once until it is fixed

private:
  vtkFXCutawayEffect(const vtkFXCutawayEffect&) = delete;
  void operator=(const vtkFXCutawayEffect&) = delete;
};

#endif
