/**
 * @class   vtkFXRenderView
 * @brief   ParaView's render view with vtkfx's order-independent translucency
 *          and screen-space outlines drawn after compositing.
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
 * Outlines (OutlineWidth > 0) are vtkFXOutlinePass as the synchronized
 * renderers' image processing pass: on several ranks it runs after IceT has
 * composited colour and depth (vtkPVSynchronizedRenderer::SetUseDepthBuffer),
 * on the composited picture, so the edges where the ranks' pieces meet are
 * not edges and show no seam; on one rank it runs on the rank's picture.
 * While ParaView composites in visibility order (translucent geometry or
 * volumes on several ranks) IceT composites no depth: the view then draws
 * without outlines and says so once with vtkWarningMacro.
 *
 * Translucent bodies (the vtkfx Translucent Body representation,
 * vtkFXTranslucentBodyEffect) are measured by vtkFXBodyThicknessPass as the
 * translucent step's first stage, before the translucent technique draws them:
 * vtkfx's method, or for "paraview" VTK's dual depth peeling with the
 * renderer's peels and occlusion ratio (ParaView's own translucency), installed
 * only for frames that hold a body. A body's thickness is the path length
 * inside the whole body, which one rank's piece does not close: with several
 * ranks rendering, the view measures no body (the vtkfx Translucent Body
 * representation is then refused with one error, and drawn as ParaView's
 * Surface).
 *
 * @sa vtkFXOrderIndependentPass vtkFXOutlinePass vtkFXBodyThicknessPass
 *     vtkPVRenderView vtkPVSynchronizedRenderer
 */
#ifndef vtkFXRenderView_h
#define vtkFXRenderView_h

#include "vtkPVRenderView.h"
#include "vtkSmartPointer.h"                    // the passes
#include "vtkfxParaViewRepresentationsModule.h" // for the export macro

#include <string> // the method's name

class vtkDualDepthPeelingPass;
class vtkFXBodyThicknessPass;
class vtkFXOrderIndependentPass;
class vtkFXOutlinePass;
class vtkRenderPass;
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

  ///@{
  /**
   * The outlines, as vtkFXOutlinePass's parameters of the same names: Width in
   * pixels, in [0, 256], default 0 (no outlines, nothing done); Color, default
   * 0, 0, 0; Opacity, default 1; DepthThreshold, default 0.02; CreaseAngle in
   * degrees, default 40. Values out of range are clamped as the pass clamps
   * them.
   */
  void SetOutlineWidth(double width);
  double GetOutlineWidth() const;
  void SetOutlineColor(double r, double g, double b);
  void SetOutlineOpacity(double opacity);
  void SetOutlineDepthThreshold(double threshold);
  void SetOutlineCreaseAngle(double degrees);
  ///@}

  ///@{
  /**
   * The accuracy budget of the view's effects, in colour units in [0, 1]
   * (vtkFXFrameReport::SetTolerance on the view's renderer): every mode=auto
   * picks its cheapest method within it. Default: 1/255. Outside [0, 1]: an
   * error naming the property, and the value stays. PrintSelf lists what the
   * last frame chose.
   */
  void SetTolerance(double tolerance);
  vtkGetMacro(Tolerance, double);
  ///@}

  /**
   * True when several ranks render VIEW's frames and IceT composites them
   * (pvbatch or pvserver on several MPI ranks, rendering remotely); each rank
   * then holds its own piece of the scene, and the bodies are not measured.
   * Valid from the view's update on.
   */
  static bool RendersOnSeveralRanks(vtkPVRenderView* view);

protected:
  vtkFXRenderView();
  ~vtkFXRenderView() override;

  /** Installs the passes the frame about to be drawn needs. */
  void AboutToRenderOnLocalProcess(bool interactive) override;

  ///@{
  /** Stages of AboutToRenderOnLocalProcess. */
  bool HasTranslucentBodies();
  vtkRenderPass* ChooseRenderPass(bool several);
  void InstallOutlinePass(bool several);
  ///@}

  double Tolerance = 1.0 / 255.0;
  std::string Method = "paraview";
  int MethodIndex = -1; ///< vtkFXOrderIndependentPass's method; -1 for "paraview"
  /// vtkfx's translucency: VTK's steps, translucent step thickness -> oit -> VTK's
  vtkSmartPointer<vtkRenderStepsPass> Steps;
  vtkSmartPointer<vtkFXBodyThicknessPass> Thickness;
  vtkSmartPointer<vtkFXOrderIndependentPass> Translucent;
  /// "paraview" with bodies: translucent step thickness -> dual depth peeling -> VTK's
  vtkSmartPointer<vtkRenderStepsPass> PeelingSteps;
  vtkSmartPointer<vtkFXBodyThicknessPass> PeelingThickness;
  vtkSmartPointer<vtkDualDepthPeelingPass> Peeling;
  vtkSmartPointer<vtkRenderPass> PlainTranslucent;   ///< PeelingSteps' own translucent pass
  vtkFXBodyThicknessPass* ActiveThickness = nullptr; ///< the last frame's, if it measured
  vtkSmartPointer<vtkFXOutlinePass> Outline;
  bool WarnedNoDepth = false; ///< the warning about outlines and visibility order, said once

private:
  vtkFXRenderView(const vtkFXRenderView&) = delete;
  void operator=(const vtkFXRenderView&) = delete;
};

#endif
