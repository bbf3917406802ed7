#include "vtkfxRenderScene.h"

#include "vtkfxDescriptions.h"   // the effects' factories
#include "vtkfxMeshValidation.h" // hostile files stop here

#include "vtkFXAttenuationMapEffect.h" // --light positional:attenuation-map
#include "vtkFXBodyThicknessPass.h"
#include "vtkFXCookieEffect.h"           // --light ...:cookie
#include "vtkFXCutawayEffect.h"          // --effect cutaway
#include "vtkFXEffectStack.h"            // --effect
#include "vtkFXFloatCapturePass.h"       // --output-float
#include "vtkFXFrameReport.h"            // --tolerance, --report
#include "vtkFXImageReader.h"            // --texture
#include "vtkFXOrderIndependentPass.h"   // --pass oit
#include "vtkFXOutlinePass.h"            // --pass outline, toon:outline-method=screen
#include "vtkFXPlanarShadowPass.h"       // --pass planar-shadow
#include "vtkFXProjectorPass.h"          // --pass projector
#include "vtkFXSilhouetteEffect.h"       // --effect silhouette
#include "vtkFXSphereShadowEffect.h"     // --effect sphere-shadows
#include "vtkFXToonEffect.h"             // --effect toon
#include "vtkFXTwoSidedLightingEffect.h" // --effect two-sided

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h> // .vtu/.vtk datasets to polydata
#include <vtkDualDepthPeelingPass.h> // --pass depth-peeling
#include <vtkFXSphereImpostorMapper.h>
#include <vtkFloatArray.h>
#include <vtkGenericDataObjectReader.h> // .vtk
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLogger.h> // VTK's own stderr logging, replaced by the counting window
#include <vtkMath.h>   // degenerate cameras, the view angle
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOrderIndependentTranslucentPass.h> // VTK's default translucency
#include <vtkOutputWindow.h>                    // counting VTK's errors
#include <vtkPDBReader.h>
#include <vtkPLYReader.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricKlein.h>
#include <vtkParametricMobius.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtksys/SystemTools.hxx> // file checks

#include <OpenImageIO/imageio.h> // PNG and EXR output

#include <algorithm> // any_of
#include <cerrno>    // rename failures
#include <cmath>     // the view angle
#include <cstdint>
#include <cstdio>  // std::rename
#include <cstring> // std::strerror
#include <fstream>
#include <random>
#include <sstream>
#include <sys/stat.h> // stat: outputs must be regular files
#include <unistd.h>   // access, getpid

namespace vtkfx
{
namespace
{
// Forwards VTK's messages to a stream and counts the errors, so that a GL or
// shader failure turns into exit status 1 with its log.
class ErrorCountingOutputWindow : public vtkOutputWindow
{
public:
  static ErrorCountingOutputWindow* New();
  vtkTypeMacro(ErrorCountingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_ERROR)
    {
      ++this->Errors;
    }
    if (this->Log && text)
    {
      *this->Log << text << (text[0] && text[strlen(text) - 1] == '\n' ? "" : "\n");
    }
  }
  std::ostream* Log = nullptr;
  int Errors = 0;
};
vtkStandardNewMacro(ErrorCountingOutputWindow);

// Installs an ErrorCountingOutputWindow writing to `log` while it lives.
struct CountedMessages
{
  vtkNew<ErrorCountingOutputWindow> Messages;
  vtkSmartPointer<vtkOutputWindow> Previous = vtkOutputWindow::GetInstance();
  explicit CountedMessages(std::ostream& log)
  {
    this->Messages->Log = &log;
    vtkOutputWindow::SetInstance(this->Messages);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // messages come once, through here
  }
  ~CountedMessages() { vtkOutputWindow::SetInstance(this->Previous); }
  CountedMessages(const CountedMessages&) = delete;
  void operator=(const CountedMessages&) = delete;
};

// The first message VTK logged: "vtkXMLDataParser (0x...): Error parsing XML ..."
// becomes "Error parsing XML ...".
std::string FirstMessage(const std::string& text)
{
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    const size_t end = line.find("): ");
    if (end != std::string::npos)
    {
      return line.substr(end + 3);
    }
  }
  return "VTK reported an error";
}

// X,Y,Z as the options write them.
std::string Text(const std::array<double, 3>& v)
{
  std::ostringstream out;
  out << v[0] << "," << v[1] << "," << v[2];
  return out.str();
}

void CheckNotEmpty(vtkPolyData* mesh, const std::string& what)
{
  if (mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
  {
    throw UsageError(what + " is an empty mesh (no points or no cells)");
  }
}

// Checks that `path` can be written before anything is rendered: a known
// image type and a writable folder. Throws UsageError naming the option.
void CheckOutputPath(const std::string& path, const std::string& option)
{
  if (path.empty())
  {
    return;
  }
  struct stat existing;
  if (stat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode))
  {
    throw UsageError(option + " " + path + ": not a regular file"); // a device, a folder
  }
  if (option != "--report" && !OIIO::ImageOutput::create(path))
  {
    throw UsageError("cannot write " + path + ": unknown image type (use .png or .exr)");
  }
  std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  folder = folder.empty() ? "." : folder;
  if (!vtksys::SystemTools::FileIsDirectory(folder))
  {
    throw UsageError(option + " " + path + ": no such folder " + folder);
  }
  if (access(folder.c_str(), W_OK) != 0)
  {
    throw UsageError(option + " " + path + ": the folder " + folder + " is not writable");
  }
}

