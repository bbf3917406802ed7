// The effect framework: VTK's shaders untouched without effects, composition
// in order, rebuilds only when code changes, compile failures reported with
// the actor drawn without its effects, the vtkfx mapper, edges (geometry
// shader), lighting, and VTK's translucent passes.
#include "vtkFXAlphaCutoutEffect.h"
#include "vtkFXAttenuationMapEffect.h"
#include "vtkFXBrushedMetalEffect.h"
#include "vtkFXCookieEffect.h"
#include "vtkFXCutawayEffect.h"
#include "vtkFXEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFresnelEffect.h"
#include "vtkFXGlossyTextureEffect.h"
#include "vtkFXNormalMapEffect.h"
#include "vtkFXParallaxEffect.h"
#include "vtkFXPolyDataMapper.h"
#include "vtkFXShaderCode.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkFXSkylightEffect.h"
#include "vtkFXSphericalTextureEffect.h"
#include "vtkFXTextureLayersEffect.h"
#include "vtkFXToonEffect.h"
#include "vtkFXTranslucentBodyEffect.h"
#include "vtkFXTranslucentSurfaceEffect.h"
#include "vtkFXTwoSidedLightingEffect.h"
#include "vtkfxTestUtilities.h"

#include <vtkAssembly.h>
#include <vtkCallbackCommand.h>
#include <vtkDualDepthPeelingPass.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOrderIndependentTranslucentPass.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <tuple>

using namespace vtkfx::test;

namespace
{
// A test effect that writes one line of GLSL before the lighting.
class LineEffect : public vtkFXEffect
{
public:
  static LineEffect* New();
  vtkTypeMacro(LineEffect, vtkFXEffect);
  const char* GetEffectName() const override { return this->Name.c_str(); }
  void GetShaderCode(const vtkFXShaderCode::Context&, vtkFXShaderCode& code) override
  {
    code.FragmentPreLight += "  " + this->Line + "\n";
  }
  void SetUniforms(vtkShaderProgram*, const std::string&, vtkActor*) override {}
  std::string Name = "line", Line;
};
vtkStandardNewMacro(LineEffect);

vtkSmartPointer<LineEffect> NewLine(const std::string& name, const std::string& line)
{
  auto effect = vtkSmartPointer<LineEffect>::New();
  effect->Name = name;
  effect->Line = line;
  return effect;
}

// Records the shader sources and the programs a mapper draws with.
// A translucent sphere with silhouette enhancement, drawn once, and the
// shaders its mapper uses.
struct SilhouetteSphere
{
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor = NewSphereActor(16, 1, 1, 1);
  vtkSmartPointer<vtkRenderWindow> Window;
  ShaderRecorder Shaders{ Actor->GetMapper() };
  vtkNew<vtkFXSilhouetteEffect> Silhouette;

  SilhouetteSphere()
  {
    this->Actor->GetProperty()->SetOpacity(0.5);
    this->Renderer->AddActor(this->Actor);
    this->Window = NewWindow(this->Renderer, 32, 32);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Silhouette);
    this->Window->Render();
  }
  ~SilhouetteSphere() { this->Window->Finalize(); }
  auto Parts() { return std::tie(this->Actor, this->Window, this->Shaders, this->Silhouette); }
};

// An unlit white quad (or lit sphere) over black, read back as floats.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;

  explicit Scene(vtkPolyDataMapper* mapper = nullptr, bool sphere = false)
  {
    this->Mapper = mapper ? mapper : vtkPolyDataMapper::New();
    if (!mapper)
    {
      this->Mapper->Delete();
    }
    if (sphere)
    {
      vtkNew<vtkSphereSource> source;
      source->SetThetaResolution(24);
      source->SetPhiResolution(24);
      this->Mapper->SetInputConnection(source->GetOutputPort());
    }
    else
    {
      vtkNew<vtkPlaneSource> source;
      this->Mapper->SetInputConnection(source->GetOutputPort());
    }
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetColor(1, 1, 1);
    this->Actor->GetProperty()->SetLighting(sphere);
    this->Capture->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Capture);
    this->Renderer->AddActor(this->Actor);
    this->Window = NewWindow(this->Renderer, 32, 32);
  }
  ~Scene() { this->Window->Finalize(); }
  float Red()
  {
    this->Window->Render();
    float rgba[4];
    this->Capture->GetPixel(16, 16, rgba);
    return rgba[0];
  }
};
}

