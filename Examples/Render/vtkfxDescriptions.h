// What vtkfx's command layer knows of each effect and pass, described once:
// names, parameter types, ranges, defaults and help, and for effects the
// factory that turns checked parameters into the configured effect.
//
// vtkfx-render's --effect/--pass checking, --list-effects, the interactive
// window's key list and vtkfx-viewer's panels all read these descriptions, so
// a new effect appears everywhere by being described here.
#ifndef vtkfxDescriptions_h
#define vtkfxDescriptions_h

#include "vtkfxRenderOptions.h" // NamedParameters, UsageError

#include <vtkSmartPointer.h> // the factories' results

#include <functional> // the factories
#include <string>
#include <vector>

class vtkFXEffect;
class vtkProperty;

namespace vtkfx
{
/// How a parameter is written and which control the viewer gives it.
enum class ParameterType
{
  Number,  ///< one number in [Min, Max]: a slider over [Min, SliderMax] and a spin box
  Integer, ///< one integer in [Min, Max]
  Flag,    ///< 0 or 1: a check box
  Choice,  ///< one of Choices: a choice list
  Color,   ///< R,G,B in [0, 1]: a colour button
  Numbers  ///< Components numbers (a multiple of -Components when negative): a text field
};

struct ParameterDescription
{
  std::string Key;
  ParameterType Type;
  std::string Default; ///< the value when not given; words ("the actor's colour") where it depends
  std::string Help;
  double Min = 0, Max = 1;
  double SliderMax = 1; ///< the slider's upper end (Number, Integer): the useful range
  std::vector<std::string> Choices;
  int Components = 1; ///< Numbers: how many, or -k for any positive multiple of k
  int MaxGroups = 0;  ///< Numbers with -k: at most this many groups of k (0: no limit)

  /// True when Default is a value a control can show (not words).
  bool HasValueDefault() const;
};

/// An effect or a pass.
struct Description
{
  std::string Name, Summary;
  std::vector<ParameterDescription> Parameters;
  /// Effects: the configured effect; `front` is the actor's property (the
  /// back materials start as its copy). Null for passes.
  std::function<vtkSmartPointer<vtkFXEffect>(const NamedParameters&, vtkProperty* front)> Make;

  const ParameterDescription* Find(const std::string& key) const;
};

/// Every effect --effect accepts and every pass --pass accepts, in the order
/// --list-effects shows them.
const std::vector<Description>& EffectDescriptions();
const std::vector<Description>& PassDescriptions();

/// The description of an effect (`option` "--effect") or pass ("--pass");
/// throws UsageError naming the valid names.
const Description& FindDescription(const std::string& option, const std::string& name);

/// Checks every parameter against its description; throws UsageError naming
/// the option, the parameter and what is valid.
void CheckParameters(
  const Description& description, const NamedParameters& given, const std::string& option);

/// The --list-effects text.
std::string ListDescriptions();

/// Typed reads of checked parameters, with the fallback when not given.
double NumberOf(const NamedParameters& p, const std::string& key, double fallback);
std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, std::array<double, 3> fallback);
}

#endif