// Writes an image to a temporary file beside `path` (same type), checking
// every step; returns the temporary's name, or throws WriteError with the reason
// (the temporary removed). The caller renames it over `path` once every
// output is written, so a failure leaves earlier files as they were.
struct WriteError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// Writes `text` to a temporary file beside `path`, as WriteTemporary does for images.
std::string WriteTextTemporary(const std::string& path, const std::string& text)
{
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  std::string temporary = (folder.empty() ? "" : folder + "/") + "." +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".vtkfx-" +
    std::to_string(getpid()) + vtksys::SystemTools::GetFilenameLastExtension(path);
  FILE* file = std::fopen(temporary.c_str(), "wb");
  const bool written = file && std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool closed = file && std::fclose(file) == 0;
  if (!written || !closed)
  {
    const std::string why = std::strerror(errno);
    vtksys::SystemTools::RemoveFile(temporary);
    throw WriteError("cannot write " + path + ": " + why);
  }
  return temporary;
}

std::string WriteTemporary(const std::string& path, int width, int height, int channels,
  const OIIO::TypeDesc& type, const void* bottomUpPixels)
{
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  std::string temporary = (folder.empty() ? "" : folder + "/") + "." +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".vtkfx-" +
    std::to_string(getpid()) + vtksys::SystemTools::GetFilenameLastExtension(path);
  auto fail = [&](std::string why) {
    vtksys::SystemTools::RemoveFile(temporary);
    // OIIO's errors come one a line: one line for the user (the first two)
    while (!why.empty() && why.back() == '\n')
    {
      why.pop_back();
    }
    const size_t first = why.find('\n');
    if (first != std::string::npos)
    {
      const size_t second = why.find('\n', first + 1);
      why = why.substr(0, second).replace(first, 1, "; ") +
        (second != std::string::npos ? "; ..." : "");
    }
    throw WriteError("cannot write " + path + ": " + why);
  };
  auto out = OIIO::ImageOutput::create(temporary);
  OIIO::ImageSpec spec(width, height, channels, type);
  if (!out || !out->open(temporary, spec))
  {
    fail(out ? out->geterror() : "unknown image type");
  }
  const size_t rowBytes = static_cast<size_t>(width) * channels * type.size();
  // GL rows run bottom to top; images top to bottom: start at the last row
  // and step backwards.
  const char* lastRow = static_cast<const char*>(bottomUpPixels) + rowBytes * (height - 1);
  const bool written =
    out->write_image(type, lastRow, OIIO::AutoStride, -static_cast<OIIO::stride_t>(rowBytes));
  const std::string error = out->geterror();
  if (!out->close() || !written || !error.empty())
  {
    fail(error.empty() ? "the write failed (is the disk full?)" : error);
  }
  // OIIO may report a full disk only through the file's size: read it back.
  auto in = OIIO::ImageInput::open(temporary);
  if (!in || in->spec().width != width || in->spec().height != height)
  {
    fail("the written file does not read back (is the disk full?)");
  }
  in->close();
  return temporary;
}
}

//------------------------------------------------------------------------------
void ReadMesh(const std::string& path, vtkPolyData* output)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    throw UsageError("--input " + path + ": no such file");
  }
  if (!std::ifstream(path).good())
  {
    throw UsageError("--input " + path + ": cannot be read");
  }
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  const std::string what = "--input " + path;
  CheckMeshFile(path, ext, what); // what VTK's readers would crash on, before they run
  vtkSmartPointer<vtkAlgorithm> reader;
  bool needsSurface = false;
  if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".pdb")
  {
    auto r = vtkSmartPointer<vtkPDBReader>::New(); // atoms as points, bonds as lines
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".vtu")
  {
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    needsSurface = true;
  }
  else if (ext == ".vtk")
  {
    auto r = vtkSmartPointer<vtkGenericDataObjectReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    needsSurface = true;
  }
  else if (ext == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    throw UsageError("--input " + path + ": unknown file type '" + ext +
      "' (valid: .vtp .vtu .vtk .stl .ply .obj .pdb)");
  }
  vtkSmartPointer<vtkAlgorithm> last = reader;
  try
  {
    reader->Update();
    if (needsSurface)
    {
      // the cells checked before the surface filter walks them
      CheckCells(vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0)), what);
      auto surface = vtkSmartPointer<vtkDataSetSurfaceFilter>::New();
      surface->SetInputConnection(reader->GetOutputPort());
      surface->Update();
      last = surface;
    }
  }
  catch (const UsageError&)
  {
    throw;
  }
  catch (const std::exception& error) // std::bad_alloc for a header's absurd counts
  {
    throw UsageError(what + ": cannot be read (" + error.what() +
      ": the file claims more data than it holds or memory can take)");
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
  if (!mesh)
  {
    throw UsageError("--input " + path + ": not a polygonal or unstructured dataset");
  }
  output->ShallowCopy(mesh);
  if (ext == ".pdb" && output->GetNumberOfPoints() > 0)
  {
    // a cell per atom, as the spheres source has: a lone atom has no bond
    vtkNew<vtkCellArray> atoms;
    for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
    {
      atoms->InsertNextCell(1, &i);
    }
    output->SetVerts(atoms);
  }
  CheckNotEmpty(output, what);
  CheckMesh(output, what);
}

