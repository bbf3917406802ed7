#include "vtkFXRenderView.h"

#include "vtkFXOrderIndependentPass.h"
#include "vtkFXOutlinePass.h"
#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h" // SetRenderPass: each rank's renderer
#include "vtkRenderStepsPass.h"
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
    this->SynchronizedRenderers->SetRenderPass(nullptr);
    this->Method = method;
    this->Modified();
    return;
  }
  std::string valid = "paraview";
  for (int m = vtkFXOrderIndependentPass::Additive; m <= vtkFXOrderIndependentPass::PerPixelLists;
       ++m)
  {
    valid += std::string(", ") + vtkFXOrderIndependentPass::GetMethodAsString(m);
    if (method == vtkFXOrderIndependentPass::GetMethodAsString(m))
    {
      if (!this->Steps)
      {
        // VTK's steps, with the translucent step handed to the vtkfx pass
        this->Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
        this->Translucent = vtkSmartPointer<vtkFXOrderIndependentPass>::New();
        this->Translucent->SetTranslucentPass(this->Steps->GetTranslucentPass());
        this->Steps->SetTranslucentPass(this->Translucent);
      }
      this->Translucent->SetMethod(m);
      this->SynchronizedRenderers->SetRenderPass(this->Steps);
      this->Method = method;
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
  // Several ranks composite through IceT; in visibility order (translucent geometry, volumes)
  // IceT composites colour only, and the depth left in each rank's buffer is its own piece's.
  vtkSynchronizedRenderers* parallel = this->SynchronizedRenderers->GetParallelSynchronizer();
  const bool iceT = parallel && parallel->IsA("vtkIceTSynchronizedRenderers");
  const bool noDepth = iceT && this->GetUseOrderedCompositing();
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
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
}

//------------------------------------------------------------------------------
void vtkFXRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OrderIndependentMethod: " << this->Method << "\n";
  os << indent << "Outline:\n";
  this->Outline->PrintSelf(os, indent.GetNextIndent());
}
