#include "vtkFXShaderComposer.h"

#include "vtkActor.h"             // the actor given to the effects
#include "vtkFXCommonFunctions.h" // GLSL: vtkfxSafeNormalize
#include "vtkFXDrawScale.h"       // DrawnPolyData
#include "vtkFXEffect.h"          // the effects
#include "vtkFXShaderCode.h"      // what the effects give
#include "vtkFXTriangleCopyGS.h"  // GLSL: the geometry shader for triangle copies
#include "vtkGlyph3DMapper.h"     // instances' colours
#include "vtkNew.h"               // the trial compile's shaders
#include "vtkPointData.h"         // does the input have point normals
#include "vtkPolyData.h"          // the mapper's input
#include "vtkProperty.h"          // representation, interpolation
#include "vtkShader.h"            // the trial compile
#include "vtkShaderProgram.h"     // Substitute

#include <sstream> // code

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
const char* const FragmentFinal = "//VTKFX::Final::Impl";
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
  for (const char* tag : { FragmentDec, FragmentUniformFlow, FragmentEarly, FragmentPreLight,
         FragmentPostLight, FragmentFinal })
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

std::string Declare(const std::string& source, const std::string& declaration)
{
  // VTK declares e.g. "uniform mat4 MCVCMatrix;" only when it needs it.
  return Has(source, declaration) ? std::string() : declaration + "\n";
}

// What VTK generated for this draw, as the effects and the stack need it.
struct VTKShaders
{
  vtkFXShaderCode::Context Context;
  // the vertex shader's model-space values: a glyph instance's placed in the
  // actor's model coordinates by its matrix (GCMCMatrix), which turns normals
  // by its inverse transpose and tangents by itself
  std::string PositionMC = "vertexMC", NormalMC = "normalMC", TangentMC = "tangentMC";
  bool Position = false;      // VTK interpolates vertexVCVSOutput (lit shaders)
  bool Normal = false;        // VTK interpolates normalVCVSOutput (lit, point normals)
  bool ViewFromPixel = false; // V from the pixel pays (ActiveEffects), if the effects allow
};

// Glyph instances carry a colour each (vertexColorVSOutput): their point's
// scalar colour, or the actor's colour in bytes where the glyph mapper maps no
// scalars (vtkOpenGLGlyph3DMapper::Render, VTK 9.1 to 9.3). True for anything
// but instances.
bool GlyphsColoredByScalars(const std::string& vs, vtkActor* actor)
{
  auto* glyphs = vtkGlyph3DMapper::SafeDownCast(actor ? actor->GetMapper() : nullptr);
  if (std::string(vtkfx::ShaderComposer::ModelPosition(vs)) == "vertexMC" || !glyphs)
  {
    return true;
  }
  if (!glyphs->GetScalarVisibility())
  {
    return false;
  }
  vtkDataSet* input = glyphs->GetInput();
  int cellFlag = 0;
  return !input || // composite input: per block, kept as scalars
    vtkAbstractMapper::GetScalars(input, glyphs->GetScalarMode(), glyphs->GetArrayAccessMode(),
      glyphs->GetArrayId(), glyphs->GetArrayName(), cellFlag) != nullptr;
}