//------------------------------------------------------------------------------
void MakeSpheres(const NamedParameters& p, vtkPolyData* output)
{
  // the same cloud for the same seed on every machine: the generator's raw
  // 32-bit outputs, not a library's distributions
  const auto count = static_cast<vtkIdType>(NumberOf(p, "count", 1000));
  std::mt19937 random(static_cast<std::uint32_t>(NumberOf(p, "seed", 1)));
  auto uniform = [&random]() { return random() / 4294967296.0; };
  const double size = NumberOf(p, "size", 2.0), radius = NumberOf(p, "radius", 0.05);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radius");
  radii->SetNumberOfValues(count);
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double x = (uniform() - 0.5) * size, y = (uniform() - 0.5) * size,
                 z = (uniform() - 0.5) * size;
    points->SetPoint(i, x, y, z);
    radii->SetValue(i, static_cast<float>(radius * (0.5 + uniform())));
    vertices->InsertNextCell(1, &i);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(radii);
}

//------------------------------------------------------------------------------
bool DrawsImpostors(const ActorOptions& a)
{
  return a.Input.empty() ? a.Source.Name == "spheres"
                         : vtksys::SystemTools::LowerCase(
                             vtksys::SystemTools::GetFilenameLastExtension(a.Input)) == ".pdb";
}

//------------------------------------------------------------------------------
void MakeSource(const NamedParameters& p, vtkPolyData* output)
{
  vtkSmartPointer<vtkAlgorithm> source;
  const int resolution = static_cast<int>(NumberOf(p, "resolution", -1));
  if (p.Name == "textured-sphere")
  {
    auto s = vtkSmartPointer<vtkTexturedSphereSource>::New();
    s->SetRadius(NumberOf(p, "radius", 0.5));
    s->SetThetaResolution(resolution > 0 ? resolution : 32);
    s->SetPhiResolution(resolution > 0 ? resolution : 32);
    source = s;
  }
  else if (p.Name == "sphere")
  {
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetRadius(NumberOf(p, "radius", 0.5));
    s->SetThetaResolution(resolution > 0 ? resolution : 32);
    s->SetPhiResolution(resolution > 0 ? resolution : 32);
    const auto c = VectorOf(p, "center", { 0, 0, 0 });
    s->SetCenter(c.data());
    source = s;
  }
  else if (p.Name == "plane")
  {
    auto s = vtkSmartPointer<vtkPlaneSource>::New();
    const double h = 0.5 * NumberOf(p, "size", 1.0);
    const auto c = VectorOf(p, "center", { 0, 0, 0 });
    s->SetOrigin(c[0] - h, c[1] - h, c[2]);
    s->SetPoint1(c[0] + h, c[1] - h, c[2]);
    s->SetPoint2(c[0] - h, c[1] + h, c[2]);
    s->SetResolution(resolution > 0 ? resolution : 1, resolution > 0 ? resolution : 1);
    source = s;
  }
  else if (p.Name == "cube")
  {
    auto s = vtkSmartPointer<vtkCubeSource>::New();
    const auto size = VectorOf(p, "size", { 1, 1, 1 });
    s->SetXLength(size[0]);
    s->SetYLength(size[1]);
    s->SetZLength(size[2]);
    const auto c = VectorOf(p, "center", { 0, 0, 0 });
    s->SetCenter(c.data());
    source = s;
  }
  else if (p.Name == "spheres")
  {
    MakeSpheres(p, output);
    return;
  }
  else
  {
    vtkSmartPointer<vtkParametricFunction> function;
    if (p.Name == "torus")
    {
      auto f = vtkSmartPointer<vtkParametricTorus>::New();
      f->SetRingRadius(NumberOf(p, "ring-radius", 1.0));
      f->SetCrossSectionRadius(NumberOf(p, "cross-section-radius", 0.5));
      function = f;
    }
    else if (p.Name == "mobius")
    {
      auto f = vtkSmartPointer<vtkParametricMobius>::New();
      f->SetRadius(NumberOf(p, "radius", 1.0));
      const double halfWidth = 0.5 * NumberOf(p, "width", 0.6);
      f->SetMinimumV(-halfWidth);
      f->SetMaximumV(halfWidth);
      function = f;
    }
    else if (p.Name == "klein")
    {
      function = vtkSmartPointer<vtkParametricKlein>::New();
    }
    else
    {
      throw UsageError("--source: unknown source '" + p.Name + "'");
    }
    auto s = vtkSmartPointer<vtkParametricFunctionSource>::New();
    s->SetParametricFunction(function);
    const int n = resolution > 0 ? resolution : 64;
    s->SetUResolution(n);
    s->SetVResolution(n);
    s->GenerateNormalsOn();
    source = s;
  }
  source->Update();
  output->ShallowCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  CheckNotEmpty(output, "--source " + p.Name);
}

//------------------------------------------------------------------------------
std::string ListEffects()
{
  return ListDescriptions();
}

//------------------------------------------------------------------------------
Scene::Scene() = default;
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

