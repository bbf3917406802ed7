#include "vtkFXSideMaterials.h"

#include "vtkActor.h"                   // the front material
#include "vtkFXLightModel.h"            // VTK's lights
#include "vtkFXSideMaterialsTemplate.h" // GLSL: the fixed code
#include "vtkProperty.h"                // the materials

namespace
{
const char* const Sides[2] = { "front", "back" };
// A side's uniforms: index side * MaterialUniforms + one of these.
const char* const Materials[] = { "Ambient", "Diffuse", "Specular", "Shininess", "Opacity", "Ka",
  "Kd" };
enum Material
{
  AmbientUniform,
  DiffuseUniform,
  SpecularUniform,
  ShininessUniform,
  OpacityUniform,
  KaUniform,
  KdUniform,
  MaterialUniforms
};

std::string Section(const char* name, const std::string& prefix,
  std::vector<std::pair<std::string, std::string>> values = {})
{
  values.emplace_back("P", prefix);
  return vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXSideMaterialsTemplate, name), values);
}
}

//------------------------------------------------------------------------------
vtkFXSideMaterials::vtkFXSideMaterials()
{
  std::vector<std::string> suffixes;
  for (const char* side : Sides)
  {
    for (const char* name : Materials)
    {
      suffixes.push_back(std::string(side) + name);
    }
  }
  this->Uniforms.SetSuffixes(suffixes);
}

//------------------------------------------------------------------------------
const char* vtkFXSideMaterials::GetColoringAsString(int coloring)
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

int vtkFXSideMaterials::GetColoringFromString(const std::string& name)
{
  return name == "material" ? MaterialColors
    : name == "tinted"      ? ScalarsTimesMaterial
                            : ScalarColors;
}

//------------------------------------------------------------------------------
void vtkFXSideMaterials::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code, bool perVertex, int coloring)
{
  const std::string& p = context.Prefix;
  const bool lit = vtkFXLightModel::IsLit(context);
  const bool vertexMode = lit && perVertex && context.PointNormals;
  code.RequireSide = true;
  code.FragmentDeclarations += Section("Declarations", p);
  if (lit)
  {
    code.RequireNormal = true;
    code.RequireView = true;
    code.RequireSeenNormal = !vertexMode;
  }

  // 1. before VTK's lighting: the side's material
  const std::string& S = context.ScalarColor;
  std::vector<std::pair<std::string, std::string>> material;
  for (const char* side : Sides)
  {
    const std::string Side = side[0] == 'f' ? "Front" : "Back";
    const bool scalars = !S.empty() && (side[0] == 'f' || coloring != MaterialColors);
    std::string ambient = p + side + "Ambient", diffuse = p + side + "Diffuse",
                opacity = p + side + "Opacity";
    if (scalars && (side[0] == 'f' || coloring == ScalarColors))
    {
      // the scalars stand for the ambient and diffuse colours (VTK's default scalar material mode)
      ambient = p + side + "Ka * " + S + ".rgb";
      diffuse = p + side + "Kd * " + S + ".rgb";
      opacity = p + side + "Opacity * " + S + ".a";
    }
    else if (scalars) // tinted
    {
      ambient += " * " + S + ".rgb";
      diffuse += " * " + S + ".rgb";
      opacity += " * " + S + ".a";
    }
    material.emplace_back(Side + "Ambient", ambient);
    material.emplace_back(Side + "Diffuse", diffuse);
    material.emplace_back(Side + "Opacity", opacity);
  }
  std::string pre = Section("Material", p, material);
  if (context.Edges)
  {
    pre += Section("Edges", p);
  }
  if (!lit)
  {
    code.FragmentPreLight += pre;
    code.FragmentPostLight += Section("Unlit", p);
    return;
  }
  code.FragmentPreLight += pre + Section("Specular", p);

  // 2. after VTK's lighting: the lighting again with the side's material
  if (!vertexMode)
  {
    code.FragmentPostLight += Section("PerPixel", p,
      { { "Lights",
        vtkFXLightModel::AddLightTerms(context, code, "vtkfxNSeen", "vtkfxV", context.PositionVC,
          "specularPower", "d", "s") } });
    return;
  }
  code.FragmentPostLight += Section("PerVertex", p);
  for (const char* side : Sides)
  {
    code.AddVarying("vec3", p + side + "DiffuseLight");
    code.AddVarying("vec3", p + side + "SpecularLight");
  }
  code.RequireVertexValues = true;
  code.VertexDeclarations +=
    vtkFXLightModel::VertexUniforms(context) + Section("VertexDeclarations", p);
  code.VertexImpl += Section("Vertex", p,
    { { "FrontLights",
        vtkFXLightModel::AddLightTerms(
          context, code, "N", "vtkfxV", "vtkfxPosVC.xyz", p + "frontShininess", "fd", "fs") },
      { "BackLights",
        vtkFXLightModel::AddLightTerms(
          context, code, "NB", "vtkfxV", "vtkfxPosVC.xyz", p + "backShininess", "bd", "bs") } });
}

//------------------------------------------------------------------------------
void vtkFXSideMaterials::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkProperty* back)
{
  if (!actor)
  {
    return;
  }
  vtkProperty* front = actor->GetProperty();
  back = back ? back : actor->GetBackfaceProperty() ? actor->GetBackfaceProperty() : front;
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  for (int i = 0; i < 2; ++i)
  {
    vtkProperty* m = i == 0 ? front : back;
    const int side = i * MaterialUniforms;
    u.Set3(side + AmbientUniform, m->GetAmbientColor(), m->GetAmbient());
    u.Set3(side + DiffuseUniform, m->GetDiffuseColor(), m->GetDiffuse());
    u.Set3(side + SpecularUniform, m->GetSpecularColor(), m->GetSpecular());
    u.Set(side + ShininessUniform, m->GetSpecularPower());
    u.Set(side + OpacityUniform, m->GetOpacity());
    u.Set(side + KaUniform, m->GetAmbient());
    u.Set(side + KdUniform, m->GetDiffuse());
  }
}