// Stage 1, the one place that reads the text VTK generated. Written for the
// shaders of VTK 9.1's vtkOpenGLPolyDataMapper; with another VTK it checks
// that what it reads is still there, and says what is not.
bool ReadVTKShaders(const std::string& vs, const std::string& gs, const std::string& fs,
  vtkAbstractMapper* mapper, vtkActor* actor, VTKShaders& out, std::string& problem)
{
  // the variables effects write and read, which every fragment shader VTK
  // 9.1 generates declares (Color::Dec, Light::Impl)
  for (const char* needed :
    { "vec3 ambientColor", "vec3 diffuseColor", "float opacity", "gl_FragData[0] =" })
  {
    if (!Has(fs, needed))
    {
      problem = std::string("VTK's fragment shader has no \"") + needed + "\"";
      return false;
    }
  }
  vtkFXShaderCode::Context& context = out.Context;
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
  // Color::Impl: a colour texture or cell scalars in texColor, point scalars
  // in vertexColorVSOutput (renamed by the cache with a geometry shader)
  context.ScalarColor = Has(fs, "vec4 texColor =") ? "texColor"
    : Has(fs, "vertexColorVSOutput.rgb;")          ? "vertexColorVSOutput"
                                                   : "";
  // VTK 9.1 to 9.3: point scalars (vertexColorVSOutput = scalarColor) and
  // instances (vertexColorVSOutput =  glyphColor) multiply their alpha in
  if (Has(vs, "vertexColorVSOutput =") && context.ScalarColor == "vertexColorVSOutput")
  {
    context.VertexOpacity = "(opacityUniform * vertexColorVSOutput.a)";
  }
  if (!GlyphsColoredByScalars(vs, actor))
  {
    context.ScalarColor.clear(); // the instances' colour is the actor's: a plain material
  }
  context.Edges = Has(fs, "float emix =");
  context.TriangleCopy = Has(gs, GeometryCopyImpl);
  vtkPolyData* input = vtkfx::DrawnPolyData(mapper);
  context.PointNormals = input && input->GetPointData()->GetNormals() &&
    !(actor && actor->GetProperty()->GetInterpolation() == VTK_FLAT);
  vtkDataArray* tangents = input ? input->GetPointData()->GetTangents() : nullptr;
  context.PointTangents = tangents && tangents->IsA("vtkFloatArray") &&
    tangents->GetNumberOfComponents() == 3; // what VTK 9.1's VBO takes as tangentMC
  // lit shaders already interpolate the view-space position and normal
  out.Position = Has(vs, "out vec4 vertexVCVSOutput;") && Has(fs, "in vec4 vertexVCVSOutput;");
  out.Normal = context.PointNormals && Has(vs, "out vec3 normalVCVSOutput;") &&
    Has(fs, "in vec3 normalVCVSOutput;");
  // VTK 9.1 negates its normal on back faces
  context.NormalFlippedOnBackFaces = out.Normal;
  context.PositionVC = out.Position ? "vertexVCVSOutput.xyz" : "vtkfxPositionVCVSOutput";
  out.PositionMC = vtkfx::ShaderComposer::ModelPosition(vs);
  if (out.PositionMC != "vertexMC")
  {
    out.NormalMC = "(transpose(inverse(mat3(GCMCMatrix))) * normalMC)";
    out.TangentMC = "(mat3(GCMCMatrix) * tangentMC)";
  }
  return true;
}

// Stage 2: every effect's code, in order, and what the merged code asks for.
// The fragment shader needs N (V) where an effect asks for it other than in
// the vertex shader alone (vtkFXShaderCode::VertexValuesOnly).
struct FragmentNeeds
{
  bool Normal = false, View = false;
};

vtkFXShaderCode CollectCode(const std::vector<vtkFXEffect*>& effects,
  const std::vector<int>& variants, vtkFXShaderCode::Context context, std::string& names,
  FragmentNeeds& fragment)
{
  vtkFXShaderCode merged;
  for (size_t i = 0; i < effects.size(); ++i)
  {
    context.Prefix = vtkfx::ShaderComposer::Prefix(i);
    context.Variant = variants[i];
    context.PerVertex = variants[i] != 0;
    vtkFXShaderCode code;
    effects[i]->GetShaderCode(context, code);
    if (!(code.VertexValuesOnly && code.RequireVertexValues))
    {
      fragment.Normal = fragment.Normal || code.RequireNormal || code.RequireSeenNormal;
      fragment.View = fragment.View || code.RequireView || code.RequireSeenNormal;
    }
    merged.Append(code);
    names += (i ? ", " : "") + std::string(effects[i]->GetEffectName());
  }
  if (merged.RequireSeenNormal)
  {
    merged.RequireNormal = merged.RequireView = merged.RequireSide = true;
  }
  return merged;
}