//------------------------------------------------------------------------------
namespace
{
// Whether `pass` is a chain InstallPasses built: VTK's render steps with vtkfx's thickness pass
// as the translucent step, under an outline pass or a float capture or not.
bool BuiltByInstallPasses(vtkRenderPass* pass)
{
  for (int depth = 0; pass && depth < 3; ++depth)
  {
    if (auto* steps = vtkRenderStepsPass::SafeDownCast(pass))
    {
      return vtkFXBodyThicknessPass::SafeDownCast(steps->GetTranslucentPass()) != nullptr;
    }
    if (auto* capture = vtkFXFloatCapturePass::SafeDownCast(pass))
    {
      pass = capture->GetDelegatePass();
    }
    else if (auto* outline = vtkFXOutlinePass::SafeDownCast(pass))
    {
      pass = outline->GetDelegatePass();
    }
    else
    {
      return false;
    }
  }
  return false;
}

// What a renderer stops drawing once a pass chain is set on it: VTK's renderer draws its own
// SSAO, shadow maps, FXAA and depth peeling only without a pass (vtkOpenGLRenderer::
// DeviceRender, VTK 9.1 to 9.3), and a pass set before is replaced. Said once per
// installation, never silent (issue 36). The renderer's depth peeling is kept where no
// translucency pass is asked for (InstallPasses puts VTK's dual depth peeling there).
void SayWhatThePassesReplace(vtkRenderer* renderer, bool translucencyAsked)
{
  std::vector<std::string> lost;
  vtkRenderPass* own = renderer->GetPass();
  if (own && !BuiltByInstallPasses(own))
  {
    lost.push_back(std::string("its own pass (") + own->GetClassName() + ")");
  }
  if (renderer->GetUseSSAO())
  {
    lost.emplace_back("UseSSAO");
  }
  if (renderer->GetUseShadows())
  {
    lost.emplace_back("UseShadows");
  }
  if (renderer->GetUseFXAA())
  {
    lost.emplace_back("UseFXAA");
  }
  if (renderer->GetUseDepthPeeling() && translucencyAsked)
  {
    lost.emplace_back("UseDepthPeeling (the translucency pass asked for draws instead)");
  }
  if (lost.empty())
  {
    return;
  }
  std::string list;
  for (size_t i = 0; i < lost.size(); ++i)
  {
    list += (i == 0 ? "" : i + 1 == lost.size() ? " and " : ", ") + lost[i];
  }
  vtkGenericWarningMacro(<< "vtkfx passes on " << renderer->GetClassName() << " (" << renderer
                         << ") replace the renderer's " << list
                         << ": VTK's renderer draws those only without a render pass "
                            "(vtkRenderer::SetPass), so they no longer draw");
}
}

