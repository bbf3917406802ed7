#include "vtkFXSilhouetteEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                 // the opacity the bound needs
#include "vtkFXDrawScale.h"           // ColoursByScalars
#include "vtkFXSilhouetteFunctions.h" // GLSL: vtkfxSilhouetteOpacity
#include "vtkMapper.h"                // scalar colours
#include "vtkObjectFactory.h"         // for vtkStandardNewMacro
#include "vtkProperty.h"              // the opacity

#include <algorithm> // std::min
#include <cmath>     // the bound

vtkStandardNewMacro(vtkFXSilhouetteEffect);

namespace
{
enum Uniform
{
  ExponentUniform
};

// The opacity a the bounds weigh, or -1 where they cannot know it or the
// scale is unknown (scalar colours, whose alpha varies; turns of a radian or more).
double BoundedOpacity(vtkActor* actor, const vtkFXShaderCode::DrawScale& scale)
{
  auto* mapper = actor ? actor->GetMapper() : nullptr;
  if (!mapper || !(scale.NormalTurn < 1.0 && scale.ViewTurn < 1.0) ||
    vtkfx::ColoursByScalars(mapper))
  {
    return -1.0;
  }
  return std::min(1.0, actor->GetProperty()->GetOpacity());
}
}

//------------------------------------------------------------------------------
vtkFXSilhouetteEffect::vtkFXSilhouetteEffect()
{
  this->Uniforms.SetSuffixes({ "exponent" });
}

vtkFXSilhouetteEffect::~vtkFXSilhouetteEffect() = default;

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::SetExponent(double p)
{
  p = p < 0.0 ? 0.0 : (p > 10000.0 ? 10000.0 : p);
  if (p != this->Exponent)
  {
    const bool linear = this->Exponent == 1.0;
    this->Exponent = p;
    if (linear != (p == 1.0) && this->Mode == Fragment)
    {
      this->CodeModified(); // p = 1 has its own code (no pow)
    }
    else
    {
      this->Modified();
    }
  }
}

//------------------------------------------------------------------------------
const char* vtkFXSilhouetteEffect::GetModeAsString(int mode)
{
  return mode == Vertex ? "vertex" : (mode == Auto ? "auto" : "fragment");
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  code.RequireNormal = true;
  code.RequireView = true;
  code.AddFunction("vtkfxSilhouetteOpacity", vtkFXSilhouetteFunctions);
  code.FragmentDeclarations += "uniform float " + p + "exponent;\n";
  // |V.N| where both are known; 1 (alpha unchanged) where the normal is not.
  const std::string vDotN = "(vtkfxHasN && vtkfxHasV ? dot(vtkfxV, vtkfxN) : 1.0)";
  if ((this->Mode == Vertex || context.Variant == AlphaPerVertex) && context.PointNormals)
  {
    code.RequireVertexValues = code.VertexValuesOnly = true;
    code.VertexDeclarations +=
      "uniform float " + p + "exponent;\n" + "uniform float opacityUniform;\n";
    code.AddVarying("float", p + "alpha");
    code.VertexImpl += "  " + p + "alphaVSOutput = vtkfxSilhouetteOpacity(" +
      context.VertexOpacity + ", " + vDotN + ", " + p + "exponent);\n";
    code.FragmentPreLight += "  opacity = " + p + "alphaVSOutput; // silhouette, per vertex\n";
    return;
  }
  const std::string exponent = this->Exponent == 1.0 ? "" : ", " + p + "exponent";
  if (context.Variant == CosinePerVertex && context.PointNormals)
  {
    // a fine mesh: V.N interpolated (one varying), the opacity per fragment
    code.RequireVertexValues = code.VertexValuesOnly = true;
    code.AddVarying("float", p + "cosine");
    code.VertexImpl += "  " + p + "cosineVSOutput = " + vDotN + ";\n";
    code.FragmentPreLight += "  opacity = vtkfxSilhouetteOpacity(opacity, " + p + "cosineVSOutput" +
      exponent + "); // V.N interpolated\n";
    return;
  }
  // Per fragment only the angle matters: one inverse square root for both vectors.
  // p = 1 (the default) without pow: llvmpipe evaluates both sides of a
  // choice made by a uniform, so the shader for p = 1 has its own call
  code.FragmentPreLight += "  {\n    float c = vtkfxAbsCosine(vtkfxVRaw, vtkfxNRaw);\n"
                           "    opacity = vtkfxSilhouetteOpacity(opacity, c < 0.0 ? 1.0 : c" +
    exponent + ");\n  }\n";
}

