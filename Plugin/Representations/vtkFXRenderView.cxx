#include "vtkFXRenderView.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkFXBodyThicknessPass.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFrameReport.h" // the accuracy budget
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXOutlinePass.h"
#include "vtkFXTranslucentBodyEffect.h"
#include "vtkMultiProcessController.h" // how many ranks
#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h" // SetRenderPass: each rank's renderer
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSynchronizedRenderers.h" // is IceT compositing: the parallel synchronizer

vtkStandardNewMacro(vtkFXRenderView);

vtkFXRenderView::vtkFXRenderView()
  : Outline(vtkSmartPointer<vtkFXOutlinePass>::New())
{
  this->Outline->SetWidth(0.0); // ParaView's view: no outlines until asked
}

vtkFXRenderView::~vtkFXRenderView() = default;

void vtkFXRenderView::SetOrderIndependentMethod(const char* name)
{
  const std::string method = name ? name : "";
  if (method == this->Method)
  {
    return;
  }
  if (method == "paraview")
  {
    this->Method = method;
    this->MethodIndex = -1;
    this->Modified();
    return;
  }
  std::string valid = "paraview";
  const int last = vtkFXOrderIndependentPass::Auto;
  for (int m = vtkFXOrderIndependentPass::Additive; m <= last; ++m)
  {
    valid += std::string(", ") + vtkFXOrderIndependentPass::GetMethodAsString(m);
    if (method == vtkFXOrderIndependentPass::GetMethodAsString(m))
    {
      this->Method = method;
      this->MethodIndex = m;
      this->Modified();
      return;
    }
  }
  vtkErrorMacro(<< "vtkfx Render View: property OrderIndependentMethod: '" << method
                << "' (valid: " << valid << "); the method stays " << this->Method);
}

//------------------------------------------------------------------------------
void vtkFXRenderView::SetOutlineWidth(double width)
{
  this->Outline->SetWidth(width);
  this->Modified();
}

double vtkFXRenderView::GetOutlineWidth() const
{
  return this->Outline->GetWidth();
}

void vtkFXRenderView::SetOutlineColor(double r, double g, double b)
{
  this->Outline->SetColor(r, g, b);
  this->Modified();
}

void vtkFXRenderView::SetOutlineOpacity(double opacity)
{
  this->Outline->SetOpacity(opacity);
  this->Modified();
}

void vtkFXRenderView::SetOutlineDepthThreshold(double threshold)
{
  this->Outline->SetDepthThreshold(threshold);
  this->Modified();
}

void vtkFXRenderView::SetOutlineCreaseAngle(double degrees)
{
  this->Outline->SetCreaseAngle(degrees);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  const bool several = vtkFXRenderView::RendersOnSeveralRanks(this);
  vtkFXFrameReport::For(this->GetRenderer())->SetTolerance(this->Tolerance);
  this->SynchronizedRenderers->SetRenderPass(this->ChooseRenderPass(several));
  this->InstallOutlinePass(several);
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
}

//------------------------------------------------------------------------------
bool vtkFXRenderView::RendersOnSeveralRanks(vtkPVRenderView* view)
{
  // on the client (built-in or connected) the global controller has one process; on the
  // server's ranks the frame is distributed unless the client renders it locally
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return view && controller && controller->GetNumberOfProcesses() > 1 &&
    view->GetUseDistributedRenderingForRender();
}

