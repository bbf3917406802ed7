#include "vtkFXEffectStack.h"

#include "vtkCallbackCommand.h" // leaving a dying actor
#include "vtkCollection.h"      // GetEnabledEffects
#include "vtkCommand.h"         // DeleteEvent

#include "vtkAbstractMapper.h"                 // its information
#include "vtkActor.h"                          // the actor given to the effects
#include "vtkAssembly.h"                       // parts keep their effects in its keys
#include "vtkFXDrawScale.h"                    // how the actor is drawn now
#include "vtkFXEffect.h"                       // the effects
#include "vtkFXFrameReport.h"                  // the accuracy budget, and the choices made
#include "vtkFXMeshTurns.h"                    // DrawScale: the mesh's spans
#include "vtkFXShaderComposer.h"               // the merge
#include "vtkInformation.h"                    // the actor's property keys
#include "vtkInformationIntegerKey.h"          // MapperMergesEffects
#include "vtkInformationObjectBaseVectorKey.h" // RenderPasses()
#include "vtkMatrix4x4.h"                      // the actor's transform mirrors or not
#include "vtkNew.h"                            // matrices
#include "vtkObjectFactory.h"                  // for vtkStandardNewMacro
#include "vtkProp.h"                           // the owner
#include "vtkRenderer.h"                       // the renderer drawing the actor, for its camera
#include "vtkShaderProgram.h"                  // uniforms
#include "vtkVersionMacros.h"                  // the VTK the shader reading is checked against
#include "vtkfxOpenGL.h"                       // the viewport

#include <algorithm>  // std::find
#include <functional> // std::hash

vtkStandardNewMacro(vtkFXEffectStack);
vtkInformationKeyMacro(vtkFXEffectStack, MapperMergesEffects, Integer);

namespace
{
// A vtkfx mapper calls the stack's merge itself, with its own effects first.
bool MergedByMapper(vtkAbstractMapper* mapper)
{
  vtkInformation* info = mapper ? mapper->GetInformation() : nullptr;
  return info && info->Has(vtkFXEffectStack::MapperMergesEffects());
}

// The uniforms of the shared values (vtkFXShaderCode's Require flags).
void SetSharedUniforms(vtkShaderProgram* program, vtkActor* actor)
{
  if (program->IsUniformUsed("vtkfxMirrored"))
  {
    program->SetUniformi("vtkfxMirrored", actor && actor->GetMatrix()->Determinant() < 0.0 ? 1 : 0);
  }
  if (program->IsUniformUsed("vtkfxViewport"))
  {
    GLint v[4] = { 0, 0, 1, 1 };
    glGetIntegerv(GL_VIEWPORT, v); // the renderer's, set before its props draw
    const float size[2] = { static_cast<float>(std::max(v[2], 1)),
      static_cast<float>(std::max(v[3], 1)) };
    program->SetUniform2f("vtkfxViewport", size);
  }
}

}

//------------------------------------------------------------------------------
vtkFXEffectStack::vtkFXEffectStack()
  : MeshTurns(new vtkfx::MeshTurnsCache)
{
  this->ListTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXEffectStack::~vtkFXEffectStack()
{
  this->LetGoOfHolders();
  this->RemoveAllEffects();
}

namespace
{
// The stack of `owner` among the render passes of `info`.
vtkFXEffectStack* StackIn(vtkInformation* info, vtkProp* owner)
{
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return nullptr;
  }
  const int n = info->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    auto* stack = vtkFXEffectStack::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    if (stack && stack->GetOwner() == owner)
    {
      return stack;
    }
  }
  return nullptr;
}

// The vtkAssembly objects that hold `prop` as a part, at any depth: VTK 9.1's
// vtkAssembly gives each part its own property keys before drawing it
// (vtkAssembly::RenderOpaqueGeometry), so a part's effects live in theirs.
std::vector<vtkAssembly*> AssembliesHolding(vtkProp* prop)
{
  std::vector<vtkAssembly*> found;
  std::vector<vtkProp*> todo{ prop };
  while (!todo.empty() && found.size() < 64) // 64: a bound against a cycle
  {
    vtkProp* p = todo.back();
    todo.pop_back();
    for (int c = 0; c < p->GetNumberOfConsumers(); ++c)
    {
      auto* assembly = vtkAssembly::SafeDownCast(p->GetConsumer(c));
      if (assembly && std::find(found.begin(), found.end(), assembly) == found.end())
      {
        found.push_back(assembly);
        todo.push_back(assembly);
      }
    }
  }
  return found;
}

