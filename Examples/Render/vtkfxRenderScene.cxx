#include "vtkfxRenderScene.h"

#include "vtkFXEffectStack.h"          // --effect
#include "vtkFXFloatCapturePass.h"      // --output-float
#include "vtkFXSilhouetteEffect.h"      // --effect silhouette
#include "vtkFXCutawayEffect.h"          // --effect cutaway
#include "vtkFXOutlinePass.h"            // --pass outline, toon:outline-method=screen
#include "vtkFXToonEffect.h"             // --effect toon
#include "vtkFXTwoSidedLightingEffect.h" // --effect two-sided
#include "vtkFXOrderIndependentPass.h"  // --pass oit

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkDataSetSurfaceFilter.h>       // .vtu/.vtk datasets to polydata
#include <vtkDualDepthPeelingPass.h>       // --pass depth-peeling
#include <vtkGenericDataObjectReader.h>    // .vtk
#include <vtkLight.h>
#include <vtkLogger.h> // VTK's own stderr logging, replaced by the counting window
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOrderIndependentTranslucentPass.h> // VTK's default translucency
#include <vtkOutputWindow.h>               // counting VTK's errors
#include <vtkPLYReader.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricKlein.h>
#include <vtkParametricMobius.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtksys/SystemTools.hxx> // file checks

#include <OpenImageIO/imageio.h> // PNG and EXR output

#include <fstream>
#include <sstream>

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

double Number(const NamedParameters& p, const char* key, double fallback)
{
  const std::string* v = p.Find(key);
  return v ? ParseNumber(*v, key, -1e300, 1e300) : fallback;
}

std::array<double, 3> Vector(const NamedParameters& p, const char* key, std::array<double, 3> fb)
{
  const std::string* v = p.Find(key);
  return v ? ParseVector3(*v, key) : fb;
}

void CheckNotEmpty(vtkPolyData* mesh, const std::string& what)
{
  if (mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
  {
    throw UsageError(what + " is an empty mesh (no points or no cells)");
  }
}

void WriteImage(const std::string& path, int width, int height, int channels,
  OIIO::TypeDesc type, const void* bottomUpPixels)
{
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    throw UsageError("cannot write " + path + ": unknown image type (use .png or .exr)");
  }
  OIIO::ImageSpec spec(width, height, channels, type);
  if (!out->open(path, spec))
  {
    throw UsageError("cannot write " + path + ": " + out->geterror());
  }
  const size_t rowBytes = static_cast<size_t>(width) * channels * type.size();
  // GL rows run bottom to top; images top to bottom: start at the last row
  // and step backwards.
  const char* lastRow = static_cast<const char*>(bottomUpPixels) + rowBytes * (height - 1);
  out->write_image(type, lastRow, OIIO::AutoStride, -static_cast<OIIO::stride_t>(rowBytes));
  out->close();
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
  const std::string ext = vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(path));
  vtkSmartPointer<vtkAlgorithm> reader;
  bool needsSurface = false;
  if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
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
    throw UsageError(
      "--input " + path + ": unknown file type '" + ext + "' (valid: .vtp .vtu .vtk .stl .ply .obj)");
  }
  vtkSmartPointer<vtkAlgorithm> last = reader;
  if (needsSurface)
  {
    auto surface = vtkSmartPointer<vtkDataSetSurfaceFilter>::New();
    surface->SetInputConnection(reader->GetOutputPort());
    last = surface;
  }
  last->Update();
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
  if (!mesh)
  {
    throw UsageError("--input " + path + ": not a polygonal or unstructured dataset");
  }
  output->ShallowCopy(mesh);
  CheckNotEmpty(output, "--input " + path);
}