TEST(EffectFramework, WithoutEffectsTheShadersAreVTKsOwn)
{
  for (bool lit : { false, true })
  {
    for (bool edges : { false, true })
    {
      vtkNew<vtkRenderer> renderer;
      auto actor = NewSphereActor(16, 1, 1, 1);
      actor->GetProperty()->SetLighting(lit);
      actor->GetProperty()->SetEdgeVisibility(edges);
      renderer->AddActor(actor);
      auto window = NewWindow(renderer, 32, 32);
      ShaderRecorder shaders(actor->GetMapper());
      window->Render();
      const std::string vs = shaders.VS, gs = shaders.GS, fs = shaders.FS;
      ASSERT_FALSE(fs.empty());
      EXPECT_EQ(gs.empty(), !edges);

      // an empty stack, then an effect that is off: VTK's shaders still
      vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
      window->Render();
      EXPECT_EQ(shaders.VS, vs);
      EXPECT_EQ(shaders.GS, gs);
      EXPECT_EQ(shaders.FS, fs);
      vtkNew<vtkFXSilhouetteEffect> silhouette;
      silhouette->EnabledOff();
      stack->AddEffect(silhouette);
      window->Render();
      EXPECT_EQ(shaders.FS, fs);

      // on: the effect's code is there
      silhouette->EnabledOn();
      window->Render();
      EXPECT_NE(shaders.FS.find("vtkfxSilhouetteOpacity(opacity"), std::string::npos);
      EXPECT_NE(shaders.VS, vs);

      // removed, detached: VTK's own again, character for character
      stack->RemoveEffect(silhouette);
      window->Render();
      EXPECT_EQ(shaders.VS, vs);
      EXPECT_EQ(shaders.GS, gs);
      EXPECT_EQ(shaders.FS, fs);
      vtkFXEffectStack::Detach(actor);
      EXPECT_EQ(vtkFXEffectStack::Find(actor), nullptr);
      window->Render();
      EXPECT_EQ(shaders.FS, fs);
      window->Finalize();
    }
  }
}