// `prop`'s property keys, made if it has none.
vtkInformation* KeysOf(vtkProp* prop)
{
  if (!prop->GetPropertyKeys())
  {
    vtkNew<vtkInformation> keys;
    prop->SetPropertyKeys(keys);
  }
  return prop->GetPropertyKeys();
}
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::Find(vtkProp* prop)
{
  if (!prop)
  {
    return nullptr;
  }
  if (vtkFXEffectStack* stack = StackIn(prop->GetPropertyKeys(), prop))
  {
    return stack;
  }
  for (vtkAssembly* assembly : AssembliesHolding(prop))
  {
    if (vtkFXEffectStack* stack = StackIn(assembly->GetPropertyKeys(), prop))
    {
      return stack;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::For(vtkActor* actor)
{
  if (!actor)
  {
    vtkGenericWarningMacro(<< "vtkFXEffectStack::For: no actor given");
    return nullptr;
  }
  if (vtkFXEffectStack* existing = vtkFXEffectStack::Find(actor))
  {
    return existing;
  }
  vtkNew<vtkFXEffectStack> stack;
  stack->Owner = actor;
  // The stack lives as long as its actor (or until Detach): its place in the
  // actor's keys may be taken from it (a vtkAssembly that gains the actor as a
  // part replaces them), and it then takes a place in the new ones.
  stack->Register(nullptr);
  vtkNew<vtkCallbackCommand> changed;
  changed->SetClientData(stack);
  changed->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    auto* me = static_cast<vtkFXEffectStack*>(self);
    if (event == vtkCommand::DeleteEvent)
    {
      me->LetGoOfHolders();
      me->UnRegister(nullptr);
    }
    else
    {
      me->TakePlace();
    }
  });
  stack->OwnerObserver = actor->AddObserver(vtkCommand::ModifiedEvent, changed);
  stack->OwnerDeleteObserver = actor->AddObserver(vtkCommand::DeleteEvent, changed);
  stack->TakePlace();
  actor->Modified();
  return stack;
}

//------------------------------------------------------------------------------
namespace
{
// Whether destroying a vtkInformation keeps one reference of each object in a
// vtkInformationObjectBaseVectorKey: VTK 9.1's Append registers the object and
// stores it in a smart pointer; Remove(info, value) gives both back, the
// information's destruction one. Measured once, whatever the VTK version.
bool DestroyedKeysKeepAReference()
{
  static const bool keeps = [] {
    vtkNew<vtkObject> probe;
    {
      vtkNew<vtkInformation> keys;
      keys->Append(vtkOpenGLRenderPass::RenderPasses(), probe);
    }
    const bool kept = probe->GetReferenceCount() > 1;
    if (kept)
    {
      probe->UnRegister(nullptr);
    }
    return kept;
  }();
  return keeps;
}
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::TakePlace()
{
  vtkProp* owner = this->Owner;
  if (!owner || this->TakingPlace)
  {
    return;
  }
  this->TakingPlace = true; // making keys modifies the owner: no recursion
  const std::vector<vtkAssembly*> assemblies = AssembliesHolding(owner);
  // (built whole: GCC 14 takes a push_back into the empty vector for a free of its storage,
  // -Wfree-nonheap-object, a false warning)
  const std::vector<vtkProp*> holders = assemblies.empty()
    ? std::vector<vtkProp*>{ owner }
    : std::vector<vtkProp*>(assemblies.begin(), assemblies.end());
  // 1. the places that are no longer where the owner is drawn from: keys
  // replaced (an assembly gives a part its own), or the owner's own keys
  // once it is a part
  std::vector<Place> kept;
  int lost = 0;
  for (Place& place : this->Places)
  {
    const bool current = place.Holder && place.Keys &&
      place.Holder->GetPropertyKeys() == place.Keys &&
      std::find(holders.begin(), holders.end(), place.Holder.GetPointer()) != holders.end();
    if (current)
    {
      kept.push_back(place);
    }
    else if (place.Keys)
    {
      place.Keys->Remove(vtkOpenGLRenderPass::RenderPasses(), this);
    }
    else
    {
      lost += DestroyedKeysKeepAReference() ? 1 : 0; // destroyed with the stack in them
    }
  }
  this->Places.swap(kept);
  // 2. a place in the keys of each holder that has none
  for (vtkProp* holder : holders)
  {
    vtkInformation* keys = KeysOf(holder);
    if (StackIn(keys, owner) != this)
    {
      keys->Append(vtkOpenGLRenderPass::RenderPasses(), this);
      this->Places.push_back({ holder, keys });
    }
  }
  this->TakingPlace = false;
  for (int i = 0; i < lost; ++i)
  {
    this->UnRegister(nullptr); // For's reference keeps the stack alive
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::LetGoOfHolders()
{
  std::vector<Place> places;
  places.swap(this->Places);
  const bool alive = this->GetReferenceCount() > 0; // not from the destructor
  if (alive)
  {
    this->Register(nullptr); // alive through the removals
  }
  this->TakingPlace = true; // the holders' Modified must not bring it back
  int lost = 0;
  for (Place& place : places)
  {
    if (place.Keys && StackIn(place.Keys, this->Owner) == this)
    {
      place.Keys->Remove(vtkOpenGLRenderPass::RenderPasses(), this);
      if (place.Keys->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
      {
        place.Keys->Remove(vtkOpenGLRenderPass::RenderPasses());
      }
      if (place.Holder)
      {
        place.Holder->Modified();
      }
    }
    else if (!place.Keys)
    {
      lost += DestroyedKeysKeepAReference() ? 1 : 0;
    }
  }
  this->TakingPlace = false;
  if (alive)
  {
    for (int i = 0; i < lost; ++i)
    {
      this->UnRegister(nullptr);
    }
    this->UnRegister(nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Detach(vtkActor* actor)
{
  vtkFXEffectStack* stack = vtkFXEffectStack::Find(actor);
  if (!stack)
  {
    return;
  }
  actor->RemoveObserver(stack->OwnerObserver);
  actor->RemoveObserver(stack->OwnerDeleteObserver);
  stack->OwnerObserver = stack->OwnerDeleteObserver = 0;
  stack->LetGoOfHolders();
  actor->Modified();
  stack->UnRegister(nullptr); // For's reference: the stack goes now
}

//------------------------------------------------------------------------------
vtkProp* vtkFXEffectStack::GetOwner() const
{
  return this->Owner;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::DrawsFor(vtkProp* prop) const
{
  // The owner itself, or a prop drawn on its behalf: a vtkFollower's or
  // vtkLODActor's device actor, which carries the owner's keys and is in no
  // renderer. The other parts of an assembly carry its keys too, with every
  // part's stack among them: each stack draws for its own part only.
  return !this->Owner || prop == this->Owner || !prop || prop->GetNumberOfConsumers() == 0;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::ListModified()
{
  this->ListTime.Modified();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::AddEffect(vtkFXEffect* effect)
{
  this->InsertEffect(this->GetNumberOfEffects(), effect);
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::InsertEffect(int index, vtkFXEffect* effect)
{
  if (!effect)
  {
    vtkErrorMacro(<< "InsertEffect: no effect given");
    return;
  }
  effect->Register(this);
  this->RemoveEffect(effect);
  index = std::max(0, std::min(index, this->GetNumberOfEffects()));
  this->Effects.insert(this->Effects.begin() + index, effect);
  this->ListModified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveEffect(vtkFXEffect* effect)
{
  auto it = std::find(this->Effects.begin(), this->Effects.end(), effect);
  if (it != this->Effects.end())
  {
    this->Effects.erase(it);
    this->IdleReported.erase(effect);
    effect->UnRegister(this);
    this->ListModified();
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveAllEffects()
{
  while (!this->Effects.empty())
  {
    this->RemoveEffect(this->Effects.back());
  }
}

//------------------------------------------------------------------------------
vtkFXEffect* vtkFXEffectStack::GetEffect(int index) const
{
  return index >= 0 && index < this->GetNumberOfEffects() ? this->Effects[index] : nullptr;
}

//------------------------------------------------------------------------------
std::vector<vtkFXEffect*> vtkFXEffectStack::EnabledEffects() const
{
  std::vector<vtkFXEffect*> enabled;
  for (vtkFXEffect* effect : this->Effects)
  {
    if (effect->GetEnabled())
    {
      enabled.push_back(effect);
    }
  }
  return enabled;
}

//------------------------------------------------------------------------------
std::vector<vtkFXEffect*> vtkFXEffectStack::ActiveEffects(vtkActor* actor)
{
  std::vector<vtkFXEffect*> active;
  bool hides = false;
  for (vtkFXEffect* effect : this->EnabledEffects())
  {
    if (!actor || !effect->IsIdle(actor))
    {
      active.push_back(effect);
      hides = hides || (actor && effect->HidesActor(actor));
      this->IdleReported.erase(effect);
      continue;
    }
    // idle because of how the actor is set up: said once, never silent
    const std::string why = effect->GetIdleReason(actor);
    if (why.empty())
    {
      this->IdleReported.erase(effect);
    }
    else if (this->IdleReported[effect] != why)
    {
      this->IdleReported[effect] = why;
      vtkWarningMacro(<< effect->GetEffectName() << " on " << actor->GetClassName() << " (" << actor
                      << ") changes nothing: " << why);
    }
  }
  const bool pixel = actor && !active.empty() && this->ViewFromPixelPossible &&
    this->ViewVectorSource != InterpolatedViewVector &&
    vtkfx::ViewFromPixelPays(actor, this->ViewFromPixel, this->ViewVectorSource == PixelViewVector);
  // the effects with cheaper variants weigh the actor's scale on screen
  // against the accuracy budget; the scale is measured only for them
  std::vector<int> variants(active.size(), 0);
  bool measured = false;
  vtkFXShaderCode::DrawScale scale;
  vtkRenderer* renderer = nullptr;
  double tolerance = this->Tolerance;
  for (size_t i = 0; actor && i < active.size(); ++i)
  {
    if (active[i]->UsesDrawScale())
    {
      if (!measured)
      {
        scale = vtkfx::MeasureDrawScale(actor, *this->MeshTurns);
        renderer = vtkfx::RendererDrawing(actor);
        tolerance = tolerance >= 0.0 ? tolerance : vtkFXFrameReport::ToleranceFor(renderer);
        measured = true;
      }
      const vtkFXEffect::Choice choice =
        active[i]->ChooseVariant(actor, scale, tolerance, this->Variant(active[i]));
      variants[i] = choice.Variant;
      if (vtkFXFrameReport* report = vtkFXFrameReport::For(renderer))
      {
        report->Record(
          actor, active[i]->GetEffectName(), choice.Mode, choice.Reason, choice.Bound, tolerance);
      }
    }
  }
  if (active != this->LastActive || hides != this->LastHides || pixel != this->ViewFromPixel ||
    variants != this->LastVariants)
  {
    // the code changes with the set: the mapper rebuilds (or finds the
    // shader in its cache) once, not every frame
    this->LastActive = active;
    this->LastHides = hides;
    this->ViewFromPixel = pixel;
    this->LastVariants = variants;
    this->ActiveTime.Modified();
  }
  return active;
}

//------------------------------------------------------------------------------
int vtkFXEffectStack::Variant(vtkFXEffect* effect) const
{
  auto at = std::find(this->LastActive.begin(), this->LastActive.end(), effect);
  return at != this->LastActive.end()
    ? this->LastVariants[static_cast<size_t>(at - this->LastActive.begin())]
    : 0;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetTolerance(double tolerance)
{
  if (!(tolerance < 0.0 || tolerance <= 1.0)) // NaN or above 1
  {
    vtkErrorMacro(<< "tolerance: " << tolerance << " is not a colour difference in [0, 1] (or "
                  << "negative: the renderer's); it stays " << this->Tolerance);
    return;
  }
  tolerance = tolerance < 0.0 ? -1.0 : tolerance;
  if (tolerance != this->Tolerance)
  {
    this->Tolerance = tolerance;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFXEffectStack::GetShaderStageMTime()
{
  if (auto* owner = vtkActor::SafeDownCast(this->Owner))
  {
    this->ActiveEffects(owner); // before each draw: an effect may have become idle
  }
  vtkMTimeType time = std::max(this->ListTime.GetMTime(), this->ActiveTime.GetMTime());
  for (vtkFXEffect* effect : this->Effects)
  {
    time = std::max(time, effect->GetCodeMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
vtkActor* vtkFXEffectStack::ActorFor(vtkProp* prop) const
{
  // a vtkFollower's device actor is drawn for the stack's owner
  auto* owner = vtkActor::SafeDownCast(this->Owner);
  return owner ? owner : vtkActor::SafeDownCast(prop);
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Render(const vtkRenderState*)
{
  vtkErrorMacro(<< "a vtkFXEffectStack belongs to an actor (vtkFXEffectStack::For(actor)), "
                   "not to vtkRenderer::SetPass");
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PreReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!MergedByMapper(mapper) && this->DrawsFor(prop))
  {
    this->Pre(this->ActiveEffects(this->ActorFor(prop)), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Pre(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (effects.empty())
  {
    return; // VTK's own shaders, untouched
  }
  if (!vtkfx::ShaderComposer::InsertTags(effects, vs, gs, fs, mapper, prop))
  {
    std::string names;
    for (vtkFXEffect* effect : effects)
    {
      names += (names.empty() ? "" : ", ") + std::string(effect->GetEffectName());
    }
    // vtkPointGaussianMapper draws through a helper of this name (VTK 9.1 to 9.3)
    const bool splats = mapper && mapper->IsA("vtkOpenGLPointGaussianMapperHelper");
    vtkErrorMacro(<< "the effects on " << prop->GetClassName() << " (" << prop << ") are left out ("
                  << names << "): "
                  << (splats ? "vtkPointGaussianMapper draws its splats with shaders of its own, "
                               "which effects cannot enter"
                             : "its shader templates lack VTK's tags (replaced whole by a "
                               "vtkShaderProperty?)"));
  }
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!MergedByMapper(mapper) && this->DrawsFor(prop))
  {
    this->Post(this->ActiveEffects(this->ActorFor(prop)), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------

//------------------------------------------------------------------------------
void vtkFXEffectStack::Post(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  using vtkfx::ShaderComposer;
  if (effects.empty() || !ShaderComposer::HasTags(fs))
  {
    return;
  }
  std::vector<int> variants;
  variants.reserve(effects.size());
  for (vtkFXEffect* effect : effects)
  {
    variants.push_back(this->Variant(effect));
  }
  const ShaderComposer::Composed out =
    ShaderComposer::Compose(effects, variants, this->ViewFromPixel, vs, gs, fs, mapper, prop);
  if (out.Outcome == ShaderComposer::Composed::Unreadable)
  {
    if (!this->ReportedUnreadable)
    {
      vtkErrorMacro(<< "vtkfx reads the shaders VTK " << ShaderComposer::WrittenForVTK()
                    << " generates, and this VTK (" << VTK_VERSION << ") generated one it cannot "
                    << "read: " << out.Problem << ". The effects on " << prop->GetClassName()
                    << " (" << prop << ") are left out; vtkFXShaderComposer's ReadVTKShaders "
                    << "needs updating");
      this->ReportedUnreadable = true;
    }
    ShaderComposer::RemoveAllTags(vs, gs, fs);
    return;
  }
  if (out.Outcome == ShaderComposer::Composed::Merged)
  {
    // ActiveEffects weighs V from the pixel before each draw only where it could be taken
    this->ViewFromPixelPossible = out.ViewFromPixelPossible;
    if (!this->UseIfItCompiles(out.VS, out.GS, out.FS, out.Names, prop))
    {
      ShaderComposer::RemoveAllTags(vs, gs, fs);
      return;
    }
  }
  vs = out.VS;
  gs = out.GS;
  fs = out.FS;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::UseIfItCompiles(const std::string& vs, const std::string& gs,
  const std::string& fs, const std::string& names, vtkProp* prop)
{
  // Stage 8: each new configuration compiled once before VTK does; on
  // failure, reported, and the actor drawn without effects.
  const size_t key = std::hash<std::string>()(vs + "\x1f" + gs + "\x1f" + fs);
  if (this->Compiled.count(key))
  {
    return true;
  }
  if (this->Failed.count(key))
  {
    return false;
  }
  std::string stage, log;
  if (vtkfx::ShaderComposer::TestCompile(vs, gs, fs, stage, log))
  {
    this->Compiled.insert(key);
    return true;
  }
  this->Failed.insert(key);
  vtkErrorMacro(<< "effects [" << names << "] on " << prop->GetClassName() << " (" << prop
                << "): the " << stage
                << " shader failed to compile, so the actor is drawn without them."
                << " GLSL log:\n"
                << log);
  return false;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  if (!MergedByMapper(mapper) && this->DrawsFor(prop))
  {
    vtkFXEffectStack::SetUniforms(
      this->ActiveEffects(this->ActorFor(prop)), program, prop, nullptr, this->Owner);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetUniforms(const std::vector<vtkFXEffect*>& effects,
  vtkShaderProgram* program, vtkProp* prop, vtkRenderer* renderer, vtkProp* owner)
{
  // A prop in no renderer is drawn on behalf of the stack's owner (a
  // vtkFollower's device actor, which has no mapper of its own either): the
  // effects then see the owner, with its mapper, input and renderers.
  auto inRenderer = [](vtkProp* p) {
    for (int c = 0; p && c < p->GetNumberOfConsumers(); ++c)
    {
      if (vtkRenderer::SafeDownCast(p->GetConsumer(c)))
      {
        return true;
      }
    }
    return false;
  };
  vtkProp* holder = !inRenderer(prop) && inRenderer(owner) ? owner : prop;
  auto* actor = vtkActor::SafeDownCast(holder);
  SetSharedUniforms(program, actor);
  for (size_t i = 0; i < effects.size(); ++i)
  {
    effects[i]->SetUniforms(program, vtkfx::ShaderComposer::Prefix(i), actor);
  }
  // the renderer drawing the prop, for effects that need its camera
  renderer = renderer ? renderer : vtkfx::RendererDrawing(holder);
  if (program->IsUniformUsed("vtkfxPixelRay"))
  {
    GLint viewport[4] = { 0, 0, 1, 1 };
    glGetIntegerv(GL_VIEWPORT, viewport); // the pixels gl_FragCoord counts
    vtkNew<vtkMatrix4x4> projection;
    float ray[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    if (!vtkfx::DrawnProjection(renderer, projection) ||
      !vtkfx::PixelRay(projection, viewport, ray))
    {
      // ActiveEffects checked this projection before the draw
      vtkGenericWarningMacro(<< "vtkfx: V from the pixel under a projection it does not fit");
    }
    program->SetUniform4f("vtkfxPixelRay", ray);
  }
  for (size_t i = 0; renderer && i < effects.size(); ++i)
  {
    effects[i]->SetRendererUniforms(program, vtkfx::ShaderComposer::Prefix(i), actor, renderer);
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetViewVectorSource(int source)
{
  source = std::min(
    std::max(source, static_cast<int>(AutomaticViewVector)), static_cast<int>(PixelViewVector));
  if (source != this->ViewVectorSource)
  {
    this->ViewVectorSource = source;
    this->ActiveTime.Modified(); // decided again before the next draw
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXEffectStack::GetViewVectorSourceAsString(int source)
{
  return source == InterpolatedViewVector ? "interpolated"
    : source == PixelViewVector           ? "pixel"
                                          : "automatic";
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewVectorSource: " << GetViewVectorSourceAsString(this->ViewVectorSource)
     << (this->ViewFromPixel ? " (from the pixel now)" : "") << "\n";
  os << indent << "Tolerance: " << this->Tolerance
     << (this->Tolerance < 0 ? " (the renderer's)" : "") << "\n";
  os << indent << "Effects (" << this->Effects.size() << ", in composition order):\n";
  for (vtkFXEffect* effect : this->Effects)
  {
    os << indent.GetNextIndent() << effect->GetEffectName()
       << (effect->GetEnabled() ? "" : " (off)") << "\n";
  }
  os << indent << "NumberOfFailedConfigurations: " << this->Failed.size() << "\n";
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::GetEnabledEffects(vtkCollection* effects) const
{
  effects->RemoveAllItems();
  for (vtkFXEffect* effect : this->EnabledEffects())
  {
    effects->AddItem(effect);
  }
}
