// An effect's image as a GL texture (private to vtkfx::Effects): the image given as
// vtkImageData or through a vtkTexture, uploaded in its own precision (8-bit, 16-bit
// normalized, 32-bit float; grey and grey-alpha swizzled to RGB), once per window and again
// when the image changes, and bound to a texture unit for the draws of one frame (freed at the
// renderer's EndEvent, so that many textured actors do not hold units beyond their frame).
// GL resources are made lazily and freed by Release or with the holder.
#ifndef vtkFXEffectTexture_h
#define vtkFXEffectTexture_h

#include "vtkSmartPointer.h" // the image, the texture object
#include "vtkWeakPointer.h"  // the window, the renderers

#include <string>
#include <vector>

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTexture;
class vtkTextureObject;

namespace vtkfx
{
class EffectTexture
{
public:
  EffectTexture();
  ~EffectTexture();
  EffectTexture(const EffectTexture&) = delete;
  void operator=(const EffectTexture&) = delete;

  ///@{
  /// The image: a vtkImageData, or the input of a vtkTexture (its pipeline updated before each
  /// upload). Setting one clears the other.
  void SetImage(vtkImageData* image);
  vtkImageData* GetImage() const;
  void SetTexture(vtkTexture* texture);
  vtkTexture* GetTexture() const;
  ///@}

  /// The image the next draw uploads (the texture's input brought up to date), or null.
  vtkImageData* CurrentImage();

  /// Why there is nothing to draw with ("no image", "an empty image", "3 components of type
  /// int"), or "" when CurrentImage can be uploaded as far as the CPU can tell.
  std::string Problem();

  /// How texels are read: Repeat or ClampToEdge (vtkTextureObject's), with or without mipmaps.
  struct Sampling
  {
    int WrapS = 0, WrapT = 0;
    bool Mipmaps = false;
  };

  /**
   * Makes the texture current in `renderer`'s window (uploading it when the image or the
   * sampling changed since, or the window is another) and binds it to a texture unit until
   * the renderer's EndEvent. Returns the unit, or -1 with `error` set: no image, or one larger
   * than the window's GL_MAX_TEXTURE_SIZE (named), or no unit left.
   */
  int Bind(vtkRenderer* renderer, const Sampling& sampling, std::string& error);

  /// Frees the GL texture (in its window, if that still exists).
  void Release();

  /// The GL limit found at the last upload attempt (0 before).
  int GetMaximumSize() const { return this->MaximumSize; }

private:
  void Unbind();
  bool Upload(vtkImageData* image, const Sampling& sampling, std::string& error);

  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkTexture> Texture;
  vtkSmartPointer<vtkTextureObject> Object;
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  vtkMTimeType UploadedTime = 0;
  vtkMTimeType ContextTime = 0; ///< the window's context when the texture was made
  vtkImageData* UploadedImage = nullptr;
  Sampling Uploaded;
  int MaximumSize = 0;
  bool Bound = false;
  struct Observer
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    unsigned long Tag;
  };
  std::vector<Observer> Observers;
};
}

#endif