TEST(EffectFramework, ShadersCarryOnlyTheModeInUse)
{
  SilhouetteSphere scene;
  auto [actor, window, shaders, silhouette] = scene.Parts();
  EXPECT_NE(shaders.FS.find("opacity = vtkfxSilhouetteOpacity(opacity"), std::string::npos);
  EXPECT_EQ(shaders.VS.find("alphaVSOutput"), std::string::npos);
  silhouette->SetModeToVertex();
  window->Render();
  EXPECT_NE(shaders.VS.find("vtkfx0_alphaVSOutput = vtkfxSilhouetteOpacity"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("vtkfxSilhouetteOpacity(opacity"), std::string::npos);
}

TEST(EffectFramework, ASingleEffectsShadersCarryOnlyWhatItUses)
{
  // Names only one effect, the light model or one shared value brings in.
  const std::vector<std::pair<std::string, std::vector<std::string>>> owners = {
    { "silhouette", { "vtkfxSilhouetteOpacity", "silhouette" } },
    { "toon", { "vtkfxToonBand", "vtkfxToonHighlight", "toon" } },
    { "two-sided", { "two-sided", "frontAmbient", "backDiffuse" } },
    { "cutaway", { "vtkfxCut", "vtkfxPlaneInterval", "cutaway" } },
    { "skylight", { "vtkfxSkyFraction", "vtkfxSkylight", "skylight" } },
    { "fresnel", { "vtkfxFresnelSchlick", "vtkfxFresnelExact", "fresnel" } },
    { "translucent surface", { "vtkfxAddTranslucency", "translucent surface" } },
    { "brushed metal", { "vtkfxAddWard", "vtkfxBrushDirection", "brushed metal" } },
    { "translucent body", { "vtkfxBodyDistance", "vtkfxBodyCrossing", "translucent body" } },
    { "spherical texture", { "vtkfxSphericalCoordinates", "spherical texture" } },
    { "spherical mipmaps", { "vtkfxSphericalMipmapped", "textureGrad" } },
    { "glossy texture", { "glossy texture" } },
    { "texture coordinates", { "vtkfxTCoordMC" } },
    { "alpha cut-out", { "alpha cut-out" } },
    { "texture layers", { "texture layers" } },
    { "level per vertex", { "levelVSOutput" } },
    { "normal map", { "vtkfxNormalMapDecode", "vtkfxNormalMapTurn", "normal map" } },
    { "cotangent frame", { "dFdx(vtkfxTCoord)" } },
    { "parallax", { "vtkfxParallax", "parallax (book chapter 22)" } },
    { "cookie", { "q.xy / q.w + 0.5" } },
    { "attenuation map", { "range, 0.0, 1.0)" } },
    { "light factor", { "lightFactor(", "vtkfxPhongRedrawn" } },
    { "tangent", { "vtkfxTangentVC" } },
    { "light model", { "vtkfxLightVector", "vtkfxAddLight", "vtkfxAddHeadlight" } },
    { "side", { "vtkfxFront", "vtkfxMirrored" } },
    { "seen normal", { "vtkfxNSeen" } },
    { "viewport", { "vtkfxViewport" } },
    { "model from view", { "vtkfxMCFromVC" } },
  };
  struct Case
  {
    std::string Name;
    vtkSmartPointer<vtkFXEffect> Effect;
    std::set<std::string> Uses; // the owners whose names must be there; the others must not
    vtkSmartPointer<vtkFXEffect> Then = nullptr; // a second effect after it (parallax's reader)
  };
  auto toon = [](int outline) {
    auto effect = vtkSmartPointer<vtkFXToonEffect>::New();
    effect->SetOutlineMethod(outline);
    return effect;
  };
  auto cutaway = [](bool caps) {
    auto effect = vtkSmartPointer<vtkFXCutawayEffect>::New();
    effect->AddPlane(1, 0, 0, 0);
    effect->SetCapping(caps);
    return effect;
  };
  auto skylight = [](int mode) {
    auto effect = vtkSmartPointer<vtkFXSkylightEffect>::New();
    effect->SetMode(mode);
    return effect;
  };
  auto cutout = []() {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXAlphaCutoutEffect>::New();
    effect->SetImage(map);
    return effect;
  };
  auto glossy = []() {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXGlossyTextureEffect>::New();
    effect->SetImage(map);
    return effect;
  };
  auto layers = [](int level) {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXTextureLayersEffect>::New();
    effect->SetDayImage(map);
    effect->SetNightImage(map);
    effect->SetLevel(level);
    return effect;
  };
  auto bumps = [](int frame) {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXNormalMapEffect>::New();
    effect->SetImage(map);
    effect->SetFrame(frame);
    return effect;
  };
  auto parallax = []() {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXParallaxEffect>::New();
    effect->SetImage(map);
    return effect;
  };
  auto lightTexture = [](const vtkSmartPointer<vtkFXLightTextureEffect>& effect) {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    map->GetPointData()->GetScalars()->Fill(200);
    effect->SetImage(map);
    return vtkSmartPointer<vtkFXEffect>(effect.Get());
  };
  auto spherical = [](int filter) {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(4, 2, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    map->GetPointData()->GetScalars()->Fill(200);
    auto effect = vtkSmartPointer<vtkFXSphericalTextureEffect>::New();
    effect->SetImage(map);
    effect->SetFilter(filter);
    return effect;
  };
  const std::vector<Case> cases = {
    { "silhouette", vtkSmartPointer<vtkFXSilhouetteEffect>::New(), { "silhouette" } },
    { "toon, normal outline", toon(vtkFXToonEffect::NormalOutline),
      { "toon", "light model", "side", "seen normal" } },
    { "toon, hull", toon(vtkFXToonEffect::HullOutline),
      { "toon", "light model", "side", "seen normal", "viewport", "model from view" } },
    { "two-sided", vtkSmartPointer<vtkFXTwoSidedLightingEffect>::New(),
      { "two-sided", "light model", "side", "seen normal" } },
    { "cutaway", cutaway(false), { "cutaway", "side" } },
    { "cutaway with caps", cutaway(true), { "cutaway", "side", "light model" } },
    { "skylight", vtkSmartPointer<vtkFXSkylightEffect>::New(),
      { "skylight", "side", "seen normal" } },
    { "skylight, per vertex", skylight(vtkFXSkylightEffect::Vertex), { "skylight", "side" } },
    { "fresnel", vtkSmartPointer<vtkFXFresnelEffect>::New(),
      { "fresnel", "light model", "side", "seen normal" } },
    { "translucent surface", vtkSmartPointer<vtkFXTranslucentSurfaceEffect>::New(),
      { "translucent surface", "light model", "side", "seen normal" } },
    { "brushed metal", vtkSmartPointer<vtkFXBrushedMetalEffect>::New(),
      { "brushed metal", "light model", "side", "seen normal" } },
    { "translucent body", vtkSmartPointer<vtkFXTranslucentBodyEffect>::New(),
      { "translucent body", "light model", "side", "seen normal" } },
    { "spherical texture", spherical(vtkFXSphericalTextureEffect::Linear),
      { "spherical texture" } },
    { "spherical texture, mipmapped", spherical(vtkFXSphericalTextureEffect::Mipmap),
      { "spherical texture", "spherical mipmaps" } },
    { "glossy texture", glossy(), { "glossy texture", "texture coordinates" } },
    { "alpha cut-out", cutout(), { "alpha cut-out", "texture coordinates" } },
    { "texture layers", layers(vtkFXTextureLayersEffect::Pixel),
      { "texture layers", "texture coordinates", "light model", "side", "seen normal" } },
    { "texture layers, per vertex", layers(vtkFXTextureLayersEffect::Vertex),
      { "texture layers", "texture coordinates", "light model", "level per vertex" } },
    // no tangents on this mesh (no PrepareActor): the derivatives' frame, said once
    { "normal map, derivatives", bumps(vtkFXNormalMapEffect::Derivatives),
      { "normal map", "cotangent frame", "texture coordinates", "side", "seen normal" } },
    // parallax moves the coordinates a texture effect after it reads (alone it is idle)
    { "parallax, then a glossy texture", parallax(),
      { "parallax", "glossy texture", "texture coordinates", "cotangent frame" }, glossy() },
    // on the test's spot light (the key light); VTK's lighting drawn again once for both
    { "cookie", lightTexture(vtkSmartPointer<vtkFXCookieEffect>::New()),
      { "cookie", "light factor", "light model", "side", "seen normal" } },
    { "cookie, then an attenuation map", lightTexture(vtkSmartPointer<vtkFXCookieEffect>::New()),
      { "cookie", "attenuation map", "light factor", "light model", "side", "seen normal" },
      lightTexture(vtkSmartPointer<vtkFXAttenuationMapEffect>::New()) },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkLight> spot; // a positional light: VTK's most complete light model
    spot->SetLightTypeToSceneLight();
    spot->SetPositional(true);
    spot->SetPosition(0, 0, 3);
    spot->SetConeAngle(30);
    renderer->AddLight(spot);
    auto actor = NewSphereActor(16, 1, 1, 1);
    actor->GetProperty()->SetSpecular(0.5); // without, the Fresnel effect is idle
    renderer->AddActor(actor);
    auto window = NewWindow(renderer, 32, 32);
    ShaderRecorder shaders(actor->GetMapper());
    vtkFXEffectStack::For(actor)->AddEffect(c.Effect);
    if (c.Then)
    {
      vtkFXEffectStack::For(actor)->AddEffect(c.Then);
    }
    window->Render();
    const std::string all = shaders.VS + shaders.GS + shaders.FS;
    ASSERT_NE(all.find("vtkfx: " + std::string(c.Effect->GetEffectName())), std::string::npos)
      << c.Name;
    EXPECT_EQ(all.find('@'), std::string::npos) << c.Name << ": a GLSL template's tag unfilled";
    // VTK's lighting drawn again once at most: every copy (one per light factor's effect)
    // under the guard, so that the preprocessor keeps the first
    auto count = [&](const std::string& what) {
      int n = 0;
      for (size_t at = all.find(what); at != std::string::npos; at = all.find(what, at + 1))
      {
        ++n;
      }
      return n;
    };
    EXPECT_EQ(
      count("#ifndef vtkfxPhongRedrawn\n#define vtkfxPhongRedrawn"), count("vtkfxPhongRedrawn") / 2)
      << c.Name << ": a copy of the redrawn lighting outside its guard";
    for (const auto& [owner, names] : owners)
    {
      for (const std::string& name : names)
      {
        EXPECT_EQ(all.find(name) != std::string::npos, c.Uses.count(owner) > 0)
          << c.Name << ": " << name << " (" << owner << ")";
      }
    }
    window->Finalize();
  }
}

TEST(EffectFramework, TemplateSectionsAndTags)
{
  const char* glsl = "//VTKFX::Section First\nuniform vec3 @P@lit;\n"
                     "//VTKFX::Section Second\n  c = @P@lit * @Light@;\n  @Light@;\n"
                     "//VTKFX::Section Last\n  end;\n";
  EXPECT_EQ(vtkFXShaderCode::Section(glsl, "First"), "uniform vec3 @P@lit;\n");
  EXPECT_EQ(vtkFXShaderCode::Section(glsl, "Last"), "  end;\n");
  const std::string second = vtkFXShaderCode::Section(glsl, "Second");
  EXPECT_EQ(second, "  c = @P@lit * @Light@;\n  @Light@;\n");
  EXPECT_EQ(vtkFXShaderCode::Fill(second, { { "P", "vtkfx3_" }, { "Light", "lightColor0" } }),
    "  c = vtkfx3_lit * lightColor0;\n  lightColor0;\n");
  CapturedMessages messages;
  EXPECT_EQ(vtkFXShaderCode::Section(glsl, "Firs"), ""); // a name is matched whole
  EXPECT_EQ(vtkFXShaderCode::Fill(second, { { "P", "p" } }), "  c = plit * ;\n  ;\n");
  EXPECT_EQ(messages.Warnings(), 3);
  EXPECT_NE(messages.Text().find("tag @Light@ is not filled"), std::string::npos);
  EXPECT_NE(messages.Text().find("no section Firs"), std::string::npos);
}

TEST(EffectFramework, IdleEffectsAddNoCodeAndAFullyCutActorIsNotDrawn)
{
  vtkNew<vtkRenderer> renderer;
  auto actor = NewSphereActor(16, 1, 0.5, 0.2); // radius 0.5 at the origin, opaque
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 1);
  auto window = NewWindow(renderer, 48, 48);
  ShaderRecorder shaders(actor->GetMapper());
  CapturedMessages messages;
  auto image = [&]() {
    window->Render();
    vtkNew<vtkUnsignedCharArray> rgba;
    window->GetRGBACharPixelData(0, 0, 47, 47, 0, rgba);
    return std::vector<unsigned char>(rgba->GetPointer(0), rgba->GetPointer(0) + 48 * 48 * 4);
  };
  const std::vector<unsigned char> plain = image();
  const std::string vs = shaders.VS, fs = shaders.FS;
  auto background = [](const std::vector<unsigned char>& rgba) {
    for (size_t i = 0; i < rgba.size(); i += 4)
    {
      if (rgba[i] != 0 || rgba[i + 1] != 0 || rgba[i + 2] != 255)
      {
        return false;
      }
    }
    return true;
  };

  vtkNew<vtkFXCutawayEffect> cutaway;
  cutaway->AddPlane(1, 0, 0, 10); // cuts x > 10: nothing of the sphere
  vtkFXEffectStack::For(actor)->AddEffect(cutaway);
  EXPECT_EQ(image(), plain);
  EXPECT_EQ(shaders.VS, vs) << "an idle cutaway adds no code";
  EXPECT_EQ(shaders.FS, fs);

  const double cuts[4] = { 1, 0, 0, 0.1 };
  cutaway->SetCutterParameters(0, cuts);
  EXPECT_NE(image(), plain);
  EXPECT_NE(shaders.FS.find("cutaway"), std::string::npos);

  const double all[4] = { 1, 0, 0, -10 }; // x > -10: all of it
  cutaway->SetCutterParameters(0, all);
  EXPECT_TRUE(background(image())) << "cut away entirely: nothing drawn";
  EXPECT_NE(shaders.VS.find("removes all of the actor"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("cutaway (book"), std::string::npos);

  cutaway->InvertOn(); // keeps x > -10: all of it
  EXPECT_EQ(image(), plain);
  EXPECT_EQ(shaders.FS, fs);
  cutaway->InvertOff();

  // object space follows the actor, world space does not
  actor->SetPosition(20, 0, 0);
  renderer->ResetCamera();
  const std::vector<unsigned char> moved = (cutaway->SetEnabled(false), image());
  cutaway->SetEnabled(true);
  const double misses[4] = { 1, 0, 0, 10 }; // object space: x > 10 of the mesh, nothing
  cutaway->SetCutterParameters(0, misses);
  EXPECT_EQ(image(), moved);
  EXPECT_EQ(shaders.FS, fs);
  cutaway->RemoveAllCutters();
  cutaway->AddPlane(1, 0, 0, 10, vtkFXCutawayEffect::WorldSpace); // the actor is at x = 20
  EXPECT_TRUE(background(image()));
  // a sphere cutter beside the mesh, a box holding it
  cutaway->RemoveAllCutters();
  cutaway->AddSphere(0, 3, 0, 1);
  EXPECT_EQ(image(), moved);
  EXPECT_EQ(shaders.FS, fs);
  cutaway->AddBox(-1, 1, -1, 1, -1, 1);
  EXPECT_TRUE(background(image()));
  // culling changes pixels whatever the cutters do: never idle
  cutaway->RemoveAllCutters();
  cutaway->AddSphere(0, 3, 0, 1);
  cutaway->SetCulling(vtkFXCutawayEffect::BackCulling);
  image();
  EXPECT_NE(shaders.FS.find("cutaway"), std::string::npos);
  EXPECT_EQ(messages.Errors(), 0) << messages.Text();

  // silhouette enhancement with exponent 0 leaves alpha as it is
  vtkFXEffectStack::Detach(actor);
  actor->GetProperty()->SetOpacity(0.5);
  const std::vector<unsigned char> translucent = image();
  const std::string translucentFS = shaders.FS;
  vtkNew<vtkFXSilhouetteEffect> silhouette;
  silhouette->SetExponent(0);
  vtkFXEffectStack::For(actor)->AddEffect(silhouette);
  EXPECT_EQ(image(), translucent);
  EXPECT_EQ(shaders.FS, translucentFS);
  silhouette->SetExponent(1);
  EXPECT_NE(image(), translucent);
  EXPECT_NE(shaders.FS.find("vtkfxSilhouetteOpacity(opacity"), std::string::npos);
  window->Finalize();
}

TEST(EffectFramework, UniformChangesDoNotRecompileModeChangesRecompileOnce)
{
  SilhouetteSphere scene;
  auto [actor, window, shaders, silhouette] = scene.Parts();
  // p = 1 (the default) has code of its own, without pow: leaving it compiles once
  const size_t linear = shaders.Programs.size();
  ASSERT_GE(linear, 1u);
  EXPECT_EQ(shaders.FS.find("exponent);"), std::string::npos) << "p = 1: no exponent, no pow";
  silhouette->SetExponent(0.5);
  window->Render();
  const size_t programs = shaders.Programs.size();
  EXPECT_EQ(programs, linear + 1) << "p = 1 to p != 1 compiles once";
  const vtkMTimeType stage = vtkFXEffectStack::Find(actor)->GetShaderStageMTime();
  for (double p : { 2.0, 8.0, 64.0, 0.25 })
  {
    silhouette->SetExponent(p);
    window->Render();
  }
  EXPECT_EQ(shaders.Programs.size(), programs) << "a uniform must not recompile";
  EXPECT_EQ(vtkFXEffectStack::Find(actor)->GetShaderStageMTime(), stage) << "nor rebuild";
  silhouette->SetExponent(1.0); // back: the shader cache has it
  window->Render();
  EXPECT_EQ(shaders.Programs.size(), programs);
  silhouette->SetExponent(0.5);
  window->Render();
  EXPECT_EQ(shaders.Programs.size(), programs);

  silhouette->SetModeToVertex();
  window->Render();
  window->Render();
  EXPECT_EQ(shaders.Programs.size(), programs + 1) << "a mode change compiles once";
  silhouette->SetModeToFragment(); // back: the shader cache has it
  window->Render();
  EXPECT_EQ(shaders.Programs.size(), programs + 1);
}

TEST(EffectFramework, EffectsOnOnePointComposeInOrder)
{
  // alpha 0.4; "halve" then "add" gives 0.4, "add" then "halve" 0.3.
  auto halve = NewLine("halve", "opacity = opacity * 0.5;");
  auto add = NewLine("add", "opacity = opacity + 0.2;");
  Scene scene;
  scene.Actor->GetProperty()->SetOpacity(0.4);
  vtkFXEffectStack* stack = vtkFXEffectStack::For(scene.Actor);
  stack->AddEffect(halve);
  stack->AddEffect(add);
  EXPECT_NEAR(scene.Red(), 0.4, 1e-6);
  stack->InsertEffect(0, add); // moves it first
  ASSERT_EQ(stack->GetNumberOfEffects(), 2);
  EXPECT_EQ(stack->GetEffect(0), add.Get());
  EXPECT_NEAR(scene.Red(), 0.3, 1e-6);

  // a colour effect and the opacity effects all take effect
  auto tint = NewLine("tint", "diffuseColor = vec3(0.5, 0.0, 0.0);");
  stack->AddEffect(tint);
  EXPECT_NEAR(scene.Red(), 0.5 * 0.3, 1e-6);
}

TEST(EffectFramework, CompileFailureIsReportedAndTheActorDrawnWithoutEffects)
{
  Scene scene;
  scene.Actor->GetProperty()->SetOpacity(0.4);
  vtkFXEffectStack* stack = vtkFXEffectStack::For(scene.Actor);
  stack->AddEffect(NewLine("halve", "opacity = opacity * 0.5;"));
  stack->AddEffect(NewLine("broken", "opacity = undeclaredThing;"));
  CapturedMessages messages;
  const float red = scene.Red();
  EXPECT_NEAR(red, 0.4, 1e-6) << "drawn without any effect";
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("effects [halve, broken]"), std::string::npos) << messages.Text();
  EXPECT_NE(messages.Text().find("the fragment shader failed to compile"), std::string::npos);
  EXPECT_NE(messages.Text().find("undeclaredThing"), std::string::npos) << "the GLSL log";
  EXPECT_EQ(stack->GetNumberOfFailedConfigurations(), 1);
  scene.Red(); // reported once, not on every frame
  EXPECT_EQ(messages.Errors(), 1);

  // fixing the stack brings the effects back
  stack->RemoveEffect(stack->GetEffect(1));
  EXPECT_NEAR(scene.Red(), 0.2, 1e-6);
  EXPECT_EQ(messages.Errors(), 1);
}

TEST(EffectFramework, TheVtkfxMapperCarriesEffectsBeforeTheActorsOwn)
{
  vtkNew<vtkFXPolyDataMapper> mapper;
  Scene scene(mapper);
  scene.Actor->GetProperty()->SetOpacity(0.4);
  mapper->GetEffects()->AddEffect(NewLine("halve", "opacity = opacity * 0.5;"));
  EXPECT_NEAR(scene.Red(), 0.2, 1e-6);
  // the actor's effects run after the mapper's
  vtkFXEffectStack::For(scene.Actor)->AddEffect(NewLine("add", "opacity = opacity + 0.2;"));
  EXPECT_NEAR(scene.Red(), 0.4, 1e-6);
  std::ostringstream out;
  mapper->Print(out);
  EXPECT_NE(out.str().find("halve"), std::string::npos) << out.str();
}

TEST(EffectFramework, SilhouetteThroughTheVtkfxMapperEqualsTheStockMapper)
{
  auto render = [](bool fxMapper) {
    vtkNew<vtkFXPolyDataMapper> mapper;
    Scene scene(fxMapper ? mapper.Get() : nullptr, true);
    scene.Actor->GetProperty()->SetOpacity(0.3);
    scene.Actor->GetProperty()->LightingOff();
    vtkNew<vtkFXSilhouetteEffect> silhouette;
    silhouette->SetExponent(2);
    (fxMapper ? mapper->GetEffects() : vtkFXEffectStack::For(scene.Actor))->AddEffect(silhouette);
    scene.Window->Render();
    return scene.Capture->GetRGBA();
  };
  const std::vector<float> stock = render(false), fx = render(true);
  ASSERT_EQ(stock.size(), fx.size());
  EXPECT_EQ(stock, fx);
}

// Composite mappers (multiblock data, ParaView's surfaces) draw each block through a helper
// mapper: the effects see the block's point normals as with a plain mapper. (VTK 9.2's
// helpers, in ParaView, have an empty GetInput(); the ParaView tests check that case.)
TEST(EffectFramework, ACompositeMappersBlocksDrawAsThePlainMapperDraws)
{
  auto render = [](bool composite) {
    vtkNew<vtkfx::test::CompositeMapper> blocks;
    Scene scene(composite ? blocks.Get() : nullptr, true);
    if (composite)
    {
      vtkNew<vtkSphereSource> source;
      source->SetThetaResolution(24);
      source->SetPhiResolution(24);
      source->Update();
      vtkNew<vtkMultiBlockDataSet> data;
      data->SetBlock(0, source->GetOutput());
      blocks->SetInputDataObject(data);
    }
    vtkNew<vtkFXToonEffect> toon;
    toon->SetNumberOfBands(4);
    vtkFXEffectStack::For(scene.Actor)->AddEffect(toon);
    scene.Window->Render();
    return scene.Capture->GetRGBA();
  };
  const std::vector<float> plain = render(false), blocks = render(true);
  ASSERT_EQ(plain.size(), blocks.size());
  EXPECT_EQ(plain, blocks) << "the blocks drawn with face normals, or without the effect";
}

TEST(EffectFramework, SilhouetteWorksLitWithEdgesAndInVTKsTranslucentPasses)
{
  for (const char* translucency : { "plain", "oit", "depth-peeling" })
  {
    for (bool edges : { false, true })
    {
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(1, 1, 1);
      auto actor = NewSphereActor(48, 0.2, 0.4, 1.0);
      actor->GetProperty()->SetOpacity(0.2);
      actor->GetProperty()->SetEdgeVisibility(edges);
      actor->GetProperty()->SetEdgeColor(0.2, 0.4, 1.0); // edges the surface's colour
      renderer->AddActor(actor);
      vtkNew<vtkRenderStepsPass> steps;
      vtkSmartPointer<vtkRenderPass> pass;
      if (std::string(translucency) == "oit")
      {
        auto oit = vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
        oit->SetTranslucentPass(steps->GetTranslucentPass());
        pass = oit;
      }
      else if (std::string(translucency) == "depth-peeling")
      {
        auto peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
        peeling->SetTranslucentPass(steps->GetTranslucentPass());
        pass = peeling;
      }
      if (pass)
      {
        steps->SetTranslucentPass(pass);
      }
      renderer->SetPass(steps);
      auto window = NewWindow(renderer, 96, 96);
      CapturedMessages messages;
      window->Render();
      const auto centreBefore = Pixel(window, 48, 48);
      vtkNew<vtkFXSilhouetteEffect> silhouette;
      vtkFXEffectStack::For(actor)->AddEffect(silhouette);
      window->Render();
      EXPECT_EQ(messages.Errors(), 0)
        << translucency << (edges ? " edges " : " ") << messages.Text();
      // near the rim the surface is now much more opaque (less of the white
      // background shows); at the centre (V.N ~ 1) almost nothing changes
      const auto centre = Pixel(window, 48, 48);
      vtkFXEffectStack::Find(actor)->GetEffect(0)->EnabledOff();
      window->Render();
      int rimX = 95; // the last pixel of row 48 that the sphere covers, one inside
      while (rimX > 48 && Pixel(window, rimX, 48)[0] == 255)
      {
        --rimX;
      }
      rimX -= 1;
      const auto rimWithout = Pixel(window, rimX, 48);
      vtkFXEffectStack::Find(actor)->GetEffect(0)->EnabledOn();
      window->Render();
      const auto rimWith = Pixel(window, rimX, 48);
      EXPECT_NEAR(centre[0], centreBefore[0], 3) << translucency;
      EXPECT_LT(rimWith[0], rimWithout[0] - 40) << translucency << (edges ? " edges" : "");
      window->Finalize();
    }
  }
}

TEST(EffectFramework, AttachingAndMisuse)
{
  EXPECT_EQ(vtkFXEffectStack::For(nullptr), nullptr);
  vtkNew<vtkActor> actor;
  vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
  EXPECT_EQ(vtkFXEffectStack::For(actor), stack) << "one stack an actor";
  CapturedMessages messages;
  stack->AddEffect(nullptr);
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("no effect given"), std::string::npos);
  vtkNew<vtkFXSilhouetteEffect> effect;
  stack->AddEffect(effect);
  stack->AddEffect(effect); // once only
  EXPECT_EQ(stack->GetNumberOfEffects(), 1);
  EXPECT_EQ(stack->GetEffect(5), nullptr);
  std::ostringstream out;
  stack->Print(out);
  EXPECT_NE(out.str().find("Effects (1, in composition order)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("silhouette"), std::string::npos);
  EXPECT_NE(out.str().find("NumberOfFailedConfigurations: 0"), std::string::npos);
}

TEST(EffectFramework, AnActorInTwoWindowsRemovedAndReaddedAndResized)
{
  // One toon-shaded actor (lit red, no highlight) drawn in two windows, each
  // its own GL context, in turn; taken out of a renderer and put back; the
  // windows resized to 1x1 and back: the lit centre stays red everywhere.
  CapturedMessages messages;
  auto actor = NewSphereActor(48, 1, 0, 0);
  vtkNew<vtkFXToonEffect> toon;
  toon->SetLitColor(1, 0, 0);
  toon->SetSpecularColor(1, 1, 1, 0);
  vtkFXEffectStack::For(actor)->AddEffect(toon);
  vtkNew<vtkRenderer> first, second;
  first->AddActor(actor);
  second->AddActor(actor);
  auto a = NewWindow(first, 64, 64);
  auto b = NewWindow(second, 48, 48);
  auto centreIsRed = [](vtkRenderWindow* window, const char* what) {
    window->Render();
    const int* size = window->GetSize();
    const auto p = Pixel(window, size[0] / 2, size[1] / 2);
    EXPECT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 0)
      << what << ": " << p[0] << "," << p[1] << "," << p[2];
  };
  centreIsRed(a, "first window");
  centreIsRed(b, "second window");
  centreIsRed(a, "first window again");
  first->RemoveActor(actor);
  a->Render();
  EXPECT_EQ(Pixel(a, 32, 32)[0], 0) << "removed: the background";
  first->AddActor(actor);
  centreIsRed(a, "put back");
  a->SetSize(1, 1);
  a->Render();
  a->SetSize(64, 64);
  centreIsRed(a, "after 1x1");
  centreIsRed(b, "the second window after the first's resizes");
  EXPECT_EQ(messages.Errors(), 0) << messages.Text();
  b->Finalize();
  a->Finalize();
}

TEST(EffectFramework, AStackAndItsEffectsGoWithTheirActor)
{
  // VTK 9.1's RenderPasses() key takes two references and gives one back
  // when the actor's keys are destroyed: the stack (and its effects) leaked
  // (LeakSanitizer). Now both go with the actor, and a detached stack too.
  vtkWeakPointer<vtkFXEffectStack> stack;
  vtkWeakPointer<vtkFXEffect> effect;
  {
    vtkNew<vtkActor> actor;
    vtkNew<vtkFXSilhouetteEffect> silhouette;
    stack = vtkFXEffectStack::For(actor);
    stack->AddEffect(silhouette);
    effect = silhouette.Get();
  }
  EXPECT_EQ(stack, nullptr) << "the stack outlived its actor";
  EXPECT_EQ(effect, nullptr) << "the effect outlived its actor";
  {
    vtkNew<vtkActor> actor;
    stack = vtkFXEffectStack::For(actor);
    vtkFXEffectStack::Detach(actor);
    EXPECT_EQ(stack, nullptr) << "detached: nothing holds the stack";
    EXPECT_EQ(vtkFXEffectStack::Find(actor), nullptr);
  } // and the actor's death after Detach must not touch the stack again
}

// vtkAssembly gives each part the assembly's property keys as it draws it: a part's effects
// live in the assembly's keys (issue 36: they were dropped silently), whether the part joined
// the assembly before its effects or after, at any depth; the other parts draw as VTK draws
// them; Detach gives the part VTK's own picture back.
TEST(EffectFramework, AssemblyPartsKeepTheirEffectsAndOnlyTheirs)
{
  using Picture = std::vector<unsigned char>;
  auto read = [](vtkRenderWindow* window) {
    vtkNew<vtkUnsignedCharArray> rgba;
    window->GetRGBACharPixelData(0, 0, 79, 39, 0, rgba);
    return Picture(rgba->GetPointer(0), rgba->GetPointer(0) + 80 * 40 * 4);
  };
  // pixels that differ in the left (x < 40) and the right half
  auto changed = [](const Picture& a, const Picture& b) {
    std::pair<int, int> n{ 0, 0 };
    for (size_t i = 0; i < a.size(); i += 4)
    {
      const bool differs = a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
      (((i / 4) % 80) < 40 ? n.first : n.second) += differs ? 1 : 0;
    }
    return n;
  };
  for (const char* order : { "parts first", "effect first", "nested, effect first" })
  {
    const std::string how = order;
    auto left = NewSphereActor(32, 0.9, 0.6, 0.3);
    auto right = NewSphereActor(32, 0.3, 0.6, 0.9);
    left->SetPosition(-0.6, 0, 0);
    right->SetPosition(0.6, 0, 0);
    vtkNew<vtkAssembly> assembly, inner;
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(assembly);
    auto window = NewWindow(renderer, 80, 40);
    vtkNew<vtkFXToonEffect> toon;
    toon->SetNumberOfBands(2);
    auto assemble = [&] {
      if (how.rfind("nested", 0) == 0)
      {
        inner->AddPart(left);
        assembly->AddPart(inner);
      }
      else
      {
        assembly->AddPart(left);
      }
      assembly->AddPart(right);
    };
    if (how == "parts first")
    {
      assemble();
    }
    CapturedMessages messages;
    vtkFXEffectStack* stack = vtkFXEffectStack::For(left);
    stack->AddEffect(toon);
    toon->EnabledOff();
    if (how != "parts first")
    {
      assemble();
    }
    renderer->ResetCamera();
    window->Render();
    const Picture plain = read(window);
    toon->EnabledOn();
    window->Render();
    const Picture with = read(window);
    const auto n = changed(plain, with);
    EXPECT_GT(n.first, 100) << how << ": the left part's toon bands (172 of its ~700 pixels)";
    EXPECT_EQ(n.second, 0) << how << ": the right part is drawn as VTK draws it";
    EXPECT_EQ(vtkFXEffectStack::Find(left), stack) << how;
    EXPECT_EQ(vtkFXEffectStack::Find(right), nullptr) << how;
    vtkFXEffectStack::Detach(left);
    window->Render();
    EXPECT_EQ(changed(plain, read(window)), std::make_pair(0, 0)) << how << ": detached";
    EXPECT_EQ(messages.Errors() + messages.Warnings(), 0) << how << messages.Text();
    window->Finalize();
  }
}