//------------------------------------------------------------------------------
void InstallPasses(Scene& built, const std::vector<NamedParameters>& passes,
  const std::vector<NamedParameters>& effects)
{
  vtkRenderStepsPass* steps = built.Steps;
  const bool translucencyAsked = std::any_of(passes.begin(), passes.end(),
    [](const NamedParameters& p) { return p.Name == "oit" || p.Name == "depth-peeling"; });
  if (built.Renderer)
  {
    SayWhatThePassesReplace(built.Renderer, translucencyAsked);
  }
  // The passes replaced give back what they hold in the window first: VTK 9.1's
  // vtkOrderIndependentTranslucentPass frees its final quad only there, and
  // leaked it when dropped (LeakSanitizer, the soak test).
  if (built.Renderer && built.Renderer->GetRenderWindow() && steps->GetTranslucentPass())
  {
    steps->GetTranslucentPass()->ReleaseGraphicsResources(built.Renderer->GetRenderWindow());
  }
  if (built.Renderer && built.Renderer->GetRenderWindow() && built.Outline)
  {
    built.Outline->ReleaseGraphicsResources(built.Renderer->GetRenderWindow());
  }
  // Projectors and planar shadows wrap the opaque step (a projector outside, its light over
  // the shadows): unwrapped first (the viewer installs the passes again).
  if (auto* projector = vtkFXProjectorPass::SafeDownCast(steps->GetOpaquePass()))
  {
    vtkSmartPointer<vtkRenderPass> opaque = projector->GetOpaquePass();
    if (built.Renderer && built.Renderer->GetRenderWindow())
    {
      projector->ReleaseGraphicsResources(built.Renderer->GetRenderWindow());
    }
    steps->SetOpaquePass(opaque);
  }
  if (auto* shadow = vtkFXPlanarShadowPass::SafeDownCast(steps->GetOpaquePass()))
  {
    vtkSmartPointer<vtkRenderPass> opaque = shadow->GetOpaquePass();
    if (built.Renderer && built.Renderer->GetRenderWindow())
    {
      shadow->ReleaseGraphicsResources(built.Renderer->GetRenderWindow());
    }
    steps->SetOpaquePass(opaque);
  }
  for (const NamedParameters& pass : passes)
  {
    if (pass.Name == "planar-shadow")
    {
      auto shadow = vtkSmartPointer<vtkFXPlanarShadowPass>::New();
      if (const std::string* plane = pass.Find("plane"))
      {
        const std::vector<double> p =
          ParseNumbers(*plane, "--pass planar-shadow:plane", 4, -1e30, 1e30);
        if (!(p[0] != 0.0 || p[1] != 0.0 || p[2] != 0.0))
        {
          throw UsageError("--pass planar-shadow:plane: the normal NX,NY,NZ must not be 0,0,0");
        }
        shadow->SetPlane(p.data());
      }
      shadow->SetColor(VectorOf(pass, "color", { 0, 0, 0 }).data());
      shadow->SetOpacity(NumberOf(pass, "opacity", 0.5));
      shadow->SetTolerance(NumberOf(pass, "tolerance", 1e-3));
      shadow->SetOpaquePass(steps->GetOpaquePass());
      steps->SetOpaquePass(shadow);
      break; // one plane
    }
  }
  for (const NamedParameters& pass : passes)
  {
    if (pass.Name == "projector")
    {
      auto projector = vtkSmartPointer<vtkFXProjectorPass>::New();
      const std::string* image = pass.Find("image");
      if (!image)
      {
        throw UsageError("--pass projector needs image=FILE");
      }
      projector->SetImage(ReadImageParameter(*image, "--pass projector:image"));
      projector->SetPosition(VectorOf(pass, "position", projector->GetPosition()).data());
      projector->SetFocalPoint(VectorOf(pass, "focal-point", projector->GetFocalPoint()).data());
      projector->SetViewUp(VectorOf(pass, "view-up", projector->GetViewUp()).data());
      projector->SetViewAngle(NumberOf(pass, "view-angle", projector->GetViewAngle()));
      projector->SetBlend(
        ChoiceOf(pass, "blend", vtkFXProjectorPass::GetBlendAsString(projector->GetBlend())) ==
            "modulate"
          ? vtkFXProjectorPass::Modulate
          : vtkFXProjectorPass::Add);
      projector->SetIntensity(NumberOf(pass, "intensity", projector->GetIntensity()));
      double p[3], f[3], u[3], d[3], side[3];
      projector->GetPosition(p);
      projector->GetFocalPoint(f);
      projector->GetViewUp(u);
      for (int k = 0; k < 3; ++k)
      {
        d[k] = f[k] - p[k];
      }
      vtkMath::Cross(d, u, side);
      if (vtkMath::Norm(d) == 0.0)
      {
        throw UsageError("--pass projector: position and focal-point are the same point, so "
                         "the projector has no direction");
      }
      if (!(vtkMath::Norm(side) > 1e-9 * vtkMath::Norm(d) * vtkMath::Norm(u)))
      {
        throw UsageError("--pass projector:view-up is along the projector's direction (or "
                         "0,0,0): the image has no up");
      }
      projector->SetOpaquePass(steps->GetOpaquePass());
      steps->SetOpaquePass(projector);
      break; // one projector
    }
  }
  vtkSmartPointer<vtkRenderPass> translucent;
  built.OIT = nullptr;
  built.OutlineFromPass = false;
  for (const NamedParameters& pass : passes)
  {
    if (pass.Name == "depth-peeling")
    {
      auto peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
      peeling->SetTranslucentPass(built.TranslucentGeometry);
      peeling->SetMaximumNumberOfPeels(static_cast<int>(NumberOf(pass, "peels", 4)));
      peeling->SetOcclusionRatio(NumberOf(pass, "occlusion", 0.0));
      translucent = peeling;
    }
  }
  for (const NamedParameters& pass : passes)
  {
    if (pass.Name == "oit")
    {
      auto oit = vtkSmartPointer<vtkFXOrderIndependentPass>::New();
      const std::string* method = pass.Find("method");
      if (method) // the description checked the name
      {
        oit->SetMethod(vtkFXOrderIndependentPass::GetMethodFromString(method->c_str()));
      }
      oit->SetWeightFunction(static_cast<int>(NumberOf(pass, "weight", 7)));
      oit->SetNumberOfPeels(static_cast<int>(NumberOf(pass, "peels", 16)));
      oit->SetTranslucentPass(built.TranslucentGeometry);
      translucent = oit;
      built.OIT = oit;
    }
  }
  if (!translucent && built.Renderer && built.Renderer->GetUseDepthPeeling())
  {
    // the renderer's own depth peeling, kept: VTK's dual depth peeling with its settings
    auto peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
    peeling->SetTranslucentPass(built.TranslucentGeometry);
    peeling->SetMaximumNumberOfPeels(built.Renderer->GetMaximumNumberOfPeels());
    peeling->SetOcclusionRatio(built.Renderer->GetOcclusionRatio());
    translucent = peeling;
  }
  if (!translucent)
  {
    auto oit = vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
    oit->SetTranslucentPass(built.TranslucentGeometry);
    translucent = oit;
  }
  // translucent bodies (translucent-body) are measured before the technique
  // draws them; without one the pass only hands on
  auto thickness = vtkSmartPointer<vtkFXBodyThicknessPass>::New();
  thickness->SetTranslucentPass(translucent);
  steps->SetTranslucentPass(thickness);
  // Screen-space outlines around everything drawn: --pass outline, or the
  // first toon effect with outline-method=screen (its colour and width).
  vtkSmartPointer<vtkRenderPass> scene = built.Steps;
  vtkSmartPointer<vtkFXOutlinePass> outline;
  for (const NamedParameters& pass : passes)
  {
    if (pass.Name == "outline" && !outline)
    {
      built.OutlineFromPass = true;
      outline = vtkSmartPointer<vtkFXOutlinePass>::New();
      outline->SetWidth(NumberOf(pass, "width", 2));
      outline->SetColor(VectorOf(pass, "color", { 0, 0, 0 }).data());
      outline->SetOpacity(NumberOf(pass, "opacity", 1));
      outline->SetDepthThreshold(NumberOf(pass, "depth-threshold", 0.02));
      outline->SetCreaseAngle(NumberOf(pass, "crease-angle", 40));
    }
  }
  for (const NamedParameters& effect : effects)
  {
    const std::string* method = effect.Find("outline-method");
    if (effect.Name == "toon" && method && *method == "screen" && !outline)
    {
      outline = vtkSmartPointer<vtkFXOutlinePass>::New();
      outline->SetWidth(NumberOf(effect, "outline-width", 2));
      outline->SetColor(VectorOf(effect, "outline", { 0, 0, 0 }).data());
    }
  }
  if (outline)
  {
    outline->SetDelegatePass(steps);
    scene = outline;
  }
  built.Outline = outline;
  if (built.Capture)
  {
    built.Capture->SetDelegatePass(scene);
    built.Renderer->SetPass(built.Capture);
  }
  else
  {
    built.Renderer->SetPass(scene);
  }
}

