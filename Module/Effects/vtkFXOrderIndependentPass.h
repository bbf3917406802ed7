/**
 * @class   vtkFXOrderIndependentPass
 * @brief   Order-independent translucency for the translucent step of a
 *          renderer: the book's blending (chapter 8), weighted blended OIT,
 *          or VTK's dual depth peeling.
 *
 * Install it the way VTK installs its own translucent passes:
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
 * - Additive (chapter 8, "Blend SrcAlpha One"): result = background +
 *   sum(alpha C). Order independent; brightens, never attenuates.
 * - Multiplicative ("Blend Zero OneMinusSrcAlpha"): result = background x
 *   prod(1 - alpha). Attenuation only: the fragments' colours are not used.
 * - Book: the two passes of chapter 8, the multiplicative attenuation of the
 *   background by every fragment, then the additive colour: background x
 *   prod(1 - alpha) + sum(alpha C), the order-independent approximation of
 *   alpha blending that is good for small alpha.
 * - Weighted: weighted blended OIT (McGuire and Bavoil, "Weighted Blended
 *   Order-Independent Transparency", JCGT 2(2) 2013): the weighted average
 *   of the fragments' colours, over the background attenuated by
 *   prod(1 - alpha). WeightFunction selects the paper's equation 7, 8, 9 or
 *   10, or 0 for w = 1 (VTK's own vtkOrderIndependentTranslucentPass).
 *   Accumulation targets are 32-bit float, so weights cannot overflow half
 *   floats.
 * - Peeling: VTK's vtkDualDepthPeelingPass with NumberOfPeels peels: exact up
 *   to the peel count, the baseline to beat. VTK 9.1's dual depth peeling draws
 *   wrong pixels with multisampling: in a multisampled window this method
 *   draws with Exact instead (and warns once).
 * - Exact: per-pixel linked lists (Yang, Hensley, Grun and Thibieroz,
 *   "Real-Time Concurrent Linked List Construction on the GPU", EGSR 2010):
 *   one pass over the translucent geometry appends every visible fragment
 *   (early depth test against the opaque geometry) to its pixel's list in a
 *   shader storage buffer through an atomic counter; a compute shader sorts
 *   each list by depth and composites it front to back. The node pool starts
 *   at one node a pixel and grows to what the scene needs, up to
 *   MaximumNumberOfNodes; a frame that needs more is drawn with the Weighted
 *   method instead, counted (GetNumberOfOverflows) and warned about. Pixels
 *   deeper than 128 fragments keep their nearest 128 sorted and composite the
 *   rest behind them as their weighted average (GetLastNumberOfDeepPixels).
 *   Needs GL 4.3 features (shader storage buffers, atomic counters, image
 *   load/store), which llvmpipe has.
 *
 * For every method translucent fragments are depth-tested against the opaque
 * geometry (they do not write depth), the framebuffer's alpha ends as
 * 1 - (1 - alpha_before) prod(1 - alpha), opaque actors are untouched, and a
 * frame without translucent geometry costs nothing extra.
 *
 * @sa vtkOrderIndependentTranslucentPass vtkDualDepthPeelingPass vtkRenderStepsPass
 */
#ifndef vtkFXOrderIndependentPass_h
#define vtkFXOrderIndependentPass_h

#include "vtkFXPerPixelListStatistics.h" // the exact method's statistics (vtkNew)
#include "vtkNew.h"                      // the statistics
#include "vtkOpenGLRenderPass.h"
#include "vtkWeakPointer.h"     // the window its GL objects live in
#include "vtkfxEffectsModule.h" // for the export macro

class vtkDualDepthPeelingPass;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXOrderIndependentPass : public vtkOpenGLRenderPass
{
public:
  static vtkFXOrderIndependentPass* New();
  vtkTypeMacro(vtkFXOrderIndependentPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    Additive = 0,
    Multiplicative = 1,
    Book = 2,
    Weighted = 3,
    Peeling = 4,
    Exact = 5
  };

  ///@{
  /// The method. Default: Weighted.
  virtual void SetMethod(int method);
  vtkGetMacro(Method, int);
  void SetMethodToAdditive() { this->SetMethod(Additive); }
  void SetMethodToMultiplicative() { this->SetMethod(Multiplicative); }
  void SetMethodToBook() { this->SetMethod(Book); }
  void SetMethodToWeighted() { this->SetMethod(Weighted); }
  void SetMethodToPeeling() { this->SetMethod(Peeling); }
  void SetMethodToExact() { this->SetMethod(Exact); }
  static const char* GetMethodAsString(int method);
  ///@}

  ///@{
  /**
   * Weighted method: the weight function, an equation number of McGuire and
   * Bavoil (7, 8, 9 or 10), or 0 for w = 1. Default: 7.
   */
  virtual void SetWeightFunction(int function);
  vtkGetMacro(WeightFunction, int);
  ///@}

