// The command line of vtkfx-render, parsed into plain values.
//
// Parsing and validation live here and in vtkfx::Parameters: VTK classes never
// parse strings. A bad value throws vtkfx::UsageError with one line that names
// the option and, where there is a choice, the valid values.
#ifndef vtkfxRenderOptions_h
#define vtkfxRenderOptions_h

#include "vtkfxParameters.h" // NamedParameters, UsageError (vtkfx::Parameters)

#include <array> // vectors
#include <string>
#include <vector>

namespace vtkfx
{
struct ActorOptions
{
  std::string Input;                      ///< a file, or empty for a source
  NamedParameters Source;                 ///< when Input is empty
  std::array<double, 3> Color{ 1, 1, 1 }; ///< vtkProperty default
  bool ColorGiven = false;                ///< --color was given (a PDB's elements otherwise)
  double Opacity = 1.0;
  bool Lighting = true;
  double Ambient = 0.0, Diffuse = 1.0, Specular = 0.0, SpecularPower = 1.0;
  std::string Culling = "none";         ///< none | back | front
  std::string Texture;                  ///< --texture: VTK's own texture, or empty
  std::vector<NamedParameters> Effects; ///< in composition order
};

struct LightOptions
{
  std::string Kind = "headlight"; ///< headlight | directional | positional
  std::array<double, 3> Direction{ 0, 0, -1 };
  std::array<double, 3> Position{ 0, 0, 1 };
  std::array<double, 3> FocalPoint{ 0, 0, 0 };
  std::array<double, 3> Color{ 1, 1, 1 };
  double Intensity = 1.0;
  double ConeAngle = 180.0; ///< degrees; 180 or more is a point light
  double Exponent = 1.0;
  std::array<double, 3> Attenuation{ 1, 0, 0 };
  /// The light's radius for soft shadows (--effect sphere-shadows): radians
  /// for directional lights, world units for others; < 0: not given.
  double Radius = -1.0;
  /// A cookie on the light (directional or spot; vtkFXCookieEffect on every actor): the image's
  /// file, its width for a directional light and its up direction; empty: none.
  std::string Cookie;
  double CookieSize = 1.0;
  std::array<double, 3> CookieUp{ 0, 1, 0 };
  /// An attenuation map on a positional light (vtkFXAttenuationMapEffect on every actor) and
  /// the distance its right edge stands for; empty: none.
  std::string AttenuationMap;
  double AttenuationRange = 1.0;
};

struct RenderOptions
{
  std::vector<ActorOptions> Actors;
  std::vector<NamedParameters> Passes;
  std::vector<LightOptions> Lights; ///< empty: VTK's headlight
  int Width = 512, Height = 512;
  std::array<double, 3> Background{ 0, 0, 0 };
  bool HasPosition = false, HasFocalPoint = false, HasViewUp = false;
  std::array<double, 3> CameraPosition{ 0, 0, 1 }, FocalPoint{ 0, 0, 0 }, ViewUp{ 0, 1, 0 };
  double ViewAngle = 30.0;    ///< vtkCamera default
  double ParallelScale = 0.0; ///< > 0: parallel projection
  std::string Output, OutputFloat;
  /// --report FILE.json: what the frame chose to meet the accuracy budget (vtkFXFrameReport).
  std::string Report;
  /// --tolerance: the accuracy budget in colour units; < 0: not given (1/255).
  double Tolerance = -1.0;
  /// "headless" (EGL where it works, else OSMesa), "egl" or "osmesa" (vtkfx-render), or
  /// "x" (VTK's X window, vtkfx-render-x).
  std::string Window = "headless";
  /// Say on stderr which window, backend and GL drew the picture.
  bool Verbose = false;
  /// Draw in VTK's X window with a trackball camera and effect keys (implies Window "x").
  bool Interactive = false;
  bool ListEffects = false;
  bool Help = false;
};

/// Parses argv (without the program name). Throws UsageError. Without
/// `needOutput` (the viewer) no --output is required.
RenderOptions ParseRenderOptions(const std::vector<std::string>& args, bool needOutput = true);

/// The usage text of vtkfx-render.
std::string RenderUsage();
}

#endif
