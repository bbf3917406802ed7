#include "vtkFXTwoSidedLightingEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkProperty.h"      // the back material

vtkStandardNewMacro(vtkFXTwoSidedLightingEffect);

//------------------------------------------------------------------------------
vtkFXTwoSidedLightingEffect::vtkFXTwoSidedLightingEffect() = default;
vtkFXTwoSidedLightingEffect::~vtkFXTwoSidedLightingEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : "pixel";
}

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetBackColoringAsString(int coloring)
{
  return vtkFXSideMaterials::GetColoringAsString(coloring);
}

int vtkFXTwoSidedLightingEffect::GetBackColoringFromString(const std::string& name)
{
  return vtkFXSideMaterials::GetColoringFromString(name);
}

//------------------------------------------------------------------------------
vtkProperty* vtkFXTwoSidedLightingEffect::GetBackProperty() const
{
  return this->BackProperty;
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetBackProperty(vtkProperty* property)
{
  if (property != this->BackProperty)
  {
    this->BackProperty = property;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  this->Sides.GetShaderCode(context, code, this->Mode == Vertex, this->BackColoring);
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  this->Sides.SetUniforms(program, prefix, actor, this->BackProperty);
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "BackColoring: " << GetBackColoringAsString(this->BackColoring) << "\n";
  os << indent << "BackProperty: ";
  if (vtkProperty* back = this->BackProperty)
  {
    const double* d = back->GetDiffuseColor();
    const double* sc = back->GetSpecularColor();
    os << "diffuse " << d[0] << ", " << d[1] << ", " << d[2] << "; specular " << back->GetSpecular()
       << " (colour " << sc[0] << ", " << sc[1] << ", " << sc[2] << ", power "
       << back->GetSpecularPower() << "); ambient " << back->GetAmbient() << "\n";
  }
  else
  {
    os << "(none: the actor's BackfaceProperty, else its Property)\n";
  }
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeTwoSided(const NamedParameters& p, vtkProperty* front)
{
  auto twoSided = vtkSmartPointer<vtkFXTwoSidedLightingEffect>::New();
  twoSided->SetMode(ChoiceOf(p, "mode",
                      vtkFXTwoSidedLightingEffect::GetModeAsString(twoSided->GetMode())) == "vertex"
      ? vtkFXTwoSidedLightingEffect::Vertex
      : vtkFXTwoSidedLightingEffect::Pixel);
  twoSided->SetBackColoring(
    vtkFXTwoSidedLightingEffect::GetBackColoringFromString(ChoiceOf(p, "back-coloring",
      vtkFXTwoSidedLightingEffect::GetBackColoringAsString(twoSided->GetBackColoring()))));
  if (p.Has("back-diffuse") || p.Has("back-specular") || p.Has("back-shininess") ||
    p.Has("back-ambient"))
  {
    // the back starts as a copy of the front and takes what is given
    auto back = vtkSmartPointer<vtkProperty>::New();
    back->DeepCopy(front);
    if (p.Has("back-diffuse"))
    {
      back->SetDiffuseColor(VectorOf(p, "back-diffuse", { 1, 1, 1 }).data());
      back->SetAmbientColor(back->GetDiffuseColor());
    }
    if (p.Has("back-specular"))
    {
      back->SetSpecularColor(VectorOf(p, "back-specular", { 1, 1, 1 }).data());
    }
    back->SetSpecularPower(NumberOf(p, "back-shininess", front->GetSpecularPower()));
    back->SetAmbient(NumberOf(p, "back-ambient", front->GetAmbient()));
    twoSided->SetBackProperty(back);
  }
  return twoSided;
}
}

Description TwoSidedDescription()
{
  return { "two-sided",
    "two-sided lighting (book chapters 12 and 14): the back faces in their own material",
    { Choice("mode", "pixel", "where the lighting is computed", { "pixel", "vertex" }),
      Color("back-diffuse", "the actor's colour", "the back's diffuse colour R,G,B"),
      Color("back-specular", "the actor's", "the back's specular colour R,G,B"),
      Number("back-shininess", "the actor's",
        "the back's specular power (at most 128, as vtkProperty keeps it)", 0.0, 128.0, 100),
      Number("back-ambient", "the actor's", "the back's ambient coefficient", 0.0, 1.0, 1),
      Choice("back-coloring", "scalars", "what the back of a scalar-coloured actor shows",
        { "scalars", "material", "tinted" }) },
    MakeTwoSided,
    // the defaults give the back the front's material: a red back shows it (tinted: on a
    // scalar-coloured actor too)
    { "--source", "mobius:resolution=48", "--effect",
      "two-sided:back-diffuse=1,0,0,back-coloring=tinted", "--camera-position", "1,2,3" } };
}
}
