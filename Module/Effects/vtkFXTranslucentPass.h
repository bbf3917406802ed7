/**
 * @class   vtkFXTranslucentPass
 * @brief   Base of vtkfx's passes for the translucent step of a renderer:
 *          the delegate that draws the translucent geometry, and the GL
 *          objects a pass makes in its window's context.
 *
 * A subclass replaces the translucent step of a vtkRenderStepsPass and calls
 * the delegate (usually the steps' own translucent pass) as its technique
 * needs: once with a blend function, once into float targets, or once to fill
 * per-pixel lists. ShouldRender() is the common start of Render: no delegate
 * is a warning, and a frame without translucent geometry costs nothing.
 *
 * GL objects a subclass makes live in the window's context; the subclass
 * frees them in ReleaseOwnResources, which runs when the renderer releases
 * its graphics resources or, if the window still lives, when the pass is
 * deleted (its destructor calls ReleaseWhileTheWindowLives).
 *
 * @sa vtkFXBlendingPass vtkFXWeightedBlendPass vtkFXPerPixelListPass
 * vtkFXOrderIndependentPass vtkRenderStepsPass
 */
#ifndef vtkFXTranslucentPass_h
#define vtkFXTranslucentPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkWeakPointer.h"     // the window its GL objects live in
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXTranslucentPass : public vtkOpenGLRenderPass
{
public:
  vtkTypeMacro(vtkFXTranslucentPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The delegate that renders the translucent geometry (usually the
  /// vtkRenderStepsPass's own translucent pass). Default: none.
  virtual void SetTranslucentPass(vtkRenderPass* pass);
  vtkGetObjectMacro(TranslucentPass, vtkRenderPass);
  ///@}

  /// Frees what this pass made in `w`'s context, and the delegate's.
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkFXTranslucentPass() = default;
  ~vtkFXTranslucentPass() override;

  /**
   * The start of Render: false (nothing to draw, nothing rendered) without a
   * delegate (warned) or without translucent geometry among the props;
   * otherwise remembers the window the pass draws in.
   */
  bool ShouldRender(const vtkRenderState* s);

  /// What the subclass made in `w`'s context. Default: nothing.
  virtual void ReleaseOwnResources(vtkWindow* w);

  /// For a subclass's destructor: ReleaseOwnResources in the window's context
  /// if a window still holds what the pass made.
  void ReleaseWhileTheWindowLives();

  vtkRenderPass* TranslucentPass = nullptr;

private:
  vtkFXTranslucentPass(const vtkFXTranslucentPass&) = delete;
  void operator=(const vtkFXTranslucentPass&) = delete;

  // (VTK's own callback for this, vtkOpenGLResourceFreeCallback.h, is not
  // among Debian's VTK 9.1 headers.)
  vtkWeakPointer<vtkWindow> ContextWindow;
};

#endif
