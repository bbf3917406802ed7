#include "vtkFXEffectStack.h"

#include "vtkCallbackCommand.h" // leaving a dying actor
#include "vtkCollection.h"      // GetEnabledEffects
#include "vtkCommand.h"         // DeleteEvent

#include "vtkActor.h"                          // the actor given to the effects
#include "vtkFXCommonFunctions.h"              // GLSL: vtkfxSafeNormalize
#include "vtkFXEffect.h"                       // the effects
#include "vtkFXPolyDataMapper.h"               // merges its effects with the actor's
#include "vtkFXTriangleCopyGS.h"               // GLSL: the geometry shader for triangle copies
#include "vtkInformation.h"                    // the actor's property keys
#include "vtkInformationObjectBaseVectorKey.h" // RenderPasses()
#include "vtkObjectFactory.h"                  // for vtkStandardNewMacro
#include "vtkPointData.h"                      // does the input have point normals
#include "vtkPolyData.h"                       // the mapper's input
#include "vtkPolyDataMapper.h"                 // the mapper's input
#include "vtkProperty.h"                       // flat interpolation drops normals
#include "vtkRenderWindow.h"                   // whose context is current
#include "vtkRenderer.h"                       // the renderer drawing the actor, for its camera
#include "vtkShader.h"                         // the trial compile
#include "vtkShaderProgram.h"                  // Substitute, uniforms
#include "vtk_glew.h"                          // the viewport, to tell renderers apart

#include <algorithm>  // std::find
#include <functional> // std::hash
#include <sstream>    // code and messages

vtkStandardNewMacro(vtkFXEffectStack);

namespace
{
// The private tags, each inserted on a line of its own next to a VTK tag.
const char* const VertexDec = "//VTKFX::Dec";
const char* const VertexImpl = "//VTKFX::Impl";
const char* const FragmentDec = "//VTKFX::Dec";
const char* const FragmentUniformFlow = "//VTKFX::UniformFlow::Impl";
const char* const FragmentEarly = "//VTKFX::Early::Impl";
const char* const FragmentPreLight = "//VTKFX::PreLight::Impl";
const char* const FragmentPostLight = "//VTKFX::PostLight::Impl";
const char* const GeometryDec = "//VTKFX::Dec";
const char* const GeometryImpl = "//VTKFX::Impl";
const char* const GeometryCopyImpl = "//VTKFX::CopyImpl";

bool Has(const std::string& source, const std::string& text)
{
  return source.find(text) != std::string::npos;
}

// Inserts `tag` on its own line before or after VTK's `anchor`.
bool InsertTag(std::string& source, const std::string& anchor, const char* tag, bool after)
{
  const std::string replacement = after ? anchor + "\n" + tag : std::string(tag) + "\n" + anchor;
  return vtkShaderProgram::Substitute(source, anchor, replacement, false);
}

// Replaces a private tag with code, or removes the tag and its line break.
void FillTag(std::string& source, const char* tag, const std::string& code)
{
  if (code.empty())
  {
    if (!vtkShaderProgram::Substitute(source, std::string("\n") + tag, "", false))
    {
      vtkShaderProgram::Substitute(source, std::string(tag) + "\n", "", false);
    }
    return;
  }
  vtkShaderProgram::Substitute(source, tag, code, false);
}

void RemoveAllTags(std::string& vs, std::string& gs, std::string& fs)
{
  for (const char* tag : { VertexDec, VertexImpl })
  {
    FillTag(vs, tag, "");
  }
  for (const char* tag :
    { FragmentDec, FragmentUniformFlow, FragmentEarly, FragmentPreLight, FragmentPostLight })
  {
    FillTag(fs, tag, "");
  }
  for (const char* tag : { GeometryDec, GeometryImpl })
  {
    FillTag(gs, tag, "");
  }
  if (Has(gs, GeometryCopyImpl))
  {
    gs.clear(); // the stack's own geometry shader goes with the effects
  }
}

// What the shader cache does last (vtkOpenGLShaderCache::ReplaceShaderValues
// in VTK 9.1), so that the trial compile sees what the driver will see.
std::string FinalSource(std::string source, vtkShader::Type type, bool geometryShader)
{
  std::string version = "#version 150\n#define highp\n#define mediump\n#define lowp\n";
  if (type == vtkShader::Vertex)
  {
    version += "#define attribute in\n#define varying out\n";
  }
  else if (type == vtkShader::Fragment)
  {
    version += "#define varying in\n#define texelFetchBuffer texelFetch\n"
               "#define texture1D texture\n#define texture2D texture\n#define texture3D texture\n";
  }
  vtkShaderProgram::Substitute(source, "//VTK::System::Dec", version, false);
  if (type == vtkShader::Fragment)
  {
    if (geometryShader)
    {
      vtkShaderProgram::Substitute(source, "VSOut", "GSOut", true);
    }
    std::string outputs;
    for (int i = 0; Has(source, "gl_FragData[" + std::to_string(i) + "]"); ++i)
    {
      const std::string name = "fragOutput" + std::to_string(i);
      vtkShaderProgram::Substitute(source, "gl_FragData[" + std::to_string(i) + "]", name, true);
      outputs += "out vec4 " + name + ";\n";
    }
    vtkShaderProgram::Substitute(source, "//VTK::Output::Dec", outputs, false);
  }
  return source;
}

// The uniform prefix of the i-th enabled effect, made once: SetShaderParameters
// runs on every draw.
const std::string& Prefix(size_t i)
{
  static std::vector<std::string> prefixes;
  while (prefixes.size() <= i)
  {
    prefixes.push_back("vtkfx" + std::to_string(prefixes.size()) + "_");
  }
  return prefixes[i];
}

std::string Declare(const std::string& source, const std::string& declaration)
{
  // VTK declares e.g. "uniform mat4 MCVCMatrix;" only when it needs it.
  return Has(source, declaration) ? std::string() : declaration + "\n";
}
}