//------------------------------------------------------------------------------
void PrepareActorForEffect(const NamedParameters& given, vtkFXEffect* effect, vtkActor* actor)
{
  const std::string why = effect->PrepareActor(actor);
  if (!why.empty())
  {
    throw UsageError("--effect " + given.Name + ": " + why);
  }
}

//------------------------------------------------------------------------------
// --effect sphere-shadows: every sphere impostor of the scene casts.
void ConnectSphereShadows(
  const Scene& built, const std::vector<vtkSmartPointer<vtkFXEffect>>& effects)
{
  std::vector<vtkActor*> casters;
  for (vtkActor* actor : built.Actors)
  {
    if (vtkFXSphereImpostorMapper::SafeDownCast(actor->GetMapper()))
    {
      casters.push_back(actor);
    }
  }
  for (const auto& effect : effects)
  {
    auto* shadows = vtkFXSphereShadowEffect::SafeDownCast(effect);
    if (!shadows)
    {
      continue;
    }
    if (casters.empty())
    {
      throw UsageError("--effect sphere-shadows: no sphere impostors cast shadows (give "
                       "--input FILE.pdb or --source spheres too)");
    }
    shadows->RemoveAllCasters();
    for (vtkActor* caster : casters)
    {
      shadows->AddCaster(caster);
    }
    if (built.LightRadius >= 0)
    {
      shadows->SetLightRadius(built.LightRadius);
    }
  }
}

