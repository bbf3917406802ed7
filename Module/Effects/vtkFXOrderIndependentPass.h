/**
 * @class   vtkFXOrderIndependentPass
 * @brief   Order-independent translucency for the translucent step of a
 *          renderer, by a method chosen at run time: the book's blending
 *          (chapter 8), weighted blended OIT, VTK's dual depth peeling, or
 *          per-pixel lists.
 *
 * A switch: each method is its own pass, and this class draws with the one
 * Method names, passing on its parameters. Install it the way VTK installs
 * its own translucent passes:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXOrderIndependentPass> oit;
 * oit->SetMethodToWeighted();
 * oit->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(oit);
 * renderer->SetPass(steps);
 * @endcode
 *
 * Methods (SetMethod):
 * - Additive, Multiplicative, Book: vtkFXBlendingPass's modes, the
 *   fixed-function blending of chapter 8.
 * - Weighted: vtkFXWeightedBlendPass (McGuire and Bavoil 2013) with
 *   WeightFunction.
 * - Peeling: VTK's vtkDualDepthPeelingPass with NumberOfPeels peels: exact up
 *   to the peel count. VTK 9.1's dual depth peeling draws wrong pixels with
 *   multisampling: in a multisampled window this method draws with per-pixel
 *   lists instead (and warns once).
 * - PerPixelLists: vtkFXPerPixelListPass with MaximumNumberOfNodes, the
 *   sorted composite within the limits its statistics report every frame
 *   (GetLastFrameStatistics). `Exact` is its former name, kept as an alias.
 * - Auto: the cheapest of weighted blending and the lists whose error bound
 *   is within the renderer's accuracy budget (vtkFXFrameReport's tolerance),
 *   chosen every frame from what the last frame measured, and recorded in
 *   the frame report ("oit", on this pass) with the bound of the frame
 *   drawn. Weighted blending differs from the sorted composite by at most
 *   (1 - prod(1 - a)) (max C - min C) on a pixel (its colour range over
 *   the pixel's layers: vtkFXWeightedBlendPass::GetLastErrorBound), exactly
 *   0 where each pixel's layers have one colour (one layer among them); the
 *   lists are exact within their limits. Where every translucent prop is
 *   an unlit vtkActor of VTK's own polydata mapper in its property's colour
 *   (no scalars, textures, edges, back-face property, PBR or vtkfx effects),
 *   the actors' colours bound it before the frame: blending, nothing
 *   measured. Otherwise both methods measure that bound in the frames they
 *   draw (the lists compute it in their sort), so the choice lags one frame: a frame drawn blended whose own bound exceeds the
 *   tolerance is reported as not within it, and the next frame takes the
 *   lists. The first frame takes the lists. Peeling is never chosen: it
 *   blends in 8-bit textures (2 levels off the sorted composite in the
 *   bench, beyond the default tolerance), it is exact only to 2N layers,
 *   which a blended frame does not count, and it measures nothing of its
 *   own frame. VTK's plain blending is not a candidate either: it rounds to
 *   the window's 8 bits at every layer. Needs GL 4.3, as the lists do.
 *
 * For every method translucent fragments are depth-tested against the opaque
 * geometry (they do not write depth), the framebuffer's alpha ends as
 * 1 - (1 - alpha_before) prod(1 - alpha), opaque actors are untouched, and a
 * frame without translucent geometry costs nothing extra.
 *
 * @sa vtkFXBlendingPass vtkFXWeightedBlendPass vtkFXPerPixelListPass
 * vtkDualDepthPeelingPass vtkOrderIndependentTranslucentPass vtkRenderStepsPass
 */
#ifndef vtkFXOrderIndependentPass_h
#define vtkFXOrderIndependentPass_h

#include "vtkFXTranslucentPass.h"
#include "vtkNew.h"             // the methods' passes
#include "vtkfxEffectsModule.h" // for the export macro

class vtkDualDepthPeelingPass;
class vtkFXBlendingPass;
class vtkFXPerPixelListPass;
class vtkFXPerPixelListStatistics;
class vtkFXWeightedBlendPass;

class VTKFXEFFECTS_EXPORT vtkFXOrderIndependentPass : public vtkFXTranslucentPass
{
public:
  static vtkFXOrderIndependentPass* New();
  vtkTypeMacro(vtkFXOrderIndependentPass, vtkFXTranslucentPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    Additive = 0,
    Multiplicative = 1,
    Book = 2,
    Weighted = 3,
    Peeling = 4,
    PerPixelLists = 5,
    Auto = 6,
    Exact = PerPixelLists // the former name of PerPixelLists
  };

