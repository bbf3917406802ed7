// Builds and renders the scene vtkfx-render's options describe.
#ifndef vtkfxRenderScene_h
#define vtkfxRenderScene_h

#include "vtkfxRenderOptions.h" // RenderOptions

#include <vtkSmartPointer.h> // Scene members

#include <iosfwd> // std::ostream
#include <memory> // InteractiveSession
#include <vector> // Scene members

class vtkActor;
class vtkFXEffect;
class vtkFXFloatCapturePass;
class vtkFXOrderIndependentPass;
class vtkFXOutlinePass;
class vtkFXToonEffect;
class vtkPolyData;
class vtkRenderPass;
class vtkRenderStepsPass;
class vtkRenderWindow;
class vtkRenderer;

namespace vtkfx
{
/// Reads a mesh file (.vtp .vtu .vtk .stl .ply .obj) as polydata; throws
/// UsageError when it is missing, unreadable, of an unknown type, or empty.
void ReadMesh(const std::string& path, vtkPolyData* output);

/// Makes the polydata of a --source; throws UsageError on an empty result.
void MakeSource(const NamedParameters& source, vtkPolyData* output);

/// What the options built: the renderer with its actors, each actor's effects
/// and the passes, so that an interactive window can switch them.
struct Scene
{
  // out of line: the members' classes are only declared here
  Scene();
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  vtkSmartPointer<vtkRenderer> Renderer;
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  /// Per actor, its effects in composition order (the names as given).
  std::vector<std::vector<vtkSmartPointer<vtkFXEffect>>> Effects;
  std::vector<std::vector<std::string>> EffectNames;
  vtkSmartPointer<vtkRenderStepsPass> Steps;
  vtkSmartPointer<vtkRenderPass> TranslucentGeometry; ///< VTK's translucent step, inside any OIT
  vtkSmartPointer<vtkFXOrderIndependentPass> OIT;     ///< --pass oit, else null
  vtkSmartPointer<vtkFXOutlinePass> Outline;          ///< --pass outline or toon screen outlines
  bool OutlineFromPass = false;                       ///< Outline came from --pass outline
  vtkSmartPointer<vtkFXFloatCapturePass> Capture;     ///< --output-float, else null
  double LightRadius = -1.0; ///< the lights' radius= (one for all), < 0: not given
};

/// What the effect `given` made needs of its actor beyond the effect
/// (vtkFXEffect::PrepareActor: translucent-body forces it translucent,
/// brushed-metal:tangent=tcoords puts point tangents into its mesh); throws
/// UsageError "--effect NAME: why" where the actor cannot take it.
void PrepareActorForEffect(const NamedParameters& given, vtkFXEffect* effect, vtkActor* actor);

/// --effect sphere-shadows: gives each of `effects` that is one every sphere
/// impostor actor of the scene as a caster, and the lights' radius if given;
/// UsageError when the scene has no impostors.
void ConnectSphereShadows(
  const Scene& scene, const std::vector<vtkSmartPointer<vtkFXEffect>>& effects);

/// Builds the scene the options describe (no window). Throws UsageError on
/// bad input; VTK's messages while reading go to `log` (as the first line of
/// the UsageError when a reader fails).
Scene BuildScene(const RenderOptions& options, std::ostream& log);

/// (Re)builds the renderer's passes from --pass options (and the toon
/// effects' screen outlines among `effects`) on top of the scene's render
/// steps and under its float capture, as BuildScene does.
void InstallPasses(Scene& scene, const std::vector<NamedParameters>& passes,
  const std::vector<NamedParameters>& effects);

/// Renders into `window` and writes the outputs; in interactive mode runs
/// the window's event loop first (vtkfxRenderInteractive.cxx). Returns the
/// exit status: 0 when rendered, 1 when VTK reported an error (GL, shader),
/// with the log on `log`. Throws UsageError on bad input.
int RenderScene(const RenderOptions& options, std::ostream& log, vtkRenderWindow* window);

/// The interactive loop: trackball camera, keys that switch the effects,
/// cycle the OIT method and the outline technique, reset the camera, and an
/// overlay with the key list (h). Returns when the window closes.
void RunInteractive(Scene& scene, vtkRenderWindow* window, std::ostream& log);

/// The interactive window on a scene: the overlay, the trackball style and
/// its keys, set up on construction; Press does what a key press does (the
/// same event path), Run starts the event loop until the window closes.
class InteractiveSession
{
public:
  InteractiveSession(Scene& scene, vtkRenderWindow* window, std::ostream& log);
  ~InteractiveSession();
  InteractiveSession(const InteractiveSession&) = delete;
  void operator=(const InteractiveSession&) = delete;
  void Press(char key);
  void Run();
  /// The status line: what the last key did.
  std::string GetStatus() const;
  /// Whether the key list overlay shows.
  bool GetKeysShown() const;

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

/// The keys RunInteractive answers, one line each (its overlay and --help).
std::string InteractiveKeys(const Scene& scene);

/// The effects and passes vtkfx-render knows, with parameters, defaults and ranges.
std::string ListEffects();
}

#endif
