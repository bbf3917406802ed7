/**
 * @class   vtkFXUniforms
 * @brief   An effect's uniform names, made once per prefix, and setters that
 *          touch only the uniforms a program uses.
 *
 * An effect names its uniforms by suffix once (SetSuffixes, when its code
 * changes); the full names (the stack's prefix + suffix) are made the first
 * time a prefix is seen and kept, so a draw builds no string. Bind picks the
 * program and prefix for one draw; each Set then sets the uniform of that
 * index only if the program uses it (a uniform the code of this
 * configuration leaves out, or one the compiler dropped, is skipped).
 *
 * @code
 * enum { Exponent };                          // indices into the suffixes
 * this->Uniforms.SetSuffixes({ "exponent" }); // in the constructor
 * this->Uniforms.Bind(program, prefix);       // in SetUniforms
 * this->Uniforms.Set(Exponent, this->Exponent);
 * @endcode
 *
 * Not a vtkObject: a member of the effect.
 *
 * @sa vtkFXEffect vtkShaderProgram
 */
#ifndef vtkFXUniforms_h
#define vtkFXUniforms_h

#include "vtkfxEffectsModule.h" // for the export macro

#include <map>    // names by prefix
#include <string> // names
#include <vector> // suffixes

class vtkMatrix4x4;
class vtkShaderProgram;

class VTKFXEFFECTS_EXPORT vtkFXUniforms
{
public:
  /// The uniforms' suffixes, by index; forgets the names made so far.
  void SetSuffixes(const std::vector<std::string>& suffixes);
  int GetNumberOfSuffixes() const { return static_cast<int>(this->Suffixes.size()); }

  /// The program and prefix the next Set calls are for.
  void Bind(vtkShaderProgram* program, const std::string& prefix);

  /// The full name of uniform `index` for the bound prefix.
  const char* Name(int index) const;

  /// Whether the bound program uses uniform `index`.
  bool IsUsed(int index) const;

  ///@{
  /// Sets uniform `index` if the bound program uses it (floats from doubles;
  /// Set3 scales the colour or vector by `scale`).
  void Set(int index, int value) const;
  void Set(int index, double value) const;
  void Set2(int index, double x, double y) const;
  void Set3(int index, const double v[3], double scale = 1.0) const;
  void Set4(int index, double x, double y, double z, double w) const;
  void Set4(int index, const double v[4]) const { this->Set4(index, v[0], v[1], v[2], v[3]); }
  /// An array of `count` vec3 from 3 * count doubles.
  void Set3v(int index, const double* v, int count) const;
  /// `m` as GLSL reads it (SetUniformMatrix hands rows over as columns).
  void SetMatrix(int index, vtkMatrix4x4* m) const;
  ///@}

private:
  std::vector<std::string> Suffixes;
  std::map<std::string, std::vector<std::string>> Names; // by prefix
  vtkShaderProgram* Program = nullptr;
  const std::vector<std::string>* Bound = nullptr;
};

#endif
