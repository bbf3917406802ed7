/**
 * @class   vtkFXGeometryRepresentation
 * @brief   A ParaView surface representation whose actors carry one vtkfx effect.
 *
 * ParaView's Surface representation (vtkGeometryRepresentationWithFaces) with a
 * vtkfx effect attached to its actors through vtkFXEffectStack: the front
 * actor and the back-face actor each get their own instance of the effect.
 * Every MPI rank of pvserver or pvbatch holds its own representation, and the
 * server manager sends every property to all of them, so each rank draws its
 * piece with the same effect before IceT composites the image.
 *
 * The effect is named as vtkfx-render names it ("toon", "silhouette", ...) and
 * its parameters are set by key, as text or numbers; the plugin's
 * ServerManager XML is generated from the same parameter descriptions as
 * vtkfx-render's --effect options (Module/Effects/vtkfxDescriptions.cxx), so
 * a property's range, default and help are written once. The effect is made
 * again from the parameters before the next render after any change; a value
 * the descriptions refuse is reported with vtkErrorMacro, naming the effect
 * and the parameter, and the actors are drawn without the effect until it is
 * mended.
 *
 * A translucent body (translucent-body) is drawn
 * in the translucent step (its actors forced translucent, and ordered
 * compositing asked for) and needs its thickness measured by the vtkfx Render
 * View (vtkFXRenderView) on one rank; in another view, or on several ranks,
 * it is refused with one error and drawn as ParaView's Surface. Sphere shadows
 * (sphere-shadows) fall from the view's vtkfx Sphere Impostors
 * (vtkFXSphereImpostorRepresentation); on several ranks, where each rank
 * holds its own share of the spheres, every rank's spheres are gathered (an
 * MPI all-gather at the start of each frame) into one hidden caster.
 *
 * @sa vtkFXEffectStack vtkGeometryRepresentationWithFaces vtkFXRenderView
 */
#ifndef vtkFXGeometryRepresentation_h
#define vtkFXGeometryRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h"                             // the gathered caster
#include "vtkSmartPointer.h"                    // the effects
#include "vtkWeakPointer.h"                     // the casters gathered from
#include "vtkfxParaViewRepresentationsModule.h" // for the export macro

#include <string>  // names and values
#include <utility> // parameter pairs
#include <vector>  // parameters

class vtkActor;
class vtkFXEffect;
class vtkFXSphereImpostorMapper;
class vtkPVRenderView;
class vtkRenderer;

class VTKFXPARAVIEWREPRESENTATIONS_EXPORT vtkFXGeometryRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkFXGeometryRepresentation* New();
  vtkTypeMacro(vtkFXGeometryRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The effect, by its vtkfx-render name ("toon"). Default: none (the
   * representation draws as ParaView's Surface). Changing it forgets the
   * parameters given so far.
   */
  void SetEffectName(const char* name);
  const char* GetEffectName() const { return this->EffectName.c_str(); }
  ///@}

  ///@{
  /**
   * One parameter of the effect, by its key ("threshold"); numbers are passed
   * on as vtkfx-render would read them. Text: a choice, a list of numbers
   * ("0,0,1,0,1,0,0,0.2"), or the empty string for "not given" (the
   * description's default, which may be words: "the actor's colour"). A
   * number or colour whose default is words and whose values are never
   * negative takes -1 (all three components) for "not given".
   */
  void SetNumberParameter(const char* key, double value);
  void SetIntegerParameter(const char* key, int value);
  void SetVectorParameter(const char* key, double x, double y, double z);
  void SetVector4Parameter(const char* key, double x, double y, double z, double w);
  void SetTextParameter(const char* key, const char* value);
  ///@}

  /// The effect on the front actor, made at the last render (null when none
  /// is named or the parameters are refused).
  vtkFXEffect* GetEffect() const;

  /// How many times the parameters were refused (each time also reported).
  int GetNumberOfRefusals() const { return this->Refusals; }

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkFXGeometryRepresentation();
  ~vtkFXGeometryRepresentation() override;

  /// Makes the effects again if a parameter or an actor's property changed since the last
  /// render.
  void UpdateEffects();
  /// The sphere-shadows effects' casters: the view's visible sphere impostors, or on several
  /// ranks the one caster of every rank's spheres (GatherSpheres at each frame's start).
  void UpdateCasters(vtkPVRenderView* view);
  void GatherSpheres();
  /// True for an effect that needs its body measured (vtkFXEffect::MeasuresPaths).
  bool MeasuresBody() const;
  /// A measured body is translucent: ParaView composites it in visibility order.
  bool NeedsOrderedCompositing() override;
  void SetParameter(const std::string& key, const std::string& value);
  bool NotGiven(const std::string& key, double value) const;
  void DetachEffects();

  std::string EffectName;
  std::vector<std::pair<std::string, std::string>> Parameters; ///< given, in order
  bool EffectsDirty = false;
  vtkMTimeType PropertiesTime = 0; ///< the actors' properties when the effects were made
  int Refusals = 0;
  std::string Refusal; ///< why a body cannot be measured in its view, reported once
  std::vector<vtkWeakPointer<vtkActor>> GatherFrom; ///< this rank's casters
  std::vector<double> Gathered;                     ///< every rank's spheres: X, Y, Z, radius
  vtkNew<vtkFXSphereImpostorMapper> GatheredMapper;
  vtkNew<vtkActor> GatheredCaster;
  vtkRenderer* GatherRenderer = nullptr; ///< observed at each frame's start
  unsigned long GatherObserver = 0;
  vtkSmartPointer<vtkFXEffect> FrontEffect;
  vtkSmartPointer<vtkFXEffect> BackEffect;

private:
  vtkFXGeometryRepresentation(const vtkFXGeometryRepresentation&) = delete;
  void operator=(const vtkFXGeometryRepresentation&) = delete;
};

#endif
