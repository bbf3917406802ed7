/**
 * @class   vtkFXImageReader
 * @brief   Reads an image file (PNG, JPEG, OpenEXR, TIFF, and whatever else
 *          OpenImageIO reads) into vtkImageData in its own precision, for the
 *          texture effects.
 *
 * The texture effects (vtkFXSphericalTextureEffect, ...) take a vtkImageData;
 * this reader gives them one from a file, as every front end does for
 * `map=FILE`. The output keeps the file's precision: 8-bit files give
 * unsigned char scalars, 16-bit files unsigned short, half, float and every
 * other type float (OpenImageIO's conversion: unsigned integers to [0, 1]).
 * The first four channels are read (grey, grey and alpha, RGB or RGBA); rows
 * run bottom to top, as VTK's images and GL's textures do. Colour values are
 * kept as stored (no sRGB decoding, and not multiplied by the alpha, which
 * OpenImageIO would otherwise do for PNG and TIFF), as vtkTexture uses them.
 *
 * A missing, unreadable or empty file, or one whose decoded pixels would
 * exceed 1 GiB (or 65536 pixels a side), gives a vtkErrorMacro naming the
 * file and the reason, and an empty output; GetErrorText keeps the reason
 * for a front end's one-line message.
 *
 * @sa vtkFXSphericalTextureEffect vtkImageData
 */
#ifndef vtkFXImageReader_h
#define vtkFXImageReader_h

#include "vtkImageAlgorithm.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include "vtkSmartPointer.h" // ReadImageParameter's image

#include <string> // the file name, the error

class vtkImageData;

class VTKFXEFFECTS_EXPORT vtkFXImageReader : public vtkImageAlgorithm
{
public:
  static vtkFXImageReader* New();
  vtkTypeMacro(vtkFXImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// Why the last read failed ("no such file", "empty image", ...), or "" after a good read.
  const char* GetErrorText() const { return this->ErrorText.c_str(); }

  /// The largest image read, in bytes of decoded pixels: 1 GiB.
  static constexpr double MaximumBytes = 1024.0 * 1024.0 * 1024.0;
  /// The largest side read, in pixels.
  static constexpr int MaximumSide = 65536;

protected:
  vtkFXImageReader();
  ~vtkFXImageReader() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;
  int RequestData(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;

  std::string FileName;
  std::string ErrorText;

private:
  vtkFXImageReader(const vtkFXImageReader&) = delete;
  void operator=(const vtkFXImageReader&) = delete;
};

namespace vtkfx
{
/// A description's file parameter read as an image, for the factories: the image, or a
/// vtkfx::UsageError "WHAT: 'FILE': why" (vtkfx-render exits 2 with it).
VTKFXEFFECTS_EXPORT vtkSmartPointer<vtkImageData> ReadImageParameter(
  const std::string& file, const std::string& what);
}

#endif
