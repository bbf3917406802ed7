// vtkfx-render's command layer: NAME:k=v parsing and validation messages.
#include "vtkfxRenderOptions.h"

#include "vtkfxDescriptions.h" // the effects' names
#include "vtkfxReferenceModel.h"

#include <vtkCamera.h>

#include <gtest/gtest.h>

using vtkfx::NamedParameters;
using vtkfx::ParseRenderOptions;
using vtkfx::UsageError;

namespace
{
std::string ErrorOf(const std::vector<std::string>& args)
{
  try
  {
    ParseRenderOptions(args);
  }
  catch (const UsageError& error)
  {
    return error.what();
  }
  return "(no error)";
}
}

TEST(RenderOptions, CommaListsContinueThePreviousValue)
{
  const NamedParameters p =
    NamedParameters::Parse("cutaway:plane=0,1,0,0,back-color=1,0,0,invert=1", "--effect");
  EXPECT_EQ(p.Name, "cutaway");
  ASSERT_EQ(p.Parameters.size(), 3u);
  EXPECT_EQ(p.Parameters[0], std::make_pair(std::string("plane"), std::string("0,1,0,0")));
  EXPECT_EQ(p.Parameters[1], std::make_pair(std::string("back-color"), std::string("1,0,0")));
  EXPECT_EQ(p.Parameters[2], std::make_pair(std::string("invert"), std::string("1")));
  EXPECT_EQ(NamedParameters::Parse("sphere", "--source").Parameters.size(), 0u);
}

TEST(RenderOptions, MalformedParametersAreRejected)
{
  EXPECT_THROW(NamedParameters::Parse(":a=1", "--source"), UsageError);
  EXPECT_THROW(NamedParameters::Parse("sphere:1,2", "--source"), UsageError);
  EXPECT_THROW(NamedParameters::Parse("sphere:radius=1,radius=2", "--source"), UsageError);
  EXPECT_THROW(NamedParameters::Parse("sphere:=3", "--source"), UsageError);
}

TEST(RenderOptions, ActorOptionsApplyToTheLastActor)
{
  const auto options = ParseRenderOptions({ "--source", "sphere:radius=2,center=1,2,3", "--color",
    "1,0,0", "--source", "cube", "--opacity", "0.25", "--culling", "back", "--output", "x.png" });
  ASSERT_EQ(options.Actors.size(), 2u);
  EXPECT_EQ(options.Actors[0].Color, (std::array<double, 3>{ 1, 0, 0 }));
  EXPECT_EQ(options.Actors[0].Opacity, 1.0);
  EXPECT_EQ(options.Actors[1].Opacity, 0.25);
  EXPECT_EQ(options.Actors[1].Culling, "back");
  EXPECT_EQ(*options.Actors[0].Source.Find("center"), "1,2,3");
}

TEST(RenderOptions, SceneOptions)
{
  const auto options = ParseRenderOptions(
    { "--source", "torus", "--size", "320,200", "--background", "0.1,0.2,0.3", "--camera-position",
      "0,0,5", "--focal-point", "0,0,0", "--view-up", "0,1,0", "--view-angle", "45",
      "--parallel-scale", "2", "--light", "directional:dir=0,0,-1,color=1,0.9,0.8,intensity=0.5",
      "--light", "positional:pos=1,2,3,cone-angle=30", "--pass", "depth-peeling:peels=8",
      "--output-float", "x.exr", "--tolerance", "0.02", "--report", "r.JSON" });
  EXPECT_EQ(options.Tolerance, 0.02);
  EXPECT_EQ(options.Report, "r.JSON");
  EXPECT_EQ(ParseRenderOptions({ "--source", "torus", "--output", "x.png" }).Tolerance, -1.0)
    << "not given: the default budget";
  EXPECT_EQ(options.Width, 320);
  EXPECT_EQ(options.Height, 200);
  EXPECT_TRUE(options.HasPosition);
  EXPECT_EQ(options.ViewAngle, 45.0);
  EXPECT_EQ(options.ParallelScale, 2.0);
  ASSERT_EQ(options.Lights.size(), 2u);
  EXPECT_EQ(options.Lights[0].Kind, "directional");
  EXPECT_EQ(options.Lights[0].Color, (std::array<double, 3>{ 1, 0.9, 0.8 }));
  EXPECT_EQ(options.Lights[0].Intensity, 0.5);
  EXPECT_EQ(options.Lights[1].ConeAngle, 30.0);
  ASSERT_EQ(options.Passes.size(), 1u);
  EXPECT_EQ(*options.Passes[0].Find("peels"), "8");
}

