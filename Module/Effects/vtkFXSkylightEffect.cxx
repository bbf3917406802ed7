#include "vtkFXSkylightEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"               // the material the bound weighs
#include "vtkCamera.h"              // the view transform
#include "vtkFXDrawScale.h"         // ColoursByScalars
#include "vtkFXLightModel.h"        // IsLit
#include "vtkFXSkylightFunctions.h" // GLSL: vtkfxSkyFraction, vtkfxSkylight
#include "vtkMapper.h"              // scalar colours
#include "vtkMatrix4x4.h"           // the view transform
#include "vtkObjectFactory.h"       // for vtkStandardNewMacro
#include "vtkProperty.h"            // the diffuse colour
#include "vtkRenderer.h"            // the camera

#include <algorithm> // std::max
#include <cmath>     // std::isfinite, the bound

vtkStandardNewMacro(vtkFXSkylightEffect);

namespace
{
enum Uniform
{
  UpUniform,
  UpperUniform,
  LowerUniform
};
}

//------------------------------------------------------------------------------
vtkFXSkylightEffect::vtkFXSkylightEffect()
{
  this->Uniforms.SetSuffixes({ "up", "upper", "lower" });
}

vtkFXSkylightEffect::~vtkFXSkylightEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXSkylightEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : (mode == Auto ? "auto" : "pixel");
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::SetUpperColor(double r, double g, double b)
{
  this->SetColorParameter("UpperColor", this->UpperColor, r, g, b);
}

void vtkFXSkylightEffect::SetLowerColor(double r, double g, double b)
{
  this->SetColorParameter("LowerColor", this->LowerColor, r, g, b);
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::SetUp(double x, double y, double z)
{
  const double length2 = x * x + y * y + z * z;
  if (!(length2 > 0.0) || !std::isfinite(length2))
  {
    vtkErrorMacro(<< "skylight: Up (" << x << ", " << y << ", " << z
                  << ") is not a direction; kept (" << this->Up[0] << ", " << this->Up[1] << ", "
                  << this->Up[2] << ")");
    return;
  }
  if (this->Up[0] != x || this->Up[1] != y || this->Up[2] != z)
  {
    this->Up[0] = x;
    this->Up[1] = y;
    this->Up[2] = z;
    this->Modified(); // a uniform
  }
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  code.AddFunction("vtkfxSkylight", vtkFXSkylightFunctions);
  const std::string uniforms = "uniform vec3 " + p + "up;\n";
  code.FragmentDeclarations +=
    uniforms + "uniform vec3 " + p + "upper;\nuniform vec3 " + p + "lower;\n";
  std::string w;
  if ((this->Mode == Vertex || context.Variant == 1) && context.PointNormals)
  {
    // the book's shader: w per vertex, for the outward normal; the back of a
    // face sees the other hemisphere (1 - w)
    code.RequireNormal = true;
    code.RequireVertexValues = true;
    code.RequireSide = true;
    code.VertexDeclarations += uniforms;
    code.AddVarying("float", p + "w");
    code.VertexImpl += "  " + p + "wVSOutput = vtkfxHasN ? vtkfxSkyFraction(vtkfxN, " + p +
      "up) : 0.5; // skylight, per vertex\n";
    w = "(vtkfxFront ? " + p + "wVSOutput : 1.0 - " + p + "wVSOutput)";
  }
  else
  {
    code.RequireSeenNormal = true;
    w = "vtkfxSkyFraction(vtkfxNSeen, " + p + "up)";
  }
  const std::string sky = "vtkfxSkylight(" + w + ", " + p + "upper, " + p + "lower) * diffuseColor";
  if (vtkFXLightModel::IsLit(context))
  {
    code.FragmentPostLight += "  gl_FragData[0].rgb += " + sky + "; // skylight\n";
  }
  else
  {
    // unlit: the sky instead of VTK's full diffuse colour
    code.FragmentPostLight +=
      "  gl_FragData[0].rgb = ambientColor + " + sky + "; // skylight, unlit\n";
  }
}

//------------------------------------------------------------------------------
double vtkFXSkylightEffect::VertexInterpolationError(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const
{
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  const double tN = scale.NormalTurn;
  if (!mapper || !(tN >= 0.0 && tN < 1.0))
  {
    return HUGE_VAL;
  }
  const bool scalars = vtkfx::ColoursByScalars(mapper);
  vtkProperty* property = actor->GetProperty();
  double worst = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    // scalar colours stand for the diffuse colour (at most 1)
    const double diffuse =
      property->GetDiffuse() * std::max(property->GetDiffuseColor()[k], scalars ? 1.0 : 0.0);
    worst = std::max(worst, std::abs(this->UpperColor[k] - this->LowerColor[k]) * diffuse);
  }
  return worst * (1.0 - std::sqrt(std::cos(tN))) / 2.0;
}

//------------------------------------------------------------------------------
vtkFXEffect::Choice vtkFXSkylightEffect::ChooseVariant(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now)
{
  // one varying instead of the normal's three: per vertex is never more work (bench rows
  // "skylight sphere": 1.13x against 1.20x at 2M triangles, 18 a pixel)
  return ChoosePerVertex(this->Mode == Vertex, this->VertexInterpolationError(actor, scale),
    tolerance, scale, now, HUGE_VAL, "pixel", "w per vertex is within the tolerance",
    "no bound (the normals' turn unknown)", "w per vertex is over the tolerance");
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set3(UpperUniform, this->UpperColor);
  this->Uniforms.Set3(LowerUniform, this->LowerColor);
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*, vtkRenderer* renderer)
{
  // world to view: VTK's view transform is a rotation and a translation, so
  // directions turn by its linear part
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  double up[3] = { 0, 0, 0 };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      up[r] += view->GetElement(r, c) * this->Up[c];
    }
  }
  const double length = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set3(UpUniform, up, length > 0.0 ? 1.0 / length : 0.0);
}

