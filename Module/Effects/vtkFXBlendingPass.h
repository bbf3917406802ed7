/**
 * @class   vtkFXBlendingPass
 * @brief   The order-independent blending of chapter 8 of the Wikibook "GLSL
 *          Programming/Unity" for the translucent step of a renderer:
 *          additive, multiplicative, or the book's two passes.
 *
 * Install it in place of a vtkRenderStepsPass's translucent step:
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXBlendingPass> blending;
 * blending->SetModeToBook();
 * blending->SetTranslucentPass(steps->GetTranslucentPass());
 * steps->SetTranslucentPass(blending);
 * renderer->SetPass(steps);
 * @endcode
 *
 * Modes (the fixed-function blend equations of the chapter; no shader code):
 * - Additive ("Blend SrcAlpha One"): result = background + sum(alpha C).
 *   Order independent; brightens, never attenuates.
 * - Multiplicative ("Blend Zero OneMinusSrcAlpha"): result = background x
 *   prod(1 - alpha). Attenuation only: the fragments' colours are not used.
 * - Book: the chapter's two passes, the multiplicative attenuation of the
 *   background by every fragment, then the additive colour:
 *   background x prod(1 - alpha) + sum(alpha C), the order-independent
 *   approximation of alpha blending that is good for small alpha.
 *
 * Translucent fragments are depth-tested against the opaque geometry (they
 * write no depth), and the framebuffer's alpha ends as coverage,
 * 1 - (1 - alpha_before) prod(1 - alpha), in every mode.
 *
 * @sa vtkFXWeightedBlendPass vtkFXPerPixelListPass vtkFXOrderIndependentPass
 */
#ifndef vtkFXBlendingPass_h
#define vtkFXBlendingPass_h

#include "vtkFXTranslucentPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXBlendingPass : public vtkFXTranslucentPass
{
public:
  static vtkFXBlendingPass* New();
  vtkTypeMacro(vtkFXBlendingPass, vtkFXTranslucentPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    Additive = 0,
    Multiplicative = 1,
    Book = 2
  };

  ///@{
  /// How the layers combine. Default: Book.
  vtkSetClampMacro(Mode, int, Additive, Book);
  vtkGetMacro(Mode, int);
  void SetModeToAdditive() { this->SetMode(Additive); }
  void SetModeToMultiplicative() { this->SetMode(Multiplicative); }
  void SetModeToBook() { this->SetMode(Book); }
  static const char* GetModeAsString(int mode);
  ///@}

  void Render(const vtkRenderState* s) override;

protected:
  vtkFXBlendingPass() = default;
  ~vtkFXBlendingPass() override = default;

private:
  vtkFXBlendingPass(const vtkFXBlendingPass&) = delete;
  void operator=(const vtkFXBlendingPass&) = delete;

  int Mode = Book;
};

#endif
