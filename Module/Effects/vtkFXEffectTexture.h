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

class vtkActor;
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

  /**
   * Why an effect with this image changes nothing on `actor` now, for its IsIdle and
   * GetIdleReason, or "": no usable image ("it has no map (map=FILE, ...)"), or one larger than
   * the GL_MAX_TEXTURE_SIZE of the window drawing the actor (checked before the first draw;
   * said once as an error by `effect`), or the reason the last Bind failed, until the image
   * changes. `key` names the file parameter (`map`; another, `night`, names its setters
   * SetNightImage / SetNightTexture).
   */
  std::string IdleReason(vtkActor* actor, const char* effect, const char* key);

  /// For a failed Bind: keeps its reason for IdleReason, and says it once as an error.
  void Refuse(const std::string& error, vtkActor* actor, const char* effect);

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
  std::string Refusal;          ///< why GL refused the image, until it changes
  vtkMTimeType RefusedTime = 0; ///< the image's time then
  struct Observer
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    unsigned long Tag;
  };
  std::vector<Observer> Observers;
};

/**
 * Maps the point texture coordinates of the mesh `actor`'s polydata mapper draws to the
 * vertex attribute `attribute` (VTK 9.1 sends its own only for a vtkTexture, and an array
 * mapped to two attributes reaches the second one wrong, so the attribute reads a copy named
 * `array`, refreshed when the coordinates change). Returns "" or why not ("the mesh has no
 * point texture coordinates", "the actor has no polydata mapper").
 */
std::string MapTextureCoordinates(vtkActor* actor, const char* array, const char* attribute);

/**
 * Point tangents dP/du from the mesh's texture coordinates: vtkPolyDataTangents (on the mesh
 * triangulated, with normals where it has none) once per mesh, the mapper's input replaced by
 * a shallow copy with them as a float Tangents array (what VTK 9.1's mapper sends as
 * tangentMC) and a mark, so that a second call changes nothing. Returns "" or why not ("the
 * actor has no polydata mapper", "the mesh has no point texture coordinates", "no tangents
 * from the texture coordinates (vtkPolyDataTangents)"). For brushed metal's tangent=tcoords
 * and normal maps.
 */
std::string AddTangentsFromTextureCoordinates(vtkActor* actor);
}

#endif
