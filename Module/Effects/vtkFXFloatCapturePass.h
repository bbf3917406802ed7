/**
 * @class   vtkFXFloatCapturePass
 * @brief   Renders its delegate into a 32-bit float framebuffer and keeps the
 *          linear RGBA and depth values for readback.
 *
 * VTK 9.1 renders into its own 8-bit RenderFramebuffer, which quantises every
 * colour to 1/255 and clamps it to [0,1]. Tests that compare a shader's
 * output with a CPU reference need the values as the fragment shader wrote
 * them. This pass is a vtkFramebufferPass with a GL_RGBA32F colour texture and
 * a 32-bit float depth texture; after each Render it copies both to the CPU.
 * The colour is also blitted (clamped) to the window as usual.
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkFXFloatCapturePass> capture;
 * capture->SetDelegatePass(steps);
 * renderer->SetPass(capture);
 * window->Render();
 * float rgba[4];
 * capture->GetPixel(x, y, rgba); // linear, unclamped
 * @endcode
 *
 * Pixel (0,0) is the bottom-left of the renderer's viewport, as in GL.
 *
 * @sa vtkFramebufferPass vtkFXOffscreenRenderWindow
 */
#ifndef vtkFXFloatCapturePass_h
#define vtkFXFloatCapturePass_h

#include "vtkFramebufferPass.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <vector> // the captured values

class vtkFloatArray;

class VTKFXEFFECTS_EXPORT vtkFXFloatCapturePass : public vtkFramebufferPass
{
public:
  static vtkFXFloatCapturePass* New();
  vtkTypeMacro(vtkFXFloatCapturePass, vtkFramebufferPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;

  ///@{
  /**
   * Whether Render copies the depth texture to the CPU too. Default: true.
   */
  vtkSetMacro(CaptureDepth, bool);
  vtkGetMacro(CaptureDepth, bool);
  vtkBooleanMacro(CaptureDepth, bool);
  ///@}

  ///@{
  /**
   * Size of the last capture, 0x0 before the first Render.
   */
  int GetCaptureWidth() const { return this->Width; }
  int GetCaptureHeight() const { return this->Height; }
  ///@}

  /**
   * RGBA of pixel (x, y) of the last capture. Returns false (and leaves rgba
   * alone) outside the capture.
   */
  bool GetPixel(int x, int y, float rgba[4]) const;

  /**
   * Window-space depth in [0,1] of pixel (x, y) of the last capture; -1
   * outside it or when CaptureDepth is off.
   */
  float GetDepth(int x, int y) const;

  /**
   * How many captured colour and depth values are NaN or infinite: an effect's
   * formula at its extremes must leave this at 0.
   */
  size_t CountNonFiniteValues() const;

  /**
   * All captured values, rows bottom to top: 4 floats a pixel for colour,
   * 1 for depth.
   */
  const std::vector<float>& GetRGBA() const { return this->RGBA; }
  const std::vector<float>& GetDepthValues() const { return this->Depth; }

  /// The same values in VTK arrays (4 and 1 components, rows bottom to top),
  /// the form Python and numpy reach (vtkmodules.util.numpy_support).
  void GetRGBAArray(vtkFloatArray* rgba) const;
  void GetDepthArray(vtkFloatArray* depth) const;

protected:
  vtkFXFloatCapturePass();
  ~vtkFXFloatCapturePass() override;

private:
  vtkFXFloatCapturePass(const vtkFXFloatCapturePass&) = delete;
  void operator=(const vtkFXFloatCapturePass&) = delete;

  bool CaptureDepth = true;
  int Width = 0;
  int Height = 0;
  std::vector<float> RGBA;
  std::vector<float> Depth;
};

#endif
