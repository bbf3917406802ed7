/**
 * @class   vtkFXEffectStack
 * @brief   The ordered effects of one actor, merged into its shaders.
 *
 * A VTK application enables effects on an actor it already has, with VTK's
 * own vtkPolyDataMapper:
 *
 * @code
 * vtkNew<vtkFXSilhouetteEffect> silhouette;
 * vtkFXEffectStack::For(actor)->AddEffect(silhouette);
 * @endcode
 *
 * The stack is a vtkOpenGLRenderPass that is never installed on a renderer:
 * it lives in the actor's vtkOpenGLRenderPass::RenderPasses() information
 * key, where vtkOpenGLPolyDataMapper looks for shader hooks on every build
 * and draw. That gives the two-phase substitution of vtkSSAOPass: before
 * VTK's own replacements (PreReplaceShaderValues) the stack inserts private
 * tags next to VTK's (`//VTKFX::Dec`, `//VTKFX::PreLight::Impl`, ...); after
 * them (PostReplaceShaderValues), knowing what VTK generated (lit or not,
 * point normals or not, a geometry shader for edges or not), it fills the tags
 * with the code of every enabled effect, in the stack's order. Effects that
 * touch the same point all take effect, in that order. Uniforms are set in
 * SetShaderParameters on every draw; GetShaderStageMTime tells the mapper to
 * rebuild only when an effect's code changed (a mode, Enabled, the list).
 *
 * VTK's vtkShaderProperty is not used: it keys replacements by tag string, so
 * they apply in alphabetical order and a second replacement of a tag
 * overwrites the first; the stack owns the merge instead.
 *
 * Where the stack lives: in the actor's property keys, or, for a part of a
 * vtkAssembly, in the assembly's (VTK gives each part its assembly's keys as
 * it draws it); a part added to an assembly after its effects moves them
 * there itself. The other parts of an assembly see the stack and are drawn as
 * VTK draws them: a stack draws for its own actor only (and for the device
 * actor a vtkFollower or vtkLODActor draws it through).
 *
 * Guarantees:
 * - With no enabled effect the shaders are VTK's own, character for character.
 * - An effect that is idle because of how the actor is set up (its lighting
 *   off, for an effect that shapes VTK's lighting) says so once with a
 *   warning naming the effect, the actor and the reason
 *   (vtkFXEffect::GetIdleReason): no effect does nothing silently.
 * - The generated code holds only what the enabled effects and modes need.
 * - The merged shaders are compiled once per new configuration before VTK
 *   uses them; if one fails, the stack reports the effects, the stage and the
 *   GLSL log through vtkErrorMacro and the actor is drawn without effects
 *   (until the configuration changes).
 * - VTK's generated shader text is read in one function (ReadVTKShaders in
 *   vtkFXShaderComposer.cxx), written for VTK 9.1 and checked on 9.3 and
 *   9.7; if a VTK's shaders lack what it relies on, one error names the VTK
 *   version and what is missing, and the actor is drawn without effects.
 *
 * The merge is the shader composer's (vtkfx::ShaderComposer, private:
 * vtkFXShaderComposer.h), in named stages as vtkOpenGLPolyDataMapper::
 * ReplaceShaderValues runs its own: InsertTags before VTK's replacements;
 * after them ReadVTKShaders, CollectCode, PlanSharedValues, EmitVertex,
 * EmitFragment, EmitGeometry, FillTags, then the stack's UseIfItCompiles
 * (the trial compile, once per configuration). How the actor is drawn now
 * (its renderer, projection, draw scale) is read by vtkFXDrawScale.h.
 *
 * vtkFXPolyDataMapper embeds a stack of its own for pipelines built around a
 * vtkfx mapper; on an actor drawn by one, the mapper's effects come first and
 * the actor's after them, merged by the mapper.
 *
 * @sa vtkFXEffect vtkFXShaderCode vtkFXPolyDataMapper vtkOpenGLRenderPass
 */
#ifndef vtkFXEffectStack_h
#define vtkFXEffectStack_h

#include "vtkOpenGLRenderPass.h"
#include "vtkWeakPointer.h"     // the actor the stack was made for
#include "vtkfxEffectsModule.h" // for the export macro

