#include "vtkFXBrushedMetalEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                   // its property and matrix
#include "vtkCamera.h"                  // the view transform
#include "vtkFXBrushedMetalFunctions.h" // GLSL: vtkfxBrushDirection, vtkfxAddWard
#include "vtkFXEffectTexture.h"         // tangents from texture coordinates
#include "vtkFXLightModel.h"            // every light
#include "vtkMatrix4x4.h"               // transforms
#include "vtkNew.h"
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkProperty.h"      // lighting
#include "vtkRenderer.h"      // the camera

#include <cmath> // std::isfinite

vtkStandardNewMacro(vtkFXBrushedMetalEffect);

namespace
{
enum Uniform
{
  AxisUniform,
  RoughnessXUniform,
  RoughnessYUniform
};
}

//------------------------------------------------------------------------------
vtkFXBrushedMetalEffect::vtkFXBrushedMetalEffect()
{
  this->Uniforms.SetSuffixes({ "axis", "roughnessX", "roughnessY" });
}

vtkFXBrushedMetalEffect::~vtkFXBrushedMetalEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXBrushedMetalEffect::GetTangentSourceAsString(int source)
{
  return source == FromPointTangents   ? "tangents"
    : source == FromTextureCoordinates ? "tcoords"
                                       : "axis";
}

//------------------------------------------------------------------------------
void vtkFXBrushedMetalEffect::SetAxis(double x, double y, double z)
{
  const double length2 = x * x + y * y + z * z;
  if (!(length2 > 0.0) || !std::isfinite(length2))
  {
    vtkErrorMacro(<< "brushed-metal: Axis (" << x << ", " << y << ", " << z
                  << ") is not a direction; kept (" << this->Axis[0] << ", " << this->Axis[1]
                  << ", " << this->Axis[2] << ")");
    return;
  }
  if (this->Axis[0] != x || this->Axis[1] != y || this->Axis[2] != z)
  {
    this->Axis[0] = x;
    this->Axis[1] = y;
    this->Axis[2] = z;
    this->Modified(); // a uniform
  }
}

//------------------------------------------------------------------------------
void vtkFXBrushedMetalEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  if (!vtkFXLightModel::IsLit(context))
  {
    return;
  }
  const std::string& p = context.Prefix;
  bool tangents = this->TangentSource != FromAxis; // tcoords: tangents PrepareActor made
  if (tangents && !context.PointTangents)
  {
    if (!this->ReportedNoTangents)
    {
      vtkErrorMacro(<< "brushed-metal: TangentSource is the point tangents, but the mesh has no "
                       "float Tangents array of 3 components: the Axis is used");
      this->ReportedNoTangents = true;
    }
    tangents = false;
  }
  code.RequireSeenNormal = true;
  code.RequireTangent = tangents;
  code.AddFunction("vtkfxBrushedMetal", vtkFXBrushedMetalFunctions);
  code.FragmentDeclarations += "uniform vec3 " + p + "axis;\nuniform float " + p +
    "roughnessX;\nuniform float " + p + "roughnessY;\n";
  code.FragmentPostLight += std::string("  { // brushed metal: Ward's anisotropic highlights\n") +
    "    vec3 T;\n    bool brushed = vtkfxBrushDirection(vtkfxNSeen, " +
    (tangents ? std::string("vtkfxT") : p + "axis") + ", T);\n" +
    "    vec3 d = vec3(0.0), s = vec3(0.0);\n" +
    vtkFXLightModel::ForEachLight(context, code, "vtkfxNSeen", context.PositionVC,
      "    vtkfxAddWard(vtkfxNSeen, vtkfxV, L, a, C, T, brushed, " + p + "roughnessX, " + p +
        "roughnessY, d, s);\n") +
    "    gl_FragData[0].rgb = ambientColor + d * diffuseColor + s * specularColor;\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXBrushedMetalEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(RoughnessXUniform, this->RoughnessX);
  this->Uniforms.Set(RoughnessYUniform, this->RoughnessY);
}

