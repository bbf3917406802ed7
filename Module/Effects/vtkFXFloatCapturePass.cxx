#include "vtkFXFloatCapturePass.h"

#include "vtkFloatArray.h" // the arrays Python reads

#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the colour and depth textures
#include "vtkfxOpenGL.h"      // glGetTexImage

#include <algorithm> // std::count_if
#include <cmath>     // std::isfinite

vtkStandardNewMacro(vtkFXFloatCapturePass);

//------------------------------------------------------------------------------
vtkFXFloatCapturePass::vtkFXFloatCapturePass()
{
  this->SetColorFormat(vtkTextureObject::Float32);
  this->SetDepthFormat(vtkTextureObject::Float32);
}

//------------------------------------------------------------------------------
vtkFXFloatCapturePass::~vtkFXFloatCapturePass() = default;

//------------------------------------------------------------------------------
void vtkFXFloatCapturePass::Render(const vtkRenderState* s)
{
  this->Superclass::Render(s);
  vtkTextureObject* color = this->GetColorTexture();
  if (!color || !color->GetHandle())
  {
    return; // the superclass has reported why
  }
  this->Width = static_cast<int>(color->GetWidth());
  this->Height = static_cast<int>(color->GetHeight());
  const size_t pixels = static_cast<size_t>(this->Width) * this->Height;

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  this->RGBA.resize(pixels * 4);
  color->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, this->RGBA.data());
  color->Deactivate();

  vtkTextureObject* depth = this->GetDepthTexture();
  if (this->CaptureDepth && depth && depth->GetHandle())
  {
    this->Depth.resize(pixels);
    depth->Activate();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, this->Depth.data());
    depth->Deactivate();
  }
  else
  {
    this->Depth.clear();
  }
}

//------------------------------------------------------------------------------
bool vtkFXFloatCapturePass::GetPixel(int x, int y, float rgba[4]) const
{
  if (x < 0 || y < 0 || x >= this->Width || y >= this->Height || this->RGBA.empty())
  {
    return false;
  }
  const float* p = this->RGBA.data() + 4 * (static_cast<size_t>(y) * this->Width + x);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = p[c];
  }
  return true;
}

//------------------------------------------------------------------------------
float vtkFXFloatCapturePass::GetDepth(int x, int y) const
{
  if (x < 0 || y < 0 || x >= this->Width || y >= this->Height || this->Depth.empty())
  {
    return -1.0f;
  }
  return this->Depth[static_cast<size_t>(y) * this->Width + x];
}

//------------------------------------------------------------------------------
size_t vtkFXFloatCapturePass::CountNonFiniteValues() const
{
  auto nonFinite = [](float v) { return !std::isfinite(v); };
  return static_cast<size_t>(std::count_if(this->RGBA.begin(), this->RGBA.end(), nonFinite) +
    std::count_if(this->Depth.begin(), this->Depth.end(), nonFinite));
}

//------------------------------------------------------------------------------
void vtkFXFloatCapturePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CaptureDepth: " << (this->CaptureDepth ? "On" : "Off") << "\n";
  os << indent << "CaptureSize: " << this->Width << "x" << this->Height << "\n";
}

//------------------------------------------------------------------------------
void vtkFXFloatCapturePass::GetRGBAArray(vtkFloatArray* rgba) const
{
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(this->RGBA.size() / 4));
  std::copy(this->RGBA.begin(), this->RGBA.end(), rgba->GetPointer(0));
}

//------------------------------------------------------------------------------
void vtkFXFloatCapturePass::GetDepthArray(vtkFloatArray* depth) const
{
  depth->SetNumberOfComponents(1);
  depth->SetNumberOfTuples(static_cast<vtkIdType>(this->Depth.size()));
  std::copy(this->Depth.begin(), this->Depth.end(), depth->GetPointer(0));
}
