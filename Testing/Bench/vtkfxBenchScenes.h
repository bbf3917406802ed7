// The benchmark scenes: plain VTK, opaque and translucent, from 10k to 1M
// triangles. Effects add their cases next to these.
#ifndef vtkfxBenchScenes_h
#define vtkfxBenchScenes_h

#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class vtkClipClosedSurface;
class vtkFXFloatCapturePass;
class vtkPolyData;
class vtkRenderPass;
class vtkRenderStepsPass;
class vtkRenderWindow;
class vtkRenderer;
namespace benchmark
{
class State;
}

namespace vtkfx
{
namespace bench
{
/// One row of the results: a scene, a method and a mesh size.
struct Case
{
  std::string Scene;    ///< "opaque" or "translucent"
  std::string Method;   ///< e.g. "plain VTK", "VTK dual depth peeling"
  std::string Baseline; ///< the Method of the same scene this row is a ratio to
  int Triangles = 0;    ///< requested; the mesh has about this many
  double Opacity = 1.0;
  int Peels = 0;            ///< > 0: VTK's dual depth peeling with this many peels
  bool Approximate = false; ///< measure its error against the exact reference
  std::string Effect;       ///< "", "silhouette-fragment" or "silhouette-vertex"
  int Resolution = 0;       ///< silhouette scene: the sphere's theta and phi resolution
  /// Silhouette scene: VTK's headlight on (error read from alpha); OIT scene: the layers lit.
  bool Lit = false;
  /// Silhouette scene: the baseline's actor in this row's renderer, the
  /// frames in turn by visibility (several actors in one renderer), not two
  /// renderers in turn.
  bool OneRenderer = false;
  int Layers = 0;         ///< OIT scene: full-view translucent quads, out of depth order
  bool OneColour = false; ///< OIT scene: every layer one colour (weighted blending is exact)
  /// A fixed mode the scene's auto row chooses between (--quick keeps these
  /// two, the auto row, the baseline and the harness check of such a scene).
  bool AutoChoice = false;
  int Size = 512;          ///< the window's width and height
  std::string OIT;         ///< OIT scene: "" (VTK's default), or a vtkfx method name
  int Weight = 7;          ///< OIT scene, weighted: the weight function
  bool PlainSteps = false; ///< vtkRenderStepsPass as it comes: no translucency pass at all
  bool TwoSided =
    false;          ///< two-sided scene: an open half sphere, Effect "two-sided-pixel|vertex|auto"
  std::string Toon; ///< toon scene: "sphere" or a file in Data/
  int ToonResolution = 0; ///< toon scene, sphere: its theta and phi resolution
  std::string Outline;    ///< toon scene: "" (plain VTK), "none", "normal", "hull" or "screen"
  std::string Cut; ///< cutaway scene: "none", "vtk-plane", "discard", "discard-caps", "clip-closed"
  std::string Lighting; ///< lighting scene: "skylight", "fresnel", "brushed metal" or
                        ///< "translucent surface" (Effect: the mode, or "on")
  std::string Body;     ///< translucent-body scene: "sphere" or "torus" (Effect: the mode)
  std::string Spheres;  ///< sphere scene: "glyphs" (Resolution: facets), "vtk" or "vtkfx";
                        ///< Triangles: the number of spheres
  std::string Shadow;   ///< ground-shadow scene: "none", "planar" or "map" (VTK's shadow map);
                        ///< sphere-shadow scene: "none", "spheres" or "map"
  bool SphereShadows = false; ///< sphere-shadow scene (Triangles: the sphere count)
  int ShadowMapSize = 0;      ///< ground-shadow scene, map: the map's width and height
  /// textured-sphere scene: "none" (plain VTK), "vtk" (VTK's texture through the per-vertex
  /// coordinates), "linear" or "mipmap" (spherical-texture); day and night sphere:
  /// "plain-lit", "day" (VTK's texture), "layers-pixel" or "layers-vertex" (texture-layers);
  /// bumpy sphere: "bumps-none", "bumps-tangents", "bumps-derivatives"; parallax plane:
  /// "parallax-plain", "parallax-none", "parallax-book", "parallax-steep-N",
  /// "parallax-relief-N-K" (Resolution: the view's angle off the normal, degrees);
  /// Resolution: the sphere's
  std::string Texture;

