#include "vtkFXPolyDataMapper.h"

#include "vtkActor.h"                 // the actor's own effects
#include "vtkFXEffect.h"              // the effects
#include "vtkFXEffectStack.h"         // the effects
#include "vtkInformation.h"           // MapperMergesEffects
#include "vtkInformationIntegerKey.h" // MapperMergesEffects
#include "vtkObjectFactory.h"         // for vtkStandardNewMacro
#include "vtkOpenGLHelper.h"          // cellBO
#include "vtkShader.h"                // sources

vtkStandardNewMacro(vtkFXPolyDataMapper);

//------------------------------------------------------------------------------
vtkFXPolyDataMapper::vtkFXPolyDataMapper()
  : Effects(vtkFXEffectStack::New())
{
  // the actor's own stack steps aside: this mapper merges both lists
  this->GetInformation()->Set(vtkFXEffectStack::MapperMergesEffects(), 1);
}

//------------------------------------------------------------------------------
vtkFXPolyDataMapper::~vtkFXPolyDataMapper()
{
  this->Effects->Delete();
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXPolyDataMapper::GetEffects()
{
  return this->Effects;
}

namespace
{
// The mapper's enabled effects, then those of the actor's own stack.
std::vector<vtkFXEffect*> MergedEffects(vtkFXEffectStack* own, vtkActor* actor)
{
  std::vector<vtkFXEffect*> effects = own->ActiveEffects(actor);
  if (vtkFXEffectStack* attached = vtkFXEffectStack::Find(actor))
  {
    const std::vector<vtkFXEffect*> more = attached->ActiveEffects(actor);
    effects.insert(effects.end(), more.begin(), more.end());
  }
  return effects;
}
}

//------------------------------------------------------------------------------
void vtkFXPolyDataMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  auto source = [&](vtkShader::Type type) {
    vtkShader* shader = shaders[type];
    return shader ? shader->GetSource() : std::string();
  };
  auto store = [&](vtkShader::Type type, const std::string& text) {
    if (vtkShader* shader = shaders[type])
    {
      shader->SetSource(text);
    }
  };
  std::string vs = source(vtkShader::Vertex), gs = source(vtkShader::Geometry),
              fs = source(vtkShader::Fragment);
  const std::vector<vtkFXEffect*> effects = MergedEffects(this->Effects, act);
  this->Effects->Pre(effects, vs, gs, fs, this, act);
  store(vtkShader::Vertex, vs);
  store(vtkShader::Geometry, gs);
  store(vtkShader::Fragment, fs);

  this->Superclass::ReplaceShaderValues(shaders, ren, act);

  vs = source(vtkShader::Vertex);
  gs = source(vtkShader::Geometry);
  fs = source(vtkShader::Fragment);
  this->Effects->Post(effects, vs, gs, fs, this, act);
  store(vtkShader::Vertex, vs);
  store(vtkShader::Geometry, gs);
  store(vtkShader::Fragment, fs);
}

//------------------------------------------------------------------------------
void vtkFXPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkFXEffectStack::SetUniforms(MergedEffects(this->Effects, act), cellBO.Program, act, ren);
}

//------------------------------------------------------------------------------
bool vtkFXPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Effects->ActiveEffects(act); // records whether an effect became idle
  return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act) ||
    this->Effects->GetShaderStageMTime() > cellBO.ShaderSourceTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkFXPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effects:\n";
  this->Effects->PrintSelf(os, indent.GetNextIndent());
}
