#include "vtkFXShaderCode.h"

#include "vtkObject.h" // vtkGenericWarningMacro: template errors

#include <algorithm> // std::find_if

//------------------------------------------------------------------------------
void vtkFXShaderCode::AddVarying(const std::string& type, const std::string& name)
{
  for (const Varying& v : this->Varyings)
  {
    if (v.Name == name)
    {
      return; // one varying of a name (effects sharing one: the texture coordinates)
    }
  }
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
  this->FragmentFinal += other.FragmentFinal;
  this->GeometryDeclarations += other.GeometryDeclarations;
  this->GeometryCopyImpl += other.GeometryCopyImpl;
  this->RequireNormal = this->RequireNormal || other.RequireNormal;
  this->RequireView = this->RequireView || other.RequireView;
  this->RequireSide = this->RequireSide || other.RequireSide;
  this->RequireSeenNormal = this->RequireSeenNormal || other.RequireSeenNormal;
  this->RequireViewport = this->RequireViewport || other.RequireViewport;
  this->RequireVertexValues = this->RequireVertexValues || other.RequireVertexValues;
  this->RequireModelFromView = this->RequireModelFromView || other.RequireModelFromView;
  this->RequireTangent = this->RequireTangent || other.RequireTangent;
  for (const Varying& v : other.Varyings)
  {
    this->AddVarying(v.Type, v.Name);
  }
  this->Functions.insert(other.Functions.begin(), other.Functions.end());
}

//------------------------------------------------------------------------------
std::string vtkFXShaderCode::Section(const char* glsl, const std::string& name)
{
  const std::string text = glsl ? glsl : "";
  const std::string marker = "//VTKFX::Section ";
  const std::string start = marker + name + "\n";
  size_t begin = text.rfind(start, 0) == 0 ? 0 : text.find("\n" + start);
  if (begin == std::string::npos)
  {
    vtkGenericWarningMacro(<< "vtkfx: a GLSL template has no section " << name);
    return std::string();
  }
  begin = text.find('\n', begin + (text[begin] == '\n' ? 1 : 0)) + 1;
  const size_t end = text.find("\n" + marker, begin - 1);
  return text.substr(begin, end == std::string::npos ? std::string::npos : end + 1 - begin);
}

//------------------------------------------------------------------------------
std::string vtkFXShaderCode::Fill(
  const std::string& glsl, const std::vector<std::pair<std::string, std::string>>& values)
{
  std::string out;
  out.reserve(glsl.size() + 256);
  size_t at = 0;
  for (;;)
  {
    const size_t open = glsl.find('@', at);
    const size_t close = open == std::string::npos ? open : glsl.find('@', open + 1);
    if (close == std::string::npos)
    {
      out.append(glsl, at, std::string::npos);
      return out;
    }
    out.append(glsl, at, open - at);
    const std::string tag = glsl.substr(open + 1, close - open - 1);
    const auto found = std::find_if(values.begin(), values.end(),
      [&tag](const std::pair<std::string, std::string>& v) { return v.first == tag; });
    if (found == values.end())
    {
      vtkGenericWarningMacro(<< "vtkfx: a GLSL template's tag @" << tag << "@ is not filled");
    }
    else
    {
      out += found->second;
    }
    at = close + 1;
  }
}
