#include "vtkFXLightTextureEffect.h"

#include "vtkFXLightModel.h" // the light's uniform index, Phong again

#include "vtkActor.h"           // the actor's name and lighting
#include "vtkCamera.h"          // the view transform
#include "vtkLight.h"           // the light
#include "vtkLightCollection.h" // LightIndex
#include "vtkMatrix4x4.h"       // the view transform
#include "vtkProperty.h"        // the actor's lighting
#include "vtkRenderer.h"        // the lights
#include "vtkShaderProgram.h"   // IsUniformUsed

#include <sstream> // messages

//------------------------------------------------------------------------------
vtkFXLightTextureEffect::vtkFXLightTextureEffect() = default;
vtkFXLightTextureEffect::~vtkFXLightTextureEffect() = default;

//------------------------------------------------------------------------------
void vtkFXLightTextureEffect::SetLight(vtkLight* light)
{
  if (this->Light != light)
  {
    this->Light = light;
    this->Modified();
  }
}

vtkLight* vtkFXLightTextureEffect::GetLight() const
{
  return this->Light;
}

//------------------------------------------------------------------------------
vtkLight* vtkFXLightTextureEffect::FindLight(vtkRenderer* renderer) const
{
  if (this->Light)
  {
    return this->Light;
  }
  if (!renderer)
  {
    return nullptr;
  }
  if (this->LightIndex < 0)
  {
    return vtkFXLightModel::LightOfUniform(renderer, vtkFXLightModel::KeyLight(renderer));
  }
  vtkLightCollection* lights = renderer->GetLights();
  return lights ? vtkLight::SafeDownCast(lights->GetItemAsObject(this->LightIndex)) : nullptr;
}

//------------------------------------------------------------------------------
std::string vtkFXLightTextureEffect::GetLightFactorFunction(const std::string& prefix) const
{
  return prefix + "lightFactor";
}

//------------------------------------------------------------------------------
bool vtkFXLightTextureEffect::IsIdle(vtkActor* actor)
{
  return !this->GetIdleReason(actor).empty();
}

std::string vtkFXLightTextureEffect::GetIdleReason(vtkActor* actor)
{
  if (actor && !actor->GetProperty()->GetLighting())
  {
    return std::string("the actor's lighting is off (vtkProperty::LightingOff), and ") +
      this->GetEffectName() + " shapes one of VTK's lights";
  }
  return this->Superclass::GetIdleReason(actor);
}

//------------------------------------------------------------------------------
void vtkFXLightTextureEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  if (!vtkFXLightModel::IsLit(context))
  {
    return;
  }
  const std::string& p = context.Prefix;
  std::string declarations;
  const std::string body = this->FactorCode(p, declarations);
  // the light's factor, 1 for the other lights; Context::LightFactors names it, so every
  // lighting effect on the actor multiplies the light's colour by it
  code.FragmentDeclarations += "uniform int " + p + "light;\nuniform sampler2D " + p + "map;\n" +
    declarations + "vec3 " + p + "lightFactor(int i, vec3 P)\n{\n  if (i != " + p +
    "light)\n  {\n    return vec3(1.0);\n  }\n" + body + "  return f;\n}\n";
  code.FragmentPostLight += vtkFXLightModel::RedrawPhong(context, code);
}

//------------------------------------------------------------------------------
void vtkFXLightTextureEffect::SetUniforms(vtkShaderProgram*, const std::string&, vtkActor*)
{
  // the light, its frame and the texture's unit depend on the renderer: SetRendererUniforms
}

void vtkFXLightTextureEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  if (!renderer || !this->Uniforms.IsUsed(LightUniform))
  {
    return;
  }
  int index = -1;
  vtkLight* light = this->FindLight(renderer);
  std::ostringstream why;
  why << this->GetEffectName() << " on " << (actor ? actor->GetClassName() : "an actor") << " ("
      << static_cast<void*>(actor) << "): ";
  bool error = true;
  if (!light)
  {
    if (this->Light || this->LightIndex < 0)
    {
      why << "the renderer has no light to shape";
    }
    else
    {
      why << "LightIndex " << this->LightIndex << " is past the renderer's "
          << renderer->GetLights()->GetNumberOfItems() << " lights";
    }
  }
  else if (light->GetSwitch() <= 0)
  {
    why << "its light is switched off: the actor is drawn without " << this->GetEffectName();
    error = false;
  }
  else if ((index = vtkFXLightModel::UniformIndex(renderer, light)) < 0)
  {
    why << "its light is not one of the renderer's lights";
  }
  else
  {
    const std::string refusal = this->RefuseLight(light);
    if (!refusal.empty())
    {
      why << refusal;
      index = -1;
    }
    else if (!this->SetLightUniforms(
               actor, renderer, light, renderer->GetActiveCamera()->GetModelViewTransformMatrix()))
    {
      index = -1; // BindImage said why
    }
    else
    {
      this->Uniforms.Set(LightUniform, index);
      return;
    }
  }
  const std::string message = why.str();
  if (message.back() != ' ') // (not where BindImage refused: it said why)
  {
    this->Say(message, error);
  }
  this->Uniforms.Set(LightUniform, -1); // VTK's lighting, as if no effect were attached
}

//------------------------------------------------------------------------------
void vtkFXLightTextureEffect::Say(const std::string& message, bool error)
{
  // once per actor and reason (the message names both): an effect on many actors, drawn
  // every frame, says each thing once; bounded, since a program names few actors
  if (message.empty() || this->Said.count(message) || this->Said.size() >= 1000)
  {
    return;
  }
  this->Said.insert(message);
  if (error)
  {
    vtkErrorMacro(<< message);
  }
  else
  {
    vtkWarningMacro(<< message);
  }
}

//------------------------------------------------------------------------------
void vtkFXLightTextureEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Light: " << static_cast<void*>(this->Light.GetPointer()) << "\n";
  os << indent << "LightIndex: " << this->LightIndex << "\n";
}