//------------------------------------------------------------------------------
void vtkFXBrushedMetalEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  // a direction on the surface: model to world by the actor's matrix, world
  // to view by the camera's (tangents turn with the matrices themselves)
  vtkNew<vtkMatrix4x4> modelView;
  vtkMatrix4x4::Multiply4x4(
    renderer->GetActiveCamera()->GetViewTransformMatrix(), actor->GetMatrix(), modelView);
  double axis[3] = { 0, 0, 0 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      axis[r] += modelView->GetElement(r, c) * this->Axis[c];
    }
  }
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set3(
    AxisUniform, axis, length > 0.0 && std::isfinite(length) ? 1.0 / length : 0.0);
}

//------------------------------------------------------------------------------
std::string vtkFXBrushedMetalEffect::PrepareActor(vtkActor* actor)
{
  if (this->TangentSource != FromTextureCoordinates)
  {
    return std::string();
  }
  // The brush along the first texture coordinate: point tangents dP/du from
  // vtkPolyDataTangents, once per mesh (shared with the normal map).
  const std::string why = vtkfx::AddTangentsFromTextureCoordinates(actor);
  return why.empty() ? why : "tangent=tcoords: " + why;
}

//------------------------------------------------------------------------------
std::string vtkFXBrushedMetalEffect::GetIdleReason(vtkActor* actor)
{
  return this->IsIdle(actor)
    ? "the actor's lighting is off (vtkProperty::LightingOff), and brushed-metal "
      "shapes VTK's lighting"
    : "";
}

//------------------------------------------------------------------------------
bool vtkFXBrushedMetalEffect::IsIdle(vtkActor* actor)
{
  return actor && !actor->GetProperty()->GetLighting();
}

//------------------------------------------------------------------------------
void vtkFXBrushedMetalEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RoughnessX: " << this->RoughnessX << "\n";
  os << indent << "RoughnessY: " << this->RoughnessY << "\n";
  os << indent << "TangentSource: " << GetTangentSourceAsString(this->TangentSource) << "\n";
  os << indent << "Axis: " << this->Axis[0] << ", " << this->Axis[1] << ", " << this->Axis[2]
     << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeBrushedMetal(const NamedParameters& p, vtkProperty*)
{
  auto metal = vtkSmartPointer<vtkFXBrushedMetalEffect>::New();
  metal->SetRoughnessX(NumberOf(p, "roughness-x", metal->GetRoughnessX()));
  metal->SetRoughnessY(NumberOf(p, "roughness-y", metal->GetRoughnessY()));
  const std::string tangent = ChoiceOf(
    p, "tangent", vtkFXBrushedMetalEffect::GetTangentSourceAsString(metal->GetTangentSource()));
  // tcoords: point tangents PrepareActor makes from the texture coordinates
  metal->SetTangentSource(tangent == "tangents" ? vtkFXBrushedMetalEffect::FromPointTangents
      : tangent == "tcoords"                    ? vtkFXBrushedMetalEffect::FromTextureCoordinates
                                                : vtkFXBrushedMetalEffect::FromAxis);
  const std::array<double, 3> axis = VectorOf(p, "axis", metal->GetAxis());
  if (!(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2] > 0))
  {
    throw UsageError("--effect brushed-metal:axis: " + *p.Find("axis") + " is not a direction");
  }
  metal->SetAxis(axis.data());
  return metal;
}
}

Description BrushedMetalDescription()
{
  return { "brushed-metal",
    "brushed metal (book chapter 30): Ward's anisotropic highlights, stretched across the "
    "brush direction",
    { Number("roughness-x", "0.1", "the roughness along the brush direction", 0.001, 10.0, 1),
      Number("roughness-y", "0.5", "the roughness across it", 0.001, 10.0, 1),
      Choice("tangent", "axis",
        "the brush direction: the axis, the mesh's point tangents, or the direction its first "
        "texture coordinate grows in",
        { "axis", "tangents", "tcoords" }),
      Numbers("axis", "1,0,0", "the brush direction X,Y,Z in model coordinates", 3, -1e6, 1e6) },
    MakeBrushedMetal };
}
}
