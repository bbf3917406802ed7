#include "vtkfxDescriptions.h"

namespace vtkfx
{
// Each description lives next to its class, in the class's .cxx.
Description SilhouetteDescription();
Description TwoSidedDescription();
Description ToonDescription();
Description CutawayDescription();
Description SkylightDescription();
Description FresnelDescription();
Description TranslucentSurfaceDescription();
Description BrushedMetalDescription();
Description TranslucentBodyDescription();
Description SphereShadowsDescription();
Description SphericalTextureDescription();
Description GlossyTextureDescription();
Description AlphaCutoutDescription();
Description TextureLayersDescription();
Description NormalMapDescription();
Description ParallaxDescription();
Description CookieDescription();
Description AttenuationMapDescription();
Description ShaderDebugDescription();
Description OrderIndependentDescription();
Description OutlineDescription();
Description PlanarShadowDescription();
Description ProjectorDescription();

namespace
{
// VTK's own dual depth peeling (vtkDualDepthPeelingPass), as the renderer
// takes it.
Description DepthPeelingDescription()
{
  return { "depth-peeling", "VTK's dual depth peeling for the translucent step",
    { Integer("peels", "4", "maximum number of peels", 1, 1000, 64),
      Number(
        "occlusion", "0", "stop when fewer than this fraction of the pixels change", 0.0, 1.0, 1) },
    nullptr };
}
}

//------------------------------------------------------------------------------
const std::vector<Description>& EffectDescriptions()
{
  static const std::vector<Description> effects = { SilhouetteDescription(), TwoSidedDescription(),
    ToonDescription(), CutawayDescription(), SkylightDescription(), FresnelDescription(),
    TranslucentSurfaceDescription(), BrushedMetalDescription(), TranslucentBodyDescription(),
    SphereShadowsDescription(), SphericalTextureDescription(), GlossyTextureDescription(),
    AlphaCutoutDescription(), TextureLayersDescription(), NormalMapDescription(),
    ParallaxDescription(), CookieDescription(), AttenuationMapDescription(),
    ShaderDebugDescription() };
  return effects;
}

const std::vector<Description>& PassDescriptions()
{
  static const std::vector<Description> passes = { DepthPeelingDescription(),
    OrderIndependentDescription(), OutlineDescription(), PlanarShadowDescription(),
    ProjectorDescription() };
  return passes;
}

//------------------------------------------------------------------------------
const Description& FindDescription(const std::string& option, const std::string& name)
{
  const bool effect = option == "--effect";
  const std::vector<Description>& all = effect ? EffectDescriptions() : PassDescriptions();
  std::vector<std::string> names;
  for (const Description& d : all)
  {
    if (d.Name == name)
    {
      return d;
    }
    names.push_back(d.Name);
  }
  throw UsageError(option + ": unknown " + (effect ? "effect" : "pass") + " '" + name +
    "' (valid: " + Join(names) + ")");
}

//------------------------------------------------------------------------------
std::string ListDescriptions()
{
  return ListDescriptions(EffectDescriptions(), PassDescriptions());
}
}
