#include "vtkFXRenderView.h"

#include "vtkFXOrderIndependentPass.h"
#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h" // SetRenderPass: each rank's renderer
#include "vtkRenderStepsPass.h"

vtkStandardNewMacro(vtkFXRenderView);

vtkFXRenderView::vtkFXRenderView() = default;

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

void vtkFXRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OrderIndependentMethod: " << this->Method << "\n";
}