// Stage 3: how the shared values are had, from VTK's values or the stack's.
struct SharedValues
{
  bool FragmentNormal;        // the fragment shader has vtkfxN
  bool FragmentView;          // ... and vtkfxV
  bool NormalVarying;         // the normal is interpolated (point normals)
  bool VertexNormal;          // the vertex shader reads the point normal
  bool ViewFromPixelPossible; // the effects need V alone: V could come from the pixel
  bool ViewFromPixel;         // V from gl_FragCoord (vtkfxPixelRay), not from the position
  bool PositionVarying;       // the view-space position is needed in the fragment shader
  bool VertexPosition;        // the vertex shader computes vtkfxPosVC
  std::string PositionName, NormalName;
  std::vector<vtkFXShaderCode::Varying> Varyings; // the effects' and the stack's own
  std::string Functions;
};

SharedValues PlanSharedValues(
  const vtkFXShaderCode& merged, const FragmentNeeds& fragment, const VTKShaders& vtk)
{
  SharedValues plan;
  const bool pointNormals = vtk.Context.PointNormals;
  plan.FragmentNormal = fragment.Normal;
  plan.FragmentView = fragment.View;
  plan.NormalVarying = fragment.Normal && pointNormals;
  plan.VertexNormal =
    pointNormals && (plan.NormalVarying || (merged.RequireNormal && merged.RequireVertexValues));
  // V alone, and no effect reads the position (Context::PositionVC names the
  // stack's varying where VTK has none): V can come from the pixel
  auto readsPosition = [](const std::string& code) {
    return code.find("vtkfxPositionVC") != std::string::npos;
  };
  bool positionRead = readsPosition(merged.FragmentDeclarations) ||
    readsPosition(merged.FragmentEarly) || readsPosition(merged.FragmentPreLight) ||
    readsPosition(merged.FragmentPostLight) || readsPosition(merged.FragmentFinal) ||
    readsPosition(merged.GeometryCopyImpl);
  for (const auto& function : merged.Functions)
  {
    positionRead = positionRead || readsPosition(function.second);
  }
  plan.ViewFromPixelPossible =
    fragment.View && !merged.RequireVertexValues && !vtk.Position && pointNormals && !positionRead;
  plan.ViewFromPixel = vtk.ViewFromPixel && plan.ViewFromPixelPossible;
  plan.PositionVarying =
    (fragment.View && !plan.ViewFromPixel) || (fragment.Normal && !pointNormals);
  plan.VertexPosition =
    (plan.PositionVarying && !vtk.Position) || (merged.RequireView && merged.RequireVertexValues);
  plan.PositionName = vtk.Position ? "vertexVCVSOutput" : "vtkfxPositionVCVSOutput";
  plan.NormalName = vtk.Normal ? "normalVCVSOutput" : "vtkfxNormalVCVSOutput";
  plan.Varyings = merged.Varyings;
  if (plan.NormalVarying && !vtk.Normal)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxNormalVC" });
  }
  if (plan.PositionVarying && !vtk.Position)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxPositionVC" }); // w is 1: three floats to interpolate
  }
  if (merged.RequireTangent && vtk.Context.PointTangents)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxTangentVC" });
  }
  plan.Functions = std::string(vtkFXCommonFunctions) + "\n";
  for (const auto& function : merged.Functions)
  {
    plan.Functions += function.second + "\n";
  }
  return plan;
}

// The code the tags receive.
struct TagCode
{
  std::string VertexDec, VertexImpl;
  std::string FragmentDec, FragmentFlow, FragmentEarly, FragmentPreLight, FragmentPostLight,
    FragmentFinal;
  std::string GeometryDec, GeometryImpl, GeometryCopyImpl;
};