  /// The row this one is a ratio to (set by vtkfx-bench's main); when it is
  /// another row of the same size, its frames are drawn interleaved with this
  /// row's, one each in turn, and BaselineMilliseconds is their time.
  const Case* BaselineCase = nullptr;
  double BaselineMilliseconds = -1;

  /// What the frame report said the effects chose in the case's last frame
  /// ("silhouette: vertex; ..."; empty where nothing chose): the auto rows' choice.
  std::string Chose;

  double MillisecondsPerFrame = -1;
  int ActualTriangles = 0;
  double ErrorRms = -1, ErrorMax = -1; ///< levels (0..255) against the reference
  double PercentOver = -1;  ///< OIT scene: % of pixels with a channel off by more than 1 level
  double EdgeCoverage = -1; ///< toon scene: % of true edge pixels with an outline within 1.5 px
  double EdgeSpurious = -1; ///< toon scene: % of outline pixels farther from any true edge
  double UpdateMilliseconds = -1; ///< cutaway scene: CPU time to cut again when the cutter moves
  double EdgeOffset = -1; ///< cutaway scene: the cut edge's mean offset from the analytic one, px

  std::string Name() const;
};

/// The foundation's rows: plain VTK, opaque and translucent (VTK's default
/// order-independent translucency and its dual depth peeling), 10k to 1M.
std::vector<Case> BaselineCases();

/// Silhouette enhancement: one translucent sphere (opacity 0.3, unlit, back
/// faces culled) tessellated from 20x20 to 1000x1000, without the effect
/// (plain VTK), per fragment and per vertex; errors against the exact
/// alpha' of the true sphere.
std::vector<Case> SilhouetteCases();

/// Two-sided lighting: an open half sphere (both sides in view) under VTK's
/// headlight, tessellated from 20x20 to 1000x1000, drawn by VTK alone (its
/// back in the front material) and with the effect per pixel and per vertex;
/// errors against the two-material Phong model of the true half sphere.
std::vector<Case> TwoSidedCases();

/// Order-independent translucency: 2 to 128 layers of full-view quads at
/// 512x512 and 1024x1024, through VTK's default pass and vtkfx's methods;
/// errors against the exactly sorted composite.
std::vector<Case> OITCases();

/// Toon shading: a smooth sphere (40k and 1M triangles), a smooth generated
/// body and a CAD-like part, drawn by plain VTK and toon-shaded without
/// outlines, with the book's normal outlines, the inverted hull and the
/// screen-space outline pass; outline quality against the true silhouette
/// and crease edges.
std::vector<Case> ToonCases();

/// Cutaways: a sphere of 10k to 1M triangles cut by a plane, uncut (plain
/// VTK), by VTK's clipping plane, by the cutaway effect's discard, with caps,
/// and by vtkClipClosedSurface (its CPU time per cutter move apart); the
/// cut edge's offset from the analytic circle.
std::vector<Case> CutawayCases();

/// Lighting beyond Phong: skylight (pixel, vertex, auto; unlit, the book's shader),
/// Fresnel highlights (Schlick, exact), brushed metal and translucent surfaces
/// (a front light and a backlight) on a sphere tessellated from 20x20 to
/// 1000x1000, beside plain VTK; errors against each effect's model on the
/// true sphere.
std::vector<Case> LightingCases();

/// Translucent bodies: a black sphere and a torus over white, seen along
/// parallel rays, coarse and fine, by plain VTK at one opacity and by the
/// effect's book, two-depth and exact modes; errors of the transmittance
/// against exp(-sigma t) of the true shape.
std::vector<Case> BodyCases();

/// Spheres: random clouds of 1k to 1M spheres seen close up, drawn by
/// vtkGlyph3D (8x8 to 32x32 facets, while a frame stays under about 1e7
/// triangles), VTK 9.1's vtkOpenGLSphereMapper (the baseline) and
/// vtkFXSphereImpostorMapper; errors against a CPU ray caster of the true
/// spheres under VTK's headlight (to 100k spheres).
std::vector<Case> SphereCases();

/// Shadows on a ground plane: a sphere of 10k to 1M triangles over a lit
/// ground under a directional light, drawn by plain VTK (no shadow, the
/// baseline), with vtkFXPlanarShadowPass and with VTK's vtkShadowMapPass at
/// 512 to 4096 texels; the error: the share of ground pixels shadowed where
/// the true sphere casts none, or lit where it does.
std::vector<Case> ShadowCases();
/// Soft shadows of spheres: 10 to 100k sphere impostors over a floor under a
/// sun of 0.03 rad, without shadows (the baseline), with
/// vtkFXSphereShadowEffect and with VTK's vtkShadowMapPass at 1024 to 4096;
/// the error on the floor against the true visible fraction of the sun (Monte
/// Carlo), in levels of the floor's unshadowed brightness.
std::vector<Case> SphereShadowCases();
/// Textured spheres: the planet's map on a vtkTexturedSphereSource of 16x16 to 1000x1000,
/// unlit, by plain VTK without the map (the baseline), VTK's own texture through per-vertex
/// coordinates, and spherical-texture (linear, mipmap); errors against the per-pixel mapping
/// of the true sphere. And the day and night sphere (16x16 to 256x256, a sun from the side):
/// plain VTK lit, VTK's texture of the day map, texture-layers per pixel and per vertex (its
/// error against the per-pixel picture). And the light textures (16x16 to 256x256 planes): a
/// lamp with VTK's 1 / (1 + d + d^2) against attenuation maps of 16, 64 and 256 texels
/// sampled from it (their error against VTK's picture), a spot light without and with a
/// cookie (bilinear; mipmapped, its error against the bilinear picture); and the same plane
/// under a projector (vtkFXProjectorPass, added and modulating) against plain VTK.
std::vector<Case> TextureCases();
/// The ground-shadow scene's caster: the sphere resolution for about this
/// many triangles.
int ShadowCasterResolution(int triangles);

/// GL_VERSION / GL_RENDERER of the bench's window and its EGL display (the card and its driver
/// on a GPU), once a case has drawn; empty before.
std::string GLInUse();

/// The folder of vtkfx's datasets: $VTKFX_DATA_DIR where set (the GPU bundle carries them),
/// else the checkout's Data/.
std::string DataDir();
/// The Effect of a harness check: a row that draws its baseline's scene
/// again, in a renderer of its own, interleaved with the baseline.
const char* const HarnessCheckEffect = "harness-check";

/// A row that draws plain VTK again, in a renderer of its own, interleaved
/// with plain VTK: its ratio is the harness's own error, and should be 1.
Case HarnessCheck(const Case& plain);

/// Renders the cases in one headless window; caches meshes and renderers.
class Bench
{
public:
  Bench(int width, int height);
  ~Bench();
  void Run(Case& c, benchmark::State& state);
  /// Error of each Approximate case against the exact reference of its scene.
  void MeasureErrors(std::vector<Case>& cases);
  /// Where the toon rows' pictures go (each technique and the true edges).
  void SetPictureDirectory(const std::string& dir) { this->PictureDirectory = dir; }
  /// Untimed frames of each case and its baseline before the timed ones (5).
  void SetWarmupFrames(int frames) { this->WarmupFrames = frames; }

private:
  vtkRenderer* RendererFor(const Case& c);
  /// Keeps the window's GL strings for GLInUse(), after its first frames.
  void RecordGL();
  /// Draws `renderer` alone in the window through `steps`, into a float
  /// capture (for the errors against a CPU model); returns the capture.
  vtkSmartPointer<vtkFXFloatCapturePass> RenderToFloat(vtkRenderer* renderer, vtkRenderPass* steps);
  /// A sphere of radius 0.5 at the origin, made once per resolution.
  vtkPolyData* SphereMesh(int resolution);
  std::vector<unsigned char> Capture(const Case& c);
  void MeasureSilhouetteError(Case& c);
  void AddSilhouetteScene(const Case& c, vtkRenderer* renderer);
  void AddTwoSidedScene(const Case& c, vtkRenderer* renderer);
  void MeasureTwoSidedError(Case& c);
  void AddNestedSpheres(const Case& c, vtkRenderer* renderer);
  void AddLayers(const Case& c, vtkRenderer* renderer);
  vtkPolyData* ToonMeshFor(const Case& c);
  void AddToonScene(const Case& c, vtkRenderer* renderer);
  vtkSmartPointer<vtkRenderPass> ToonPass(const Case& c, vtkRenderPass* steps);
  void MeasureToonQuality(Case& c);
  void AddCutawayScene(const Case& c, vtkRenderer* renderer);
  void TimeCutterMoves(Case& c);
  void MeasureCutawayError(Case& c);
  void AddLightingScene(const Case& c, vtkRenderer* renderer);
  void MeasureLightingError(Case& c);
  void AddBodyScene(const Case& c, vtkRenderer* renderer);
  void MeasureBodyError(Case& c);
  void AddSphereScene(const Case& c, vtkRenderer* renderer);
  void MeasureSphereError(Case& c);
  void AddShadowScene(const Case& c, vtkRenderer* renderer);
  /// The pass a ground-shadow row draws with (the steps, wrapped or not).
  vtkSmartPointer<vtkRenderPass> ShadowPass(const Case& c, vtkRenderStepsPass* steps);
  void MeasureShadowError(Case& c);
  void AddSphereShadowScene(const Case& c, vtkRenderer* renderer);
  void AddTextureScene(const Case& c, vtkRenderer* renderer);
  void AddLightTextureScene(const Case& c, vtkRenderer* renderer);
  /// For the projector rows: vtkFXProjectorPass around `steps`' opaque pass; else nothing.
  void AddProjector(const Case& c, vtkRenderStepsPass* steps);
  void MeasureTextureError(Case& c);
  void MeasureLayersError(Case& c);
  void AddParallaxScene(const Case& c, vtkRenderer* renderer);
  void MeasureParallaxError(Case& c);
  void MeasureSphereShadowError(Case& c);
  std::map<int, vtkSmartPointer<vtkPolyData>> SphereClouds; // by sphere count
  /// The translucent step of the body rows: a vtkFXBodyThicknessPass around
  /// VTK's default translucency (`geometry` the steps' own translucent pass).
  vtkSmartPointer<vtkRenderPass> BodyPass(vtkRenderPass* geometry);
  std::map<int, vtkSmartPointer<vtkPolyData>> CutawayMeshes;                // by triangle budget
  std::map<std::string, vtkSmartPointer<vtkClipClosedSurface>> ClipFilters; // by case name
  std::map<std::string, vtkSmartPointer<vtkPolyData>> ToonMeshCache;
  std::string PictureDirectory;
  vtkSmartPointer<vtkRenderWindow> Window;
  std::map<int, std::vector<vtkSmartPointer<vtkPolyData>>> Meshes; // by triangle count
  std::map<std::string, vtkSmartPointer<vtkRenderer>> Renderers;   // by case name
  std::string KeptCase; // the case whose renderer is kept between its runs
  int Width, Height;
  int WarmupFrames = 5;
};
}
}

#endif