//------------------------------------------------------------------------------
double vtkFXSilhouetteEffect::CosineInterpolationError(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const
{
  const double tN = scale.NormalTurn, tV = scale.ViewTurn, p = this->Exponent;
  const double a = BoundedOpacity(actor, scale);
  if (a < 0.0)
  {
    return HUGE_VAL;
  }
  if (p == 0.0 || !(a > 0.0))
  {
    return 0.0; // alpha' = alpha, or 0, whatever V.N is
  }
  // With weights w, unit vertex normals N_i and directions V_i: V.N
  // interpolated = sum w_i N_i.V_i = |N'| |V'| n.v + c, n, v the unit
  // directions of N' = sum w_i N_i and V' = sum w_i V_i (|N'|^2 >= cos tN),
  // |c| <= tN tV / 3 (the weights' cross terms, sum_i!=j w_i w_j <= 2/3); v is
  // within tV^2 of the fragment's true direction to the eye (the weights
  // differ by the ratio of the vertices' distances, within tV of 1). alpha'
  // changes by at most p / |V.N| per unit of V.N, and is 1 where
  // |V.N| <= a^(1/p).
  return p * (1.0 - std::sqrt(std::cos(tN) * std::cos(tV))) +
    p * (tN * tV / 3.0 + tV * tV) / std::pow(a, 1.0 / p);
}

//------------------------------------------------------------------------------
double vtkFXSilhouetteEffect::VertexInterpolationError(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale) const
{
  const double tN = scale.NormalTurn, tV = scale.ViewTurn, p = this->Exponent;
  const double a = BoundedOpacity(actor, scale);
  if (a < 0.0)
  {
    return HUGE_VAL;
  }
  if (p == 0.0 || !(a > 0.0) || a == 1.0)
  {
    return 0.0; // alpha' = alpha, 0 or 1, whatever V.N is
  }
  // alpha' = f(t) = min(1, a / cos(t)^p) of the angle t between N and V.
  // Per vertex, the fragment gets a weighted mean of f at the vertices; the
  // exact f is at the angle between the renormalised interpolated normal
  // (within tN of each vertex's) and the direction to the eye (within tV of
  // each vertex's), so within tN + tV of every vertex's angle. f rises with
  // t, steepest where it reaches 1 (cos t = a^(1/p)): f' = p tan t there.
  // Every value lies in [a, 1].
  const double c = std::pow(a, 1.0 / p);
  return std::min(1.0 - a, p * (tN + tV) * std::sqrt(std::max(0.0, 1.0 - c * c)) / c);
}

//------------------------------------------------------------------------------
vtkFXEffect::Choice vtkFXSilhouetteEffect::ChooseVariant(
  vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now)
{
  const double budget = this->CosineTolerance >= 0.0 ? this->CosineTolerance : tolerance;
  if (this->Mode == Vertex)
  {
    return Choice{ AlphaPerVertex, "vertex", "mode=vertex",
      this->VertexInterpolationError(actor, scale) };
  }
  // about one triangle a pixel: coarser, per fragment costs little; finer,
  // the stack's V from the pixel is cheaper (bench rows "silhouette sphere").
  const double density = scale.TrianglesPerPixel;
  const bool band = density >= (now ? 0.75 : 1.0) && density < (now ? 5.0 : 4.0);
  const bool lit = actor && actor->GetProperty()->GetLighting();
  if (this->Mode == Auto)
  {
    // alpha' per vertex: no fragment work at all, and per vertex no more
    // work than per fragment below about 4 triangles a pixel
    const double vertexBound = this->VertexInterpolationError(actor, scale);
    if (vertexBound <= budget && density < (now == AlphaPerVertex ? 5.0 : 4.0))
    {
      return Choice{ AlphaPerVertex, "vertex", "alpha' per vertex is within the tolerance",
        vertexBound };
    }
  }
  // V.N per vertex, alpha' per fragment. Lit, VTK interpolates N and the
  // position anyway: V.N would add a varying.
  const double cosineBound = this->CosineInterpolationError(actor, scale);
  if (band && !lit && cosineBound <= budget)
  {
    return Choice{ CosinePerVertex, "fragment, V.N per vertex",
      "about a triangle a pixel, V.N interpolated within the tolerance", cosineBound };
  }
  const char* why = !band ? "not about a triangle a pixel"
                          : (lit ? "lit: VTK interpolates N and the position anyway"
                                 : (budget <= 0.0 ? "tolerance 0: the exact method"
                                                  : "no cheaper method within the tolerance"));
  return Choice{ ExactPerFragment, "fragment", why, 0.0 };
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(ExponentUniform, this->Exponent);
}

//------------------------------------------------------------------------------
bool vtkFXSilhouetteEffect::IsIdle(vtkActor*)
{
  return this->Exponent == 0.0; // |V.N|^0 = 1: alpha' = min(1, alpha) = alpha
}

//------------------------------------------------------------------------------
void vtkFXSilhouetteEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "CosineTolerance: " << this->CosineTolerance << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeSilhouette(const NamedParameters& p, vtkProperty*)
{
  auto silhouette = vtkSmartPointer<vtkFXSilhouetteEffect>::New();
  silhouette->SetExponent(NumberOf(p, "exponent", silhouette->GetExponent()));
  const std::string mode =
    ChoiceOf(p, "mode", vtkFXSilhouetteEffect::GetModeAsString(silhouette->GetMode()));
  silhouette->SetMode(mode == "vertex"
      ? vtkFXSilhouetteEffect::Vertex
      : (mode == "auto" ? vtkFXSilhouetteEffect::Auto : vtkFXSilhouetteEffect::Fragment));
  silhouette->SetCosineTolerance(NumberOf(p, "cosine-tolerance", silhouette->GetCosineTolerance()));
  return silhouette;
}
}

Description SilhouetteDescription()
{
  return { "silhouette",
    "silhouette enhancement (book chapter 9): opacity' = min(1, opacity / |V.N|^exponent)",
    { Number("exponent", "1", "the exponent p; 1 is the physical model, 0 turns the effect off",
        0.0, 1e4, 8),
      Choice("mode", "fragment",
        "where opacity' is computed; auto: per vertex where that is within the tolerance",
        { "fragment", "vertex", "auto" }),
      Number("cosine-tolerance", "-1",
        "the largest change in opacity' allowed from interpolating per vertex on fine meshes; "
        "0: always per fragment; negative: the scene's accuracy budget (--tolerance, 1/255)",
        -1.0, 1.0, 0.01) },
    MakeSilhouette };
}
}
