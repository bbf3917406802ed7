#include "vtkFXTextureEffect.h"

#include "vtkFXEffectTexture.h" // the image as a GL texture
#include "vtkImageData.h"       // the image

#include <string>

//------------------------------------------------------------------------------
vtkFXTextureEffect::vtkFXTextureEffect()
  : Map(new vtkfx::EffectTexture)
{
}

vtkFXTextureEffect::~vtkFXTextureEffect() = default;

//------------------------------------------------------------------------------
void vtkFXTextureEffect::SetImage(vtkImageData* image)
{
  if (image != this->Map->GetImage() || this->Map->GetTexture())
  {
    this->Map->SetImage(image);
    this->Modified();
  }
}

vtkImageData* vtkFXTextureEffect::GetImage()
{
  return this->Map->GetImage();
}

void vtkFXTextureEffect::SetTexture(vtkTexture* texture)
{
  if (texture != this->Map->GetTexture() || this->Map->GetImage())
  {
    this->Map->SetTexture(texture);
    this->Modified();
  }
}

vtkTexture* vtkFXTextureEffect::GetTexture()
{
  return this->Map->GetTexture();
}

bool vtkFXTextureEffect::SetImageParameter(const char* key, vtkImageData* image)
{
  if (!key || std::string(key) != this->GetImageKey())
  {
    return false;
  }
  this->SetImage(image);
  return true;
}

//------------------------------------------------------------------------------
const char* vtkFXTextureEffect::GetFilterAsString(int filter)
{
  return filter == Linear ? "linear" : "mipmap";
}

//------------------------------------------------------------------------------
bool vtkFXTextureEffect::BindImage(
  vtkActor* actor, vtkRenderer* renderer, int wrapS, int wrapT, int uniform)
{
  vtkfx::EffectTexture::Sampling sampling;
  sampling.WrapS = wrapS;
  sampling.WrapT = wrapT;
  sampling.Mipmaps = this->Filter == Mipmap;
  std::string error;
  const int unit = this->Map->Bind(renderer, sampling, error);
  if (unit < 0)
  {
    this->Map->Refuse(
      error + "; the actor is drawn without the " + this->GetImageKey() + " from the next frame on",
      actor, this->GetEffectName());
    return false;
  }
  this->Uniforms.Set(uniform, unit);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkFXTextureEffect::MapTextureCoordinates(vtkActor* actor)
{
  return vtkfx::MapTextureCoordinates(actor, "vtkfx texture tcoords", "vtkfxTCoordMC");
}

void vtkFXTextureEffect::AddTextureCoordinates(vtkFXShaderCode& code, const std::string& prefix)
{
  // the attribute MapTextureCoordinates maps; declared once however many effects read it
  code.VertexDeclarations +=
    "#ifndef VTKFX_TCOORD\n#define VTKFX_TCOORD\nin vec2 vtkfxTCoordMC;\n#endif\n";
  code.AddVarying("vec2", prefix + "tcoord");
  code.VertexImpl += "  " + prefix + "tcoordVSOutput = vtkfxTCoordMC; // texture coordinates\n";
}

std::string vtkFXTextureEffect::Lookup(const std::string& prefix, const std::string& uv) const
{
  const std::string sampler = prefix + this->GetImageKey();
  return this->Filter == Mipmap ? "texture(" + sampler + ", " + uv + ")"
                                : "textureLod(" + sampler + ", " + uv + ", 0.0)";
}

//------------------------------------------------------------------------------
bool vtkFXTextureEffect::IsIdle(vtkActor* actor)
{
  return !this->GetIdleReason(actor).empty();
}

std::string vtkFXTextureEffect::GetIdleReason(vtkActor* actor)
{
  return this->Map->IdleReason(actor, this->GetEffectName(), this->GetImageKey());
}

void vtkFXTextureEffect::ReleaseGraphicsResources()
{
  this->Map->Release();
}

//------------------------------------------------------------------------------
void vtkFXTextureEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Image: " << this->Map->GetImage() << "\n";
  os << indent << "Texture: " << this->Map->GetTexture() << "\n";
  os << indent << "Filter: " << GetFilterAsString(this->Filter) << "\n";
}