  ///@{
  /// The method, clamped to [Additive, Auto]. Default: Weighted.
  vtkSetClampMacro(Method, int, Additive, Auto);
  vtkGetMacro(Method, int);
  void SetMethodToAdditive() { this->SetMethod(Additive); }
  void SetMethodToMultiplicative() { this->SetMethod(Multiplicative); }
  void SetMethodToBook() { this->SetMethod(Book); }
  void SetMethodToWeighted() { this->SetMethod(Weighted); }
  void SetMethodToPeeling() { this->SetMethod(Peeling); }
  void SetMethodToPerPixelLists() { this->SetMethod(PerPixelLists); }
  void SetMethodToExact() { this->SetMethod(PerPixelLists); } // the former name
  void SetMethodToAuto() { this->SetMethod(Auto); }
  /// "additive", "multiplicative", "book", "weighted", "peeling", "lists", "auto".
  static const char* GetMethodAsString(int method);
  /// The method a name names (GetMethodAsString's, or "exact"); -1 for none.
  static int GetMethodFromString(const char* name);
  ///@}

  ///@{
  /**
   * Weighted method (and the per-pixel lists' fallback): the weight function,
   * an equation number of McGuire and Bavoil (7, 8, 9 or 10), or 0 for w = 1.
   * Default: 7.
   */
  virtual void SetWeightFunction(int function);
  int GetWeightFunction();
  ///@}

  ///@{
  /// Peeling method: the maximum number of peels, in [1, 10000]. Default: 16.
  vtkSetClampMacro(NumberOfPeels, int, 1, 10000);
  vtkGetMacro(NumberOfPeels, int);
  ///@}

  ///@{
  /**
   * Per-pixel lists: the most nodes (32 bytes each) the pool may hold, in
   * [1024, 2^27]. Default: 2^24 (512 MiB).
   */
  virtual void SetMaximumNumberOfNodes(vtkIdType nodes);
  vtkIdType GetMaximumNumberOfNodes();
  ///@}

  ///@{
  /**
   * Per-pixel lists: what the last frame drawn with them did (fragments,
   * nodes, pixels sorted, the deepest pixel, pixels over the sort limit, a
   * fallback and why; IsExact() says whether it was exactly sorted), the
   * pool's size, and the frames so far that needed more nodes than
   * MaximumNumberOfNodes. Shortcuts: the last frame's fragments and pixels
   * over the sort limit.
   */
  vtkFXPerPixelListStatistics* GetLastFrameStatistics();
  vtkIdType GetNodeCapacity();
  int GetNumberOfOverflows();
  vtkIdType GetLastNumberOfFragments();
  vtkIdType GetLastNumberOfDeepPixels();
  ///@}

  /// The pass of each method (to set what this switch does not pass on).
  vtkFXBlendingPass* GetBlendingPass();
  vtkFXWeightedBlendPass* GetWeightedBlendPass();
  vtkDualDepthPeelingPass* GetPeelingPass();
  vtkFXPerPixelListPass* GetPerPixelListPass();

  void SetTranslucentPass(vtkRenderPass* pass) override;
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkFXOrderIndependentPass();
  ~vtkFXOrderIndependentPass() override;

private:
  vtkFXOrderIndependentPass(const vtkFXOrderIndependentPass&) = delete;
  void operator=(const vtkFXOrderIndependentPass&) = delete;

  vtkRenderPass* PassFor(const vtkRenderState* s);
  /// Auto: draws with the cheapest method the last measurement allows, and
  /// reports the frame.
  void RenderAuto(const vtkRenderState* s);

  int Method = Weighted;
  double LastWeightedBound = -1.0; // Auto: weighted blending's, as last measured (-1: none)
  int NumberOfPeels = 16;
  bool WarnedPeelingMultisampled = false;
  vtkNew<vtkFXBlendingPass> Blending;
  vtkNew<vtkFXWeightedBlendPass> WeightedBlend;
  vtkNew<vtkDualDepthPeelingPass> DualDepthPeeling;
  vtkNew<vtkFXPerPixelListPass> PerPixelList;
};

#endif
