#include "vtkFXShaderCode.h"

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
  this->Varyings.insert(this->Varyings.end(), other.Varyings.begin(), other.Varyings.end());
  this->Functions.insert(other.Functions.begin(), other.Functions.end());
}