TEST(RenderOptions, BadInputNamesTheProblem)
{
  EXPECT_EQ(ErrorOf({ "--bogus" }), "unknown option '--bogus' (see --help)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--tolerance", "-0.5", "--output", "x.png" }),
    "--tolerance: '-0.5' is not a colour difference in [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--tolerance", "0.1x", "--output", "x.png" }),
    "--tolerance: '0.1x' is not a colour difference in [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--tolerance" }), "--tolerance needs a value");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--report", "r.jsn", "--output", "x.png" }),
    "--report r.jsn: the report is JSON (give FILE.json)");
  EXPECT_EQ(ErrorOf({ "--source", "sphre", "--output", "x.png" }),
    "--source: unknown source 'sphre' (valid: cube, klein, mobius, plane, sphere, spheres, "
    "textured-sphere, torus)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere:radius=-1", "--output", "x.png" }),
    "--source sphere:radius: -1 is out of range [1e-15, 1e+15]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere:radus=1", "--output", "x.png" }),
    "--source sphere: unknown parameter 'radus' (valid: radius, resolution, center)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--opacity", "1.5", "--output", "x.png" }),
    "--opacity: 1.5 is out of range [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--opacity", "nan", "--output", "x.png" }),
    "--opacity: 'nan' is not a number");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--lighting", "maybe" }),
    "--lighting: 'maybe' (valid: on, off)");
  EXPECT_EQ(ErrorOf({ "--color", "1,0,0" }),
    "--color applies to an actor: give --input or --source before it");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--size", "0,10", "--output", "x.png" }),
    "--size width: 0 is out of range [1, 16384]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--color", "1,0" }),
    "--color: expected three numbers X,Y,Z, got '1,0'");
  {
    // every effect's name in the descriptions' order (vtkfxDescriptions.cxx): a new effect
    // joins the message without an edit here
    const std::string unknown = ErrorOf({ "--source", "sphere", "--effect", "glow" });
    EXPECT_EQ(unknown.rfind("--effect: unknown effect 'glow' (valid: silhouette, two-sided, "
                            "toon, cutaway, skylight, fresnel, translucent-surface, ",
                0),
      0U)
      << unknown;
    std::string names;
    for (const vtkfx::Description& effect : vtkfx::EffectDescriptions())
    {
      names += (names.empty() ? "" : ", ") + effect.Name;
    }
    EXPECT_EQ(unknown, "--effect: unknown effect 'glow' (valid: " + names + ")");
  }
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:plane=0,1,0" }),
    "--effect cutaway:plane: expected groups of 4 numbers separated by commas, got '0,1,0'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:box=0,1,0,1,0" }),
    "--effect cutaway:box: expected groups of 6 numbers separated by commas, got '0,1,0,1,0'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:space=local" }),
    "--effect cutaway:space: 'local' (valid: object, world)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:combine=xor" }),
    "--effect cutaway:combine: 'xor' (valid: union, intersection)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:cap=1,0" }),
    "--effect cutaway:cap: expected three numbers X,Y,Z, got '1,0'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:invert=2" }),
    "--effect cutaway:invert: '2' (valid: 0, 1)");
  // a flag is 0 or 1, not a number rounded to one
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:invert=0.3" }),
    "--effect cutaway:invert: '0.3' (valid: 0, 1)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:bands=2.7" }),
    "--effect toon:bands: '2.7' is not an integer");
  // growing costs are capped where they stop being interactive (--list-effects says so)
  std::string ramp = "toon:ramp=0.5,0.5,0.5", planes = "cutaway:plane=0,1,0,0";
  for (int i = 1; i < 65; ++i)
  {
    ramp += ",0.5,0.5,0.5";
    planes += i < 17 ? ",0,1,0,0" : "";
  }
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", ramp }),
    "--effect toon:ramp: 65 given, at most 64");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", planes }),
    "--effect cutaway:plane: 17 given, at most 16");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--pass", "oit:weight=3" }),
    "--pass oit:weight: '3' (valid: 0, 7, 8, 9, 10)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "cutaway:culling=both" }),
    "--effect cutaway:culling: 'both' (valid: none, back, front)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:specular=1,1,1" }),
    "--effect toon:specular: expected four numbers R,G,B,A, got '1,1,1'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:ramp=1,0,0,1" }),
    "--effect toon:ramp: expected groups of 3 numbers separated by commas, got '1,0,0,1'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:ramp=1,0,0,0,2,0" }),
    "--effect toon:ramp: 2 is out of range [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:outline-method=edges" }),
    "--effect toon:outline-method: 'edges' (valid: normal, hull, screen, none)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:bands=1" }),
    "--effect toon:bands: 1 is out of range [2, 64]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:threshold=1.5" }),
    "--effect toon:threshold: 1.5 is out of range [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "toon:outline-units=mm" }),
    "--effect toon:outline-units: 'mm' (valid: pixels, world)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--pass", "outline:width=300" }),
    "--pass outline:width: 300 is out of range [0, 256]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--pass", "outline:thickness=2" }),
    "--pass outline: unknown parameter 'thickness' (valid: width, color, opacity, "
    "depth-threshold, crease-angle)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--pass", "glow" }),
    "--pass: unknown pass 'glow' (valid: depth-peeling, oit, outline, planar-shadow, projector)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:back-diffuse=1,0" }),
    "--effect two-sided:back-diffuse: expected three numbers X,Y,Z, got '1,0'");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:back-diffuse=1,0,2" }),
    "--effect two-sided:back-diffuse: 2 is out of range [0, 1]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:mode=fragment" }),
    "--effect two-sided:mode: 'fragment' (valid: pixel, vertex, auto)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:back-coloring=none" }),
    "--effect two-sided:back-coloring: 'none' (valid: scalars, material, tinted)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:back-shininess=-1" }),
    "--effect two-sided:back-shininess: -1 is out of range [0, 128]");
  // vtkProperty keeps a specular power of at most 128: more was taken and
  // silently drawn as 128 until EffectDescriptions found it
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "two-sided:back-shininess=500" }),
    "--effect two-sided:back-shininess: 500 is out of range [0, 128]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "silhouette:mode=pixel" }),
    "--effect silhouette:mode: 'pixel' (valid: fragment, vertex, auto)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "silhouette:exponent=-1" }),
    "--effect silhouette:exponent: -1 is out of range [0, 10000]");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--effect", "silhouette:power=2" }),
    "--effect silhouette: unknown parameter 'power' (valid: exponent, mode, cosine-tolerance)");
  EXPECT_EQ(ErrorOf({ "--source", "sphere", "--pass", "depth-peeling:layers=3" }),
    "--pass depth-peeling: unknown parameter 'layers' (valid: peels, occlusion)");
  EXPECT_EQ(ErrorOf({ "--light", "spot:pos=1,2,3" }),
    "--light: unknown light 'spot' (valid: headlight, directional, positional)");
  EXPECT_EQ(
    ErrorOf({ "--light", "directional:dir=0,0,0" }), "--light directional:dir must not be 0,0,0");
  EXPECT_EQ(ErrorOf({ "--source", "sphere" }),
    "no output: give --output FILE.png and/or --output-float FILE.exr");
  EXPECT_EQ(ErrorOf({ "--output", "x.png" }),
    "nothing to render: give at least one --input FILE or --source NAME");
  EXPECT_EQ(
    ErrorOf({ "--source", "sphere", "--specular-power" }), "--specular-power needs a value");
}

