#include "vtkFXGeometryRepresentation.h"

#include "vtkActorCollection.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFXEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXRenderView.h" // measures bodies
#include "vtkFXSphereImpostorMapper.h"
#include "vtkFXSphereShadowEffect.h"
#include "vtkInformation.h" // the view of a request
#include "vtkMapper.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h" // REQUEST_RENDER, the renderer
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkfxDescriptions.h"  // the command layer: parameters and factories
#include "vtkfxParaViewNames.h" // the properties parameters are set by

#include <algorithm> // std::find_if
#include <cstdio>    // snprintf
#include <map>       // which effects measure bodies

vtkStandardNewMacro(vtkFXGeometryRepresentation);

namespace
{
std::string NumberText(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}
}

vtkFXGeometryRepresentation::vtkFXGeometryRepresentation()
{
  // every rank's spheres, in world coordinates, for the shadows on several ranks (never drawn)
  this->GatheredMapper->SetRadiusArrayName("radius");
  this->GatheredCaster->SetMapper(this->GatheredMapper);
}

vtkFXGeometryRepresentation::~vtkFXGeometryRepresentation()
{
  if (this->GatherRenderer)
  {
    this->GatherRenderer->RemoveObserver(this->GatherObserver);
  }
  this->DetachEffects();
}

void vtkFXGeometryRepresentation::SetEffectName(const char* name)
{
  const std::string value = name ? name : "";
  if (value == this->EffectName)
  {
    return;
  }
  this->EffectName = value;
  this->Parameters.clear();
  this->EffectsDirty = true;
  this->Modified();
}

void vtkFXGeometryRepresentation::SetParameter(const std::string& key, const std::string& value)
{
  auto given = std::find_if(this->Parameters.begin(), this->Parameters.end(),
    [&key](const std::pair<std::string, std::string>& p) { return p.first == key; });
  if (value.empty())
  {
    // not given: the description's default
    if (given == this->Parameters.end())
    {
      return;
    }
    this->Parameters.erase(given);
  }
  else if (given == this->Parameters.end())
  {
    this->Parameters.emplace_back(key, value);
  }
  else if (given->second == value)
  {
    return;
  }
  else
  {
    given->second = value;
  }
  this->EffectsDirty = true;
  this->Modified();
}

bool vtkFXGeometryRepresentation::NotGiven(const std::string& key, double value) const
{
  // -1 stands for "not given" where the default is words and values are never negative
  if (!(value < 0))
  {
    return false;
  }
  try
  {
    const vtkfx::ParameterDescription* p =
      vtkfx::FindDescription("--effect", this->EffectName).Find(key);
    return p && vtkfx::ParaViewUnsetByNegative(*p);
  }
  catch (const vtkfx::UsageError&)
  {
    return false; // no such effect: reported when the effects are made
  }
}

void vtkFXGeometryRepresentation::SetNumberParameter(const char* key, double value)
{
  const std::string k = key ? key : "";
  this->SetParameter(k, this->NotGiven(k, value) ? std::string() : NumberText(value));
}

void vtkFXGeometryRepresentation::SetIntegerParameter(const char* key, int value)
{
  const std::string k = key ? key : "";
  this->SetParameter(k, this->NotGiven(k, value) ? std::string() : std::to_string(value));
}

void vtkFXGeometryRepresentation::SetVectorParameter(const char* key, double x, double y, double z)
{
  const std::string k = key ? key : "";
  const bool unset = this->NotGiven(k, x) && this->NotGiven(k, y) && this->NotGiven(k, z);
  this->SetParameter(
    k, unset ? std::string() : NumberText(x) + "," + NumberText(y) + "," + NumberText(z));
}

void vtkFXGeometryRepresentation::SetVector4Parameter(
  const char* key, double x, double y, double z, double w)
{
  this->SetParameter(key ? key : "",
    NumberText(x) + "," + NumberText(y) + "," + NumberText(z) + "," + NumberText(w));
}

void vtkFXGeometryRepresentation::SetTextParameter(const char* key, const char* value)
{
  this->SetParameter(key ? key : "", value ? value : "");
}

vtkFXEffect* vtkFXGeometryRepresentation::GetEffect() const
{
  return this->FrontEffect;
}

int vtkFXGeometryRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  // ParaView's own render request first: it brings the actors' properties up to date
  const int result = this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  // every rank renders its own piece: each makes its effects before the view draws
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // a body's thickness is measured by the vtkfx Render View's pass, on one rank; the spheres'
    // shadows come from the spheres of the rank's own piece of the scene
    auto* view = vtkPVRenderView::SafeDownCast(inInfo->Get(vtkPVView::VIEW()));
    const bool several = vtkFXRenderView::RendersOnSeveralRanks(view);
    std::string refusal;
    if (this->MeasuresBody() && !vtkFXRenderView::SafeDownCast(view))
    {
      refusal = "needs the vtkfx Render View (CreateView(\"vtkfxRenderView\")), whose thickness "
                "pass measures the body";
    }
    else if (this->MeasuresBody() && several)
    {
      refusal = "a body's thickness is the path through the whole body, and on several ranks "
                "each rank's piece of it is open where ParaView splits the data";
    }

    if (!refusal.empty() && refusal != this->Refusal)
    {
      ++this->Refusals;
      vtkErrorMacro(<< vtkfx::ParaViewRepresentationType(this->EffectName) << ": " << refusal
                    << "; drawn without the effect");
    }
    this->Refusal = refusal;
    const bool translucent = this->MeasuresBody() && refusal.empty();
    this->Actor->SetForceTranslucent(translucent);
    this->BackfaceActor->SetForceTranslucent(translucent);
    if (!refusal.empty())
    {
      this->DetachEffects();
      this->EffectsDirty = true; // made when the view can measure it
      return result;
    }
    this->UpdateEffects();
    this->UpdateCasters(view);
  }
  return result;
}

void vtkFXGeometryRepresentation::UpdateCasters(vtkPVRenderView* view)
{
  // the shadows' casters: the view's visible sphere impostors (vtkfx Sphere Impostors)
  std::vector<vtkActor*> casters;
  const bool shadows = view && this->EffectName == "sphere-shadows";
  if (shadows)
  {
    vtkActorCollection* actors = view->GetRenderer()->GetActors();
    vtkCollectionSimpleIterator it;
    actors->InitTraversal(it);
    while (vtkActor* actor = actors->GetNextActor(it))
    {
      if (actor->GetVisibility() && actor->GetMapper() &&
        actor->GetMapper()->IsA("vtkFXSphereImpostorMapper"))
      {
        casters.push_back(actor);
      }
    }
  }
  // On several ranks each holds its own share of the spheres: every rank's, gathered when the
  // frame starts (after every representation has its data), cast through one hidden caster.
  const bool gather = shadows && vtkFXRenderView::RendersOnSeveralRanks(view);
  vtkRenderer* renderer = gather ? view->GetRenderer() : nullptr;
  if (renderer != this->GatherRenderer)
  {
    if (this->GatherRenderer)
    {
      this->GatherRenderer->RemoveObserver(this->GatherObserver);
    }
    this->GatherRenderer = renderer;
    if (renderer)
    {
      this->GatherObserver = renderer->AddObserver(
        vtkCommand::StartEvent, this, &vtkFXGeometryRepresentation::GatherSpheres);
    }
  }
  this->GatherFrom.assign(casters.begin(), casters.end());
  if (gather)
  {
    casters.assign(1, this->GatheredCaster.Get());
  }
  for (vtkFXEffect* effect : { this->FrontEffect.Get(), this->BackEffect.Get() })
  {
    if (auto* shadow = vtkFXSphereShadowEffect::SafeDownCast(effect))
    {
      shadow->RemoveAllCasters();
      for (vtkActor* caster : casters)
      {
        shadow->AddCaster(caster);
      }
    }
  }
}

