#include "vtkFXToonEffect.h"

#include "vtkActor.h"           // the diffuse colour, the transform
#include "vtkFXToonFunctions.h" // GLSL: vtkfxToonLight, vtkfxToonBand, vtkfxToonHighlight
#include "vtkMatrix4x4.h"       // the transform's determinant
#include "vtkObjectFactory.h"   // for vtkStandardNewMacro
#include "vtkPointData.h"       // the hull needs point normals
#include "vtkPolyData.h"        // the hull needs point normals
#include "vtkProperty.h"        // the diffuse colour
#include "vtkShaderProgram.h"   // uniforms
#include "vtk_glew.h"           // the viewport, for hull widths in pixels

#include <algorithm> // std::min
#include <sstream>   // generated code

vtkStandardNewMacro(vtkFXToonEffect);

namespace
{
constexpr int MaximumRampColors = 64;

}

//------------------------------------------------------------------------------
vtkFXToonEffect::vtkFXToonEffect() = default;
vtkFXToonEffect::~vtkFXToonEffect() = default;

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetLitColor(double r, double g, double b)
{
  if (r != this->LitColor[0] || g != this->LitColor[1] || b != this->LitColor[2] ||
    this->UseActorColor)
  {
    this->LitColor[0] = r;
    this->LitColor[1] = g;
    this->LitColor[2] = b;
    this->UseActorColor = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::AddRampColor(double r, double g, double b)
{
  if (this->Ramp.size() >= MaximumRampColors)
  {
    vtkErrorMacro(<< "toon: the ramp has " << MaximumRampColors
                  << " colours already, the most it can have; colour not added");
    return;
  }
  this->Ramp.push_back({ r, g, b });
  this->CodeModified(); // the uniform array's size is in the code
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::RemoveAllRampColors()
{
  if (!this->Ramp.empty())
  {
    this->Ramp.clear();
    this->CodeModified();
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::GetRampColor(int i, double rgb[3]) const
{
  if (i < 0 || i >= this->GetNumberOfRampColors())
  {
    vtkErrorMacro(<< "toon: no ramp colour " << i << " (the ramp has "
                  << this->GetNumberOfRampColors() << ")");
    return;
  }
  std::copy(this->Ramp[i].begin(), this->Ramp[i].end(), rgb);
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetOutlineMethod(int method)
{
  method = std::max(static_cast<int>(NoOutline), std::min(method, static_cast<int>(HullOutline)));
  if (method != this->OutlineMethod)
  {
    this->OutlineMethod = method;
    this->CodeModified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXToonEffect::GetOutlineMethodAsString(int method)
{
  switch (method)
  {
    case NoOutline:
      return "none";
    case HullOutline:
      return "hull";
    default:
      return "normal";
  }
}

//------------------------------------------------------------------------------
bool vtkFXToonEffect::GetDrawsTriangleCopy(vtkActor* actor, vtkPolyData* input)
{
  // the hull is pushed along the point normals, which flat shading drops
  return this->OutlineMethod == HullOutline && input->GetPointData()->GetNormals() &&
    actor->GetProperty()->GetInterpolation() != VTK_FLAT;
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = context.LightComplexity > 0 && context.NumberOfLights > 0;
  const int rampColors = this->GetNumberOfRampColors();

  std::ostringstream dec;
  dec << "uniform int " << p << "mirrored; // the actor's transform mirrors: winding reversed\n"
      << "uniform vec3 " << p << "lit;\nuniform vec3 " << p << "unlit;\n"
      << "uniform float " << p << "threshold;\n";
  if (rampColors > 0)
  {
    dec << "uniform vec3 " << p << "ramp[" << rampColors << "];\n";
  }
  else
  {
    dec << "uniform int " << p << "bands;\n";
  }
  dec << "uniform vec3 " << p << "outline;\n";
  if (this->OutlineMethod == NormalOutline)
  {
    dec << "uniform float " << p << "litThickness;\nuniform float " << p << "unlitThickness;\n";
  }
  if (lit)
  {
    dec << "uniform vec4 " << p << "specular;\nuniform float " << p << "shininess;\n";
  }
  code.FragmentDeclarations += dec.str();
  code.AddFunction("vtkfxToon", vtkFXToonFunctions);
  code.RequireNormal = true;
  code.RequireView = true;

  const bool hull = this->OutlineMethod == HullOutline && context.TriangleCopy;
  if (this->OutlineMethod == HullOutline && !context.TriangleCopy)
  {
    vtkWarningMacro(<< "toon: the hull outline needs a surface of polygons only (no lines, "
                       "vertices, wireframe or edges shown) with point normals and smooth "
                       "interpolation; this actor is drawn without outlines");
  }
  if (hull)
  {
    // The copy of each triangle is the hull: each vertex pushed out along
    // its normal, by pixels on screen or by world units (VC is world units:
    // VTK's view transform is rigid).
    code.RequireVertexValues = true;
    code.AddVarying("vec4", p + "hull");
    code.VertexDeclarations += "uniform float " + p + "hullWidth;\nuniform int " + p +
      "hullWorld;\nuniform vec2 " + p + "viewport;\n";
    std::ostringstream vimpl;
    vimpl << "  { // toon: the inverted hull's vertex\n"
          << "    vec4 c = gl_Position;\n"
          << "    // the unit view-space normal as a model-space displacement (VBO shift and\n"
          << "    // scale included in MCVCMatrix)\n"
          << "    vec3 dMC = inverse(mat3(MCVCMatrix)) * vtkfxN;\n"
          << "    vec4 e = MCDCMatrix * vec4(dMC, 0.0);\n"
          << "    vec4 h = c;\n"
          << "    if (" << p << "hullWorld != 0)\n"
          << "      h = c + " << p << "hullWidth * e;\n"
          << "    else\n    {\n"
          << "      // the normal's direction on screen, in pixels\n"
          << "      vec2 s = (e.xy * c.w - c.xy * e.w) * " << p << "viewport;\n"
          << "      float l = length(s);\n"
          << "      if (l > 0.0 && !isinf(l) && c.w > 0.0)\n"
          << "        h.xy += s / l * (2.0 * " << p << "hullWidth / " << p << "viewport) * c.w;\n"
          << "    }\n"
          << "    bool finite = !any(isnan(h)) && !any(isinf(h));\n"
          << "    " << p << "hullVSOutput = (vtkfxHasN && finite) ? h : c;\n"
          << "  }\n";
    code.VertexImpl += vimpl.str();
    // Only the copies whose faces are back faces (by the mesh's winding) show:
    // the others are not emitted at all, which spares their rasterisation.
    code.GeometryDeclarations +=
      "uniform float " + p + "hullWidth;\nuniform int " + p + "mirrored;\n";
    code.GeometryCopyImpl += "      if (j == 3)\n      {\n"
                             "        vec4 h0 = " +
      p + "hullVSOutput[0], h1 = " + p + "hullVSOutput[1], h2 = " + p +
      "hullVSOutput[2];\n"
      "        bool ahead = h0.w > 0.0 && h1.w > 0.0 && h2.w > 0.0; // else: let GL clip it\n"
      "        vec2 a = h0.xy / h0.w, b = h1.xy / h1.w, c = h2.xy / h2.w;\n"
      "        bool ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;\n"
      "        if (!(" +
      p + "hullWidth > 0.0) || (ahead && ccw != (" + p +
      "mirrored != 0)))\n"
      "          break; // a front face of the hull: hidden, never drawn\n"
      "      }\n"
      "      gl_Position = " +
      p + "hullVSOutput[i];\n";
    code.FragmentDeclarations += "uniform float " + p + "hullWidth;\n";
    // only the hull's back faces, and none at width 0 (it would fight the mesh)
    code.FragmentPreLight += "  if (vtkfxCopyVSOutput != 0 && (gl_FrontFacing != (" + p +
      "mirrored != 0) || !(" + p + "hullWidth > 0.0))) discard; // toon: hull back faces only\n";
  }

  std::ostringstream post;
  post << "  { // toon shading (book chapter 36)\n"
       << "    bool front = gl_FrontFacing != (" << p << "mirrored != 0);\n"
       << "    vec3 N = vtkfxN;\n";
  if (context.PointNormals)
  {
    // towards the viewer on the side seen, whatever the transform
    post << (context.NormalFlippedOnBackFaces ? "    if (gl_FrontFacing != front) N = -N;\n"
                                              : "    if (!front) N = -N;\n");
  }
  else
  {
    post << "    if (dot(N, vtkfxV) < 0.0) N = -N; // the face normal, towards the viewer\n";
  }
  post << "    if (!vtkfxHasN) N = vtkfxV; // no usable normal: facing the viewer\n"
       << "    vec3 V = vtkfxV;\n";
  if (lit)
  {
    post << vtkFXShaderCode::LightVectorCode(context, 0, "N", "vertexVC.xyz", "L0", "a0")
         << "    float nl = max(0.0, dot(N, L0));\n"
         << "    float d = a0 * nl;\n    vec3 light0 = lightColor0;\n";
  }
  else
  {
    post << "    float nl = 1.0, d = 1.0; // no light: everything lit\n"
         << "    vec3 light0 = vec3(1.0);\n";
  }
  // low priority: the diffuse band
  if (rampColors > 0)
  {
    post << "    vec3 c = " << p << "ramp[vtkfxToonBand(d, " << p << "threshold, " << rampColors
         << ")];\n";
  }
  else
  {
    post << "    int band = vtkfxToonBand(d, " << p << "threshold, " << p << "bands);\n"
         << "    vec3 c = mix(" << p << "unlit, light0 * " << p << "lit, float(band) / float(" << p
         << "bands - 1));\n";
  }
  if (!context.ScalarColor.empty())
  {
    post << "    c *= " << context.ScalarColor << ".rgb; // scalar colours kept\n";
  }
  // higher priority: the outline
  if (this->OutlineMethod == NormalOutline)
  {
    post << "    if (dot(V, N) < mix(" << p << "unlitThickness, " << p << "litThickness, nl))\n"
         << "      c = light0 * " << p << "outline;\n";
  }
  // highest priority: every light's highlight, blended by the specular alpha
  for (int i = 0; lit && i < context.NumberOfLights; ++i)
  {
    const std::string n = std::to_string(i);
    if (i > 0)
    {
      post << vtkFXShaderCode::LightVectorCode(context, i, "N", "vertexVC.xyz", "L" + n, "a" + n);
    }
    post << "    if (vtkfxToonHighlight(N, V, L" << n << ", a" << n << ", " << p << "shininess))\n"
         << "      c = mix(c, lightColor" << n << " * " << p << "specular.rgb, " << p
         << "specular.a);\n";
  }
  if (hull)
  {
    post << "    if (vtkfxCopyVSOutput != 0) c = light0 * " << p << "outline; // the hull\n";
  }
  if (context.Edges)
  {
    post << "    c = mix(c, edgeColor, emix); // VTK's edges on top\n";
  }
  post << "    gl_FragData[0] = vec4(c, opacity);\n  }\n";
  code.FragmentPostLight += post.str();
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  auto set3 = [&](const char* name, const double* c) {
    const std::string uniform = prefix + name;
    if (program->IsUniformUsed(uniform.c_str()))
    {
      const float v[3] = { static_cast<float>(c[0]), static_cast<float>(c[1]),
        static_cast<float>(c[2]) };
      program->SetUniform3f(uniform.c_str(), v);
    }
  };
  auto set1 = [&](const char* name, double value) {
    const std::string uniform = prefix + name;
    if (program->IsUniformUsed(uniform.c_str()))
    {
      program->SetUniformf(uniform.c_str(), static_cast<float>(value));
    }
  };
  auto seti = [&](const char* name, int value) {
    const std::string uniform = prefix + name;
    if (program->IsUniformUsed(uniform.c_str()))
    {
      program->SetUniformi(uniform.c_str(), value);
    }
  };
  const bool mirrored = actor && actor->GetMatrix()->Determinant() < 0.0;
  seti("mirrored", mirrored ? 1 : 0);
  set3(
    "lit", this->UseActorColor && actor ? actor->GetProperty()->GetDiffuseColor() : this->LitColor);
  set3("unlit", this->UnlitColor);
  set1("threshold", this->DiffuseThreshold);
  seti("bands", this->NumberOfBands);
  set3("outline", this->OutlineColor);
  set1("litThickness", this->LitOutlineThickness);
  set1("unlitThickness", this->UnlitOutlineThickness);
  set1("shininess", this->Shininess);
  set1("hullWidth", this->OutlineWidth);
  seti("hullWorld", this->OutlineWidthInWorldUnits ? 1 : 0);
  const std::string viewport = prefix + "viewport";
  if (program->IsUniformUsed(viewport.c_str()))
  {
    GLint v[4] = { 0, 0, 1, 1 };
    glGetIntegerv(GL_VIEWPORT, v); // the renderer's, set before its props draw
    const float size[2] = { static_cast<float>(std::max(v[2], 1)),
      static_cast<float>(std::max(v[3], 1)) };
    program->SetUniform2f(viewport.c_str(), size);
  }
  const std::string specular = prefix + "specular";
  if (program->IsUniformUsed(specular.c_str()))
  {
    const float s[4] = { static_cast<float>(this->SpecularColor[0]),
      static_cast<float>(this->SpecularColor[1]), static_cast<float>(this->SpecularColor[2]),
      static_cast<float>(this->SpecularColor[3]) };
    program->SetUniform4f(specular.c_str(), s);
  }
  const std::string ramp = prefix + "ramp";
  if (!this->Ramp.empty() && program->IsUniformUsed(ramp.c_str()))
  {
    std::vector<float> colors;
    for (const auto& c : this->Ramp)
    {
      colors.insert(colors.end(),
        { static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]) });
    }
    program->SetUniform3fv(ramp.c_str(), static_cast<int>(this->Ramp.size()),
      reinterpret_cast<const float(*)[3]>(colors.data()));
  }
}

//------------------------------------------------------------------------------
void vtkFXToonEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print3 = [&](const char* name, const double* c) {
    os << indent << name << ": " << c[0] << ", " << c[1] << ", " << c[2] << "\n";
  };
  print3("LitColor", this->LitColor);
  os << indent << "UseActorColor: " << (this->UseActorColor ? "On" : "Off") << "\n";
  print3("UnlitColor", this->UnlitColor);
  os << indent << "DiffuseThreshold: " << this->DiffuseThreshold << "\n";
  os << indent << "NumberOfBands: " << this->NumberOfBands << "\n";
  os << indent << "RampColors: " << this->Ramp.size() << "\n";
  for (const auto& c : this->Ramp)
  {
    print3("  RampColor", c.data());
  }
  print3("OutlineColor", this->OutlineColor);
  os << indent << "LitOutlineThickness: " << this->LitOutlineThickness << "\n";
  os << indent << "UnlitOutlineThickness: " << this->UnlitOutlineThickness << "\n";
  os << indent << "SpecularColor: " << this->SpecularColor[0] << ", " << this->SpecularColor[1]
     << ", " << this->SpecularColor[2] << ", " << this->SpecularColor[3] << "\n";
  os << indent << "Shininess: " << this->Shininess << "\n";
  os << indent << "OutlineMethod: " << GetOutlineMethodAsString(this->OutlineMethod) << "\n";
  os << indent << "OutlineWidth: " << this->OutlineWidth << "\n";
  os << indent << "OutlineWidthInWorldUnits: " << (this->OutlineWidthInWorldUnits ? "On" : "Off")
     << "\n";
}