// ---- vtkfx::ReadMesh: every input format vtkfx-render accepts ------------
#include "vtkfxRenderScene.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

TEST(ReadMesh, EveryInputFormatGivesTheSameTriangles)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  sphere->Update();
  vtkPolyData* mesh = sphere->GetOutput();
  const std::string dir = VTKFX_TEST_OUTPUT_DIR;
  auto write = [&](auto&& writer, const std::string& name, vtkDataObject* data) {
    std::string path = dir + "/readmesh." + name;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    EXPECT_EQ(writer->Write(), 1) << path;
    return path;
  };
  vtkNew<vtkAppendFilter> toGrid;
  toGrid->AddInputData(mesh);
  toGrid->Update();
  std::vector<std::string> paths;
  paths.push_back(write(vtkNew<vtkXMLPolyDataWriter>(), "vtp", mesh));
  paths.push_back(write(vtkNew<vtkXMLUnstructuredGridWriter>(), "vtu", toGrid->GetOutput()));
  paths.push_back(write(vtkNew<vtkPolyDataWriter>(), "vtk", mesh));
  paths.push_back(write(vtkNew<vtkSTLWriter>(), "stl", mesh));
  paths.push_back(write(vtkNew<vtkPLYWriter>(), "ply", mesh));
  paths.push_back(write(vtkNew<vtkOBJWriter>(), "obj", mesh));
  for (const std::string& path : paths)
  {
    vtkNew<vtkPolyData> read;
    vtkfx::ReadMesh(path, read);
    EXPECT_EQ(read->GetNumberOfCells(), mesh->GetNumberOfCells()) << path;
    double a[6], b[6];
    read->GetBounds(a);
    mesh->GetBounds(b);
    for (int i = 0; i < 6; ++i)
    {
      EXPECT_NEAR(a[i], b[i], 1e-6) << path;
    }
  }
  vtkNew<vtkPolyData> unused;
  EXPECT_THROW(vtkfx::ReadMesh(dir + "/readmesh.xyz", unused), vtkfx::UsageError);
}