void vtkFXGeometryRepresentation::GatherSpheres()
{
  // collective: every rank renders the frame, so every rank's observer runs
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  std::vector<double> local;
  for (const vtkWeakPointer<vtkActor>& caster : this->GatherFrom)
  {
    if (caster)
    {
      vtkFXSphereShadowEffect::AppendWorldSpheres(caster, local);
    }
  }
  const int ranks = controller->GetNumberOfProcesses();
  vtkIdType count = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> counts(ranks), offsets(ranks);
  controller->AllGather(&count, counts.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> all(static_cast<size_t>(total));
  controller->AllGatherV(local.data(), all.data(), count, counts.data(), offsets.data());
  if (all == this->Gathered)
  {
    return; // the same spheres: the grid stays
  }
  this->Gathered = all;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("radius");
  for (size_t i = 0; i + 3 < all.size(); i += 4)
  {
    points->InsertNextPoint(all[i], all[i + 1], all[i + 2]);
    radii->InsertNextValue(all[i + 3]);
  }
  vtkNew<vtkPolyData> spheres;
  spheres->SetPoints(points);
  spheres->GetPointData()->AddArray(radii);
  this->GatheredMapper->SetInputDataObject(spheres);
}

bool vtkFXGeometryRepresentation::MeasuresBody() const
{
  // the effect says so (vtkFXEffect::MeasuresPaths: a translucent body, whose every mode reads
  // the view's pass); before it is made, an effect of the same name with its defaults, once a name
  if (this->FrontEffect)
  {
    return this->FrontEffect->MeasuresPaths();
  }
  if (this->EffectName.empty())
  {
    return false;
  }
  static std::map<std::string, bool> measures;
  auto found = measures.find(this->EffectName);
  if (found == measures.end())
  {
    bool paths = false;
    try
    {
      vtkfx::NamedParameters defaults;
      defaults.Name = this->EffectName;
      vtkNew<vtkProperty> property;
      vtkSmartPointer<vtkFXEffect> effect =
        vtkfx::FindDescription("--effect", this->EffectName).Make(defaults, property);
      paths = effect && effect->MeasuresPaths();
    }
    catch (const vtkfx::UsageError&)
    {
      paths = false; // refused where the effects are made, with the message
    }
    found = measures.emplace(this->EffectName, paths).first;
  }
  return found->second;
}

bool vtkFXGeometryRepresentation::NeedsOrderedCompositing()
{
  return this->MeasuresBody() || this->Superclass::NeedsOrderedCompositing();
}

void vtkFXGeometryRepresentation::DetachEffects()
{
  if (this->FrontEffect)
  {
    if (vtkFXEffectStack* stack = vtkFXEffectStack::Find(this->Actor))
    {
      stack->RemoveEffect(this->FrontEffect);
    }
  }
  if (this->BackEffect)
  {
    if (vtkFXEffectStack* stack = vtkFXEffectStack::Find(this->BackfaceActor))
    {
      stack->RemoveEffect(this->BackEffect);
    }
  }
  this->FrontEffect = nullptr;
  this->BackEffect = nullptr;
}

void vtkFXGeometryRepresentation::UpdateEffects()
{
  // the effects are made from the actors' properties too (two-sided's back material starts as
  // a copy of the front): made again when ParaView changed those
  const vtkMTimeType properties = std::max(
    this->Actor->GetProperty()->GetMTime(), this->BackfaceActor->GetProperty()->GetMTime());
  if (!this->EffectsDirty && properties <= this->PropertiesTime)
  {
    return;
  }
  this->EffectsDirty = false;
  this->PropertiesTime = properties;
  this->DetachEffects();
  if (this->EffectName.empty())
  {
    return;
  }
  vtkfx::NamedParameters given;
  given.Name = this->EffectName;
  given.Parameters = this->Parameters;
  const std::string type = vtkfx::ParaViewRepresentationType(this->EffectName);
  std::string what = type;
  try
  {
    if (!vtkfx::ParaViewCarries(this->EffectName))
    {
      throw vtkfx::UsageError("the effect " + this->EffectName + " is not offered in ParaView");
    }
    const vtkfx::Description& description = vtkfx::FindDescription("--effect", this->EffectName);
    // each parameter on its own first, so that the message names its property
    for (const auto& parameter : this->Parameters)
    {
      what = type + ": property " + vtkfx::ParaViewPropertyName(this->EffectName, parameter.first) +
        " (" + this->EffectName + ":" + parameter.first + ")";
      vtkfx::NamedParameters one;
      one.Name = this->EffectName;
      one.Parameters.push_back(parameter);
      vtkfx::CheckParameters(description, one, "--effect");
      const vtkfx::ParameterDescription* p = description.Find(parameter.first);
      if (p->Type == vtkfx::ParameterType::Choice)
      {
        const std::vector<std::string> offered = vtkfx::ParaViewChoices(this->EffectName, *p);
        if (std::find(offered.begin(), offered.end(), parameter.second) == offered.end())
        {
          throw vtkfx::UsageError("'" + parameter.second +
            "' needs a full-frame pass ParaView's render view does not install");
        }
      }
    }
    what = type;
    // the front and the back-face actors each draw with their own effect, each actor made
    // ready for it as every front end does (vtkFXEffect::PrepareActor)
    this->FrontEffect = description.Make(given, this->Actor->GetProperty());
    this->BackEffect = description.Make(given, this->BackfaceActor->GetProperty());
    using Pair = std::pair<vtkFXEffect*, vtkActor*>;
    for (const Pair& pair :
      { Pair(this->FrontEffect, this->Actor), Pair(this->BackEffect, this->BackfaceActor) })
    {
      const std::string refused = pair.first ? pair.first->PrepareActor(pair.second) : "";
      if (!refused.empty())
      {
        throw vtkfx::UsageError(refused);
      }
    }
  }
  catch (const vtkfx::UsageError& error)
  {
    ++this->Refusals;
    vtkErrorMacro(<< what << ": " << error.what() << "; drawn without the effect");
    this->DetachEffects();
    return;
  }
  if (this->FrontEffect)
  {
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->FrontEffect);
  }
  if (this->BackEffect)
  {
    vtkFXEffectStack::For(this->BackfaceActor)->AddEffect(this->BackEffect);
  }
}

void vtkFXGeometryRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EffectName: " << (this->EffectName.empty() ? "(none)" : this->EffectName)
     << "\n";
  os << indent << "Parameters:";
  for (const auto& p : this->Parameters)
  {
    os << " " << p.first << "=" << p.second;
  }
  os << (this->Parameters.empty() ? " (none: the defaults)\n" : "\n");
  os << indent << "Effect: " << (this->FrontEffect ? this->FrontEffect->GetClassName() : "(none)")
     << "\n";
  if (this->FrontEffect)
  {
    this->FrontEffect->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "NumberOfRefusals: " << this->Refusals << "\n";
}
