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
#include "vtkfxEffectsModule.h" // for the export macro

#include <memory> // the targets

class vtkFXTranslucentTargets;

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

  void Render(const vtkRenderState* s) override;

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

  int WeightFunction = 7;
  float DepthRange[3] = { 0.1f, 1000.0f, 0.0f }; // near, far, 1 if parallel: this frame's
  std::unique_ptr<vtkFXTranslucentTargets> Targets;
};

#endif
