// How the plugin names vtkfx's effects and parameters in ParaView: representation types,
// proxies and properties, and which effects and choices a ParaView surface offers. Read by the
// XML generator (vtkfx-paraview-xml) and by the plugin's tests, so the names are made in one place.
#ifndef vtkfxParaViewNames_h
#define vtkfxParaViewNames_h

#include <string>
#include <vector>

namespace vtkfx
{
struct ParameterDescription;

/// The ParaView property a parameter becomes.
enum class ParaViewKind
{
  Number,  ///< DoubleVectorProperty, 1 element, a slider over [Min, SliderMax]
  Integer, ///< IntVectorProperty with a range
  Flag,    ///< IntVectorProperty with a check box
  Choice,  ///< StringVectorProperty with a list of values
  Color,   ///< DoubleVectorProperty, 3 elements, a colour button
  Vector,  ///< DoubleVectorProperty, 3 or 4 numbers with a value default
  Text,    ///< StringVectorProperty: lists of numbers, and defaults in words ("" = the default)
  File     ///< StringVectorProperty with a file chooser ("" = none)
};

ParaViewKind ParaViewKindOf(const ParameterDescription& p);

/// True for a number, integer or colour whose default is words ("the actor's colour") and whose
/// values are never negative: its property takes -1 (every component, for a colour) for "not
/// given", its default, so that Python and the GUI set it as a number or a colour.
bool ParaViewUnsetByNegative(const ParameterDescription& p);

/// Whether a ParaView surface can carry the effect: every effect can. translucent-body's
/// measurement (vtkFXBodyThicknessPass) is the vtkfx Render View's; sphere-shadows' casters are
/// the view's vtkfx Sphere Impostors (vtkFXSphereImpostorRepresentation).
bool ParaViewCarries(const std::string& effect);

/// The composite representations (ParaView's "Representation" lists) that offer the effects.
const std::vector<std::string>& ParaViewCompositeRepresentations();

/// "two-sided" -> "vtkfx Two Sided" (the Representation list), "vtkfxTwoSided" (the
/// sub-proxy), "vtkfxTwoSidedRepresentation" (the proxy).
std::string ParaViewRepresentationType(const std::string& effect);
std::string ParaViewSubProxyName(const std::string& effect);
std::string ParaViewProxyName(const std::string& effect);

/// ("two-sided", "back-diffuse") -> "TwoSidedBackDiffuse"; label "Back Diffuse".
std::string ParaViewPropertyName(const std::string& effect, const std::string& key);
std::string ParaViewPropertyLabel(const std::string& key);

/// The choices ParaView offers, and the default among them. Choices that need a full-frame
/// pass on the view (toon's screen outlines: vtkFXOutlinePass) are left out: in ParaView they
/// are the vtkfx Render View's (OutlineWidth), drawn after compositing.
std::vector<std::string> ParaViewChoices(const std::string& effect, const ParameterDescription& p);
std::string ParaViewDefaultChoice(const std::string& effect, const ParameterDescription& p);
}

#endif