//------------------------------------------------------------------------------
Scene BuildScene(const RenderOptions& options, std::ostream& log)
{
  CountedMessages counted(log);
  ErrorCountingOutputWindow* messages = counted.Messages;
  Scene built;
  built.Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkRenderer* renderer = built.Renderer;
  renderer->SetBackground(options.Background[0], options.Background[1], options.Background[2]);
  for (const ActorOptions& a : options.Actors)
  {
    vtkNew<vtkPolyData> mesh;
    // A reader's own complaints become the one-line usage error.
    std::ostringstream readerLog;
    messages->Log = &readerLog;
    std::string failure;
    try
    {
      if (a.Input.empty())
      {
        MakeSource(a.Source, mesh);
      }
      else
      {
        ReadMesh(a.Input, mesh);
      }
    }
    catch (const UsageError& error)
    {
      failure = error.what();
    }
    messages->Log = &log;
    if (messages->Errors > 0)
    {
      throw UsageError((a.Input.empty() ? "--source " + a.Source.Name : "--input " + a.Input) +
        ": cannot be read (" + FirstMessage(readerLog.str()) + ")");
    }
    if (!failure.empty())
    {
      throw UsageError(failure);
    }
    const bool impostors = DrawsImpostors(a);
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    if (impostors)
    {
      // every point a sphere: the radius array's (a PDB's van der Waals radii)
      auto spheres = vtkSmartPointer<vtkFXSphereImpostorMapper>::New();
      spheres->SetRadiusArrayName("radius");
      mapper = spheres;
      for (const NamedParameters& effect : a.Effects)
      {
        if (effect.Name != "sphere-shadows") // the one the impostors receive
        {
          throw UsageError("--effect " + effect.Name + ": " +
            (a.Input.empty() ? "--source spheres" : "--input " + a.Input) +
            " draws sphere impostors, which take no per-actor effects but sphere-shadows yet");
        }
      }
    }
    else
    {
      mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    }
    mapper->SetInputData(mesh);
    // --color decides; scalar colouring is for the examples (a PDB's atoms
    // keep their element colours unless --color is given)
    const bool elements = impostors && !a.Input.empty() && !a.ColorGiven &&
      mesh->GetPointData()->GetArray("rgb_colors");
    mapper->SetScalarVisibility(elements);
    if (elements)
    {
      mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectColorArray("rgb_colors");
      mapper->SetColorModeToDirectScalars();
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(a.Color[0], a.Color[1], a.Color[2]);
    property->SetOpacity(a.Opacity);
    property->SetLighting(a.Lighting);
    property->SetAmbient(a.Ambient);
    property->SetDiffuse(a.Diffuse);
    property->SetSpecular(a.Specular);
    property->SetSpecularPower(a.SpecularPower);
    property->SetBackfaceCulling(a.Culling == "back");
    property->SetFrontfaceCulling(a.Culling == "front");
    if (!a.Texture.empty())
    {
      // VTK's own texturing, through the mesh's texture coordinates (the cheap mode the
      // texture effects are measured against)
      vtkNew<vtkTexture> texture;
      texture->SetInputData(ReadImageParameter(a.Texture, "--texture").GetPointer());
      texture->InterpolateOn();
      texture->MipmapOff();
      actor->SetTexture(texture);
    }
    built.Effects.emplace_back();
    built.EffectNames.emplace_back();
    for (const NamedParameters& effect : a.Effects)
    {
      vtkSmartPointer<vtkFXEffect> made =
        FindDescription("--effect", effect.Name).Make(effect, property);
      PrepareActorForEffect(effect, made, actor);
      if (auto* spheres = vtkFXSphereImpostorMapper::SafeDownCast(mapper))
      {
        spheres->SetShadows(made); // (sphere-shadows, the only one the options allow)
      }
      else
      {
        vtkFXEffectStack::For(actor)->AddEffect(made);
      }
      built.Effects.back().push_back(made);
      built.EffectNames.back().push_back(effect.Name);
    }
    renderer->AddActor(actor);
    built.Actors.emplace_back(actor.Get());
  }

  for (const LightOptions& l : options.Lights)
  {
    vtkNew<vtkLight> light;
    light->SetColor(l.Color.data());
    light->SetIntensity(l.Intensity);
    if (l.Kind == "headlight")
    {
      light->SetLightTypeToHeadlight();
    }
    else if (l.Kind == "directional")
    {
      light->SetLightTypeToSceneLight();
      light->SetPositional(false);
      light->SetFocalPoint(0, 0, 0);
      light->SetPosition(-l.Direction[0], -l.Direction[1], -l.Direction[2]);
    }
    else
    {
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetPosition(l.Position.data());
      light->SetFocalPoint(l.FocalPoint.data());
      light->SetConeAngle(l.ConeAngle);
      light->SetExponent(l.Exponent);
      light->SetAttenuationValues(l.Attenuation[0], l.Attenuation[1], l.Attenuation[2]);
    }
    renderer->AddLight(light);
    // the light's textures: an effect on every actor, first on each (the lighting effects
    // composed after it light with the shaped light)
    std::vector<vtkSmartPointer<vtkFXEffect>> shaping;
    if (!l.Cookie.empty())
    {
      auto cookie = vtkSmartPointer<vtkFXCookieEffect>::New();
      cookie->SetLight(light);
      cookie->SetImage(ReadImageParameter(l.Cookie, "--light " + l.Kind + ":cookie"));
      cookie->SetSize(l.CookieSize);
      cookie->SetUp(l.CookieUp.data());
      shaping.emplace_back(cookie);
    }
    if (!l.AttenuationMap.empty())
    {
      auto map = vtkSmartPointer<vtkFXAttenuationMapEffect>::New();
      map->SetLight(light);
      map->SetImage(ReadImageParameter(l.AttenuationMap, "--light positional:attenuation-map"));
      map->SetRange(l.AttenuationRange);
      shaping.emplace_back(map);
    }
    for (const vtkSmartPointer<vtkFXEffect>& effect : shaping)
    {
      for (size_t i = 0; i < built.Actors.size(); ++i)
      {
        vtkActor* actor = built.Actors[i];
        if (vtkFXSphereImpostorMapper::SafeDownCast(actor->GetMapper()))
        {
          throw UsageError(std::string("--light ") + l.Kind + ":" + effect->GetEffectName() +
            ": the spheres drawn as impostors take no light textures yet");
        }
        vtkFXEffectStack::For(actor)->InsertEffect(0, effect);
        built.Effects[i].insert(built.Effects[i].begin(), effect);
        built.EffectNames[i].insert(built.EffectNames[i].begin(), effect->GetEffectName());
      }
    }
  }
  // one radius for all lights (--effect sphere-shadows)
  for (const LightOptions& l : options.Lights)
  {
    if (l.Radius >= 0 && built.LightRadius >= 0 && l.Radius != built.LightRadius)
    {
      std::ostringstream both;
      both << built.LightRadius << ", " << l.Radius;
      throw UsageError("--light radius: the lights give different radii (" + both.str() +
        "); --effect sphere-shadows takes one for all lights");
    }
    built.LightRadius = l.Radius >= 0 ? l.Radius : built.LightRadius;
  }
  for (const auto& effects : built.Effects)
  {
    ConnectSphereShadows(built, effects);
  }

  // The camera: VTK's ResetCamera looking down -Z (with the view angle and
  // projection given, as ResetCamera frames with them), then what the options set.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(options.ParallelScale > 0);
  renderer->ResetCamera();
  // VTK 9.1's ResetCamera sets the view angle to 30 degrees and frames the
  // bounds' sphere (radius / sin(15 deg) away): the angle given, framed the same
  const double reset = std::sin(vtkMath::RadiansFromDegrees(15.0));
  const double wanted = std::sin(vtkMath::RadiansFromDegrees(0.5 * options.ViewAngle));
  camera->Dolly(reset / wanted > 0 ? wanted / reset : 1.0);
  camera->SetViewAngle(options.ViewAngle);
  if (options.HasFocalPoint)
  {
    camera->SetFocalPoint(options.FocalPoint.data());
  }
  if (options.HasPosition)
  {
    const double* f = camera->GetFocalPoint();
    if (f[0] == options.CameraPosition[0] && f[1] == options.CameraPosition[1] &&
      f[2] == options.CameraPosition[2])
    {
      // VTK would move the focal point by a rounding error and draw black
      throw UsageError("--camera-position " + Text(options.CameraPosition) + " is the focal point" +
        (options.HasFocalPoint ? "" : " (the scene's centre)") +
        ": the camera needs a direction to look in");
    }
    camera->SetPosition(options.CameraPosition.data());
  }
  if (options.HasViewUp)
  {
    camera->SetViewUp(options.ViewUp.data());
  }
  // Degenerate cameras: refused, or corrected with a warning saying how.
  double position[3], focal[3], up[3], direction[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  for (int i = 0; i < 3; ++i)
  {
    direction[i] = focal[i] - position[i];
  }
  double side[3];
  vtkMath::Cross(direction, up, side);
  if (vtkMath::Norm(side) <= 1e-9 * vtkMath::Norm(direction) * vtkMath::Norm(up))
  {
    // the axis least aligned with the view direction
    const int axis = std::abs(direction[0]) <= std::abs(direction[1]) &&
        std::abs(direction[0]) <= std::abs(direction[2])
      ? 0
      : std::abs(direction[1]) <= std::abs(direction[2]) ? 1
                                                         : 2;
    double corrected[3] = { 0, 0, 0 };
    corrected[axis] = 1;
    camera->SetViewUp(corrected);
    log << "vtkfx-render: warning: --view-up is parallel to the view direction; using "
        << corrected[0] << "," << corrected[1] << "," << corrected[2] << " instead\n";
  }
  camera->OrthogonalizeViewUp();
  if (options.ParallelScale > 0)
  {
    camera->SetParallelScale(options.ParallelScale);
  }
  renderer->ResetCameraClippingRange();

  // The passes, built explicitly so that PNG and EXR come from one pipeline.
  built.Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  built.TranslucentGeometry = built.Steps->GetTranslucentPass();
  if (!options.OutputFloat.empty())
  {
    built.Capture = vtkSmartPointer<vtkFXFloatCapturePass>::New();
  }
  std::vector<NamedParameters> effects;
  for (const ActorOptions& a : options.Actors)
  {
    effects.insert(effects.end(), a.Effects.begin(), a.Effects.end());
  }
  InstallPasses(built, options.Passes, effects);
  return built;
}

//------------------------------------------------------------------------------
int RenderScene(const RenderOptions& options, std::ostream& log, vtkRenderWindow* window)
{
  // nothing is rendered, nothing written, until every output can be written
  CheckOutputPath(options.Output, "--output");
  CheckOutputPath(options.OutputFloat, "--output-float");
  CheckOutputPath(options.Report, "--report");
  Scene scene = BuildScene(options, log);
  CountedMessages counted(log);
  ErrorCountingOutputWindow* messages = counted.Messages;
  vtkRenderer* renderer = scene.Renderer;
  vtkFXFloatCapturePass* capture = scene.Capture;
  window->AddRenderer(renderer);
  window->SetSize(options.Width, options.Height);
  if (options.Tolerance >= 0.0)
  {
    vtkFXFrameReport::For(renderer)->SetTolerance(options.Tolerance);
  }
  if (options.Interactive)
  {
    RunInteractive(scene, window, log);
  }
  window->Render();
  if (messages->Errors > 0)
  {
    log << "vtkfx-render: rendering failed with " << messages->Errors << " VTK error(s), above\n";
    return 1;
  }

  // the window's own size: an interactive window may have been resized
  const int w = window->GetSize()[0], h = window->GetSize()[1];
  std::vector<std::pair<std::string, std::string>> written; // temporary, final
  try
  {
    if (!options.Output.empty())
    {
      vtkNew<vtkUnsignedCharArray> pixels;
      // RGB, as VTK's vtkWindowToImageFilter writes by default: the picture as
      // seen on screen, whatever the background alpha (the EXR keeps alpha).
      window->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
      written.emplace_back(
        WriteTemporary(options.Output, w, h, 3, OIIO::TypeDesc::UINT8, pixels->GetPointer(0)),
        options.Output);
    }
    if (!options.OutputFloat.empty())
    {
      if (capture->GetCaptureWidth() != w || capture->GetCaptureHeight() != h)
      {
        log << "vtkfx-render: the float capture is " << capture->GetCaptureWidth() << "x"
            << capture->GetCaptureHeight() << ", not " << w << "x" << h << "\n";
        throw WriteError("no float picture of the window's size");
      }
      written.emplace_back(WriteTemporary(options.OutputFloat, w, h, 4, OIIO::TypeDesc::FLOAT,
                             capture->GetRGBA().data()),
        options.OutputFloat);
    }
    if (!options.Report.empty())
    {
      vtkFXFrameReport* report = vtkFXFrameReport::For(renderer);
      written.emplace_back(WriteTextTemporary(options.Report, report->ToJSON()), options.Report);
    }
  }
  catch (const WriteError& error)
  {
    for (const auto& file : written)
    {
      vtksys::SystemTools::RemoveFile(file.first);
    }
    log << "vtkfx-render: " << error.what() << "\n";
    window->Finalize();
    return 1;
  }
  for (const auto& file : written)
  {
    if (std::rename(file.first.c_str(), file.second.c_str()) != 0)
    {
      log << "vtkfx-render: cannot write " << file.second << ": " << std::strerror(errno) << "\n";
      vtksys::SystemTools::RemoveFile(file.first);
      window->Finalize();
      return 1;
    }
  }
  window->Finalize(); // releases the passes' GL resources while the context exists
  return messages->Errors > 0 ? 1 : 0;
}
}
