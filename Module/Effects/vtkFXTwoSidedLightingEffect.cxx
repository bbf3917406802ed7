#include "vtkFXTwoSidedLightingEffect.h"

#include "vtkActor.h"                       // the front material, the transform
#include "vtkFXTwoSidedLightingFunctions.h" // GLSL: vtkfxAddHeadlight, vtkfxAddSceneLight
#include "vtkMatrix4x4.h"                   // the transform's determinant
#include "vtkObjectFactory.h"               // for vtkStandardNewMacro
#include "vtkProperty.h"                    // the materials
#include "vtkShaderProgram.h"               // uniforms

#include <algorithm> // std::min, std::max
#include <sstream>   // generated code

vtkStandardNewMacro(vtkFXTwoSidedLightingEffect);

namespace
{
const char* const Sides[2] = { "front", "back" };

// The uniforms VTK 9.1 declares in the fragment shader for light i at the
// given light complexity; the vertex shader needs them in vertex mode.
std::string LightUniforms(int complexity, int i)
{
  const std::string n = std::to_string(i);
  std::string d = "uniform vec3 lightColor" + n + ";\n";
  if (complexity >= 2)
  {
    d += "uniform vec3 lightDirectionVC" + n + ";\n";
  }
  if (complexity >= 3)
  {
    d += "uniform vec3 lightPositionVC" + n + ";\nuniform vec3 lightAttenuation" + n +
      ";\nuniform float lightConeAngle" + n + ";\nuniform float lightExponent" + n +
      ";\nuniform int lightPositional" + n + ";\n";
  }
  return d;
}

// Adds every light's diffuse and specular factors for unit normal N into the
// vec3 variables d and s.
std::string AddLights(const vtkFXShaderCode::Context& context, const std::string& N,
  const std::string& V, const std::string& P, const std::string& shininess, const std::string& d,
  const std::string& s)
{
  std::ostringstream code;
  for (int i = 0; i < context.NumberOfLights; ++i)
  {
    const std::string n = std::to_string(i);
    if (context.LightComplexity == 1)
    {
      code << "    vtkfxAddHeadlight(" << N << ", lightColor" << n << ", " << shininess << ", " << d
           << ", " << s << ");\n";
    }
    else if (context.LightComplexity == 2)
    {
      code << "    vtkfxAddSceneLight(" << N << ", " << V << ", " << P << ", lightColor" << n
           << ", lightDirectionVC" << n << ", vec3(0.0), vec3(1.0, 0.0, 0.0), 180.0, 0.0, false, "
           << shininess << ", " << d << ", " << s << ");\n";
    }
    else
    {
      code << "    vtkfxAddSceneLight(" << N << ", " << V << ", " << P << ", lightColor" << n
           << ", lightDirectionVC" << n << ", lightPositionVC" << n << ", lightAttenuation" << n
           << ", lightConeAngle" << n << ", lightExponent" << n << ", lightPositional" << n
           << " != 0, " << shininess << ", " << d << ", " << s << ");\n";
    }
  }
  return code.str();
}
}

