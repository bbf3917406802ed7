/**
 * @class   vtkFXPerPixelListStatistics
 * @brief   What vtkFXPerPixelListPass (the per-pixel list method) did
 *          in its last frame, so that exactness is a fact the application
 *          can check.
 *
 * The per-pixel list method is exact only within two limits: every
 * translucent fragment must fit in the node pool (MaximumNumberOfNodes), or
 * the frame is drawn with the weighted method instead; and a pixel deeper
 * than the sort limit (128 fragments) has its nearest 128 sorted and the rest
 * averaged behind them. This object says, for the last frame drawn with the
 * method: how many fragments were appended, how many nodes the pool has and
 * used, how many pixels had a list to sort and the longest list, how many
 * pixels were deeper than the sort limit, and whether the frame fell back to
 * the weighted method and why. IsExact() is true when neither limit was hit.
 *
 * @sa vtkFXPerPixelListPass vtkFXOrderIndependentPass
 */
#ifndef vtkFXPerPixelListStatistics_h
#define vtkFXPerPixelListStatistics_h

#include "vtkObject.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <algorithm> // std::min
#include <string>    // the fallback's reason

class VTKFXEFFECTS_EXPORT vtkFXPerPixelListStatistics : public vtkObject
{
public:
  static vtkFXPerPixelListStatistics* New();
  vtkTypeMacro(vtkFXPerPixelListStatistics, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The last frame's figures (0 before the first frame; set by the pass).
  vtkSetMacro(Fragments, vtkIdType);
  vtkGetMacro(Fragments, vtkIdType);
  vtkSetMacro(NodeCapacity, vtkIdType);
  vtkGetMacro(NodeCapacity, vtkIdType);
  vtkSetMacro(PixelsSorted, vtkIdType);
  vtkGetMacro(PixelsSorted, vtkIdType);
  vtkSetMacro(DeepestPixel, vtkIdType);
  vtkGetMacro(DeepestPixel, vtkIdType);
  vtkSetMacro(PixelsOverSortLimit, vtkIdType);
  vtkGetMacro(PixelsOverSortLimit, vtkIdType);
  vtkSetMacro(SortLimit, int);
  vtkGetMacro(SortLimit, int);
  ///@}

  ///@{
  /**
   * What weighted blending's bound would have been on the same layers
   * (vtkFXWeightedBlendPass::GetLastErrorBound): the largest
   * (1 - prod(1 - a)) (max C - min C) over the pixels, in colour units; 0
   * where every pixel's layers have one colour; -1 before a sorted frame
   * (and after a fallback). vtkFXOrderIndependentPass's automatic method
   * reads it.
   */
  vtkSetMacro(WeightedErrorBound, double);
  vtkGetMacro(WeightedErrorBound, double);
  ///@}

  /// The nodes the frame used: its fragments, at most the pool's size.
  vtkIdType GetNodesUsed() const { return std::min(this->Fragments, this->NodeCapacity); }

  ///@{
  /// Whether the frame was drawn with the weighted method instead, and why
  /// (empty when it was not).
  void SetFallback(const std::string& reason);
  bool GetFellBack() const { return !this->FallbackReason.empty(); }
  const char* GetFallbackReason() const { return this->FallbackReason.c_str(); }
  ///@}

  /// True when the frame was sorted exactly: no fallback, no pixel over the sort limit.
  bool IsExact() const { return !this->GetFellBack() && this->PixelsOverSortLimit == 0; }

  /// Back to a new frame: every figure 0, no fallback.
  void Reset();

protected:
  vtkFXPerPixelListStatistics();
  ~vtkFXPerPixelListStatistics() override;

private:
  vtkFXPerPixelListStatistics(const vtkFXPerPixelListStatistics&) = delete;
  void operator=(const vtkFXPerPixelListStatistics&) = delete;

  vtkIdType Fragments = 0;
  vtkIdType NodeCapacity = 0;
  vtkIdType PixelsSorted = 0;
  vtkIdType DeepestPixel = 0;
  vtkIdType PixelsOverSortLimit = 0;
  int SortLimit = 128;
  double WeightedErrorBound = -1.0;
  std::string FallbackReason;
};

#endif
