/**
 * @class   vtkFXWeightedBlendPass
 * @brief   Weighted blended order-independent transparency for the
 *          translucent step of a renderer.
 *
 * McGuire and Bavoil, "Weighted Blended Order-Independent Transparency",
 * JCGT 2(2) 2013: one pass over the translucent geometry accumulates, per
 * pixel, the weighted sums of w alpha C and w alpha (into 32-bit float
 * targets, so weights cannot overflow half floats) and the revealage
 * prod(1 - alpha); a full-screen step composites the weighted average colour
 * over the background attenuated by the revealage. WeightFunction selects
 * the paper's equation 7, 8, 9 or 10, which weigh near fragments more, or 0
 * for w = 1 (the plain average of VTK's vtkOrderIndependentTranslucentPass).
 * Exact for one layer and for layers of one colour; otherwise an
 * approximation whose error the OIT bench measures.
 *
 * Install it like any vtkfx translucent pass:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXWeightedBlendPass> weighted;
 * weighted->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(weighted);
 * renderer->SetPass(steps);
 * @endcode
 *
 * The weights need view depth: the shader rebuilds it from the window depth
 * and the camera's clipping range (perspective or parallel). Translucent
 * fragments are depth-tested against a copy of the opaque depth; the
 * framebuffer's alpha ends as coverage.
 *
 * @sa vtkOrderIndependentTranslucentPass vtkFXPerPixelListPass
 * vtkFXOrderIndependentPass
 */
#ifndef vtkFXWeightedBlendPass_h
#define vtkFXWeightedBlendPass_h

#include "vtkFXTranslucentPass.h"
#include "vtkTimeStamp.h"       // the fragment code's time
#include "vtkfxEffectsModule.h" // for the export macro

#include <memory> // the targets

class vtkFXTranslucentTargets;
class vtkOpenGLRenderWindow;

class VTKFXEFFECTS_EXPORT vtkFXWeightedBlendPass : public vtkFXTranslucentPass
{
public:
  static vtkFXWeightedBlendPass* New();
  vtkTypeMacro(vtkFXWeightedBlendPass, vtkFXTranslucentPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The weight function, an equation number of McGuire and Bavoil (7, 8, 9
   * or 10), or 0 for w = 1; any other value is an error and changes nothing.
   * Default: 7.
   */
  virtual void SetWeightFunction(int function);
  vtkGetMacro(WeightFunction, int);
  ///@}

  ///@{
  /**
   * Measure every frame how far its colour can be from the sorted composite
   * of the same layers (GetLastErrorBound): for vtkFXOrderIndependentPass's
   * automatic method. Costs two more float targets (32 bytes a pixel), a
   * maximum per fragment and a compute pass over the area; needs GL 4.3
   * (compute shaders, shader storage). Default: off.
   */
  virtual void SetMeasureErrorBound(bool measure);
  vtkGetMacro(MeasureErrorBound, bool);
  vtkBooleanMacro(MeasureErrorBound, bool);
  ///@}

  /**
   * The last measured frame's bound on the difference, in colour units, of
   * any pixel's colour channel from the sorted composite:
   * max over pixels of (1 - prod(1 - a)) (max C - min C), the range over the
   * pixel's layers (alpha above 0) of each channel, the largest channel's.
   * Both composites are the covered share 1 - prod(1 - a) times an average
   * of the layers' colours (the weighted one with the weights', the sorted
   * one with a_i prod(front of i)(1 - a_j)), over the same background times
   * prod(1 - a); two averages of the same colours differ by at most their
   * range. 0: exact (every pixel's layers have one colour: one layer, or
   * equal colours). -1: the last frame did not measure (nothing drawn, or
   * MeasureErrorBound off).
   */
  double GetLastErrorBound() const { return this->LastErrorBound; }

  void Render(const vtkRenderState* s) override;
  /// Changes when MeasureErrorBound does (the fragment code's extra outputs).
  vtkMTimeType GetShaderStageMTime() override;

  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;

protected:
  vtkFXWeightedBlendPass();
  ~vtkFXWeightedBlendPass() override;
  void ReleaseOwnResources(vtkWindow* w) override;

private:
  vtkFXWeightedBlendPass(const vtkFXWeightedBlendPass&) = delete;
  void operator=(const vtkFXWeightedBlendPass&) = delete;

  /// The bound of the frame just accumulated, from the range targets.
  double MeasureBound(vtkOpenGLRenderWindow* window, int width, int height);

  int WeightFunction = 7;
  bool MeasureErrorBound = false;
  double LastErrorBound = -1.0;
  vtkTimeStamp CodeTime;         // the fragment code's last change
  unsigned int BoundProgram = 0; // raw GL: VTK 9.1 has no compute shader wrapper
  unsigned int BoundBuffer = 0;
  float DepthRange[3] = { 0.1f, 1000.0f, 0.0f }; // near, far, 1 if parallel: this frame's
  std::unique_ptr<vtkFXTranslucentTargets> Targets;
};

#endif
