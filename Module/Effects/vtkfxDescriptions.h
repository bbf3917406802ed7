// Every effect and pass the front ends offer (vtkfx-render's --effect and
// --pass, Python's keyword arguments, vtkfx-viewer's panels, ParaView's
// representations), each described once next to its class.
//
// Adding an effect: its description in its own .cxx
// (vtkfx::NAMEDescription()), and one line here in vtkfxDescriptions.cxx's list.
#ifndef vtkfxDescriptions_h
#define vtkfxDescriptions_h

#include "vtkfxEffectsModule.h"        // VTKFXEFFECTS_EXPORT
#include "vtkfxParameterDescription.h" // Description

#include <string>
#include <vector>

namespace vtkfx
{
/// Every effect --effect accepts and every pass --pass accepts, in the order
/// --list-effects shows them.
VTKFXEFFECTS_EXPORT const std::vector<Description>& EffectDescriptions();
VTKFXEFFECTS_EXPORT const std::vector<Description>& PassDescriptions();

/// The description of an effect (`option` "--effect") or pass ("--pass");
/// throws UsageError naming the valid names.
VTKFXEFFECTS_EXPORT const Description& FindDescription(
  const std::string& option, const std::string& name);

/// The --list-effects text.
VTKFXEFFECTS_EXPORT std::string ListDescriptions();
}

#endif