//------------------------------------------------------------------------------
void MakeSource(const NamedParameters& p, vtkPolyData* output)
{
  vtkSmartPointer<vtkAlgorithm> source;
  const int resolution = static_cast<int>(Number(p, "resolution", -1));
  if (p.Name == "sphere")
  {
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetRadius(Number(p, "radius", 0.5));
    s->SetThetaResolution(resolution > 0 ? resolution : 32);
    s->SetPhiResolution(resolution > 0 ? resolution : 32);
    const auto c = Vector(p, "center", { 0, 0, 0 });
    s->SetCenter(c.data());
    source = s;
  }
  else if (p.Name == "plane")
  {
    auto s = vtkSmartPointer<vtkPlaneSource>::New();
    const double h = 0.5 * Number(p, "size", 1.0);
    const auto c = Vector(p, "center", { 0, 0, 0 });
    s->SetOrigin(c[0] - h, c[1] - h, c[2]);
    s->SetPoint1(c[0] + h, c[1] - h, c[2]);
    s->SetPoint2(c[0] - h, c[1] + h, c[2]);
    s->SetResolution(resolution > 0 ? resolution : 1, resolution > 0 ? resolution : 1);
    source = s;
  }
  else if (p.Name == "cube")
  {
    auto s = vtkSmartPointer<vtkCubeSource>::New();
    const auto size = Vector(p, "size", { 1, 1, 1 });
    s->SetXLength(size[0]);
    s->SetYLength(size[1]);
    s->SetZLength(size[2]);
    const auto c = Vector(p, "center", { 0, 0, 0 });
    s->SetCenter(c.data());
    source = s;
  }
  else
  {
    vtkSmartPointer<vtkParametricFunction> function;
    if (p.Name == "torus")
    {
      auto f = vtkSmartPointer<vtkParametricTorus>::New();
      f->SetRingRadius(Number(p, "ring-radius", 1.0));
      f->SetCrossSectionRadius(Number(p, "cross-section-radius", 0.5));
      function = f;
    }
    else if (p.Name == "mobius")
    {
      auto f = vtkSmartPointer<vtkParametricMobius>::New();
      f->SetRadius(Number(p, "radius", 1.0));
      const double halfWidth = 0.5 * Number(p, "width", 0.6);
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
  std::ostringstream out;
  out << "Effects (--effect NAME[:k=v,...], repeatable; applied in the order given):\n";
  for (const EffectSpec& spec : EffectSpecs())
  {
    out << "  " << spec.Name << "    " << spec.Description << "\n";
    for (const EffectParameter& p : spec.Parameters)
    {
      out << "    " << p.Key << "=";
      if (p.Choices.empty())
      {
        out << "X in [" << p.Min << ", " << p.Max << "]";
      }
      else
      {
        for (size_t i = 0; i < p.Choices.size(); ++i)
        {
          out << (i ? "|" : "") << p.Choices[i];
        }
      }
      out << " (default " << p.Default << "): " << p.Help << "\n";
    }
  }
  out << "Passes (--pass NAME[:k=v,...]):\n"
         "  depth-peeling    VTK's dual depth peeling for the translucent step\n"
         "    peels=N        maximum number of peels, 1..1000 (default 4)\n"
         "    occlusion=R    stop when fewer than R of the pixels change, 0..1 (default 0)\n"
         "  oit              vtkfx's order-independent translucency\n"
         "    method=additive|multiplicative|book|weighted|peeling|exact (default weighted)\n"
         "    weight=0|7|8|9|10  weighted: McGuire-Bavoil equation, 0 for w = 1 (default 7)\n"
         "    peels=N        peeling: maximum number of peels, 1..10000 (default 16)\n"
         "  outline          screen-space outlines from the depth buffer (vtkFXOutlinePass)\n"
         "    width=PIXELS   0..256 (default 2)   color=R,G,B (0,0,0)   opacity=A (1)\n"
         "    depth-threshold=T  relative depth jump that is an edge (default 0.02)\n"
         "    crease-angle=DEG   normal change that is a crease, 180: none (default 40)\n"
         "  (without --pass, translucent geometry goes through VTK's default\n"
         "   vtkOrderIndependentTranslucentPass)\n";
  return out.str();
}

namespace
{
// The vtkfx effect an --effect option describes (validated by the parser).
vtkSmartPointer<vtkFXEffect> MakeEffect(const NamedParameters& p, vtkProperty* front)
{
  if (p.Name == "silhouette")
  {
    auto silhouette = vtkSmartPointer<vtkFXSilhouetteEffect>::New();
    silhouette->SetExponent(Number(p, "exponent", 1.0));
    const std::string* mode = p.Find("mode");
    silhouette->SetMode(mode && *mode == "vertex" ? vtkFXSilhouetteEffect::Vertex
                                                  : vtkFXSilhouetteEffect::Fragment);
    return silhouette;
  }
  if (p.Name == "two-sided")
  {
    auto twoSided = vtkSmartPointer<vtkFXTwoSidedLightingEffect>::New();
    const std::string* mode = p.Find("mode");
    twoSided->SetMode(mode && *mode == "vertex" ? vtkFXTwoSidedLightingEffect::Vertex
                                                : vtkFXTwoSidedLightingEffect::Pixel);
    if (const std::string* coloring = p.Find("back-coloring"))
    {
      twoSided->SetBackColoring(*coloring == "material" ? vtkFXTwoSidedLightingEffect::MaterialColors
          : *coloring == "tinted" ? vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial
                                  : vtkFXTwoSidedLightingEffect::ScalarColors);
    }
    if (p.Has("back-diffuse") || p.Has("back-specular") || p.Has("back-shininess") ||
      p.Has("back-ambient"))
    {
      // the back starts as a copy of the front and takes what is given
      auto back = vtkSmartPointer<vtkProperty>::New();
      back->DeepCopy(front);
      if (p.Has("back-diffuse"))
      {
        back->SetDiffuseColor(Vector(p, "back-diffuse", { 1, 1, 1 }).data());
        back->SetAmbientColor(back->GetDiffuseColor());
      }
      if (p.Has("back-specular"))
      {
        back->SetSpecularColor(Vector(p, "back-specular", { 1, 1, 1 }).data());
      }
      back->SetSpecularPower(Number(p, "back-shininess", front->GetSpecularPower()));
      back->SetAmbient(Number(p, "back-ambient", front->GetAmbient()));
      twoSided->SetBackProperty(back);
    }
    return twoSided;
  }
  if (p.Name == "toon")
  {
    auto toon = vtkSmartPointer<vtkFXToonEffect>::New();
    toon->SetDiffuseThreshold(Number(p, "threshold", 0.1));
    toon->SetNumberOfBands(static_cast<int>(Number(p, "bands", 2)));
    if (p.Has("lit"))
    {
      toon->SetLitColor(Vector(p, "lit", { 1, 1, 1 }).data());
    }
    toon->SetUnlitColor(Vector(p, "unlit", { 0.5, 0.5, 0.5 }).data());
    if (const std::string* ramp = p.Find("ramp"))
    {
      const std::vector<double> c = ParseNumbers(*ramp, "ramp", -3, 0.0, 1.0);
      for (size_t i = 0; i + 2 < c.size(); i += 3)
      {
        toon->AddRampColor(c[i], c[i + 1], c[i + 2]);
      }
    }
    toon->SetOutlineColor(Vector(p, "outline", { 0, 0, 0 }).data());
    toon->SetLitOutlineThickness(Number(p, "lit-thickness", 0.1));
    toon->SetUnlitOutlineThickness(Number(p, "unlit-thickness", 0.4));
    if (const std::string* specular = p.Find("specular"))
    {
      toon->SetSpecularColor(ParseNumbers(*specular, "specular", 4, 0.0, 1.0).data());
    }
    toon->SetShininess(Number(p, "shininess", 10));
    const std::string* method = p.Find("outline-method");
    // "screen": the outline pass on the renderer draws them (RenderScene installs it)
    toon->SetOutlineMethod(!method || *method == "normal" ? vtkFXToonEffect::NormalOutline
        : *method == "hull"                               ? vtkFXToonEffect::HullOutline
                                                          : vtkFXToonEffect::NoOutline);
    toon->SetOutlineWidth(Number(p, "outline-width", 2));
    const std::string* units = p.Find("outline-units");
    toon->SetOutlineWidthInWorldUnits(units && *units == "world");
    return toon;
  }
  if (p.Name == "cutaway")
  {
    auto cutaway = vtkSmartPointer<vtkFXCutawayEffect>::New();
    const std::string* space = p.Find("space");
    const int where = space && *space == "world" ? vtkFXCutawayEffect::WorldSpace
                                                : vtkFXCutawayEffect::ObjectSpace;
    auto numbers = [&](const char* key, int group) {
      const std::string* v = p.Find(key);
      return v ? ParseNumbers(*v, key, -group, -1e30, 1e30) : std::vector<double>();
    };
    const std::vector<double> planes = numbers("plane", 4), spheres = numbers("sphere", 4),
                              boxes = numbers("box", 6);
    for (size_t i = 0; i + 3 < planes.size(); i += 4)
    {
      if (planes[i] == 0 && planes[i + 1] == 0 && planes[i + 2] == 0)
      {
        throw UsageError("--effect cutaway:plane: the normal must not be 0,0,0");
      }
      cutaway->AddPlane(planes[i], planes[i + 1], planes[i + 2], planes[i + 3], where);
    }
    for (size_t i = 0; i + 3 < spheres.size(); i += 4)
    {
      if (spheres[i + 3] < 0)
      {
        throw UsageError("--effect cutaway:sphere: the radius must be 0 or more");
      }
      cutaway->AddSphere(spheres[i], spheres[i + 1], spheres[i + 2], spheres[i + 3], where);
    }
    for (size_t i = 0; i + 5 < boxes.size(); i += 6)
    {
      if (boxes[i] > boxes[i + 1] || boxes[i + 2] > boxes[i + 3] || boxes[i + 4] > boxes[i + 5])
      {
        throw UsageError("--effect cutaway:box: each minimum must not exceed its maximum");
      }
      cutaway->AddBox(boxes[i], boxes[i + 1], boxes[i + 2], boxes[i + 3], boxes[i + 4],
        boxes[i + 5], where);
    }
    const std::string* combine = p.Find("combine");
    cutaway->SetCombination(combine && *combine == "intersection"
        ? vtkFXCutawayEffect::Intersection
        : vtkFXCutawayEffect::Union);
    cutaway->SetInvert(Number(p, "invert", 0) >= 0.5);
    if (p.Has("back-color"))
    {
      auto back = vtkSmartPointer<vtkProperty>::New();
      back->DeepCopy(front);
      back->SetColor(Vector(p, "back-color", { 1, 1, 1 }).data());
      cutaway->SetBackProperty(back);
    }
    if (const std::string* coloring = p.Find("back-coloring"))
    {
      cutaway->SetBackColoring(*coloring == "scalars" ? vtkFXTwoSidedLightingEffect::ScalarColors
          : *coloring == "tinted" ? vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial
                                  : vtkFXTwoSidedLightingEffect::MaterialColors);
    }
    if (p.Has("cap"))
    {
      cutaway->CappingOn();
      cutaway->SetCapColor(Vector(p, "cap", { 1, 1, 1 }).data());
    }
    cutaway->SetCapHatching(Number(p, "hatch", 0));
    const std::string* culling = p.Find("culling");
    cutaway->SetCulling(!culling || *culling == "none" ? vtkFXCutawayEffect::NoCulling
        : *culling == "back"                           ? vtkFXCutawayEffect::BackCulling
                                                       : vtkFXCutawayEffect::FrontCulling);
    return cutaway;
  }
  throw UsageError("--effect: unknown effect '" + p.Name + "'");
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
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff(); // --color decides; scalar colouring is for the examples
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
    built.Effects.emplace_back();
    built.EffectNames.emplace_back();
    for (const NamedParameters& effect : a.Effects)
    {
      vtkSmartPointer<vtkFXEffect> made = MakeEffect(effect, property);
      vtkFXEffectStack::For(actor)->AddEffect(made);
      built.Effects.back().push_back(made);
      built.EffectNames.back().push_back(effect.Name);
    }
    renderer->AddActor(actor);
    built.Actors.push_back(actor.Get());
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
  }

  // The camera: VTK's ResetCamera looking down -Z (with the view angle and
  // projection given, as ResetCamera frames with them), then what the options set.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(options.ViewAngle);
  camera->SetParallelProjection(options.ParallelScale > 0);
  renderer->ResetCamera();
  if (options.HasFocalPoint)
  {
    camera->SetFocalPoint(options.FocalPoint.data());
  }
  if (options.HasPosition)
  {
    camera->SetPosition(options.CameraPosition.data());
  }
  if (options.HasViewUp)
  {
    camera->SetViewUp(options.ViewUp.data());
  }
  camera->OrthogonalizeViewUp();
  if (options.ParallelScale > 0)
  {
    camera->SetParallelScale(options.ParallelScale);
  }
  renderer->ResetCameraClippingRange();

  // The passes, built explicitly so that PNG and EXR come from one pipeline.
  built.Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  vtkRenderStepsPass* steps = built.Steps;
  vtkSmartPointer<vtkRenderPass> translucent;
  for (const NamedParameters& pass : options.Passes)
  {
    if (pass.Name == "depth-peeling")
    {
      auto peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
      peeling->SetTranslucentPass(steps->GetTranslucentPass());
      peeling->SetMaximumNumberOfPeels(static_cast<int>(Number(pass, "peels", 4)));
      peeling->SetOcclusionRatio(Number(pass, "occlusion", 0.0));
      translucent = peeling;
    }
  }
  for (const NamedParameters& pass : options.Passes)
  {
    if (pass.Name == "oit")
    {
      auto oit = vtkSmartPointer<vtkFXOrderIndependentPass>::New();
      const std::string* method = pass.Find("method");
      for (int m = vtkFXOrderIndependentPass::Additive; m <= vtkFXOrderIndependentPass::Exact; ++m)
      {
        if (method && *method == vtkFXOrderIndependentPass::GetMethodAsString(m))
        {
          oit->SetMethod(m);
        }
      }
      oit->SetWeightFunction(static_cast<int>(Number(pass, "weight", 7)));
      oit->SetNumberOfPeels(static_cast<int>(Number(pass, "peels", 16)));
      oit->SetTranslucentPass(steps->GetTranslucentPass());
      translucent = oit;
      built.OIT = oit;
    }
  }
  if (!translucent)
  {
    auto oit = vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    translucent = oit;
  }
  steps->SetTranslucentPass(translucent);
  // Screen-space outlines around everything drawn: --pass outline, or the
  // first toon effect with outline-method=screen (its colour and width).
  vtkSmartPointer<vtkRenderPass> scene = steps;
  vtkSmartPointer<vtkFXOutlinePass> outline;
  for (const NamedParameters& pass : options.Passes)
  {
    if (pass.Name == "outline" && !outline)
    {
      built.OutlineFromPass = true;
      outline = vtkSmartPointer<vtkFXOutlinePass>::New();
      outline->SetWidth(Number(pass, "width", 2));
      outline->SetColor(Vector(pass, "color", { 0, 0, 0 }).data());
      outline->SetOpacity(Number(pass, "opacity", 1));
      outline->SetDepthThreshold(Number(pass, "depth-threshold", 0.02));
      outline->SetCreaseAngle(Number(pass, "crease-angle", 40));
    }
  }
  for (const ActorOptions& a : options.Actors)
  {
    for (const NamedParameters& effect : a.Effects)
    {
      const std::string* method = effect.Find("outline-method");
      if (effect.Name == "toon" && method && *method == "screen" && !outline)
      {
        outline = vtkSmartPointer<vtkFXOutlinePass>::New();
        outline->SetWidth(Number(effect, "outline-width", 2));
        outline->SetColor(Vector(effect, "outline", { 0, 0, 0 }).data());
      }
    }
  }
  if (outline)
  {
    outline->SetDelegatePass(steps);
    scene = outline;
  }
  built.Translucent = translucent;
  built.Outline = outline;
  if (!options.OutputFloat.empty())
  {
    built.Capture = vtkSmartPointer<vtkFXFloatCapturePass>::New();
    built.Capture->SetDelegatePass(scene);
    renderer->SetPass(built.Capture);
  }
  else
  {
    renderer->SetPass(scene);
  }
  return built;
}

//------------------------------------------------------------------------------
int RenderScene(const RenderOptions& options, std::ostream& log, vtkRenderWindow* window)
{
  Scene scene = BuildScene(options, log);
  CountedMessages counted(log);
  ErrorCountingOutputWindow* messages = counted.Messages;
  vtkRenderer* renderer = scene.Renderer;
  vtkFXFloatCapturePass* capture = scene.Capture;
  window->AddRenderer(renderer);
  window->SetSize(options.Width, options.Height);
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
  if (!options.Output.empty())
  {
    vtkNew<vtkUnsignedCharArray> pixels;
    // RGB, as VTK's vtkWindowToImageFilter writes by default: the picture as
    // seen on screen, whatever the background alpha (the EXR keeps alpha).
    window->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
    WriteImage(options.Output, w, h, 3, OIIO::TypeDesc::UINT8, pixels->GetPointer(0));
  }
  if (!options.OutputFloat.empty())
  {
    if (capture->GetCaptureWidth() != w || capture->GetCaptureHeight() != h)
    {
      log << "vtkfx-render: the float capture is " << capture->GetCaptureWidth() << "x"
          << capture->GetCaptureHeight() << ", not " << w << "x" << h << "\n";
      return 1;
    }
    WriteImage(options.OutputFloat, w, h, 4, OIIO::TypeDesc::FLOAT, capture->GetRGBA().data());
  }
  window->Finalize(); // releases the passes' GL resources while the context exists
  return messages->Errors > 0 ? 1 : 0;
}
}
