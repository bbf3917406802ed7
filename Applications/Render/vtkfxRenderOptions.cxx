#include "vtkfxRenderOptions.h"

#include "vtkfxDescriptions.h" // what --effect and --pass accept

#include <algorithm> // std::min
#include <cctype>    // std::tolower
#include <cstdlib>   // std::strtod
#include <map>       // the sources' keys
#include <sstream>   // messages

namespace vtkfx
{
namespace
{
std::string Lower(std::string text)
{
  for (char& c : text)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

// Each source's parameters: key, minimum, maximum, count of numbers.
struct SourceKey
{
  const char* Key;
  double Min, Max;
  int Count;
};
const std::map<std::string, std::vector<SourceKey>>& SourceKeys()
{
  static const std::map<std::string, std::vector<SourceKey>> keys = {
    // sizes and positions within what GL's float arithmetic draws (a sphere of
    // radius 1e-30 came out black): [1e-15, 1e15]
    { "sphere",
      { { "radius", 1e-15, 1e15, 1 }, { "resolution", 3, 4096, 1 },
        { "center", -1e15, 1e15, 3 } } },
    { "plane",
      { { "size", 1e-15, 1e15, 1 }, { "resolution", 1, 4096, 1 }, { "center", -1e15, 1e15, 3 } } },
    { "cube", { { "size", 1e-15, 1e15, 3 }, { "center", -1e15, 1e15, 3 } } },
    { "torus",
      { { "ring-radius", 1e-15, 1e15, 1 }, { "cross-section-radius", 1e-15, 1e15, 1 },
        { "resolution", 3, 4096, 1 } } },
    { "mobius",
      { { "radius", 1e-15, 1e15, 1 }, { "width", 1e-15, 1e15, 1 }, { "resolution", 3, 4096, 1 } } },
    { "klein", { { "resolution", 3, 4096, 1 } } },
    // vtkTexturedSphereSource: texture coordinates at the vertices, the seam's points doubled
    { "textured-sphere", { { "radius", 1e-15, 1e15, 1 }, { "resolution", 3, 4096, 1 } } },
    // points drawn as sphere impostors (vtkFXSphereImpostorMapper)
    { "spheres",
      { { "count", 1, 1e7, 1 }, { "seed", 0, 2147483647, 1 }, { "radius", 1e-15, 1e15, 1 },
        { "size", 1e-15, 1e15, 1 } } },
  };
  return keys;
}

void CheckSource(const NamedParameters& source)
{
  const auto& table = SourceKeys();
  auto it = table.find(source.Name);
  if (it == table.end())
  {
    std::vector<std::string> names;
    names.reserve(table.size());
    for (const auto& entry : table)
    {
      names.push_back(entry.first);
    }
    throw UsageError("--source: unknown source '" + source.Name + "' (valid: " + Join(names) + ")");
  }
  std::vector<std::string> valid;
  for (const SourceKey& key : it->second)
  {
    valid.emplace_back(key.Key);
  }
  source.CheckKeys(valid, "--source " + source.Name);
  for (const SourceKey& key : it->second)
  {
    if (const std::string* value = source.Find(key.Key))
    {
      const std::string what = "--source " + source.Name + ":" + key.Key;
      if (key.Count == 3)
      {
        ParseVector3(*value, what, key.Min, key.Max);
      }
      else if (std::string(key.Key) == "resolution" || std::string(key.Key) == "count" ||
        std::string(key.Key) == "seed")
      {
        ParseInteger(*value, what, static_cast<int>(key.Min), static_cast<int>(key.Max));
      }
      else
      {
        ParseNumber(*value, what, key.Min, key.Max);
      }
    }
  }
}

LightOptions ParseLight(const std::string& text)
{
  const NamedParameters spec = NamedParameters::Parse(text, "--light");
  LightOptions light;
  light.Kind = spec.Name;
  if (spec.Name == "headlight")
  {
    spec.CheckKeys({ "color", "intensity", "radius", "cookie", "cookie-size", "cookie-up" },
      "--light headlight");
  }
  else if (spec.Name == "directional")
  {
    spec.CheckKeys({ "dir", "color", "intensity", "radius", "cookie", "cookie-size", "cookie-up" },
      "--light directional");
    if (!spec.Has("dir"))
    {
      throw UsageError("--light directional needs dir=X,Y,Z");
    }
    light.Direction = ParseVector3(*spec.Find("dir"), "--light directional:dir");
    if (light.Direction[0] == 0 && light.Direction[1] == 0 && light.Direction[2] == 0)
    {
      throw UsageError("--light directional:dir must not be 0,0,0");
    }
  }
  else if (spec.Name == "positional")
  {
    spec.CheckKeys(
      { "pos", "focal-point", "color", "intensity", "cone-angle", "exponent", "attenuation",
        "radius", "cookie", "cookie-up", "attenuation-map", "attenuation-range" },
      "--light positional");
    if (!spec.Has("pos"))
    {
      throw UsageError("--light positional needs pos=X,Y,Z");
    }
    light.Position = ParseVector3(*spec.Find("pos"), "--light positional:pos");
    if (const std::string* v = spec.Find("focal-point"))
    {
      light.FocalPoint = ParseVector3(*v, "--light positional:focal-point");
    }
    if (const std::string* v = spec.Find("cone-angle"))
    {
      light.ConeAngle = ParseNumber(*v, "--light positional:cone-angle", 0.0, 180.0);
    }
    if (const std::string* v = spec.Find("exponent"))
    {
      light.Exponent = ParseNumber(*v, "--light positional:exponent", 0.0, 128.0);
    }
    if (const std::string* v = spec.Find("attenuation"))
    {
      light.Attenuation = ParseVector3(*v, "--light positional:attenuation", 0.0, 1e30);
    }
    if (const std::string* v = spec.Find("attenuation-map"))
    {
      // the map replaces VTK's formula here (the effect multiplies the light as VTK draws it)
      if (spec.Has("attenuation"))
      {
        throw UsageError("--light positional: attenuation-map and attenuation are two "
                         "attenuations of one light: give one");
      }
      light.AttenuationMap = *v;
    }
    if (const std::string* v = spec.Find("attenuation-range"))
    {
      if (!spec.Has("attenuation-map"))
      {
        throw UsageError("--light positional:attenuation-range is the attenuation-map's range: "
                         "give attenuation-map=FILE");
      }
      light.AttenuationRange = ParseNumber(*v, "--light positional:attenuation-range", 1e-30, 1e30);
    }
    if (spec.Has("cookie") && light.ConeAngle >= 90.0)
    {
      throw UsageError("--light positional:cookie needs a spot light (cone-angle below 90): a "
                       "point light's cookie would be a cube map");
    }
    // a spot light (VTK 9.1 tests the cone up to 90 degrees) aims from pos at
    // its focal point: the same point gives no direction, and VTK's shader a NaN
    // (a black picture, exit 0, before)
    if (light.ConeAngle < 180.0 && light.Position == light.FocalPoint)
    {
      throw UsageError("--light positional: pos and focal-point are the same point, so the "
                       "spot light (cone-angle " +
        spec.Find("cone-angle")->substr(0, 24) + ") has no direction to aim in");
    }
  }
  else
  {
    throw UsageError(
      "--light: unknown light '" + spec.Name + "' (valid: headlight, directional, positional)");
  }
  if (const std::string* v = spec.Find("color"))
  {
    light.Color = ParseVector3(*v, "--light " + spec.Name + ":color", 0.0, 1.0);
  }
  if (const std::string* v = spec.Find("intensity"))
  {
    light.Intensity = ParseNumber(*v, "--light " + spec.Name + ":intensity", 0.0, 1e6);
  }
  if (const std::string* v = spec.Find("radius"))
  {
    light.Radius = ParseNumber(*v, "--light " + spec.Name + ":radius", 0.0, 1e30);
  }
  if (const std::string* v = spec.Find("cookie"))
  {
    light.Cookie = *v;
  }
  if (const std::string* v = spec.Find("cookie-size"))
  {
    if (!spec.Has("cookie"))
    {
      throw UsageError(
        "--light " + spec.Name + ":cookie-size is the cookie's size: give cookie=FILE");
    }
    light.CookieSize = ParseNumber(*v, "--light " + spec.Name + ":cookie-size", 1e-30, 1e30);
  }
  if (const std::string* v = spec.Find("cookie-up"))
  {
    if (!spec.Has("cookie"))
    {
      throw UsageError("--light " + spec.Name + ":cookie-up is the cookie's up: give cookie=FILE");
    }
    light.CookieUp = ParseVector3(*v, "--light " + spec.Name + ":cookie-up");
    if (light.CookieUp[0] == 0 && light.CookieUp[1] == 0 && light.CookieUp[2] == 0)
    {
      throw UsageError("--light " + spec.Name + ":cookie-up must not be 0,0,0");
    }
  }
  return light;
}
}

//------------------------------------------------------------------------------
RenderOptions ParseRenderOptions(const std::vector<std::string>& args, bool needOutput)
{
  RenderOptions options;
  auto lastActor = [&](const std::string& option) -> ActorOptions& {
    if (options.Actors.empty())
    {
      throw UsageError(option + " applies to an actor: give --input or --source before it");
    }
    return options.Actors.back();
  };
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& option = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
      {
        throw UsageError(option + " needs a value");
      }
      return args[++i];
    };
    if (option == "--help" || option == "-h")
    {
      options.Help = true;
    }
    else if (option == "--verbose")
    {
      options.Verbose = true;
    }
    else if (option == "--list-effects")
    {
      options.ListEffects = true;
    }
    else if (option == "--input")
    {
      ActorOptions actor;
      actor.Input = value();
      options.Actors.push_back(actor);
    }
    else if (option == "--source")
    {
      ActorOptions actor;
      actor.Source = NamedParameters::Parse(value(), option);
      CheckSource(actor.Source);
      options.Actors.push_back(actor);
    }
    else if (option == "--color")
    {
      lastActor(option).Color = ParseVector3(value(), option, 0.0, 1.0);
      lastActor(option).ColorGiven = true;
    }
    else if (option == "--opacity")
    {
      lastActor(option).Opacity = ParseNumber(value(), option, 0.0, 1.0);
    }
    else if (option == "--lighting")
    {
      const std::string& v = value();
      if (v != "on" && v != "off")
      {
        throw UsageError("--lighting: '" + v + "' (valid: on, off)");
      }
      lastActor(option).Lighting = v == "on";
    }
    else if (option == "--ambient")
    {
      lastActor(option).Ambient = ParseNumber(value(), option, 0.0, 1.0);
    }
    else if (option == "--diffuse")
    {
      lastActor(option).Diffuse = ParseNumber(value(), option, 0.0, 1.0);
    }
    else if (option == "--specular")
    {
      lastActor(option).Specular = ParseNumber(value(), option, 0.0, 1.0);
    }
    else if (option == "--specular-power")
    {
      lastActor(option).SpecularPower = ParseNumber(value(), option, 0.0, 1e4);
    }
    else if (option == "--texture")
    {
      lastActor(option).Texture = value();
      if (lastActor(option).Texture.empty())
      {
        throw UsageError("--texture: no file named");
      }
    }
    else if (option == "--culling")
    {
      const std::string& v = value();
      if (v != "none" && v != "back" && v != "front")
      {
        throw UsageError("--culling: '" + v + "' (valid: none, back, front)");
      }
      lastActor(option).Culling = v;
    }
    else if (option == "--effect")
    {
      NamedParameters effect = NamedParameters::Parse(value(), option);
      ActorOptions& actor = lastActor(option);
      CheckParameters(FindDescription(option, effect.Name), effect, option);
      actor.Effects.push_back(effect);
    }
    else if (option == "--pass")
    {
      NamedParameters pass = NamedParameters::Parse(value(), option);
      CheckParameters(FindDescription(option, pass.Name), pass, option);
      options.Passes.push_back(pass);
    }
    else if (option == "--size")
    {
      const std::vector<std::string> parts = Split(value(), ',');
      if (parts.size() != 2)
      {
        throw UsageError("--size: expected W,H");
      }
      options.Width = ParseInteger(parts[0], "--size width", 1, 16384);
      options.Height = ParseInteger(parts[1], "--size height", 1, 16384);
    }
    else if (option == "--background")
    {
      options.Background = ParseVector3(value(), option, 0.0, 1.0);
    }
    else if (option == "--camera-position")
    {
      options.CameraPosition = ParseVector3(value(), option, -1e15, 1e15);
      options.HasPosition = true;
    }
    else if (option == "--focal-point")
    {
      options.FocalPoint = ParseVector3(value(), option, -1e15, 1e15);
      options.HasFocalPoint = true;
    }
    else if (option == "--view-up")
    {
      options.ViewUp = ParseVector3(value(), option);
      options.HasViewUp = true;
      if (options.ViewUp[0] == 0 && options.ViewUp[1] == 0 && options.ViewUp[2] == 0)
      {
        throw UsageError("--view-up must not be 0,0,0");
      }
    }
    else if (option == "--view-angle")
    {
      options.ViewAngle = ParseNumber(value(), option, 1e-3, 179.0);
    }
    else if (option == "--parallel-scale")
    {
      options.ParallelScale = ParseNumber(value(), option, 1e-30, 1e30);
    }
    else if (option == "--light")
    {
      options.Lights.push_back(ParseLight(value()));
    }
    else if (option == "--output")
    {
      options.Output = value();
    }
    else if (option == "--output-float")
    {
      options.OutputFloat = value();
      const std::string ext = Lower(options.OutputFloat.substr(
        std::min(options.OutputFloat.size(), options.OutputFloat.rfind('.'))));
      if (ext != ".exr" && ext != ".tif" && ext != ".tiff" && ext != ".pfm")
      {
        throw UsageError("--output-float " + options.OutputFloat +
          ": not a float image type (valid: .exr .tif .tiff .pfm)");
      }
    }
    else if (option == "--tolerance")
    {
      const std::string& v = value();
      char* end = nullptr;
      const double t = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(t >= 0.0 && t <= 1.0))
      {
        throw UsageError("--tolerance: '" + v + "' is not a colour difference in [0, 1]");
      }
      options.Tolerance = t;
    }
    else if (option == "--report")
    {
      options.Report = value();
      const std::string& r = options.Report;
      if (r.size() < 5 || Lower(r.substr(r.size() - 5)) != ".json")
      {
        throw UsageError("--report " + r + ": the report is JSON (give FILE.json)");
      }
    }
    else if (option == "--window")
    {
      const std::string& v = value();
      if (v != "headless" && v != "egl" && v != "osmesa" && v != "x")
      {
        throw UsageError("--window: '" + v + "' (valid: headless, egl, osmesa, x)");
      }
      options.Window = v;
    }
    else if (option == "--interactive")
    {
      options.Interactive = true;
      options.Window = "x";
    }
    else
    {
      throw UsageError("unknown option '" + option + "' (see --help)");
    }
  }
  if (options.Help || options.ListEffects)
  {
    return options;
  }
  if (options.Actors.empty())
  {
    throw UsageError("nothing to render: give at least one --input FILE or --source NAME");
  }
  if (options.Interactive && options.Window != "x")
  {
    throw UsageError(
      "--interactive draws in VTK's X window: --window " + options.Window + " contradicts it");
  }
  if (options.Output.empty() && options.OutputFloat.empty() && !options.Interactive && needOutput)
  {
    throw UsageError("no output: give --output FILE.png and/or --output-float FILE.exr");
  }
  if (options.HasPosition && options.HasFocalPoint && options.CameraPosition == options.FocalPoint)
  {
    throw UsageError("--camera-position and --focal-point must differ");
  }
  return options;
}