  ///@{
  /// Peeling method: the maximum number of peels, in [1, 10000]. Default: 16.
  vtkSetClampMacro(NumberOfPeels, int, 1, 10000);
  vtkGetMacro(NumberOfPeels, int);
  ///@}

  ///@{
  /**
   * Exact method: the most nodes (32 bytes each) the pool may hold, in
   * [1024, 2^27]. Default: 2^24 (512 MiB).
   */
  vtkSetClampMacro(MaximumNumberOfNodes, vtkIdType, 1024, vtkIdType(1) << 27);
  vtkGetMacro(MaximumNumberOfNodes, vtkIdType);
  ///@}

  ///@{
  /**
   * Exact method, for the last frame: the translucent fragments stored, the
   * pool's size, and the pixels deeper than the per-pixel sort limit; and
   * the frames so far that needed more nodes than MaximumNumberOfNodes.
   */
  vtkGetMacro(LastNumberOfFragments, vtkIdType);
  vtkGetMacro(NodeCapacity, vtkIdType);
  vtkGetMacro(LastNumberOfDeepPixels, vtkIdType);
  vtkGetMacro(NumberOfOverflows, int);
  ///@}

  /**
   * Exact method: what the last frame drawn with it did (fragments, nodes,
   * pixels sorted, the deepest pixel, pixels over the sort limit, a fallback
   * and why); IsExact() on it says whether that frame was exactly sorted.
   */
  vtkFXPerPixelListStatistics* GetLastFrameStatistics() { return this->Statistics; }

  ///@{
  /// The delegate that renders the translucent geometry (usually the
  /// vtkRenderStepsPass's own translucent pass).
  virtual void SetTranslucentPass(vtkRenderPass* pass);
  vtkGetObjectMacro(TranslucentPass, vtkRenderPass);
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;

protected:
  vtkFXOrderIndependentPass();
  ~vtkFXOrderIndependentPass() override;

private:
  vtkFXOrderIndependentPass(const vtkFXOrderIndependentPass&) = delete;
  void operator=(const vtkFXOrderIndependentPass&) = delete;

  void RenderBlended(const vtkRenderState* s);
  void RenderWeighted(const vtkRenderState* s);
  void RenderPeeling(const vtkRenderState* s);
  void RenderExact(const vtkRenderState* s);
  bool AppendFragments(const vtkRenderState* s, int width, int height);
  void MakeTargets(vtkOpenGLRenderWindow* window, int width, int height);

  void SetActiveMethod(int method);
  // What this pass made in its window's context: freed by
  // ReleaseGraphicsResources (the renderer calls it when the window goes) or,
  // if the window still lives, with the pass. (VTK's own callback for this,
  // vtkOpenGLResourceFreeCallback.h, is not among Debian's VTK 9.1 headers.)
  void ReleaseOwnResources(vtkWindow* w);
  vtkWeakPointer<vtkWindow> ContextWindow;

  int Method = Weighted;
  int ActiveMethod = Weighted; // the method being drawn (Exact falls back to Weighted)
  bool WarnedPeelingMultisampled = false;
  int WeightFunction = 7;
  int NumberOfPeels = 16;
  vtkRenderPass* TranslucentPass = nullptr;
  vtkTimeStamp CodeTime;       // the weighted shader code changed
  bool InWeightedStep = false; // the shader hooks apply only while accumulating
  bool InExactStep = false;
  int ViewportOrigin[2] = { 0, 0 };
  vtkIdType MaximumNumberOfNodes = vtkIdType(1) << 24;
  vtkIdType NodeCapacity = 0;
  vtkIdType LastNumberOfFragments = 0;
  vtkIdType LastNumberOfDeepPixels = 0;
  int NumberOfOverflows = 0;
  unsigned int NodeBuffer = 0; // GL names: VTK 9.1 wraps none of these
  unsigned int CounterBuffer = 0;
  unsigned int StatisticsBuffer = 0; // the deepest pixel (atomicMax)
  vtkNew<vtkFXPerPixelListStatistics> Statistics;
  vtkTextureObject* HeadTexture = nullptr;
  unsigned int ResolveProgram = 0; // the compute shader that sorts and composites
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;
  double ClippingRange[2] = { 0.1, 1000.0 };
  bool ParallelProjection = false;

  vtkDualDepthPeelingPass* PeelingPass = nullptr;
  vtkOpenGLFramebufferObject* Framebuffer = nullptr;
  vtkTextureObject* AccumulationTexture = nullptr;
  vtkTextureObject* WeightTexture = nullptr;
  vtkTextureObject* DepthTexture = nullptr;
  vtkOpenGLQuadHelper* FinalQuad = nullptr;
};

#endif