// ---- vtkfx::RenderScene: what the PNG and EXR files hold ------------------
#include "vtkfxTestUtilities.h" // NewWindow

#include <OpenImageIO/imagebuf.h>

#include <sstream>

TEST(RenderScene, PngAndExrHoldTheSceneTopRowFirst)
{
  const std::string dir = VTKFX_TEST_OUTPUT_DIR;
  // Red above green, unlit; a colour that 8 bits cannot hold exactly.
  const auto options = ParseRenderOptions(
    { "--source", "plane:size=1,center=0,0.5,0", "--color", "0.9,0.1234,0.2", "--lighting", "off",
      "--source", "plane:size=1,center=0,-0.5,0", "--color", "0.1,0.8,0.3", "--lighting", "off",
      "--size", "40,80", "--output", dir + "/scene.png", "--output-float", dir + "/scene.exr" });
  std::ostringstream log;
  ASSERT_EQ(vtkfx::RenderScene(options, log, vtkfx::test::NewWindow()), 0) << log.str();

  OIIO::ImageBuf exr(dir + "/scene.exr");
  ASSERT_TRUE(exr.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << exr.geterror();
  ASSERT_EQ(exr.spec().width, 40);
  ASSERT_EQ(exr.spec().height, 80);
  ASSERT_EQ(exr.spec().nchannels, 4);
  float top[4], bottom[4];
  exr.getpixel(20, 20, top, 4); // image rows run top to bottom
  exr.getpixel(20, 60, bottom, 4);
  EXPECT_NEAR(top[0], 0.9, 1e-6);
  EXPECT_NEAR(top[1], 0.1234, 1e-6);
  EXPECT_NEAR(top[3], 1.0, 1e-6);
  EXPECT_NEAR(bottom[1], 0.8, 1e-6);

  OIIO::ImageBuf png(dir + "/scene.png");
  ASSERT_TRUE(png.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << png.geterror();
  ASSERT_EQ(png.spec().nchannels, 3);
  png.getpixel(20, 20, top, 3);
  png.getpixel(20, 60, bottom, 3);
  EXPECT_NEAR(top[1] * 255, 0.1234 * 255, 0.51);
  EXPECT_NEAR(bottom[1] * 255, 0.8 * 255, 0.51);
}

TEST(RenderScene, TranslucentBodyThicknessReadsBackFromTheFloatOutput)
{
  // the contract: lighting off, a black body, an opaque white
  // background: the float picture is exp(-sigma t), t the sphere's chord
  // 2 sqrt(R^2 - r^2) along each pixel's ray (r < 0.9 R: the 128-facet mesh
  // is within 2.5e-3 of the sphere's chord there)
  const std::string dir = VTKFX_TEST_OUTPUT_DIR;
  const double sigma = 0.8, R = 1.0;
  const auto options = ParseRenderOptions({ "--source", "sphere:radius=1,resolution=128", "--color",
    "0,0,0", "--lighting", "off", "--background", "1,1,1", "--effect", "translucent-body:sigma=0.8",
    "--size", "48,48", "--camera-position", "0,0,4", "--focal-point", "0,0,0", "--view-angle", "40",
    "--output-float", dir + "/body.exr" });
  std::ostringstream log;
  ASSERT_EQ(vtkfx::RenderScene(options, log, vtkfx::test::NewWindow()), 0) << log.str();
  OIIO::ImageBuf exr(dir + "/body.exr");
  ASSERT_TRUE(exr.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << exr.geterror();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(40);
  camera->SetClippingRange(1, 10); // the rays' directions do not depend on it
  const vtkfx::test::CameraModel model(camera, 48, 48);
  int compared = 0;
  for (int y = 0; y < 48; ++y)
  {
    for (int x = 0; x < 48; ++x)
    {
      glm::dvec3 o, d;
      model.Ray(x, y, o, d);
      const double along = glm::dot(-o, d), r2 = glm::dot(o, o) - along * along;
      if (r2 > 0.81 * R * R)
      {
        continue;
      }
      float rgba[4];
      exr.getpixel(x, 47 - y, rgba, 4); // image rows run top to bottom
      const double t = -std::log(static_cast<double>(rgba[0])) / sigma;
      EXPECT_NEAR(t, 2 * std::sqrt(R * R - r2), 2.5e-3) << "pixel " << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 700);
}

#include <vtkFloatArray.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>

TEST(RenderScene, BrushedMetalAlongTheFirstTextureCoordinate)
{
  // a plane whose first texture coordinate grows along y: tangent=tcoords
  // draws what axis=0,1,0 draws (dP/du = y), not what axis=1,0,0 draws
  const std::string dir = VTKFX_TEST_OUTPUT_DIR;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(8, 8);
  plane->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(plane->GetOutput());
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  ASSERT_NE(uv, nullptr);
  for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
  {
    double t[2];
    uv->GetTuple(i, t);
    uv->SetTuple2(i, t[1], t[0]); // u along y, v along x
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName((dir + "/plane_uv.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  auto render = [&](const std::string& tangent) {
    const auto options = ParseRenderOptions({ "--input", dir + "/plane_uv.vtp", "--color",
      "0.6,0.62,0.66", "--diffuse", "0.3", "--specular", "0.9", "--light",
      "directional:dir=0.3,0.5,-1", "--camera-position", "0.2,-0.6,1.6", "--focal-point", "0,0,0",
      "--size", "64,64", "--effect", "brushed-metal:roughness-x=0.05,roughness-y=0.5," + tangent,
      "--output-float", dir + "/brushed.exr" });
    std::ostringstream log;
    EXPECT_EQ(vtkfx::RenderScene(options, log, vtkfx::test::NewWindow()), 0) << log.str();
    OIIO::ImageBuf exr(dir + "/brushed.exr");
    EXPECT_TRUE(exr.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << exr.geterror();
    std::vector<float> values(64 * 64 * 4);
    exr.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, values.data());
    return values;
  };
  const std::vector<float> tcoords = render("tangent=tcoords"), alongY = render("axis=0,1,0"),
                           alongX = render("axis=1,0,0");
  double sameWorst = 0, otherWorst = 0;
  for (size_t i = 0; i < tcoords.size(); ++i)
  {
    sameWorst = std::max(sameWorst, static_cast<double>(std::abs(tcoords[i] - alongY[i])));
    otherWorst = std::max(otherWorst, static_cast<double>(std::abs(tcoords[i] - alongX[i])));
  }
  EXPECT_LT(sameWorst, 1e-4) << "the texture coordinate's direction is the y axis";
  EXPECT_GT(otherWorst, 0.05) << "and the brush direction matters in this view";
  // a sphere has no texture coordinates: one usage error, named
  std::ostringstream log;
  try
  {
    vtkfx::BuildScene(ParseRenderOptions({ "--source", "sphere", "--effect",
                        "brushed-metal:tangent=tcoords", "--output", "x.png" }),
      log);
    ADD_FAILURE() << "no error";
  }
  catch (const UsageError& error)
  {
    EXPECT_STREQ(error.what(),
      "--effect brushed-metal: tangent=tcoords: the mesh has no point texture coordinates");
  }
}

// --help names every effect and pass with every parameter, from the descriptions: a new
// effect is in the usage without an edit of it.
TEST(RenderOptions, TheUsageNamesEveryDescriptionAndParameter)
{
  const std::string usage = vtkfx::RenderUsage();
  for (const auto* all : { &vtkfx::EffectDescriptions(), &vtkfx::PassDescriptions() })
  {
    for (const vtkfx::Description& d : *all)
    {
      const std::string line = "\n" + std::string(30, ' ') + d.Name;
      const size_t at = usage.find(line + (d.Parameters.empty() ? "\n" : "[:"));
      ASSERT_NE(at, std::string::npos) << d.Name << " in\n" << usage;
      for (const vtkfx::ParameterDescription& p : d.Parameters)
      {
        EXPECT_NE(usage.find(p.Key + "=", at), std::string::npos) << d.Name << ":" << p.Key;
      }
    }
  }
  EXPECT_NE(usage.find("cutaway[:plane=NX,NY,NZ,D,sphere=X,Y,Z,R,"), std::string::npos) << usage;
}