//------------------------------------------------------------------------------
std::string RenderUsage()
{
  // the effects' and passes' lines come from their descriptions (UsageList)
  return R"(usage: vtkfx-render [options] --output FILE.png [--output-float FILE.exr]

Renders polydata to PNG, and to linear float RGBA (EXR): headless (OSMesa) by
default, in VTK's X window with --window x, or interactively with --interactive
(trackball camera; press h in the window for the keys). Actor options apply to
the last --input/--source given.

Actors (repeatable, one actor each):
  --input FILE                .vtp .vtu .vtk .stl .ply .obj; .pdb (atoms as sphere
                              impostors, van der Waals radii, element colours)
  --source NAME[:k=v,...]     sphere:radius=0.5,resolution=32,center=X,Y,Z
                              plane:size=1,resolution=1,center=X,Y,Z
                              cube:size=X,Y,Z,center=X,Y,Z
                              torus:ring-radius=1,cross-section-radius=0.5,resolution=64
                              mobius:radius=1,width=0.6,resolution=64
                              klein:resolution=64
                              textured-sphere:radius=0.5,resolution=32 (texture
                              coordinates at the vertices: vtkTexturedSphereSource)
                              spheres:count=1000,seed=1,radius=0.05,size=2 (sphere
                              impostors at random in a cube; radii 0.5 to 1.5 x radius)
  --color R,G,B   --opacity A   --lighting on|off   --culling none|back|front
  --texture FILE              VTK's own texture (vtkTexture, bilinear) through the
                              mesh's texture coordinates
  --ambient X   --diffuse X   --specular X   --specular-power X
  --effect NAME[:k=v,...]     repeatable; order is composition order (--list-effects):
)" + UsageList(EffectDescriptions(), std::string(30, ' '), 94) +
    R"(Scene:
  --pass NAME[:k=v,...]       repeatable (--list-effects):
)" + UsageList(PassDescriptions(), std::string(30, ' '), 94) +
    R"(  --size W,H (512,512)   --background R,G,B (0,0,0)
  --camera-position X,Y,Z   --focal-point X,Y,Z   --view-up X,Y,Z   --view-angle DEG (30)
  --parallel-scale S          parallel projection
  --light headlight[:color=R,G,B,intensity=I,radius=R,cookie=FILE,cookie-size=S,
                     cookie-up=X,Y,Z]
  --light directional:dir=X,Y,Z[,color=R,G,B,intensity=I,radius=R,cookie=FILE,
                     cookie-size=S,cookie-up=X,Y,Z]
  --light positional:pos=X,Y,Z[,focal-point=X,Y,Z,cone-angle=DEG,exponent=E,
                     attenuation=C,L,Q,color=R,G,B,intensity=I,radius=R,
                     cookie=FILE,cookie-up=X,Y,Z,attenuation-map=FILE,
                     attenuation-range=D]
                              repeatable; default: VTK's headlight; radius: for
                              sphere-shadows, radians (directional) or units;
                              cookie: an image projected along the light (the
                              cookie effect on every actor; a spot's spans its
                              cone); attenuation-map: the light times the image
                              over its distance (instead of attenuation)
Accuracy:
  --tolerance X               the accuracy budget, in colour units (default 1/255):
                              each effect's mode=auto takes its cheapest method
                              whose error bound is within it; 0: every exact method
  --report FILE.json          what the frame chose for each actor and pass, why,
                              and the bound on its error (vtkFXFrameReport)
Window:
  --window headless|egl|osmesa|x
                              headless (default: EGL where a context can be made,
                              else OSMesa; VTKFX_HEADLESS=egl|osmesa picks), EGL,
                              OSMesa, or VTK's X window on $DISPLAY
  --verbose                   say on stderr which window and GL drew the picture
  --interactive               VTK's X window, trackball camera, keys switch effects;
                              --output files are written when the window closes
  --list-effects   --help
In NAME:k=v,... a token without '=' continues the previous value:
  --light directional:dir=0,0,-1,color=1,0.9,0.8
Exit status: 0 rendered, 1 GL or shader failure (log printed), 2 bad input.
)";
}
}
