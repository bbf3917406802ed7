/**
 * @class   vtkFXPerPixelListPass
 * @brief   Translucency sorted per pixel: every translucent fragment is kept
 *          in its pixel's list, and each list is sorted by depth and
 *          composited front to back.
 *
 * Per-pixel linked lists (Yang, Hensley, Grun and Thibieroz, "Real-Time
 * Concurrent Linked List Construction on the GPU", EGSR 2010):
 * 1. append: one pass over the translucent geometry adds every visible
 *    fragment (early depth test against the opaque geometry) to its pixel's
 *    list, in a node pool in a shader storage buffer, through an atomic
 *    counter;
 * 2. grow: a frame that needed more nodes than the pool holds grows the pool
 *    to what was counted and appends again;
 * 3. resolve: a compute shader sorts each list by depth and composites it
 *    front to back into a float image;
 * 4. composite: that image over the scene, as premultiplied alpha.
 *
 * The result is the sorted composite, within two limits that every frame
 * reports in GetLastFrameStatistics() (vtkFXPerPixelListStatistics::IsExact):
 * - the pool holds at most MaximumNumberOfNodes (32 bytes each); a frame
 *   needing more is drawn by the fallback pass (a vtkFXWeightedBlendPass,
 *   GetFallbackPass) instead, counted (GetNumberOfOverflows) and warned
 *   about;
 * - pixels deeper than 128 fragments keep their nearest 128 sorted and
 *   composite the rest behind them as their weighted average.
 *
 * Needs GL 4.3 features (shader storage buffers, atomic counters, image
 * load/store, compute shaders), which llvmpipe has; with multisampling, a
 * fragment joins its pixel's list when it covers the pixel's first sample.
 * Install it like any vtkfx translucent pass:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXPerPixelListPass> lists;
 * lists->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(lists);
 * renderer->SetPass(steps);
 * @endcode
 *
 * @sa vtkFXPerPixelListStatistics vtkFXWeightedBlendPass vtkDualDepthPeelingPass
 * vtkFXOrderIndependentPass
 */
#ifndef vtkFXPerPixelListPass_h
#define vtkFXPerPixelListPass_h

#include "vtkFXTranslucentPass.h"
#include "vtkNew.h"             // the statistics and the fallback
#include "vtkfxEffectsModule.h" // for the export macro

#include <memory> // the targets

class vtkFXPerPixelListStatistics;
class vtkFXTranslucentTargets;
class vtkFXWeightedBlendPass;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXPerPixelListPass : public vtkFXTranslucentPass
{
public:
  static vtkFXPerPixelListPass* New();
  vtkTypeMacro(vtkFXPerPixelListPass, vtkFXTranslucentPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The most nodes (32 bytes each) the pool may hold, in [1024, 2^27].
   * Default: 2^24 (512 MiB). The pool starts at one node a pixel and grows
   * to what a frame needs, up to this.
   */
  vtkSetClampMacro(MaximumNumberOfNodes, vtkIdType, 1024, vtkIdType(1) << 27);
  vtkGetMacro(MaximumNumberOfNodes, vtkIdType);
  ///@}

  /// The nodes the pool holds now.
  vtkGetMacro(NodeCapacity, vtkIdType);

  /// The frames so far that needed more nodes than MaximumNumberOfNodes.
  vtkGetMacro(NumberOfOverflows, int);

  /**
   * What the last frame did: fragments, nodes, pixels sorted, the deepest
   * pixel, pixels over the sort limit, a fallback and why; IsExact() on it
   * says whether that frame was exactly sorted.
   */
  vtkFXPerPixelListStatistics* GetLastFrameStatistics();

  /// The pass that draws a frame that overflows the pool (its weight function can be set).
  vtkFXWeightedBlendPass* GetFallbackPass();

  void SetTranslucentPass(vtkRenderPass* pass) override;
  void Render(const vtkRenderState* s) override;

  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;

protected:
  vtkFXPerPixelListPass();
  ~vtkFXPerPixelListPass() override;
  void ReleaseOwnResources(vtkWindow* w) override;

private:
  vtkFXPerPixelListPass(const vtkFXPerPixelListPass&) = delete;
  void operator=(const vtkFXPerPixelListPass&) = delete;

  // the stages of Render
  void MakeLists(vtkOpenGLRenderWindow* window, int width, int height);
  void AllocateNodes(vtkIdType nodes);
  vtkIdType AppendFragments(const vtkRenderState* s);
  bool FallBack(const vtkRenderState* s, vtkIdType needed);
  /// The resolve for lists of up to `layers` sorted (4 by selection; 16, 32,
  /// 64 or 128 in a local array).
  unsigned int ResolveProgramFor(int layers);
  void Resolve(vtkOpenGLRenderWindow* window, int width, int height, unsigned int program);

  vtkIdType MaximumNumberOfNodes = vtkIdType(1) << 24;
  vtkIdType NodeCapacity = 0;
  int NumberOfOverflows = 0;
  int ViewportOrigin[2] = { 0, 0 };
  vtkNew<vtkFXPerPixelListStatistics> Statistics;
  vtkNew<vtkFXWeightedBlendPass> Fallback;
  std::unique_ptr<vtkFXTranslucentTargets> Targets; // the resolved image
  vtkTextureObject* HeadTexture = nullptr;          // one list head (uint) a pixel
  unsigned int NodeBuffer = 0;                      // GL names: VTK 9.1 wraps none of these
  unsigned int CounterBuffer = 0;
  unsigned int StatisticsBuffer = 0; // the deepest pixel (atomicMax)
  // the compute shaders that sort and composite, by how many layers they sort
  // (4 by selection, 16, 32, 64, 128): less local memory is faster on llvmpipe
  unsigned int ResolvePrograms[5] = { 0, 0, 0, 0, 0 };
  vtkIdType LastDeepestPixel = 0; // the last frame's, to pick the first resolve to try
};

#endif