#include <map>    // the reasons warned
#include <memory> // the mesh measure, private
#include <set>    // the configurations already compiled
#include <string> // shader sources
#include <vector> // the effects

class vtkActor;
class vtkCollection;
class vtkFXEffect;
class vtkInformation;
class vtkInformationIntegerKey;
class vtkProp;
class vtkRenderer;
namespace vtkfx
{
class MeshTurnsCache;
}

class VTKFXEFFECTS_EXPORT vtkFXEffectStack : public vtkOpenGLRenderPass
{
public:
  static vtkFXEffectStack* New();
  vtkTypeMacro(vtkFXEffectStack, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The stack attached to `actor`: For creates and attaches one if there is
   * none (the actor's property keys hold the reference); Find returns nullptr
   * then. Detach removes it (the actor's shaders become VTK's own again).
   */
  static vtkFXEffectStack* For(vtkActor* actor);
  static vtkFXEffectStack* Find(vtkProp* prop);
  static void Detach(vtkActor* actor);
  /// The actor For() made the stack for (null for a vtkfx mapper's own stack).
  vtkProp* GetOwner() const;
  ///@}

  ///@{
  /**
   * The effects, in composition order: an effect's code runs after the code
   * of the effects before it at every insertion point. Adding an effect that
   * is already in the stack moves it to the end.
   */
  void AddEffect(vtkFXEffect* effect);
  void InsertEffect(int index, vtkFXEffect* effect);
  void RemoveEffect(vtkFXEffect* effect);
  void RemoveAllEffects();
  int GetNumberOfEffects() const { return static_cast<int>(this->Effects.size()); }
  vtkFXEffect* GetEffect(int index) const;
  /// The effects that are on, in order: those that contribute code.
  std::vector<vtkFXEffect*> EnabledEffects() const;
  /**
   * The enabled effects that are not idle on `actor` now (vtkFXEffect::
   * IsIdle): those whose code is in its shaders this frame. A change of this
   * set counts as a code change (GetShaderStageMTime).
   */
  std::vector<vtkFXEffect*> ActiveEffects(vtkActor* actor);
  /// EnabledEffects in a collection (the form Python reaches).
  void GetEnabledEffects(vtkCollection* effects) const;
  ///@}

  enum ViewVectorSources
  {
    AutomaticViewVector = 0,
    InterpolatedViewVector = 1,
    PixelViewVector = 2
  };
  ///@{
  /**
   * How the fragment shader has vtkfxV, the direction to the viewer, where
   * the effects need V and not the view-space position (the silhouette on an
   * unlit actor with point normals; lit shaders interpolate the position
   * anyway). Both are exact at the pixel centre:
   * - InterpolatedViewVector: from the interpolated view-space position (three
   *   varyings a vertex);
   * - PixelViewVector: from gl_FragCoord and the projection (no varying, one
   *   multiply-add a fragment). Only under projections whose view rays meet
   *   at the eye or are parallel (VTK's cameras, off-axis window centres
   *   included; not VTK's view shear or stereo shear): otherwise interpolated.
   * - AutomaticViewVector (the default): from the pixel where the actor has
   *   at least 4 triangles for each pixel its bounds cover on screen (back
   *   to interpolated below 2), decided before each draw. On llvmpipe the
   *   interpolated position is cheaper on larger triangles and the pixel
   *   cheaper on smaller ones (bench rows "silhouette sphere").
   */
  void SetViewVectorSource(int source);
  int GetViewVectorSource() const { return this->ViewVectorSource; }
  void SetViewVectorSourceToAutomatic() { this->SetViewVectorSource(AutomaticViewVector); }
  void SetViewVectorSourceToInterpolated() { this->SetViewVectorSource(InterpolatedViewVector); }
  void SetViewVectorSourceToPixel() { this->SetViewVectorSource(PixelViewVector); }
  static const char* GetViewVectorSourceAsString(int source);
  ///@}

  ///@{
  /**
   * The accuracy budget for this actor's effects, in colour units in [0, 1]
   * (see vtkFXFrameReport), replacing the renderer's; negative (the default,
   * -1): the renderer's tolerance (vtkFXFrameReport::SetTolerance, 1/255
   * unless set). Above 1 or not a number: an error, and the value is kept.
   */
  void SetTolerance(double tolerance);
  double GetTolerance() const { return this->Tolerance; }
  ///@}
  /**
   * How many times a merged configuration failed to compile (each is
   * reported once).
   */
  int GetNumberOfFailedConfigurations() const { return static_cast<int>(this->Failed.size()); }

  ///@{
  /**
   * For a mapper that merges effects itself (vtkFXPolyDataMapper): the key
   * it sets in its own information (vtkAlgorithm::GetInformation) so that
   * the actor's stack steps aside, and the merge it calls from its
   * ReplaceShaderValues (Pre before VTK's replacements, Post after them) and
   * its shader parameters (SetUniforms; `renderer` may be null: the stack
   * finds it).
   */
  static vtkInformationIntegerKey* MapperMergesEffects();
  void Pre(const std::vector<vtkFXEffect*>& effects, std::string& vs, std::string& gs,
    std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop);
  void Post(const std::vector<vtkFXEffect*>& effects, std::string& vs, std::string& gs,
    std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop);
  static void SetUniforms(const std::vector<vtkFXEffect*>& effects, vtkShaderProgram* program,
    vtkProp* prop, vtkRenderer* renderer, vtkProp* owner = nullptr);
  ///@}

  /// Not a renderer pass: reports an error if installed with vtkRenderer::SetPass.
  void Render(const vtkRenderState* s) override;

  ///@{
  /// The mapper's hooks (see the class description).
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;
  ///@}

protected:
  vtkFXEffectStack();
  ~vtkFXEffectStack() override;

private:
  vtkFXEffectStack(const vtkFXEffectStack&) = delete;
  void operator=(const vtkFXEffectStack&) = delete;

  void ListModified();
  vtkActor* ActorFor(vtkProp* prop) const;
  bool UseIfItCompiles(const std::string& vs, const std::string& gs, const std::string& fs,
    const std::string& names, vtkProp* prop);

  std::vector<vtkFXEffect*> Effects;                // registered references
  vtkTimeStamp ListTime;                            // the list or the order changed
  std::set<size_t> Compiled;                        // hashes of merged sources that compiled
  std::set<size_t> Failed;                          // ... and of those that did not
  std::vector<vtkFXEffect*> LastActive;             // ActiveEffects' last answer
  std::map<vtkFXEffect*, std::string> IdleReported; // the idle effects' reasons, as warned
  bool LastHides = false;
  vtkTimeStamp ActiveTime;       // ... changed
  std::vector<int> LastVariants; // ... and the variant each chose (vtkFXEffect::ChooseVariant)
  int Variant(vtkFXEffect* effect) const;
  double Tolerance = -1.0;                          // < 0: the renderer's (vtkFXFrameReport)
  std::unique_ptr<vtkfx::MeshTurnsCache> MeshTurns; // the actor's mesh, for DrawScale
  bool ViewFromPixel = false;        // whether V comes from the pixel for the actor now
  bool ViewFromPixelPossible = true; // the last merge needed V alone (true before the first)
  int ViewVectorSource = AutomaticViewVector;
  bool ReportedUnreadable = false; // VTK's shaders were not as ReadVTKShaders expects
  // The actor For() made this stack for. VTK may draw it through another
  // actor: vtkFollower (vedo's Mesh is one) renders a device actor that
  // carries the follower's keys but is in no renderer.
  vtkWeakPointer<vtkProp> Owner;
  unsigned long OwnerObserver = 0;       // the owner's ModifiedEvent: TakePlace
  unsigned long OwnerDeleteObserver = 0; // the owner's DeleteEvent: the stack leaves its keys
  // Where the stack is: in its owner's keys, or in those of the assemblies holding it as
  // a part (they give their keys to their parts as they draw them)
  struct Place
  {
    vtkWeakPointer<vtkProp> Holder;
    vtkWeakPointer<vtkInformation> Keys;
  };
  std::vector<Place> Places;
  bool TakingPlace = false;
  void TakePlace();      // into the keys the owner is drawn with, where it is not yet
  void LetGoOfHolders(); // out of every holder's keys
  bool DrawsFor(vtkProp* prop) const;
};

#endif
