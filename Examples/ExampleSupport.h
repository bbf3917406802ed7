// What every example pipeline shares: its two arguments and writing the
// window to a PNG with VTK's own writer.
#ifndef ExampleSupport_h
#define ExampleSupport_h

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>
#include <string>

struct ExampleArguments
{
  std::string Output = "example.png"; // --output FILE.png
  std::string Data = VTKFX_DATA_DIR;  // --data DIR (vtkfx's Data/ folder)

  bool Parse(int argc, char* argv[])
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if ((arg == "--output" || arg == "--data") && i + 1 < argc)
      {
        (arg == "--output" ? this->Output : this->Data) = argv[++i];
      }
      else
      {
        std::cerr << argv[0] << ": unknown argument " << arg
                  << " (valid: --output FILE.png, --data DIR)\n";
        return false;
      }
    }
    return true;
  }
};

inline void WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
}

#endif
