// vtkfx (private): depth textures that a depth blit can fill.
#ifndef vtkFXDepthFormat_h
#define vtkFXDepthFormat_h

class vtkTextureObject;

namespace vtkfx
{
/// Allocates `texture` (context set) as a width x height depth texture of the
/// format of the depth attachment of the framebuffer bound for reading (VTK's
/// render framebuffer, or a pass's float depth): a depth blit needs the same
/// format on both sides and fails silently otherwise.
void AllocateDepthLikeReadFramebuffer(vtkTextureObject* texture, int width, int height);
}

#endif