//------------------------------------------------------------------------------
void vtkFXSkylightEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UpperColor: " << this->UpperColor[0] << ", " << this->UpperColor[1] << ", "
     << this->UpperColor[2] << "\n";
  os << indent << "LowerColor: " << this->LowerColor[0] << ", " << this->LowerColor[1] << ", "
     << this->LowerColor[2] << "\n";
  os << indent << "Up: " << this->Up[0] << ", " << this->Up[1] << ", " << this->Up[2] << "\n";
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeSkylight(const NamedParameters& p, vtkProperty*)
{
  auto skylight = vtkSmartPointer<vtkFXSkylightEffect>::New();
  skylight->SetUpperColor(VectorOf(p, "upper", skylight->GetUpperColor()).data());
  skylight->SetLowerColor(VectorOf(p, "lower", skylight->GetLowerColor()).data());
  const std::array<double, 3> up = VectorOf(p, "up", skylight->GetUp());
  if (!(up[0] * up[0] + up[1] * up[1] + up[2] * up[2] > 0))
  {
    throw UsageError("--effect skylight:up: " + *p.Find("up") + " is not a direction");
  }
  skylight->SetUp(up.data());
  const std::string mode =
    ChoiceOf(p, "mode", vtkFXSkylightEffect::GetModeAsString(skylight->GetMode()));
  skylight->SetMode(mode == "vertex"
      ? vtkFXSkylightEffect::Vertex
      : (mode == "auto" ? vtkFXSkylightEffect::Auto : vtkFXSkylightEffect::Pixel));
  return skylight;
}
}

Description SkylightDescription()
{
  return { "skylight",
    "diffuse reflection of skylight (book chapter 32): hemisphere lighting, "
    "(w upper + (1 - w) lower) x diffuse colour with w = (1 + up.N) / 2",
    { Color("upper", "1,1,1", "the sky's colour R,G,B (the upper hemisphere)"),
      Color("lower", "0,0,0", "the ground's colour R,G,B (the lower hemisphere)"),
      Numbers("up", "0,1,0", "the up direction X,Y,Z in world coordinates", 3, -1e6, 1e6),
      Choice("mode", "pixel",
        "where w is computed (vertex: the book's shader; auto: per vertex where that is within "
        "the tolerance)",
        { "pixel", "vertex", "auto" }) },
    MakeSkylight };
}
}