//------------------------------------------------------------------------------
bool vtkFXRenderView::HasTranslucentBodies()
{
  vtkActorCollection* actors = this->GetRenderer()->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    vtkFXEffectStack* stack = actor->GetVisibility() ? vtkFXEffectStack::Find(actor) : nullptr;
    for (int i = 0; stack && i < stack->GetNumberOfEffects(); ++i)
    {
      vtkFXEffect* effect = stack->GetEffect(i);
      if (effect->GetEnabled() && vtkFXTranslucentBodyEffect::SafeDownCast(effect))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
vtkRenderPass* vtkFXRenderView::ChooseRenderPass(bool several)
{
  // several ranks measure no body (vtkFXGeometryRepresentation refuses those and says why)
  const bool bodies = !several && this->HasTranslucentBodies();
  this->ActiveThickness = nullptr;
  if (this->MethodIndex >= 0)
  {
    if (!this->Steps)
    {
      // VTK's steps, the translucent step handed to the oit pass (after the thickness pass)
      this->Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
      this->Translucent = vtkSmartPointer<vtkFXOrderIndependentPass>::New();
      this->Translucent->SetTranslucentPass(this->Steps->GetTranslucentPass());
      this->Thickness = vtkSmartPointer<vtkFXBodyThicknessPass>::New();
      this->Thickness->SetTranslucentPass(this->Translucent);
    }
    this->Translucent->SetMethod(this->MethodIndex);
    this->Steps->SetTranslucentPass(
      bodies ? static_cast<vtkRenderPass*>(this->Thickness) : this->Translucent);
    this->ActiveThickness = bodies ? this->Thickness.Get() : nullptr;
    return this->Steps;
  }
  if (!bodies)
  {
    return nullptr; // ParaView's own passes
  }
  if (!this->PeelingSteps)
  {
    this->PeelingSteps = vtkSmartPointer<vtkRenderStepsPass>::New();
    this->PlainTranslucent = this->PeelingSteps->GetTranslucentPass();
    this->Peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
    this->Peeling->SetTranslucentPass(this->PlainTranslucent);
    this->PeelingThickness = vtkSmartPointer<vtkFXBodyThicknessPass>::New();
    this->PeelingSteps->SetTranslucentPass(this->PeelingThickness);
  }
  // ParaView's translucency as its renderer would draw it: peeling with its settings, or not
  vtkRenderer* renderer = this->GetRenderer();
  this->Peeling->SetMaximumNumberOfPeels(renderer->GetMaximumNumberOfPeels());
  this->Peeling->SetOcclusionRatio(renderer->GetOcclusionRatio());
  this->PeelingThickness->SetTranslucentPass(renderer->GetUseDepthPeeling()
      ? static_cast<vtkRenderPass*>(this->Peeling)
      : this->PlainTranslucent.Get());
  this->ActiveThickness = this->PeelingThickness;
  return this->PeelingSteps;
}

//------------------------------------------------------------------------------
void vtkFXRenderView::InstallOutlinePass(bool several)
{
  // in visibility order (translucent geometry, volumes) IceT composites colour only, and the
  // depth left in each rank's buffer is its own piece's
  const bool noDepth = several &&
    this->SynchronizedRenderers->GetParallelSynchronizer()->IsA("vtkIceTSynchronizedRenderers") &&
    this->GetUseOrderedCompositing();
  const bool wanted = this->Outline->GetWidth() > 0.0;
  if (wanted && noDepth && !this->WarnedNoDepth)
  {
    vtkWarningMacro(<< "vtkfx Render View: property OutlineWidth: outlines need the composited "
                       "depth, which ParaView does not composite while it orders translucent "
                       "geometry or volumes between ranks; drawn without outlines");
  }
  this->WarnedNoDepth = wanted && noDepth;
  const bool on = wanted && !noDepth;
  // the pass after compositing, on the composited colour and depth (pasted back by IceT)
  this->SynchronizedRenderers->SetImageProcessingPass(on ? this->Outline.Get() : nullptr);
  this->SynchronizedRenderers->SetUseDepthBuffer(on);
}

//------------------------------------------------------------------------------
void vtkFXRenderView::SetTolerance(double tolerance)
{
  if (!(tolerance >= 0.0 && tolerance <= 1.0))
  {
    vtkErrorMacro(<< "Tolerance: " << tolerance
                  << " is not a colour difference in [0, 1]; it stays " << this->Tolerance);
    return;
  }
  if (tolerance != this->Tolerance)
  {
    this->Tolerance = tolerance;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OrderIndependentMethod: " << this->Method << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  if (vtkFXFrameReport* report = vtkFXFrameReport::Find(this->GetRenderer()))
  {
    os << indent << "FrameReport:\n";
    report->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "MeasuredBodies: "
     << (this->ActiveThickness ? this->ActiveThickness->GetNumberOfMeasuredBodies() : 0) << "\n";
  os << indent << "Outline:\n";
  this->Outline->PrintSelf(os, indent.GetNextIndent());
}
