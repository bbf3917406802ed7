#include "vtkFXImageReader.h"

#include "vtkDataArray.h"                     // the scalars
#include "vtkImageData.h"                     // the output
#include "vtkInformation.h"                   // the pipeline's keys
#include "vtkInformationVector.h"             // the pipeline's keys
#include "vtkObjectFactory.h"                 // for vtkStandardNewMacro
#include "vtkPointData.h"                     // the scalars
#include "vtkStreamingDemandDrivenPipeline.h" // WHOLE_EXTENT

#include "vtkfxParameters.h" // UsageError

#include <OpenImageIO/imageio.h>

#include <algorithm> // std::min
#include <sys/stat.h>

vtkStandardNewMacro(vtkFXImageReader);

namespace
{
// OIIO's errors come one a line: the first, for a one-line message
std::string FirstLine(const std::string& text)
{
  const size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

OIIO::TypeDesc ReadType(int scalarType)
{
  return scalarType == VTK_UNSIGNED_CHAR ? OIIO::TypeDesc::UINT8
    : scalarType == VTK_UNSIGNED_SHORT   ? OIIO::TypeDesc::UINT16
                                         : OIIO::TypeDesc::FLOAT;
}

// Colours as the file stores them: OpenImageIO would multiply a PNG's or TIFF's colours by its
// alpha (associated alpha), and a gloss map's or a cut-out's colour is not its coverage
const OIIO::ImageSpec& Unassociated()
{
  static const OIIO::ImageSpec config = []() {
    OIIO::ImageSpec c;
    c.attribute("oiio:UnassociatedAlpha", 1);
    return c;
  }();
  return config;
}

struct Header
{
  int Width = 0, Height = 0, Channels = 0, ScalarType = VTK_UNSIGNED_CHAR;
};

// The file's size, channels and type as vtkfx reads them, or why not ("" when readable).
std::string ReadHeader(const std::string& file, Header& header)
{
  if (file.empty())
  {
    return "no file name given";
  }
  struct stat status;
  if (stat(file.c_str(), &status) != 0)
  {
    return "no such file";
  }
  if (!S_ISREG(status.st_mode))
  {
    return "not a regular file";
  }
  auto in = OIIO::ImageInput::open(file, &Unassociated());
  if (!in)
  {
    const std::string why = FirstLine(OIIO::geterror());
    return why.empty() ? "not an image OpenImageIO reads" : why;
  }
  const OIIO::ImageSpec spec = in->spec();
  in->close();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
  {
    return "an empty image";
  }
  if (spec.depth > 1)
  {
    return "a volume, not an image";
  }
  header.Width = spec.width;
  header.Height = spec.height;
  header.Channels = std::min(spec.nchannels, 4);
  const OIIO::TypeDesc format = spec.format;
  header.ScalarType = format == OIIO::TypeDesc::UINT8 ? VTK_UNSIGNED_CHAR
    : format == OIIO::TypeDesc::UINT16                ? VTK_UNSIGNED_SHORT
                                                      : VTK_FLOAT;
  const double bytes = static_cast<double>(header.Width) * header.Height * header.Channels *
    static_cast<double>(ReadType(header.ScalarType).size());
  if (header.Width > vtkFXImageReader::MaximumSide ||
    header.Height > vtkFXImageReader::MaximumSide || bytes > vtkFXImageReader::MaximumBytes)
  {
    return std::to_string(header.Width) + " x " + std::to_string(header.Height) +
      " pixels, more than vtkfx reads (at most " + std::to_string(vtkFXImageReader::MaximumSide) +
      " a side and 1 GiB of pixels)";
  }
  return std::string();
}

// The pixels into `output`, or why not.
std::string ReadPixels(const std::string& file, const Header& header, vtkImageData* output)
{
  output->SetExtent(0, header.Width - 1, 0, header.Height - 1, 0, 0);
  output->AllocateScalars(header.ScalarType, header.Channels);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  scalars->SetName("Colors");
  auto in = OIIO::ImageInput::open(file, &Unassociated());
  const OIIO::TypeDesc type = ReadType(header.ScalarType);
  const OIIO::stride_t pixelBytes = static_cast<OIIO::stride_t>(header.Channels * type.size());
  const OIIO::stride_t rowBytes = pixelBytes * header.Width;
  // images run top to bottom, VTK's rows bottom to top: start at the last row, step back
  char* lastRow = static_cast<char*>(scalars->GetVoidPointer(0)) + rowBytes * (header.Height - 1);
  if (!in || !in->read_image(0, 0, 0, header.Channels, type, lastRow, pixelBytes, -rowBytes))
  {
    const std::string why = FirstLine(in ? in->geterror() : OIIO::geterror());
    output->Initialize();
    return why.empty() ? "the pixels do not read" : why;
  }
  in->close();
  return std::string();
}
}

//------------------------------------------------------------------------------
vtkFXImageReader::vtkFXImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkFXImageReader::~vtkFXImageReader() = default;

int vtkFXImageReader::FillInputPortInformation(int, vtkInformation*)
{
  return 1;
}

//------------------------------------------------------------------------------
int vtkFXImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs)
{
  Header header;
  vtkInformation* info = outputs->GetInformationObject(0);
  this->ErrorText = ReadHeader(this->FileName, header);
  if (!this->ErrorText.empty())
  {
    const int none[6] = { 0, -1, 0, -1, 0, -1 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), none, 6);
    return 1; // an empty output; RequestData reports the error
  }
  const int extent[6] = { 0, header.Width - 1, 0, header.Height - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(info, header.ScalarType, header.Channels);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFXImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs)
{
  vtkImageData* output = vtkImageData::GetData(outputs);
  output->Initialize();
  Header header;
  this->ErrorText = ReadHeader(this->FileName, header);
  if (this->ErrorText.empty())
  {
    this->ErrorText = ReadPixels(this->FileName, header, output);
  }
  if (!this->ErrorText.empty())
  {
    vtkErrorMacro(<< "'" << this->FileName << "': " << this->ErrorText);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkFXImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "ErrorText: " << this->ErrorText << "\n";
}

//------------------------------------------------------------------------------
namespace vtkfx
{
vtkSmartPointer<vtkImageData> ReadImageParameter(const std::string& file, const std::string& what)
{
  Header header;
  auto image = vtkSmartPointer<vtkImageData>::New();
  std::string why = ReadHeader(file, header);
  why = why.empty() ? ReadPixels(file, header, image) : why;
  if (!why.empty())
  {
    throw UsageError(what + ": '" + file + "': " + why);
  }
  return image;
}
}
