#include "vtkFXEffectStack.h"

#include "vtkCallbackCommand.h" // leaving a dying actor
#include "vtkCollection.h"      // GetEnabledEffects
#include "vtkCommand.h"         // DeleteEvent

#include "vtkAbstractMapper.h"                 // its information
#include "vtkActor.h"                          // the actor given to the effects
#include "vtkFXDrawScale.h"                    // how the actor is drawn now
#include "vtkFXEffect.h"                       // the effects
#include "vtkFXMeshTurns.h"                    // DrawScale: the mesh's spans
#include "vtkFXShaderComposer.h"               // the merge
#include "vtkInformation.h"                    // the actor's property keys
#include "vtkInformationIntegerKey.h"          // MapperMergesEffects
#include "vtkInformationObjectBaseVectorKey.h" // RenderPasses()
#include "vtkMatrix4x4.h"                      // the actor's transform mirrors or not
#include "vtkNew.h"                            // matrices
#include "vtkObjectFactory.h"                  // for vtkStandardNewMacro
#include "vtkRenderer.h"                       // the renderer drawing the actor, for its camera
#include "vtkShaderProgram.h"                  // uniforms
#include "vtkVersionMacros.h"                  // the VTK the shader reading is checked against
#include "vtk_glew.h"                          // the viewport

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
  this->RemoveAllEffects();
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::Find(vtkProp* prop)
{
  vtkInformation* info = prop ? prop->GetPropertyKeys() : nullptr;
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return nullptr;
  }
  const int n = info->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    if (auto* stack =
          vtkFXEffectStack::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i)))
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
  vtkInformation* info = actor->GetPropertyKeys();
  if (!info)
  {
    vtkNew<vtkInformation> keys;
    actor->SetPropertyKeys(keys);
    info = keys;
  }
  vtkNew<vtkFXEffectStack> stack;
  stack->Owner = actor;
  info->Append(vtkOpenGLRenderPass::RenderPasses(), stack);
  // VTK 9.1's vtkInformationObjectBaseVectorKey::Append takes two references;
  // Remove(info, value) gives both back, but destroying the information gives
  // back one, so a stack left on a dying actor leaked (LeakSanitizer). The
  // stack takes itself off when the actor goes, if no other prop shares the
  // actor's keys (vtkProp::ShallowCopy shares them).
  vtkNew<vtkCallbackCommand> release;
  release->SetClientData(stack);
  release->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    vtkInformation* keys = static_cast<vtkProp*>(caller)->GetPropertyKeys();
    if (keys && keys->GetReferenceCount() == 1)
    {
      keys->Remove(vtkOpenGLRenderPass::RenderPasses(), static_cast<vtkFXEffectStack*>(self));
    }
  });
  stack->OwnerObserver = actor->AddObserver(vtkCommand::DeleteEvent, release);
  actor->Modified();
  return stack;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Detach(vtkActor* actor)
{
  vtkFXEffectStack* stack = vtkFXEffectStack::Find(actor);
  if (!stack)
  {
    return;
  }
  actor->RemoveObserver(stack->OwnerObserver); // the stack leaves by Remove, balanced
  stack->OwnerObserver = 0;
  vtkInformation* info = actor->GetPropertyKeys();
  info->Remove(vtkOpenGLRenderPass::RenderPasses(), stack);
  if (info->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    info->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
  actor->Modified();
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
    }
  }
  const bool pixel = actor && !active.empty() && this->ViewFromPixelPossible &&
    this->ViewVectorSource != InterpolatedViewVector &&
    vtkfx::ViewFromPixelPays(actor, this->ViewFromPixel, this->ViewVectorSource == PixelViewVector);
  // the effects that may interpolate their values on fine meshes weigh the
  // actor's scale on screen; the scale is measured only for them
  std::vector<bool> perVertex(active.size(), false);
  bool measured = false;
  vtkFXShaderCode::DrawScale scale;
  for (size_t i = 0; actor && i < active.size(); ++i)
  {
    if (active[i]->UsesDrawScale())
    {
      if (!measured)
      {
        scale = vtkfx::MeasureDrawScale(actor, *this->MeshTurns);
        measured = true;
      }
      perVertex[i] = active[i]->InterpolatesPerVertex(actor, scale, this->PerVertex(active[i]));
    }
  }
  if (active != this->LastActive || hides != this->LastHides || pixel != this->ViewFromPixel ||
    perVertex != this->LastPerVertex)
  {
    // the code changes with the set: the mapper rebuilds (or finds the
    // shader in its cache) once, not every frame
    this->LastActive = active;
    this->LastHides = hides;
    this->ViewFromPixel = pixel;
    this->LastPerVertex = perVertex;
    this->ActiveTime.Modified();
  }
  return active;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PerVertex(vtkFXEffect* effect) const
{
  auto at = std::find(this->LastActive.begin(), this->LastActive.end(), effect);
  return at != this->LastActive.end() &&
    this->LastPerVertex[static_cast<size_t>(at - this->LastActive.begin())];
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
  if (!MergedByMapper(mapper))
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
    vtkErrorMacro(<< "the actor's shader templates lack VTK's tags (replaced whole by a "
                     "vtkShaderProperty?): its effects are left out");
  }
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!MergedByMapper(mapper))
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
  std::vector<bool> perVertex;
  perVertex.reserve(effects.size());
  for (vtkFXEffect* effect : effects)
  {
    perVertex.push_back(this->PerVertex(effect));
  }
  const ShaderComposer::Composed out =
    ShaderComposer::Compose(effects, perVertex, this->ViewFromPixel, vs, gs, fs, mapper, prop);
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
  if (!MergedByMapper(mapper))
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