//------------------------------------------------------------------------------
vtkFXTwoSidedLightingEffect::vtkFXTwoSidedLightingEffect() = default;
vtkFXTwoSidedLightingEffect::~vtkFXTwoSidedLightingEffect() = default;

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetMode(int mode)
{
  mode = mode == Vertex ? Vertex : Pixel;
  if (mode != this->Mode)
  {
    this->Mode = mode;
    this->CodeModified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : "pixel";
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetBackColoring(int coloring)
{
  coloring = std::max(
    static_cast<int>(ScalarColors), std::min(coloring, static_cast<int>(ScalarsTimesMaterial)));
  if (coloring != this->BackColoring)
  {
    this->BackColoring = coloring;
    this->CodeModified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXTwoSidedLightingEffect::GetBackColoringAsString(int coloring)
{
  switch (coloring)
  {
    case MaterialColors:
      return "material";
    case ScalarsTimesMaterial:
      return "tinted";
    default:
      return "scalars";
  }
}

//------------------------------------------------------------------------------
vtkProperty* vtkFXTwoSidedLightingEffect::GetBackProperty() const
{
  return this->BackProperty;
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetBackProperty(vtkProperty* property)
{
  if (property != this->BackProperty)
  {
    this->BackProperty = property;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = context.LightComplexity > 0 && context.NumberOfLights > 0;
  const bool vertexMode = lit && this->Mode == Vertex && context.PointNormals;

  std::ostringstream dec;
  dec << "uniform int " << p << "mirrored; // the actor's transform mirrors: winding reversed\n";
  for (const char* side : Sides)
  {
    for (const char* name : { "Ambient", "Diffuse", "Specular" })
    {
      dec << "uniform vec3 " << p << side << name << ";\n";
    }
    for (const char* name : { "Shininess", "Opacity", "Ka", "Kd" })
    {
      dec << "uniform float " << p << side << name << ";\n";
    }
  }
  code.FragmentDeclarations += dec.str();
  if (lit)
  {
    code.AddFunction("vtkfxTwoSidedLighting", vtkFXTwoSidedLightingFunctions);
    code.RequireNormal = true;
    code.RequireView = true;
  }

  // Before VTK's lighting: the side and its material, in VTK's variables, so
  // that effects after this one see them.
  const std::string front = p + "isFront";
  std::ostringstream pre;
  pre << "  // two-sided: front is the mesh's front whatever the transform\n"
      << "  bool " << front << " = gl_FrontFacing != (" << p << "mirrored != 0);\n";
  auto pick = [&](const char* name) {
    return "(" + front + " ? " + p + "front" + name + " : " + p + "back" + name + ")";
  };
  const std::string& S = context.ScalarColor;
  if (S.empty())
  {
    pre << "  ambientColor = " << pick("Ambient") << ";\n"
        << "  diffuseColor = " << pick("Diffuse") << ";\n"
        << "  opacity = " << pick("Opacity") << ";\n";
  }
  else
  {
    // the scalars stand for the ambient and diffuse colours (VTK's default scalar material mode)
    const std::string frontAmbient = p + "frontKa * " + S + ".rgb";
    const std::string frontDiffuse = p + "frontKd * " + S + ".rgb";
    const std::string frontOpacity = p + "frontOpacity * " + S + ".a";
    std::string backAmbient = p + "backKa * " + S + ".rgb";
    std::string backDiffuse = p + "backKd * " + S + ".rgb";
    std::string backOpacity = p + "backOpacity * " + S + ".a";
    if (this->BackColoring == MaterialColors)
    {
      backAmbient = p + "backAmbient";
      backDiffuse = p + "backDiffuse";
      backOpacity = p + "backOpacity";
    }
    else if (this->BackColoring == ScalarsTimesMaterial)
    {
      backAmbient = p + "backAmbient * " + S + ".rgb";
      backDiffuse = p + "backDiffuse * " + S + ".rgb";
    }
    pre << "  ambientColor = " << front << " ? " << frontAmbient << " : " << backAmbient << ";\n"
        << "  diffuseColor = " << front << " ? " << frontDiffuse << " : " << backDiffuse << ";\n"
        << "  opacity = " << front << " ? " << frontOpacity << " : " << backOpacity << ";\n";
  }
  if (context.Edges)
  {
    // VTK's edge colouring, which the lines above replaced, done again
    pre << "  diffuseColor = mix(diffuseColor, vec3(0.0), emix);\n"
           "  ambientColor = mix(ambientColor, edgeColor, emix);\n";
  }
  if (!lit)
  {
    code.FragmentPreLight += pre.str();
    code.FragmentPostLight +=
      "  gl_FragData[0] = vec4(ambientColor + diffuseColor, opacity); // two-sided, unlit\n";
    return;
  }
  pre << "  specularColor = " << pick("Specular") << ";\n"
      << "  specularPower = " << pick("Shininess") << ";\n";
  code.FragmentPreLight += pre.str();

  std::ostringstream post;
  post << "  { // two-sided lighting, " << (vertexMode ? "per vertex" : "per pixel") << "\n";
  if (vertexMode)
  {
    // the factors of both sides were interpolated from the vertices
    post << "    vec3 d = " << front << " ? " << p << "frontDiffuseLightVSOutput : " << p
         << "backDiffuseLightVSOutput;\n"
         << "    vec3 s = " << front << " ? " << p << "frontSpecularLightVSOutput : " << p
         << "backSpecularLightVSOutput;\n";
    for (const char* side : Sides)
    {
      code.AddVarying("vec3", p + side + "DiffuseLight");
      code.AddVarying("vec3", p + side + "SpecularLight");
    }
    code.RequireVertexValues = true;
    std::ostringstream vdec;
    for (int i = 0; i < context.NumberOfLights; ++i)
    {
      vdec << LightUniforms(context.LightComplexity, i);
    }
    vdec << "uniform float " << p << "frontShininess;\nuniform float " << p << "backShininess;\n";
    code.VertexDeclarations += vdec.str();
    code.AddFunction("vtkfxTwoSidedLighting", vtkFXTwoSidedLightingFunctions);
    std::ostringstream vimpl;
    vimpl << "  { // two-sided lighting per vertex: both sides (vertices are bi)\n"
          << "    vec3 N = vtkfxHasN ? vtkfxN : vtkfxV; // no usable normal: facing the viewer\n"
          << "    vec3 NB = vtkfxHasN ? -vtkfxN : vtkfxV;\n"
          << "    vec3 fd = vec3(0.0), fs = vec3(0.0), bd = vec3(0.0), bs = vec3(0.0);\n"
          << AddLights(context, "N", "vtkfxV", "vtkfxPosVC.xyz", p + "frontShininess", "fd", "fs")
          << AddLights(context, "NB", "vtkfxV", "vtkfxPosVC.xyz", p + "backShininess", "bd", "bs")
          << "    " << p << "frontDiffuseLightVSOutput = fd;\n"
          << "    " << p << "frontSpecularLightVSOutput = fs;\n"
          << "    " << p << "backDiffuseLightVSOutput = bd;\n"
          << "    " << p << "backSpecularLightVSOutput = bs;\n"
          << "  }\n";
    code.VertexImpl += vimpl.str();
  }
  else
  {
    post << "    vec3 N = vtkfxN;\n";
    if (context.PointNormals)
    {
      if (context.NormalFlippedOnBackFaces)
      {
        post << "    if (!gl_FrontFacing) N = -N; // VTK's flip undone: the mesh's normal\n";
      }
      post << "    if (!" << front << ") N = -N;\n";
    }
    else
    {
      post << "    if (dot(N, vtkfxV) < 0.0) N = -N; // the face normal, towards the viewer\n";
    }
    post << "    if (!vtkfxHasN) N = vtkfxV; // no usable normal: lit as facing the viewer\n"
         << "    vec3 d = vec3(0.0), s = vec3(0.0);\n"
         << AddLights(context, "N", "vtkfxV", "vertexVC.xyz", "specularPower", "d", "s");
  }
  post
    << "    gl_FragData[0] = vec4(ambientColor + d * diffuseColor + s * specularColor, opacity);\n"
    << "  }\n";
  code.FragmentPostLight += post.str();
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  if (!actor)
  {
    return;
  }
  vtkProperty* front = actor->GetProperty();
  vtkProperty* back = this->BackProperty ? this->BackProperty.Get()
    : actor->GetBackfaceProperty()       ? actor->GetBackfaceProperty()
                                         : front;
  auto set3 = [&](const std::string& name, double k, const double* c) {
    if (program->IsUniformUsed(name.c_str()))
    {
      const float v[3] = { static_cast<float>(k * c[0]), static_cast<float>(k * c[1]),
        static_cast<float>(k * c[2]) };
      program->SetUniform3f(name.c_str(), v);
    }
  };
  auto set1 = [&](const std::string& name, double v) {
    if (program->IsUniformUsed(name.c_str()))
    {
      program->SetUniformf(name.c_str(), static_cast<float>(v));
    }
  };
  const std::string mirrored = prefix + "mirrored";
  if (program->IsUniformUsed(mirrored.c_str()))
  {
    program->SetUniformi(mirrored.c_str(), actor->GetMatrix()->Determinant() < 0.0 ? 1 : 0);
  }
  for (int i = 0; i < 2; ++i)
  {
    vtkProperty* m = i == 0 ? front : back;
    const std::string side = prefix + Sides[i];
    set3(side + "Ambient", m->GetAmbient(), m->GetAmbientColor());
    set3(side + "Diffuse", m->GetDiffuse(), m->GetDiffuseColor());
    set3(side + "Specular", m->GetSpecular(), m->GetSpecularColor());
    set1(side + "Shininess", m->GetSpecularPower());
    set1(side + "Opacity", m->GetOpacity());
    set1(side + "Ka", m->GetAmbient());
    set1(side + "Kd", m->GetDiffuse());
  }
}

//------------------------------------------------------------------------------
void vtkFXTwoSidedLightingEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "BackColoring: " << GetBackColoringAsString(this->BackColoring) << "\n";
  os << indent << "BackProperty: "
     << (this->BackProperty ? "set" : "(none: the actor's BackfaceProperty, else its Property)")
     << "\n";
}
