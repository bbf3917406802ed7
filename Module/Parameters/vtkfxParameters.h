// The parameter layer's parser: "NAME:k=v,k=v,..." as vtkfx-render, Python,
// the viewer and ParaView take effects and passes, and the checked reads of
// numbers, integers and vectors. A bad value throws vtkfx::UsageError with one
// line that names the option and, where there is a choice, the valid values.
#ifndef vtkfxParameters_h
#define vtkfxParameters_h

#include "vtkfxParametersModule.h" // VTKFXPARAMETERS_EXPORT

#include <array>     // vectors
#include <stdexcept> // UsageError
#include <string>
#include <utility> // the key, value pairs
#include <vector>

namespace vtkfx
{
/// Bad input: vtkfx-render prints the message and exits 2.
struct VTKFXPARAMETERS_EXPORT UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// "NAME:k=v,k=v,..." -- a token without '=' continues the previous value,
/// so "cutaway:plane=0,1,0,0,back-color=1,0,0" gives plane="0,1,0,0" and
/// back-color="1,0,0". Keys keep their order of appearance.
struct VTKFXPARAMETERS_EXPORT NamedParameters
{
  std::string Name;
  std::vector<std::pair<std::string, std::string>> Parameters;

  static NamedParameters Parse(const std::string& text, const std::string& option);
  bool Has(const std::string& key) const;
  const std::string* Find(const std::string& key) const;
  /// Throws naming the option and the valid keys if a key is not in `valid`.
  void CheckKeys(const std::vector<std::string>& valid, const std::string& option) const;
};

/// Number parsing with range checks; `what` names the option in errors.
VTKFXPARAMETERS_EXPORT double ParseNumber(
  const std::string& text, const std::string& what, double min, double max);
VTKFXPARAMETERS_EXPORT int ParseInteger(
  const std::string& text, const std::string& what, int min, int max);
VTKFXPARAMETERS_EXPORT std::array<double, 3> ParseVector3(
  const std::string& text, const std::string& what, double min = -1e300, double max = 1e300);
/// `count` numbers separated by commas, or with `count` < 0 any positive
/// multiple of -count of them (a list of triples: -3).
VTKFXPARAMETERS_EXPORT std::vector<double> ParseNumbers(
  const std::string& text, const std::string& what, int count, double min, double max);

/// "a, b, c" (`separator` between items).
VTKFXPARAMETERS_EXPORT std::string Join(
  const std::vector<std::string>& items, const char* separator = ", ");
/// The parts of `text` between separators (a trailing separator gives an empty last part).
VTKFXPARAMETERS_EXPORT std::vector<std::string> Split(const std::string& text, char separator);
}

#endif