//------------------------------------------------------------------------------
vtkFXEffectStack::vtkFXEffectStack()
{
  this->ListTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXEffectStack::~vtkFXEffectStack()
{
  this->RemoveAllEffects();
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::Find(vtkProp* prop)
{
  vtkInformation* info = prop ? prop->GetPropertyKeys() : nullptr;
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return nullptr;
  }
  const int n = info->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    if (auto* stack =
          vtkFXEffectStack::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i)))
    {
      return stack;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::For(vtkActor* actor)
{
  if (!actor)
  {
    vtkGenericWarningMacro(<< "vtkFXEffectStack::For: no actor given");
    return nullptr;
  }
  if (vtkFXEffectStack* existing = vtkFXEffectStack::Find(actor))
  {
    return existing;
  }
  vtkInformation* info = actor->GetPropertyKeys();
  if (!info)
  {
    vtkNew<vtkInformation> keys;
    actor->SetPropertyKeys(keys);
    info = keys;
  }
  vtkNew<vtkFXEffectStack> stack;
  stack->Owner = actor;
  info->Append(vtkOpenGLRenderPass::RenderPasses(), stack);
  // VTK 9.1's vtkInformationObjectBaseVectorKey::Append takes two references;
  // Remove(info, value) gives both back, but destroying the information gives
  // back one, so a stack left on a dying actor leaked (LeakSanitizer). The
  // stack takes itself off when the actor goes, if no other prop shares the
  // actor's keys (vtkProp::ShallowCopy shares them).
  vtkNew<vtkCallbackCommand> release;
  release->SetClientData(stack);
  release->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    vtkInformation* keys = static_cast<vtkProp*>(caller)->GetPropertyKeys();
    if (keys && keys->GetReferenceCount() == 1)
    {
      keys->Remove(vtkOpenGLRenderPass::RenderPasses(), static_cast<vtkFXEffectStack*>(self));
    }
  });
  stack->OwnerObserver = actor->AddObserver(vtkCommand::DeleteEvent, release);
  actor->Modified();
  return stack;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Detach(vtkActor* actor)
{
  vtkFXEffectStack* stack = vtkFXEffectStack::Find(actor);
  if (!stack)
  {
    return;
  }
  actor->RemoveObserver(stack->OwnerObserver); // the stack leaves by Remove, balanced
  stack->OwnerObserver = 0;
  vtkInformation* info = actor->GetPropertyKeys();
  info->Remove(vtkOpenGLRenderPass::RenderPasses(), stack);
  if (info->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    info->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
  actor->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::ListModified()
{
  this->ListTime.Modified();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::AddEffect(vtkFXEffect* effect)
{
  this->InsertEffect(this->GetNumberOfEffects(), effect);
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::InsertEffect(int index, vtkFXEffect* effect)
{
  if (!effect)
  {
    vtkErrorMacro(<< "InsertEffect: no effect given");
    return;
  }
  effect->Register(this);
  this->RemoveEffect(effect);
  index = std::max(0, std::min(index, this->GetNumberOfEffects()));
  this->Effects.insert(this->Effects.begin() + index, effect);
  this->ListModified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveEffect(vtkFXEffect* effect)
{
  auto it = std::find(this->Effects.begin(), this->Effects.end(), effect);
  if (it != this->Effects.end())
  {
    this->Effects.erase(it);
    effect->UnRegister(this);
    this->ListModified();
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveAllEffects()
{
  while (!this->Effects.empty())
  {
    this->RemoveEffect(this->Effects.back());
  }
}

//------------------------------------------------------------------------------
vtkFXEffect* vtkFXEffectStack::GetEffect(int index) const
{
  return index >= 0 && index < this->GetNumberOfEffects() ? this->Effects[index] : nullptr;
}

//------------------------------------------------------------------------------
std::vector<vtkFXEffect*> vtkFXEffectStack::EnabledEffects() const
{
  std::vector<vtkFXEffect*> enabled;
  for (vtkFXEffect* effect : this->Effects)
  {
    if (effect->GetEnabled())
    {
      enabled.push_back(effect);
    }
  }
  return enabled;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFXEffectStack::GetShaderStageMTime()
{
  vtkMTimeType time = this->ListTime.GetMTime();
  for (vtkFXEffect* effect : this->Effects)
  {
    time = std::max(time, effect->GetCodeMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Render(const vtkRenderState*)
{
  vtkErrorMacro(<< "a vtkFXEffectStack belongs to an actor (vtkFXEffectStack::For(actor)), "
                   "not to vtkRenderer::SetPass");
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PreReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!vtkFXPolyDataMapper::SafeDownCast(mapper)) // that mapper merges the effects itself
  {
    this->Pre(this->EnabledEffects(), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Pre(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (effects.empty())
  {
    return; // VTK's own shaders, untouched
  }
  // A copy of every triangle needs a geometry shader taking triangles: only
  // for surfaces of polygons alone (VTK draws lines, vertices, wireframes and
  // edges with the same templates, or with its own geometry shader).
  auto* actor = vtkActor::SafeDownCast(prop);
  auto* polyMapper = vtkPolyDataMapper::SafeDownCast(mapper);
  vtkPolyData* input = polyMapper ? polyMapper->GetInput() : nullptr;
  if (gs.empty() && actor && input)
  {
    bool copy = false;
    for (vtkFXEffect* effect : effects)
    {
      copy = copy || effect->GetDrawsTriangleCopy(actor, input);
    }
    vtkProperty* property = actor->GetProperty();
    const bool trianglesOnly = input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0 &&
      property->GetRepresentation() == VTK_SURFACE && !property->GetEdgeVisibility() &&
      !property->GetVertexVisibility();
    if (copy && trianglesOnly)
    {
      gs = vtkFXTriangleCopyGS;
    }
  }
  bool ok = InsertTag(vs, "//VTK::CustomUniforms::Dec", VertexDec, true) &&
    InsertTag(vs, "//VTK::CustomEnd::Impl", VertexImpl, false) &&
    InsertTag(fs, "//VTK::CustomUniforms::Dec", FragmentDec, true) &&
    InsertTag(fs, "//VTK::UniformFlow::Impl", FragmentUniformFlow, true) &&
    InsertTag(fs, FragmentUniformFlow, FragmentEarly, true) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPreLight, false) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPostLight, true);
  if (ok && !gs.empty())
  {
    ok = InsertTag(gs, "//VTK::Output::Dec", GeometryDec, true) &&
      InsertTag(gs, "//VTK::Picking::Impl", GeometryImpl, true);
  }
  if (!ok)
  {
    vtkErrorMacro(<< "the actor's shader templates lack VTK's tags (replaced whole by a "
                     "vtkShaderProperty?): its effects are left out");
    RemoveAllTags(vs, gs, fs);
  }
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!vtkFXPolyDataMapper::SafeDownCast(mapper))
  {
    this->Post(this->EnabledEffects(), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Post(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (effects.empty() || !Has(fs, FragmentPreLight))
  {
    return;
  }
  auto* actor = vtkActor::SafeDownCast(prop);

  // What VTK generated for this draw.
  vtkFXShaderCode::Context context;
  // VTK 9.1 may declare light uniforms for unlit actors too; the specular
  // material appears only when it computes lighting
  context.Lit =
    Has(fs, "uniform vec3 lightColor0") && Has(fs, "uniform float specularPowerUniform;");
  context.GeometryShader = !gs.empty();
  while (Has(fs, "uniform vec3 lightColor" + std::to_string(context.NumberOfLights) + ";"))
  {
    ++context.NumberOfLights;
  }
  context.LightComplexity = !context.Lit         ? 0
    : Has(fs, "uniform vec3 lightPositionVC0;")  ? 3
    : Has(fs, "uniform vec3 lightDirectionVC0;") ? 2
                                                 : 1;
  // VTK 9.1's Color::Impl: a colour texture or cell scalars in texColor,
  // point scalars in vertexColorVSOutput (renamed by the cache with a GS).
  context.ScalarColor = Has(fs, "vec4 texColor =") ? "texColor"
    : Has(fs, "vertexColorVSOutput.rgb;")          ? "vertexColorVSOutput"
                                                   : "";
  context.Edges = Has(fs, "float emix =");
  context.TriangleCopy = Has(gs, GeometryCopyImpl);
  auto* polyMapper = vtkPolyDataMapper::SafeDownCast(mapper);
  vtkPolyData* input = polyMapper ? polyMapper->GetInput() : nullptr;
  context.PointNormals = input && input->GetPointData()->GetNormals() &&
    !(actor && actor->GetProperty()->GetInterpolation() == VTK_FLAT);
  // Lit shaders already interpolate the view-space position and normal: reuse them.
  const bool vtkPosition =
    Has(vs, "out vec4 vertexVCVSOutput;") && Has(fs, "in vec4 vertexVCVSOutput;");
  const bool vtkNormal = context.PointNormals && Has(vs, "out vec3 normalVCVSOutput;") &&
    Has(fs, "in vec3 normalVCVSOutput;");
  context.NormalFlippedOnBackFaces = vtkNormal;
  context.PositionVC = vtkPosition ? "vertexVCVSOutput.xyz" : "vtkfxPositionVCVSOutput";

  vtkFXShaderCode merged;
  std::ostringstream names;
  for (size_t i = 0; i < effects.size(); ++i)
  {
    context.Prefix = Prefix(i);
    vtkFXShaderCode code;
    effects[i]->GetShaderCode(context, code);
    merged.Append(code);
    names << (i ? ", " : "") << effects[i]->GetEffectName();
  }
  const bool normalVarying = merged.RequireNormal && context.PointNormals;
  const bool positionVarying =
    merged.RequireView || (merged.RequireNormal && !context.PointNormals);
  const std::string positionName = vtkPosition ? "vertexVCVSOutput" : "vtkfxPositionVCVSOutput";
  const std::string normalName = vtkNormal ? "normalVCVSOutput" : "vtkfxNormalVCVSOutput";
  std::vector<vtkFXShaderCode::Varying> varyings = merged.Varyings;
  if (normalVarying && !vtkNormal)
  {
    varyings.push_back({ "vec3", "vtkfxNormalVC" });
  }
  if (positionVarying && !vtkPosition)
  {
    varyings.push_back({ "vec3", "vtkfxPositionVC" }); // w is 1: three floats to interpolate
  }
  std::string functions = std::string(vtkFXCommonFunctions) + "\n";
  for (const auto& function : merged.Functions)
  {
    functions += function.second + "\n";
  }

  // Vertex shader.
  std::ostringstream vdec, vimpl;
  vdec << "// vtkfx: " << names.str() << "\n";
  const bool vertexPosition =
    (positionVarying && !vtkPosition) || (merged.RequireView && merged.RequireVertexValues);
  if (vertexPosition)
  {
    vdec << Declare(vs, "uniform mat4 MCVCMatrix;");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    vdec << Declare(vs, "uniform int cameraParallel;");
  }
  if (normalVarying && !vtkNormal)
  {
    vdec << Declare(vs, "in vec3 normalMC;") << Declare(vs, "uniform mat3 normalMatrix;");
  }
  for (const auto& v : varyings)
  {
    vdec << "out " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  vdec << functions << merged.VertexDeclarations;
  vimpl << "  // vtkfx: " << names.str() << "\n";
  if (vertexPosition)
  {
    vimpl << (vtkPosition ? "  vec4 vtkfxPosVC = vertexVCVSOutput;\n"
                          : "  vec4 vtkfxPosVC = MCVCMatrix * vertexMC;\n");
  }
  if (positionVarying && !vtkPosition)
  {
    vimpl << "  vtkfxPositionVCVSOutput = vtkfxPosVC.xyz;\n";
  }
  if (normalVarying && !vtkNormal)
  {
    vimpl << "  vtkfxNormalVCVSOutput = normalMatrix * normalMC;\n";
  }
  if (merged.RequireNormal && merged.RequireVertexValues)
  {
    vimpl << (normalVarying ? "  vec3 vtkfxN = " + normalName +
          ";\n"
          "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n"
                            : "  vec3 vtkfxN = vec3(0.0, 0.0, 1.0);\n"
                              "  bool vtkfxHasN = false; // no point normals\n");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    // under parallel projection the viewer is along +z, not at the camera position
    vimpl << "  vec3 vtkfxV = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -vtkfxPosVC.xyz;\n"
             "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  vimpl << merged.VertexImpl;

  // Fragment shader.
  std::ostringstream fdec, fflow, fearly, fpre, fpost;
  fdec << "// vtkfx: " << names.str() << "\n";
  if (merged.RequireView)
  {
    fdec << Declare(fs, "uniform int cameraParallel;");
  }
  for (const auto& v : varyings)
  {
    fdec << "in " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  if (context.TriangleCopy)
  {
    fdec << "flat in int vtkfxCopyVSOutput; // 1 on the triangle copy\n";
  }
  fdec << functions << merged.FragmentDeclarations;
  if (merged.RequireNormal && !context.PointNormals)
  {
    // derivatives only in uniform control flow, before any discard
    fflow << "  vec3 vtkfxFdx = dFdx(" << positionName << ".xyz);\n"
          << "  vec3 vtkfxFdy = dFdy(" << positionName << ".xyz);\n";
  }
  fearly << merged.FragmentEarly;
  fpre << "  // vtkfx: " << names.str() << "\n";
  if (merged.RequireNormal)
  {
    fpre << (normalVarying
                ? "  vec3 vtkfxNRaw = " + normalName + ";\n"
                : std::string("  vec3 vtkfxNRaw = cross(vtkfxFdx, vtkfxFdy); // face normal\n"))
         << "  vec3 vtkfxN = vtkfxNRaw;\n"
            "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n";
  }
  if (merged.RequireView)
  {
    fpre << "  vec3 vtkfxVRaw = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -" << positionName
         << ".xyz;\n"
            "  vec3 vtkfxV = vtkfxVRaw;\n"
            "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  fpre << merged.FragmentPreLight;
  fpost << merged.FragmentPostLight;

  // Geometry shader (edges shown): pass every varying through.
  std::ostringstream gdec, gimpl;
  for (const auto& v : varyings)
  {
    gdec << "in " << v.Type << " " << v.Name << "VSOutput[];\nout " << v.Type << " " << v.Name
         << "GSOutput;\n";
    gimpl << "    " << v.Name << "GSOutput = " << v.Name << "VSOutput[i];\n";
  }

  std::string newVS = vs, newGS = gs, newFS = fs;
  FillTag(newVS, VertexDec, vdec.str());
  FillTag(newVS, VertexImpl, vimpl.str());
  FillTag(newFS, FragmentDec, fdec.str());
  FillTag(newFS, FragmentUniformFlow, fflow.str());
  FillTag(newFS, FragmentEarly, fearly.str());
  FillTag(newFS, FragmentPreLight, fpre.str());
  FillTag(newFS, FragmentPostLight, fpost.str());
  if (context.TriangleCopy)
  {
    gdec << merged.GeometryDeclarations;
  }
  FillTag(newGS, GeometryDec, gdec.str());
  FillTag(newGS, GeometryImpl, gimpl.str());
  FillTag(newGS, GeometryCopyImpl, merged.GeometryCopyImpl);

  // Compile each new configuration once before VTK does; on failure, report
  // and draw the actor without effects.
  const size_t key = std::hash<std::string>()(newVS + "\x1f" + newGS + "\x1f" + newFS);
  bool usable = this->Compiled.count(key) > 0;
  if (!usable && !this->Failed.count(key))
  {
    std::string stage, log;
    usable = this->TestCompile(newVS, newGS, newFS, stage, log);
    if (usable)
    {
      this->Compiled.insert(key);
    }
    else
    {
      this->Failed.insert(key);
      vtkErrorMacro(<< "effects [" << names.str() << "] on " << prop->GetClassName() << " (" << prop
                    << "): the " << stage
                    << " shader failed to compile, so the actor is drawn without them."
                    << " GLSL log:\n"
                    << log);
    }
  }
  if (!usable)
  {
    RemoveAllTags(vs, gs, fs);
    return;
  }
  vs = newVS;
  gs = newGS;
  fs = newFS;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::TestCompile(const std::string& vs, const std::string& gs,
  const std::string& fs, std::string& stage, std::string& log) const
{
  const struct
  {
    vtkShader::Type Type;
    const std::string* Source;
    const char* Name;
  } stages[] = { { vtkShader::Vertex, &vs, "vertex" }, { vtkShader::Geometry, &gs, "geometry" },
    { vtkShader::Fragment, &fs, "fragment" } };
  for (const auto& s : stages)
  {
    if (s.Source->empty())
    {
      continue;
    }
    vtkNew<vtkShader> shader;
    shader->SetType(s.Type);
    shader->SetSource(FinalSource(*s.Source, s.Type, !gs.empty()));
    if (!shader->Compile())
    {
      stage = s.Name;
      log = shader->GetError();
      return false;
    }
    shader->Cleanup();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  if (!vtkFXPolyDataMapper::SafeDownCast(mapper))
  {
    vtkFXEffectStack::SetUniforms(this->EnabledEffects(), program, prop, nullptr, this->Owner);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetUniforms(const std::vector<vtkFXEffect*>& effects,
  vtkShaderProgram* program, vtkProp* prop, vtkRenderer* renderer, vtkProp* owner)
{
  // A prop in no renderer is drawn on behalf of the stack's owner (a
  // vtkFollower's device actor, which has no mapper of its own either): the
  // effects then see the owner, with its mapper, input and renderers.
  auto inRenderer = [](vtkProp* p) {
    for (int c = 0; p && c < p->GetNumberOfConsumers(); ++c)
    {
      if (vtkRenderer::SafeDownCast(p->GetConsumer(c)))
      {
        return true;
      }
    }
    return false;
  };
  vtkProp* holder = !inRenderer(prop) && inRenderer(owner) ? owner : prop;
  auto* actor = vtkActor::SafeDownCast(holder);
  for (size_t i = 0; i < effects.size(); ++i)
  {
    effects[i]->SetUniforms(program, Prefix(i), actor);
  }
  // The renderer drawing the prop, for effects that need its camera: VTK's
  // render-pass hook does not pass it, but a renderer is a consumer of the
  // props it holds (vtkViewport::AddViewProp). A prop in several renderers:
  // one of the window whose context is current, whose viewport is GL's now
  // (by size alone inside a framebuffer pass, which draws at its own origin).
  if (!renderer && holder)
  {
    std::vector<vtkRenderer*> renderers, all;
    for (int c = 0; c < holder->GetNumberOfConsumers(); ++c)
    {
      if (auto* r = vtkRenderer::SafeDownCast(holder->GetConsumer(c)))
      {
        all.push_back(r);
        if (r->GetRenderWindow() && r->GetRenderWindow()->IsCurrent())
        {
          renderers.push_back(r);
        }
      }
    }
    if (renderers.empty())
    {
      renderers = all;
    }
    renderer = renderers.empty() ? nullptr : renderers[0];
    if (renderers.size() > 1)
    {
      GLint viewport[4] = { 0, 0, 0, 0 };
      glGetIntegerv(GL_VIEWPORT, viewport);
      int bySize = -1;
      for (size_t k = 0; k < renderers.size(); ++k)
      {
        int w, h, x, y;
        renderers[k]->GetTiledSizeAndOrigin(&w, &h, &x, &y);
        if (w == viewport[2] && h == viewport[3])
        {
          if (x == viewport[0] && y == viewport[1])
          {
            renderer = renderers[k];
            bySize = -2;
            break;
          }
          bySize = bySize == -1 ? static_cast<int>(k) : bySize;
        }
      }
      if (bySize >= 0)
      {
        renderer = renderers[bySize];
      }
    }
  }
  for (size_t i = 0; renderer && i < effects.size(); ++i)
  {
    effects[i]->SetRendererUniforms(program, Prefix(i), actor, renderer);
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effects (" << this->Effects.size() << ", in composition order):\n";
  for (vtkFXEffect* effect : this->Effects)
  {
    os << indent.GetNextIndent() << effect->GetEffectName()
       << (effect->GetEnabled() ? "" : " (off)") << "\n";
  }
  os << indent << "NumberOfFailedConfigurations: " << this->Failed.size() << "\n";
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::GetEnabledEffects(vtkCollection* effects) const
{
  effects->RemoveAllItems();
  for (vtkFXEffect* effect : this->EnabledEffects())
  {
    effects->AddItem(effect);
  }
}
