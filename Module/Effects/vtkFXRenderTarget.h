// vtkfx (private): where a pass draws, and depth textures a blit can fill.
#ifndef vtkFXRenderTarget_h
#define vtkFXRenderTarget_h

#include <string> // compute shader source, its log

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderState;
class vtkTextureObject;

namespace vtkfx
{
/// The area a pass draws into: the renderer's tile of the window, or all of
/// the framebuffer object the render state names (a vtkFramebufferPass
/// renders its delegates at the origin of its own framebuffer).
void GetTargetArea(const vtkRenderState* s, int& width, int& height, int& x0, int& y0);

/// A new width x height float texture in `window`'s context, e.g.
/// (GL_RGBA32F, GL_RGBA, 4) or (GL_R32F, GL_RED, 1). The caller deletes it.
vtkTextureObject* NewFloatTexture(vtkOpenGLRenderWindow* window, int width, int height,
  int internalFormat, int format, int components);

/// Allocates `texture` (context set) as a width x height depth texture of the
/// format of the depth attachment of the framebuffer bound for reading (VTK's
/// render framebuffer, or a pass's float depth): a depth blit needs the same
/// format on both sides and fails silently otherwise.
void AllocateDepthLikeReadFramebuffer(vtkTextureObject* texture, int width, int height);

/// A new framebuffer object in `window`'s context with `color` as its first
/// colour attachment and `depth` as its depth attachment (either may be
/// null); the bindings are given back as they were. The caller deletes it.
vtkOpenGLFramebufferObject* NewFramebuffer(
  vtkOpenGLRenderWindow* window, vtkTextureObject* color, vtkTextureObject* depth);

/// A linked GL program of the compute shader `source` (its "#version 430
/// core" line put first), in the current context; raw GL, since VTK 9.1 has
/// no compute shader wrapper. 0 when it does not compile, with the
/// compiler's log in `log`. The caller deletes it (glDeleteProgram).
unsigned int MakeComputeProgram(const std::string& source, std::string& log);
}

#endif
