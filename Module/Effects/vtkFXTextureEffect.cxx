#include "vtkFXTextureEffect.h"

#include "vtkFXEffectTexture.h" // the image as a GL texture
#include "vtkImageData.h"       // the image

#include <string>

struct vtkFXTextureEffect::Extra
{
  std::string Key;
  std::unique_ptr<vtkfx::EffectTexture> Image;
};

//------------------------------------------------------------------------------
vtkFXTextureEffect::vtkFXTextureEffect()
  : Map(new vtkfx::EffectTexture)
{
}

vtkFXTextureEffect::~vtkFXTextureEffect() = default;

//------------------------------------------------------------------------------
int vtkFXTextureEffect::AddImage(const char* key)
{
  this->Extras.push_back({ key ? key : "", std::make_unique<vtkfx::EffectTexture>() });
  return static_cast<int>(this->Extras.size());
}

vtkfx::EffectTexture* vtkFXTextureEffect::ImageAt(int index) const
{
  if (index == 0)
  {
    return this->Map.get();
  }
  return index > 0 && index <= static_cast<int>(this->Extras.size())
    ? this->Extras[index - 1].Image.get()
    : nullptr;
}

const char* vtkFXTextureEffect::KeyAt(int index) const
{
  if (index == 0)
  {
    return this->GetImageKey();
  }
  return index > 0 && index <= static_cast<int>(this->Extras.size())
    ? this->Extras[index - 1].Key.c_str()
    : "";
}

//------------------------------------------------------------------------------
void vtkFXTextureEffect::SetImage(vtkImageData* image)
{
  this->SetImage(0, image);
}

vtkImageData* vtkFXTextureEffect::GetImage()
{
  return this->Map->GetImage();
}

void vtkFXTextureEffect::SetTexture(vtkTexture* texture)
{
  this->SetTexture(0, texture);
}

vtkTexture* vtkFXTextureEffect::GetTexture()
{
  return this->Map->GetTexture();
}

void vtkFXTextureEffect::SetImage(int index, vtkImageData* image)
{
  vtkfx::EffectTexture* map = this->ImageAt(index);
  if (map && (image != map->GetImage() || map->GetTexture()))
  {
    map->SetImage(image);
    this->Modified();
  }
}

vtkImageData* vtkFXTextureEffect::GetImage(int index)
{
  vtkfx::EffectTexture* map = this->ImageAt(index);
  return map ? map->GetImage() : nullptr;
}

void vtkFXTextureEffect::SetTexture(int index, vtkTexture* texture)
{
  vtkfx::EffectTexture* map = this->ImageAt(index);
  if (map && (texture != map->GetTexture() || map->GetImage()))
  {
    map->SetTexture(texture);
    this->Modified();
  }
}

vtkTexture* vtkFXTextureEffect::GetTexture(int index)
{
  vtkfx::EffectTexture* map = this->ImageAt(index);
  return map ? map->GetTexture() : nullptr;
}

bool vtkFXTextureEffect::SetImageParameter(const char* key, vtkImageData* image)
{
  for (int i = 0; key && this->ImageAt(i); ++i)
  {
    if (std::string(key) == this->KeyAt(i))
    {
      this->SetImage(i, image);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const char* vtkFXTextureEffect::GetFilterAsString(int filter)
{
  return filter == Linear ? "linear" : "mipmap";
}

//------------------------------------------------------------------------------
bool vtkFXTextureEffect::BindImage(
  int index, vtkActor* actor, vtkRenderer* renderer, int wrapS, int wrapT, int uniform)
{
  vtkfx::EffectTexture* map = this->ImageAt(index);
  if (!map)
  {
    return false;
  }
  vtkfx::EffectTexture::Sampling sampling;
  sampling.WrapS = wrapS;
  sampling.WrapT = wrapT;
  sampling.Mipmaps = this->Filter == Mipmap;
  std::string error;
  const int unit = map->Bind(renderer, sampling, error);
  if (unit < 0)
  {
    map->Refuse(
      error + "; the actor is drawn without the " + this->KeyAt(index) + " from the next frame on",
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

void vtkFXTextureEffect::AddTextureCoordinates(vtkFXShaderCode& code, const std::string&)
{
  // the attribute MapTextureCoordinates maps, one varying and one fragment variable, declared
  // once however many effects read them (vtkFXShaderCode merges varyings of one name)
  code.VertexDeclarations +=
    "#ifndef VTKFX_TCOORD\n#define VTKFX_TCOORD\nin vec2 vtkfxTCoordMC;\n#endif\n";
  code.AddVarying("vec2", "vtkfxTCoord");
  code.VertexImpl += "#ifndef VTKFX_TCOORD_SET\n#define VTKFX_TCOORD_SET\n"
                     "  vtkfxTCoordVSOutput = vtkfxTCoordMC; // texture coordinates\n#endif\n";
  code.FragmentEarly += "#ifndef VTKFX_TCOORD_READ\n#define VTKFX_TCOORD_READ\n"
                        "  vec2 vtkfxTCoord = vtkfxTCoordVSOutput; // a parallax effect moves it\n"
                        "#endif\n";
}

std::string vtkFXTextureEffect::Lookup(
  int index, const std::string& prefix, const std::string& uv) const
{
  const std::string sampler = prefix + this->KeyAt(index);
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
  for (int i = 0; this->ImageAt(i); ++i)
  {
    std::string reason = this->ImageAt(i)->IdleReason(actor, this->GetEffectName(), this->KeyAt(i));
    if (!reason.empty())
    {
      return reason;
    }
  }
  return std::string();
}

void vtkFXTextureEffect::ReleaseGraphicsResources()
{
  for (int i = 0; this->ImageAt(i); ++i)
  {
    this->ImageAt(i)->Release();
  }
}

//------------------------------------------------------------------------------
void vtkFXTextureEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int i = 0; this->ImageAt(i); ++i)
  {
    const std::string key = this->KeyAt(i);
    os << indent << "Image (" << key << "): " << this->ImageAt(i)->GetImage() << "\n";
    os << indent << "Texture (" << key << "): " << this->ImageAt(i)->GetTexture() << "\n";
  }
  os << indent << "Filter: " << GetFilterAsString(this->Filter) << "\n";
}
