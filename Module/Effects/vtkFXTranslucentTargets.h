// vtkfx (private): the float targets the order-independent passes draw
// translucent layers into, and the composite of their result over the scene.
#ifndef vtkFXTranslucentTargets_h
#define vtkFXTranslucentTargets_h

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLFramebufferObject;
class vtkTextureObject;
class vtkWindow;

/**
 * Targets of one order-independent pass, made lazily at the size of the area
 * drawn and resized with it:
 * - Colour: RGBA, 32-bit float (the weights of weighted blending reach 3e3
 *   times many layers, beyond half floats), the sums or the sorted composite;
 * - Weights (weighted blending only): R, 32-bit float;
 * - Highest and Lowest (weighted blending measuring its error bound): RGBA,
 *   32-bit float, blended by maximum: the largest r, g, b of the pixel's
 *   layers, and the largest -r, -g, -b (their smallest, negated);
 * - a copy of the opaque depth, so that hidden translucent fragments are
 *   rejected while the layers accumulate.
 * Composite draws a full-screen fragment shader over the area with
 * premultiplied alpha (ONE, ONE_MINUS_SRC_ALPHA, so the framebuffer's alpha
 * stays coverage), depth untouched; every GL state it changes is given back.
 */
class vtkFXTranslucentTargets
{
public:
  enum Kind
  {
    ColorOnly,            // an image a compute shader writes
    Accumulation,         // colour and weight targets with the opaque depth, to draw into
    AccumulationWithRange // those, and the layers' colour range (Highest, Lowest)
  };

  vtkFXTranslucentTargets() = default;
  ~vtkFXTranslucentTargets(); // the GL objects must be released before (Release)
  vtkFXTranslucentTargets(const vtkFXTranslucentTargets&) = delete;
  void operator=(const vtkFXTranslucentTargets&) = delete;

  /// Makes or resizes the targets to width x height in `window`'s context.
  void Prepare(vtkOpenGLRenderWindow* window, int width, int height, Kind kind);

  /**
   * Accumulation targets: binds them for drawing (after pushing the
   * framebuffer bindings), clears colour to (0, 0, 0, 1) and weights to 0,
   * and copies the opaque depth of the area at (x0, y0) of the framebuffer
   * that was bound for reading. It sets the viewport to the targets, disables
   * the scissor test (a renderer's tile is not where the targets are), and
   * sets the colour mask, clear colour and depth mask: the caller saves these
   * with vtkOpenGLState's scoped savers around the accumulation. End pops the
   * bindings. Prepared AccumulationWithRange, the range targets are drawn too
   * (cleared to -FLT_MAX, blended by maximum until End, which gives their
   * blend equation back).
   */
  void BeginAccumulation(vtkOpenGLRenderWindow* window, int x0, int y0);
  /// The same for the part `rect` (x, y, width, height in the targets) alone:
  /// cleared and copied there, the scissor test on and set to it (the caller
  /// saves the scissor box too); nullptr: all of it, as above.
  void BeginAccumulation(vtkOpenGLRenderWindow* window, int x0, int y0, const int rect[4]);
  void EndAccumulation(vtkOpenGLRenderWindow* window);

  /**
   * Draws `fragmentShader` (a vtkOpenGLQuadHelper fragment shader with the
   * colour target as sampler `accumulation` and the weights as `weights`) over
   * the area at (x0, y0) of the framebuffer bound for drawing.
   */
  void Composite(vtkOpenGLRenderWindow* window, const char* fragmentShader, int x0, int y0);

  vtkTextureObject* GetColor() const { return this->Color; }
  vtkTextureObject* GetWeights() const { return this->Weights; }
  /// The range targets (AccumulationWithRange; else nullptr).
  vtkTextureObject* GetHighest() const { return this->Highest; }
  vtkTextureObject* GetLowest() const { return this->Lowest; }
  /// The copy of the opaque depth (Accumulation).
  vtkTextureObject* GetDepth() const { return this->Depth; }

  /// Frees the GL objects (in `window`'s context, current).
  void Release(vtkWindow* window);

private:
  int Width = 0;
  int Height = 0;
  vtkTextureObject* Color = nullptr;
  vtkTextureObject* Weights = nullptr;
  vtkTextureObject* Depth = nullptr;
  vtkTextureObject* Highest = nullptr;
  vtkTextureObject* Lowest = nullptr;
  bool DrawRange = false; // this accumulation draws the range targets
  vtkOpenGLFramebufferObject* Framebuffer = nullptr;
  vtkOpenGLQuadHelper* Quad = nullptr;
  const char* QuadShader = nullptr; // the source the quad was made from
};

#endif
