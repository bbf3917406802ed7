/**
 * @class   vtkFXRenderView
 * @brief   ParaView's render view with vtkfx's order-independent translucency.
 *
 * vtkPVRenderView whose renderer draws with a vtkRenderStepsPass whose
 * translucent step is vtkFXOrderIndependentPass (the book's blending, weighted
 * blended OIT, depth peeling, per-pixel lists), on every MPI rank: each rank
 * blends its own piece's layers, then IceT composites the ranks' pictures (in
 * visibility order, after ParaView redistributes translucent data). With the
 * method "paraview" (default) the view draws as ParaView's own.
 *
 * The method is named as vtkfx-render names it (--pass oit:method=...); the
 * view's ServerManager XML lists the names from the same description.
 *
 * @sa vtkFXOrderIndependentPass vtkPVRenderView vtkPVSynchronizedRenderer
 */
#ifndef vtkFXRenderView_h
#define vtkFXRenderView_h

#include "vtkPVRenderView.h"
#include "vtkSmartPointer.h"                    // the passes
#include "vtkfxParaViewRepresentationsModule.h" // for the export macro

#include <string> // the method's name

class vtkFXOrderIndependentPass;
class vtkRenderStepsPass;

class VTKFXPARAVIEWREPRESENTATIONS_EXPORT vtkFXRenderView : public vtkPVRenderView
{
public:
  static vtkFXRenderView* New();
  vtkTypeMacro(vtkFXRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The translucency method: "paraview" (ParaView's own, default) or one of
   * vtkFXOrderIndependentPass's (GetMethodAsString: "weighted", "lists",
   * ...). Another name is reported with vtkErrorMacro naming the valid ones,
   * and the method stays as it was.
   */
  void SetOrderIndependentMethod(const char* name);
  const char* GetOrderIndependentMethod() const { return this->Method.c_str(); }
  ///@}

protected:
  vtkFXRenderView();
  ~vtkFXRenderView() override;

  std::string Method = "paraview";
  vtkSmartPointer<vtkRenderStepsPass> Steps;
  vtkSmartPointer<vtkFXOrderIndependentPass> Translucent;

private:
  vtkFXRenderView(const vtkFXRenderView&) = delete;
  void operator=(const vtkFXRenderView&) = delete;
};

#endif