// Stage 4: the vertex shader.
void EmitVertex(const std::string& vs, const vtkFXShaderCode& merged, const VTKShaders& vtk,
  const SharedValues& plan, const std::string& names, TagCode& tags)
{
  std::ostringstream dec, impl;
  dec << "// vtkfx: " << names << "\n";
  if (plan.VertexPosition || merged.RequireModelFromView)
  {
    dec << Declare(vs, "uniform mat4 MCVCMatrix;");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    dec << Declare(vs, "uniform int cameraParallel;");
  }
  if (plan.VertexNormal && !vtk.Normal)
  {
    dec << Declare(vs, "in vec3 normalMC;") << Declare(vs, "uniform mat3 normalMatrix;");
  }
  const bool tangents = merged.RequireTangent && vtk.Context.PointTangents;
  if (tangents)
  {
    dec << Declare(vs, "in vec3 tangentMC;")
        << (plan.VertexNormal && !vtk.Normal ? "" : Declare(vs, "uniform mat3 normalMatrix;"));
  }
  if (merged.RequireViewport && merged.RequireVertexValues)
  {
    dec << "uniform vec2 vtkfxViewport; // the viewport's size in pixels\n";
  }
  for (const auto& v : plan.Varyings)
  {
    dec << "out " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  dec << plan.Functions << merged.VertexDeclarations;
  impl << "  // vtkfx: " << names << "\n";
  if (plan.VertexPosition)
  {
    impl << (vtk.Position ? "  vec4 vtkfxPosVC = vertexVCVSOutput;\n"
                          : "  vec4 vtkfxPosVC = MCVCMatrix * " + vtk.PositionMC + ";\n");
  }
  if (plan.PositionVarying && !vtk.Position)
  {
    impl << "  vtkfxPositionVCVSOutput = vtkfxPosVC.xyz;\n";
  }
  if (plan.NormalVarying && !vtk.Normal)
  {
    impl << "  vtkfxNormalVCVSOutput = normalMatrix * " << vtk.NormalMC << ";\n";
  }
  if (tangents)
  {
    impl << "  vtkfxTangentVCVSOutput = normalMatrix * " << vtk.TangentMC
         << "; // as VTK turns tangents\n";
  }
  if (merged.RequireNormal && merged.RequireVertexValues)
  {
    const std::string normal =
      plan.NormalVarying || vtk.Normal ? plan.NormalName : "(normalMatrix * " + vtk.NormalMC + ")";
    impl << (plan.VertexNormal ? "  vec3 vtkfxN = " + normal +
          ";\n"
          "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n"
                               : "  vec3 vtkfxN = vec3(0.0, 0.0, 1.0);\n"
                                 "  bool vtkfxHasN = false; // no point normals\n");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    // under parallel projection the viewer is along +z, not at the camera position
    impl << "  vec3 vtkfxV = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -vtkfxPosVC.xyz;\n"
            "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  if (merged.RequireModelFromView)
  {
    // VBO shift and scale included: MCVCMatrix holds them
    impl << "  mat3 vtkfxMCFromVC = inverse(mat3(MCVCMatrix));\n";
  }
  impl << merged.VertexImpl;
  tags.VertexDec = dec.str();
  tags.VertexImpl = impl.str();
}

// Stage 5: the fragment shader.
void EmitFragment(const std::string& fs, const vtkFXShaderCode& merged, const VTKShaders& vtk,
  const SharedValues& plan, const std::string& names, TagCode& tags)
{
  const vtkFXShaderCode::Context& context = vtk.Context;
  std::ostringstream dec, flow, early, pre;
  dec << "// vtkfx: " << names << "\n";
  if (plan.ViewFromPixel)
  {
    dec << "uniform vec4 vtkfxPixelRay; // V = (x a + b, y c + d, 1) at pixel (x, y)\n";
  }
  else if (plan.FragmentView)
  {
    dec << Declare(fs, "uniform int cameraParallel;");
  }
  if (merged.RequireSide)
  {
    dec << "uniform int vtkfxMirrored; // the actor's transform mirrors: winding reversed\n";
  }
  if (merged.RequireViewport)
  {
    dec << "uniform vec2 vtkfxViewport; // the viewport's size in pixels\n";
  }
  for (const auto& v : plan.Varyings)
  {
    dec << "in " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  if (context.TriangleCopy)
  {
    dec << "flat in int vtkfxCopyVSOutput; // 1 on the triangle copy\n";
  }
  if (context.PathMeasurement)
  {
    dec << "uniform int vtkfxMeasuring; // a pass measures the paths through the actor\n";
  }
  dec << plan.Functions << merged.FragmentDeclarations;
  if (plan.FragmentNormal && !context.PointNormals)
  {
    // derivatives only in uniform control flow, before any discard
    flow << "  vec3 vtkfxFdx = dFdx(" << plan.PositionName << ".xyz);\n"
         << "  vec3 vtkfxFdy = dFdy(" << plan.PositionName << ".xyz);\n";
  }
  if (merged.RequireSide)
  {
    early << "  bool vtkfxFront = gl_FrontFacing != (vtkfxMirrored != 0); // the mesh's front\n";
  }
  if (context.PathMeasurement)
  {
    early
      << "  bool vtkfxPathKept = true; // not removed by an effect\n"
         "  bool vtkfxPathEntry = false; // a cap: a back face where the ray enters what is kept\n"
         "  float vtkfxPathCut = 0.0; // the share of the ray to here that effects remove\n";
  }
  early << merged.FragmentEarly;
  pre << "  // vtkfx: " << names << "\n";
  if (plan.FragmentNormal)
  {
    pre << (plan.NormalVarying
               ? "  vec3 vtkfxNRaw = " + plan.NormalName + ";\n"
               : std::string("  vec3 vtkfxNRaw = cross(vtkfxFdx, vtkfxFdy); // face normal\n"))
        << "  vec3 vtkfxN = vtkfxNRaw;\n"
           "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n";
  }
  if (plan.ViewFromPixel)
  {
    pre << "  vec3 vtkfxVRaw = vec3(gl_FragCoord.xy * vtkfxPixelRay.xz + vtkfxPixelRay.yw, 1.0);\n";
  }
  else if (plan.FragmentView)
  {
    pre << "  vec3 vtkfxVRaw = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -" << plan.PositionName
        << ".xyz;\n";
  }
  if (plan.FragmentView)
  {
    pre << "  vec3 vtkfxV = vtkfxVRaw;\n"
           "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  if (merged.RequireSeenNormal)
  {
    pre << "  vec3 vtkfxNSeen = vtkfxN; // towards the side seen\n";
    if (!context.PointNormals)
    {
      pre << "  if (dot(vtkfxNSeen, vtkfxV) < 0.0) vtkfxNSeen = -vtkfxNSeen; // a face normal\n";
    }
    else if (context.NormalFlippedOnBackFaces)
    {
      pre << "  if (gl_FrontFacing != vtkfxFront) vtkfxNSeen = -vtkfxNSeen; // VTK's flip, "
             "mirrored\n";
    }
    else
    {
      pre << "  if (!vtkfxFront) vtkfxNSeen = -vtkfxNSeen;\n";
    }
    pre << "  if (!vtkfxHasN) vtkfxNSeen = vtkfxV; // no usable normal: facing the viewer\n";
  }
  if (merged.RequireTangent)
  {
    pre << (context.PointTangents ? "  vec3 vtkfxT = vtkfxTangentVCVSOutput; // point tangent\n"
                                  : "  vec3 vtkfxT = vec3(0.0); // no point tangents\n");
  }
  pre << merged.FragmentPreLight;
  tags.FragmentDec = dec.str();
  tags.FragmentFlow = flow.str();
  tags.FragmentEarly = early.str();
  tags.FragmentPreLight = pre.str();
  tags.FragmentPostLight = merged.FragmentPostLight;
  tags.FragmentFinal = merged.FragmentFinal;
}

// Stage 6: the geometry shader (edges shown, or the triangle copy): every
// varying passed through.
void EmitGeometry(
  const vtkFXShaderCode& merged, const VTKShaders& vtk, const SharedValues& plan, TagCode& tags)
{
  std::ostringstream dec, impl;
  for (const auto& v : plan.Varyings)
  {
    dec << "in " << v.Type << " " << v.Name << "VSOutput[];\nout " << v.Type << " " << v.Name
        << "GSOutput;\n";
    impl << "    " << v.Name << "GSOutput = " << v.Name << "VSOutput[i];\n";
  }
  if (vtk.Context.TriangleCopy)
  {
    if (merged.RequireSide)
    {
      dec << "uniform int vtkfxMirrored;\n";
    }
    dec << merged.GeometryDeclarations;
    tags.GeometryCopyImpl = merged.GeometryCopyImpl;
  }
  tags.GeometryDec = dec.str();
  tags.GeometryImpl = impl.str();
}

// Stage 7: the tags filled.
void FillTags(const TagCode& tags, std::string& vs, std::string& gs, std::string& fs)
{
  FillTag(vs, VertexDec, tags.VertexDec);
  FillTag(vs, VertexImpl, tags.VertexImpl);
  FillTag(fs, FragmentDec, tags.FragmentDec);
  FillTag(fs, FragmentUniformFlow, tags.FragmentFlow);
  FillTag(fs, FragmentEarly, tags.FragmentEarly);
  FillTag(fs, FragmentPreLight, tags.FragmentPreLight);
  FillTag(fs, FragmentPostLight, tags.FragmentPostLight);
  FillTag(fs, FragmentFinal, tags.FragmentFinal);
  FillTag(gs, GeometryDec, tags.GeometryDec);
  FillTag(gs, GeometryImpl, tags.GeometryImpl);
  FillTag(gs, GeometryCopyImpl, tags.GeometryCopyImpl);
}
}

namespace vtkfx
{
//------------------------------------------------------------------------------
const char* ShaderComposer::WrittenForVTK()
{
  // written for 9.1; the effects checked on 9.3 (the suite, Debian 13) and 9.7
  // (Testing/NewerVTK's vtkfx-newer-vtk-run, Documentation/platforms.md#newer-vtk)
  return "9.1, 9.3 and 9.7";
}

//------------------------------------------------------------------------------
const std::string& ShaderComposer::Prefix(size_t i)
{
  // made once: SetShaderParameters runs on every draw
  static std::vector<std::string> prefixes;
  while (prefixes.size() <= i)
  {
    prefixes.push_back("vtkfx" + std::to_string(prefixes.size()) + "_");
  }
  return prefixes[i];
}

//------------------------------------------------------------------------------
bool ShaderComposer::HasTags(const std::string& fs)
{
  return Has(fs, FragmentPreLight);
}

//------------------------------------------------------------------------------
void ShaderComposer::RemoveAllTags(std::string& vs, std::string& gs, std::string& fs)
{
  ::RemoveAllTags(vs, gs, fs);
}

//------------------------------------------------------------------------------
void ShaderComposer::CompleteGlyphTemplate(std::string& vs)
{
  // vtkGlyph3DVS (VTK 9.1 to 9.3): //VTK::Clip::Dec ends its declarations and
  // //VTK::PositionVC::Impl its main, where vtkPolyDataVS has the custom tags
  if (Has(vs, "//VTK::Glyph::Impl") && !Has(vs, "//VTK::CustomEnd::Impl") &&
    Has(vs, "//VTK::Clip::Dec") && Has(vs, "//VTK::PositionVC::Impl"))
  {
    InsertTag(vs, "//VTK::Clip::Dec", "//VTK::CustomUniforms::Dec", true);
    InsertTag(vs, "//VTK::PositionVC::Impl", "//VTK::CustomEnd::Impl", true);
  }
}

//------------------------------------------------------------------------------
const char* ShaderComposer::ModelPosition(const std::string& vs)
{
  // vtkOpenGLGlyph3DHelper::ReplaceShaderColor's Glyph::Impl (VTK 9.1 to 9.3)
  return Has(vs, "vec4 vertex = GCMCMatrix * vertexMC;") ? "vertex" : "vertexMC";
}

//------------------------------------------------------------------------------
bool ShaderComposer::InsertTags(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  // A copy of every triangle needs a geometry shader taking triangles: only
  // for surfaces of polygons alone (VTK draws lines, vertices, wireframes and
  // edges with the same templates, or with its own geometry shader).
  auto* actor = vtkActor::SafeDownCast(prop);
  vtkPolyData* input = vtkfx::DrawnPolyData(mapper);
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
  CompleteGlyphTemplate(vs);
  bool ok = InsertTag(vs, "//VTK::CustomUniforms::Dec", VertexDec, true) &&
    InsertTag(vs, "//VTK::CustomEnd::Impl", VertexImpl, false) &&
    InsertTag(fs, "//VTK::CustomUniforms::Dec", FragmentDec, true) &&
    InsertTag(fs, "//VTK::UniformFlow::Impl", FragmentUniformFlow, true) &&
    InsertTag(fs, FragmentUniformFlow, FragmentEarly, true) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPreLight, false) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPostLight, true) &&
    // after VTK applies its texture (TCoord::Impl comes after Light::Impl in VTK 9.1 to 9.3)
    (InsertTag(fs, "//VTK::TCoord::Impl", FragmentFinal, true) ||
      InsertTag(fs, FragmentPostLight, FragmentFinal, true));
  if (ok && !gs.empty())
  {
    ok = InsertTag(gs, "//VTK::Output::Dec", GeometryDec, true) &&
      InsertTag(gs, "//VTK::Picking::Impl", GeometryImpl, true);
  }
  if (!ok)
  {
    ::RemoveAllTags(vs, gs, fs);
  }
  return ok;
}

//------------------------------------------------------------------------------
ShaderComposer::Composed ShaderComposer::Compose(const std::vector<vtkFXEffect*>& effects,
  const std::vector<int>& variants, bool viewFromPixel, const std::string& vs,
  const std::string& gs, const std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  Composed out;
  out.VS = vs;
  out.GS = gs;
  out.FS = fs;
  VTKShaders vtk;
  auto* actor = vtkActor::SafeDownCast(prop);
  if (!ReadVTKShaders(vs, gs, fs, mapper, actor, vtk, out.Problem))
  {
    out.Outcome = Composed::Unreadable;
    return out;
  }
  for (vtkFXEffect* effect : effects)
  {
    if (actor && effect->HidesActor(actor))
    {
      // every pixel removed: every vertex beyond the far plane, nothing rasterized
      FillTag(out.VS, VertexImpl,
        std::string("  // vtkfx: ") + effect->GetEffectName() +
          " removes all of the actor: not rasterized\n  gl_Position = vec4(0.0, 0.0, 2.0, 1.0);\n");
      FillTag(out.FS, FragmentEarly, "  discard;\n");
      ::RemoveAllTags(out.VS, out.GS, out.FS); // and the stack's own geometry shader, if any
      out.Outcome = Composed::Hidden;
      return out;
    }
  }
  for (size_t i = 0; i < effects.size(); ++i)
  {
    vtk.Context.PathMeasurement = vtk.Context.PathMeasurement || effects[i]->MeasuresPaths();
    const std::string factor = effects[i]->GetLightFactorFunction(Prefix(i));
    if (!factor.empty() && vtk.Context.LightComplexity > 0)
    {
      vtk.Context.LightFactors.push_back(factor);
    }
  }
  vtk.ViewFromPixel = viewFromPixel;
  FragmentNeeds fragment;
  const vtkFXShaderCode merged = CollectCode(effects, variants, vtk.Context, out.Names, fragment);
  const SharedValues plan = PlanSharedValues(merged, fragment, vtk);
  out.ViewFromPixelPossible = plan.ViewFromPixelPossible;
  TagCode tags;
  EmitVertex(vs, merged, vtk, plan, out.Names, tags);
  EmitFragment(fs, merged, vtk, plan, out.Names, tags);
  EmitGeometry(merged, vtk, plan, tags);
  FillTags(tags, out.VS, out.GS, out.FS);
  return out;
}

//------------------------------------------------------------------------------
bool ShaderComposer::TestCompile(const std::string& vs, const std::string& gs,
  const std::string& fs, std::string& stage, std::string& log)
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
}
