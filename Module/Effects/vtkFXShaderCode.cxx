#include "vtkFXShaderCode.h"

#include <sstream> // generated code

//------------------------------------------------------------------------------
void vtkFXShaderCode::AddVarying(const std::string& type, const std::string& name)
{
  this->Varyings.push_back({ type, name });
}

//------------------------------------------------------------------------------
void vtkFXShaderCode::AddFunction(const std::string& name, const std::string& code)
{
  this->Functions.emplace(name, code);
}

//------------------------------------------------------------------------------
void vtkFXShaderCode::Append(const vtkFXShaderCode& other)
{
  this->VertexDeclarations += other.VertexDeclarations;
  this->VertexImpl += other.VertexImpl;
  this->FragmentDeclarations += other.FragmentDeclarations;
  this->FragmentEarly += other.FragmentEarly;
  this->FragmentPreLight += other.FragmentPreLight;
  this->FragmentPostLight += other.FragmentPostLight;
  this->GeometryDeclarations += other.GeometryDeclarations;
  this->GeometryCopyImpl += other.GeometryCopyImpl;
  this->RequireNormal = this->RequireNormal || other.RequireNormal;
  this->RequireView = this->RequireView || other.RequireView;
  this->RequireVertexValues = this->RequireVertexValues || other.RequireVertexValues;
  this->Varyings.insert(this->Varyings.end(), other.Varyings.begin(), other.Varyings.end());
  this->Functions.insert(other.Functions.begin(), other.Functions.end());
}

//------------------------------------------------------------------------------
std::string vtkFXShaderCode::LightVectorCode(const Context& context, int i,
  const std::string& normal, const std::string& position, const std::string& L,
  const std::string& a)
{
  const std::string n = std::to_string(i);
  std::ostringstream code;
  if (context.LightComplexity == 1)
  {
    // VTK's headlight shines along the view axis
    code << "    vec3 " << L << " = vec3(0.0, 0.0, 1.0);\n    float " << a << " = 1.0;\n";
  }
  else if (context.LightComplexity == 2)
  {
    code << "    vec3 " << L << " = -lightDirectionVC" << n << ";\n    float " << a << " = 1.0;\n";
  }
  else
  {
    code << "    vec3 " << L << ";\n    float " << a << " = vtkfxToonLight(" << normal << ", "
         << position << ", lightDirectionVC" << n << ", lightPositionVC" << n
         << ", lightAttenuation" << n << ", lightConeAngle" << n << ", lightExponent" << n
         << ", lightPositional" << n << " != 0, " << L << ");\n";
  }
  return code.str();
}
