// What the front ends (vtkfx-render, Python, vtkfx-viewer, ParaView) know of an
// effect or pass, described once: its name, its parameters' types, ranges,
// defaults and help, and for effects the factory that turns checked
// parameters into the configured effect. Each effect declares its own
// description next to its class (vtkFX*Effect.cxx); vtkfxDescriptions.h in
// vtkfx::Effects lists them.
#ifndef vtkfxParameterDescription_h
#define vtkfxParameterDescription_h

#include "vtkfxParameters.h"       // NamedParameters, UsageError
#include "vtkfxParametersModule.h" // VTKFXPARAMETERS_EXPORT

#include <vtkSmartPointer.h> // the factories' results

#include <array>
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
  Numbers, ///< Components numbers (a multiple of -Components when negative): a text field
  File     ///< a file's path (no comma in it: the parser splits there): a text field and a chooser
};

struct VTKFXPARAMETERS_EXPORT ParameterDescription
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
  /// How the value is written in vtkfx-render's --help (`NX,NY,NZ,D`), where the
  /// type and the default do not say it; empty: from them (UsageForm).
  std::string Form;

  /// This parameter with Form set, for description tables: `Numbers(...).Writes("X,Y,Z,R")`.
  ParameterDescription Writes(const char* form) const;

  /// True when Default is a value a control can show (not words).
  bool HasValueDefault() const;
};

/// An effect or a pass.
struct VTKFXPARAMETERS_EXPORT Description
{
  std::string Name, Summary;
  std::vector<ParameterDescription> Parameters;
  /// Effects: the configured effect; `front` is the actor's property (the
  /// back materials start as its copy). Null for passes.
  std::function<vtkSmartPointer<vtkFXEffect>(const NamedParameters&, vtkProperty* front)> Make;
  /// vtkfx-render arguments of a small scene that shows it with its defaults, its own
  /// --effect or --pass included, for the tests that iterate the descriptions (window
  /// changes). Empty: a lit sphere with the effect or pass. `{data}` in an argument stands
  /// for vtkfx's Data folder (SceneIn puts it in).
  std::vector<std::string> Scene;

  /// Scene with `{data}` replaced by `dataDirectory`.
  std::vector<std::string> SceneIn(const std::string& dataDirectory) const;

  const ParameterDescription* Find(const std::string& key) const;
};

/// Shorthands for description tables.
VTKFXPARAMETERS_EXPORT ParameterDescription Number(
  const char* key, const char* def, const char* help, double min, double max, double slider);
VTKFXPARAMETERS_EXPORT ParameterDescription Integer(
  const char* key, const char* def, const char* help, double min, double max, double slider);
VTKFXPARAMETERS_EXPORT ParameterDescription Flag(
  const char* key, const char* def, const char* help);
VTKFXPARAMETERS_EXPORT ParameterDescription Choice(
  const char* key, const char* def, const char* help, std::vector<std::string> choices);
VTKFXPARAMETERS_EXPORT ParameterDescription Color(
  const char* key, const char* def, const char* help);
VTKFXPARAMETERS_EXPORT ParameterDescription Numbers(const char* key, const char* def,
  const char* help, int components, double min, double max, int maxGroups = 0);
VTKFXPARAMETERS_EXPORT ParameterDescription File(
  const char* key, const char* def, const char* help);

/// Checks every parameter against its description; throws UsageError naming
/// the option, the parameter and what is valid.
VTKFXPARAMETERS_EXPORT void CheckParameters(
  const Description& description, const NamedParameters& given, const std::string& option);

/// The --list-effects text of these effects and passes.
/// How vtkfx-render's --help writes a parameter: `exponent=1`, `mode=fragment|vertex`,
/// `lit=R,G,B`, `opacity=0|1`, `up=0,1,0`, or `key=Form`.
VTKFXPARAMETERS_EXPORT std::string UsageForm(const ParameterDescription& p);

/// The effects or passes as vtkfx-render's --help lists them, one a line,
/// `name[:key=form,...]`, each line starting with `indent` and broken after
/// a comma before `width` characters (continued two spaces further in).
VTKFXPARAMETERS_EXPORT std::string UsageList(
  const std::vector<Description>& all, const std::string& indent, size_t width);

VTKFXPARAMETERS_EXPORT std::string ListDescriptions(
  const std::vector<Description>& effects, const std::vector<Description>& passes);

/// Typed reads of checked parameters, with the fallback when not given (a
/// factory passes the effect's own value: the class keeps the only default).
VTKFXPARAMETERS_EXPORT double NumberOf(
  const NamedParameters& p, const std::string& key, double fallback);
VTKFXPARAMETERS_EXPORT std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, std::array<double, 3> fallback);
VTKFXPARAMETERS_EXPORT std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, const double fallback[3]);
VTKFXPARAMETERS_EXPORT std::string ChoiceOf(
  const NamedParameters& p, const std::string& key, const std::string& fallback);
}

#endif
