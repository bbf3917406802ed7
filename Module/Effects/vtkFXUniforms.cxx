#include "vtkFXUniforms.h"

#include "vtkMatrix4x4.h"     // SetMatrix
#include "vtkNew.h"           // the transposed matrix
#include "vtkShaderProgram.h" // the uniforms

//------------------------------------------------------------------------------
void vtkFXUniforms::SetSuffixes(const std::vector<std::string>& suffixes)
{
  if (suffixes != this->Suffixes)
  {
    this->Suffixes = suffixes;
    this->Names.clear();
    this->Bound = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkFXUniforms::Bind(vtkShaderProgram* program, const std::string& prefix)
{
  this->Program = program;
  auto found = this->Names.find(prefix);
  if (found == this->Names.end())
  {
    std::vector<std::string> names;
    names.reserve(this->Suffixes.size());
    for (const std::string& suffix : this->Suffixes)
    {
      names.push_back(prefix + suffix);
    }
    found = this->Names.emplace(prefix, std::move(names)).first;
  }
  this->Bound = &found->second;
}

//------------------------------------------------------------------------------
const char* vtkFXUniforms::Name(int index) const
{
  return (*this->Bound)[index].c_str();
}

//------------------------------------------------------------------------------
bool vtkFXUniforms::IsUsed(int index) const
{
  return this->Program && this->Bound && index >= 0 &&
    index < static_cast<int>(this->Bound->size()) &&
    this->Program->IsUniformUsed(this->Name(index));
}

//------------------------------------------------------------------------------
void vtkFXUniforms::Set(int index, int value) const
{
  if (this->IsUsed(index))
  {
    this->Program->SetUniformi(this->Name(index), value);
  }
}

void vtkFXUniforms::Set(int index, double value) const
{
  if (this->IsUsed(index))
  {
    this->Program->SetUniformf(this->Name(index), static_cast<float>(value));
  }
}

void vtkFXUniforms::Set2(int index, double x, double y) const
{
  if (this->IsUsed(index))
  {
    const float v[2] = { static_cast<float>(x), static_cast<float>(y) };
    this->Program->SetUniform2f(this->Name(index), v);
  }
}

void vtkFXUniforms::Set3(int index, const double v[3], double scale) const
{
  if (this->IsUsed(index))
  {
    const float f[3] = { static_cast<float>(scale * v[0]), static_cast<float>(scale * v[1]),
      static_cast<float>(scale * v[2]) };
    this->Program->SetUniform3f(this->Name(index), f);
  }
}

void vtkFXUniforms::Set4(int index, double x, double y, double z, double w) const
{
  if (this->IsUsed(index))
  {
    const float v[4] = { static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
      static_cast<float>(w) };
    this->Program->SetUniform4f(this->Name(index), v);
  }
}

void vtkFXUniforms::Set3v(int index, const double* v, int count) const
{
  if (count > 0 && this->IsUsed(index))
  {
    std::vector<float> f(v, v + 3 * count);
    this->Program->SetUniform3fv(
      this->Name(index), count, reinterpret_cast<const float(*)[3]>(f.data()));
  }
}

void vtkFXUniforms::SetMatrix(int index, vtkMatrix4x4* m) const
{
  if (this->IsUsed(index))
  {
    vtkNew<vtkMatrix4x4> transposed;
    vtkMatrix4x4::Transpose(m, transposed);
    this->Program->SetUniformMatrix(this->Name(index), transposed);
  }
}
