#include "vtkFXCutawayEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"              // the transform, the material, the input
#include "vtkCamera.h"             // view and projection
#include "vtkCellArray.h"          // closedness
#include "vtkCleanPolyData.h"      // closedness: coincident points merged
#include "vtkFXCutawayFunctions.h" // GLSL: the cutters' distances and intervals
#include "vtkFXCutawayTemplate.h"  // GLSL: the fixed code, in sections
#include "vtkFXLightModel.h"       // the caps' lighting
#include "vtkFeatureEdges.h"       // closedness: boundary and non-manifold edges
#include "vtkMapper.h"             // the input
#include "vtkMath.h"               // distances, for idleness
#include "vtkMatrix4x4.h"          // the cutters' placements
#include "vtkObjectFactory.h"      // for vtkStandardNewMacro
#include "vtkPolyData.h"           // the input
#include "vtkProp3D.h"             // cutter props
#include "vtkProperty.h"           // the material's coefficients
#include "vtkRenderer.h"           // the camera

#include <algorithm> // std::min
#include <array>     // corners
#include <cmath>     // std::abs, std::isfinite

vtkStandardNewMacro(vtkFXCutawayEffect);

namespace
{
const char* const ShapeNames[3] = { "plane", "sphere", "box" };
const int ParameterCounts[3] = { 4, 4, 6 };

// The uniforms: these, then three for each cutter (its frame, its parameters
// and a box's upper corner).
const char* const FixedUniforms[] = { "active", "culling", "capping", "capColor", "capHatch", "ka",
  "kd" };
enum Uniform
{
  ActiveUniform,
  CullingUniform,
  CappingUniform,
  CapColorUniform,
  CapHatchUniform,
  KaUniform,
  KdUniform,
  CutterUniforms // the first cutter's frame
};
int CutterUniform(int i, int k)
{
  return CutterUniforms + 3 * i + k; // k: 0 the frame, 1 a, 2 b
}
}

//------------------------------------------------------------------------------
vtkFXCutawayEffect::vtkFXCutawayEffect()
{
  this->CuttersChanged();
}
vtkFXCutawayEffect::~vtkFXCutawayEffect() = default;

//------------------------------------------------------------------------------
void vtkFXCutawayEffect::CuttersChanged()
{
  std::vector<std::string> suffixes(std::begin(FixedUniforms), std::end(FixedUniforms));
  for (size_t i = 0; i < this->Cutters.size(); ++i)
  {
    const std::string k = std::to_string(i);
    suffixes.insert(suffixes.end(), { "m" + k, "a" + k, "b" + k });
  }
  this->Uniforms.SetSuffixes(suffixes);
  this->CodeModified();
}

//------------------------------------------------------------------------------
int vtkFXCutawayEffect::AddCutter(int shape, int space, const double* parameters, int count)
{
  Cutter cutter;
  cutter.Shape = shape;
  cutter.Space = space == WorldSpace ? WorldSpace : ObjectSpace;
  std::copy(parameters, parameters + count, cutter.Parameters);
  this->Cutters.push_back(cutter);
  this->CuttersChanged();
  return static_cast<int>(this->Cutters.size()) - 1;
}

int vtkFXCutawayEffect::AddPlane(double nx, double ny, double nz, double d, int space)
{
  if (nx == 0 && ny == 0 && nz == 0)
  {
    vtkErrorMacro(<< "cutaway: a plane needs a normal other than 0, 0, 0; not added");
    return -1;
  }
  const double p[4] = { nx, ny, nz, d };
  return this->AddCutter(Plane, space, p, 4);
}

int vtkFXCutawayEffect::AddSphere(double cx, double cy, double cz, double radius, int space)
{
  if (!(radius >= 0))
  {
    vtkErrorMacro(<< "cutaway: a sphere's radius must be 0 or more, got " << radius
                  << "; not added");
    return -1;
  }
  const double p[4] = { cx, cy, cz, radius };
  return this->AddCutter(Sphere, space, p, 4);
}

int vtkFXCutawayEffect::AddBox(
  double xmin, double xmax, double ymin, double ymax, double zmin, double zmax, int space)
{
  if (!(xmin <= xmax && ymin <= ymax && zmin <= zmax))
  {
    vtkErrorMacro(<< "cutaway: a box needs min <= max on every axis; not added");
    return -1;
  }
  const double p[6] = { xmin, xmax, ymin, ymax, zmin, zmax };
  return this->AddCutter(Box, space, p, 6);
}

void vtkFXCutawayEffect::RemoveAllCutters()
{
  if (!this->Cutters.empty())
  {
    this->Cutters.clear();
    this->CuttersChanged();
  }
}

bool vtkFXCutawayEffect::CheckIndex(int i) const
{
  if (i < 0 || i >= this->GetNumberOfCutters())
  {
    vtkErrorMacro(<< "cutaway: no cutter " << i << " (it has " << this->GetNumberOfCutters()
                  << ")");
    return false;
  }
  return true;
}

int vtkFXCutawayEffect::GetCutterShape(int i) const
{
  return this->CheckIndex(i) ? this->Cutters[i].Shape : -1;
}

int vtkFXCutawayEffect::GetCutterSpace(int i) const
{
  return this->CheckIndex(i) ? this->Cutters[i].Space : -1;
}

void vtkFXCutawayEffect::GetCutterParameters(int i, double parameters[6]) const
{
  if (this->CheckIndex(i))
  {
    std::copy(this->Cutters[i].Parameters, this->Cutters[i].Parameters + 6, parameters);
  }
}

void vtkFXCutawayEffect::SetCutterParameters(int i, const double* parameters)
{
  if (this->CheckIndex(i))
  {
    Cutter& c = this->Cutters[i];
    std::copy(parameters, parameters + ParameterCounts[c.Shape], c.Parameters);
    this->Modified();
  }
}

void vtkFXCutawayEffect::SetCutterMatrix(int i, vtkMatrix4x4* matrix)
{
  if (this->CheckIndex(i))
  {
    this->Cutters[i].Matrix = matrix;
    this->Modified();
  }
}

vtkMatrix4x4* vtkFXCutawayEffect::GetCutterMatrix(int i) const
{
  return this->CheckIndex(i) ? this->Cutters[i].Matrix.Get() : nullptr;
}

void vtkFXCutawayEffect::SetCutterProp(int i, vtkProp3D* prop)
{
  if (this->CheckIndex(i))
  {
    this->Cutters[i].Prop = prop;
    this->Modified();
  }
}

vtkProp3D* vtkFXCutawayEffect::GetCutterProp(int i) const
{
  return this->CheckIndex(i) ? this->Cutters[i].Prop.Get() : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkFXCutawayEffect::GetCombinationAsString(int combination)
{
  return combination == Intersection ? "intersection" : "union";
}

const char* vtkFXCutawayEffect::GetCullingAsString(int culling)
{
  return culling == BackCulling ? "back" : culling == FrontCulling ? "front" : "none";
}

void vtkFXCutawayEffect::SetBackProperty(vtkProperty* property)
{
  if (property != this->BackProperty)
  {
    const bool styled = this->BackProperty != nullptr;
    this->BackProperty = property;
    if ((property != nullptr) != styled)
    {
      this->CodeModified();
    }
    this->Modified();
  }
}

vtkProperty* vtkFXCutawayEffect::GetBackProperty() const
{
  return this->BackProperty;
}

void vtkFXCutawayEffect::SetBackColoring(int coloring)
{
  coloring = std::min(std::max(coloring, static_cast<int>(vtkFXSideMaterials::ScalarColors)),
    static_cast<int>(vtkFXSideMaterials::ScalarsTimesMaterial));
  if (coloring != this->BackColoring)
  {
    this->BackColoring = coloring;
    this->CodeModified();
  }
}

int vtkFXCutawayEffect::GetBackColoring() const
{
  return this->BackColoring;
}

//------------------------------------------------------------------------------
bool vtkFXCutawayEffect::IsClosed(vtkPolyData* mesh)
{
  if (!mesh || mesh->GetNumberOfPolys() == 0 || mesh->GetNumberOfLines() > 0 ||
    mesh->GetNumberOfVerts() > 0)
  {
    return false;
  }
  vtkNew<vtkCleanPolyData> merge; // split normals duplicate points: one point a place
  merge->SetInputData(mesh);
  merge->PointMergingOn();
  merge->SetTolerance(0.0);
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputConnection(merge->GetOutputPort());
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->ColoringOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines() == 0;
}

//------------------------------------------------------------------------------
void vtkFXCutawayEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const int n = this->GetNumberOfCutters();
  const bool lit = vtkFXLightModel::IsLit(context);
  const bool caps = this->Capping && n > 0;
  code.RequireView = true; // the position, and the direction to the viewer for the caps
  code.RequireSide = true;
  code.AddFunction("vtkfxCutaway", vtkFXCutawayFunctions);

  // 1. the uniforms (and, while paths are measured, the cut fraction)
  const bool measured = context.PathMeasurement && n > 0;
  code.FragmentDeclarations += this->Section("Declarations", p) + this->CutterDeclarations(p) +
    (measured ? this->CutFractionFunction(p) : std::string());

  // 2. the discard, before VTK's depth-peeling and clipping code; while a path
  // through the actor is measured, a removed fragment is kept and marked
  // instead (it still bounds the path)
  const std::string remove = context.PathMeasurement
    ? "{ if (vtkfxMeasuring != 0) vtkfxPathKept = false; else discard; }"
    : "discard;";
  std::string early = this->Section("Begin", p, { { "Remove", remove } });
  if (n > 0)
  {
    early += this->Section("Position", p, { { "Position", context.PositionVC } });
    std::string region = "s0";
    for (int i = 0; i < n; ++i)
    {
      const char* shape = this->Cutters[i].Shape == Plane ? "PlaneDistance"
        : this->Cutters[i].Shape == Sphere                ? "SphereDistance"
                                                          : "BoxDistance";
      early += this->Section(
        shape, p, { { "K", std::to_string(i) }, { "Margin", this->Invert ? " + " : " - " } });
      if (i > 0)
      {
        region = std::string(this->Combination == Intersection ? "min(" : "max(") + region + ", s" +
          std::to_string(i) + ")";
      }
    }
    early += this->Section("Region", p,
      { { "Region", region }, { "Cut", this->Invert ? "<" : ">" }, { "Remove", remove } });
  }
  early += measured ? this->Section("Measured", p) : std::string();
  code.FragmentEarly += early + this->Section("End", p);

  // 3. back faces in their own material
  if (this->BackProperty)
  {
    vtkFXShaderCode::Context back = context;
    back.Prefix = p + "b"; // as in SetUniforms
    this->BackStyle.GetShaderCode(back, code, false, this->BackColoring);
  }
  if (!caps)
  {
    return;
  }

  // 4. caps: the last boundary of the cut region before the back face's
  // point, by the combination; its cutter's normal; lit by VTK's lights
  code.FragmentDeclarations += this->Section("CapDeclarations", p);
  std::string last, normals, color;
  auto each = [&](const char* section) {
    std::string lines;
    for (int i = 0; i < n; ++i)
    {
      lines += this->Section(section, p, { { "K", std::to_string(i) } });
    }
    return lines;
  };
  if (!this->Invert && this->Combination == Union)
  {
    last = each("UnionBoundary");
  }
  else if (!this->Invert)
  {
    last = this->Section("IntersectionBegin", p) + each("IntersectionBoundary") +
      this->Section("IntersectionEnd", p);
  }
  else if (this->Combination == Union)
  {
    last = this->Section("InvertedBegin", p);
    for (int r = 0; r < n; ++r) // a stretch may begin in each cutter in turn
    {
      last += each("InvertedUnionBoundary");
    }
  }
  else
  {
    last = this->Section("InvertedBegin", p) + each("InvertedIntersectionBoundary") +
      this->Section("InvertedIntersectionEnd", p);
  }
  for (int i = 0; i < n; ++i)
  {
    const std::string k = std::to_string(i);
    const char* gradient = this->Cutters[i].Shape == Plane ? "PlaneGradient"
      : this->Cutters[i].Shape == Sphere                   ? "SphereGradient"
                                                           : "BoxGradient";
    normals += this->Section(
      "Normal", p, { { "K", k }, { "Gradient", this->Section(gradient, p, { { "K", k } }) } });
  }
  if (lit)
  {
    std::string lights;
    for (int i = 0; i < context.NumberOfLights; ++i)
    {
      lights += this->Section("CapLight", p,
        { { "I", std::to_string(i) },
          { "Vector", vtkFXLightModel::LightVector(context, code, i, "n", "Q", "L", "a") } });
    }
    color = this->Section("CapLit", p, { { "Lights", lights } });
  }
  else
  {
    color = this->Section("CapUnlit", p);
  }
  code.FragmentPostLight += this->Section("Cap", p,
    { { "Position", context.PositionVC }, { "Intervals", this->IntervalCode(p) },
      { "LastBoundary", last }, { "Normals", normals }, { "Color", color },
      { "Entry", context.PathMeasurement ? this->Section("PathEntry", p) : std::string() } });
}

//------------------------------------------------------------------------------
std::string vtkFXCutawayEffect::Section(const char* name, const std::string& p,
  std::vector<std::pair<std::string, std::string>> values) const
{
  values.emplace_back("P", p);
  return vtkFXShaderCode::Fill(vtkFXShaderCode::Section(vtkFXCutawayTemplate, name), values);
}

std::string vtkFXCutawayEffect::CutterDeclarations(const std::string& p) const
{
  std::string dec = this->Section("CutterDeclarations", p);
  for (int i = 0; i < this->GetNumberOfCutters(); ++i)
  {
    const std::string k = std::to_string(i);
    dec += this->Section("CutterFrame", p, { { "K", k } });
    dec += this->Cutters[i].Shape == Box ? this->Section("BoxCorner", p, { { "K", k } }) : "";
  }
  return dec;
}

std::string vtkFXCutawayEffect::IntervalCode(const std::string& p) const
{
  std::string code;
  for (int i = 0; i < this->GetNumberOfCutters(); ++i)
  {
    const char* shape = this->Cutters[i].Shape == Plane ? "PlaneInterval"
      : this->Cutters[i].Shape == Sphere                ? "SphereInterval"
                                                        : "BoxInterval";
    code += this->Section(shape, p, { { "K", std::to_string(i) } });
  }
  return code;
}

std::string vtkFXCutawayEffect::CutFractionFunction(const std::string& p) const
{
  const int n = this->GetNumberOfCutters();
  if (n == 0)
  {
    return this->Section("NoCutFraction", p);
  }
  std::string inside;
  if (this->Combination == Union)
  {
    std::string clamped;
    for (int i = 0; i < n; ++i)
    {
      clamped += (i ? ", clamp(I" : "clamp(I") + std::to_string(i) + ", 0.0, 1.0)";
    }
    inside =
      this->Section("UnionInside", p, { { "N", std::to_string(n) }, { "Clamped", clamped } });
  }
  else
  {
    std::string start = "I0.x", stop = "I0.y";
    for (int i = 1; i < n; ++i)
    {
      start = "max(" + start + ", I" + std::to_string(i) + ".x)";
      stop = "min(" + stop + ", I" + std::to_string(i) + ".y)";
    }
    inside = this->Section("IntersectionInside", p, { { "Start", start }, { "Stop", stop } });
  }
  // inverted: the region is kept, the rest cut
  return this->Section("CutFraction", p,
    { { "Intervals", this->IntervalCode(p) }, { "Inside", inside },
      { "Kept", this->Invert ? "1.0 - inside" : "inside" } });
}

std::string vtkFXCutawayEffect::GetCutFractionCode(const std::string& prefix) const
{
  // the cutters' functions once however many cutaways' code follow each other
  return std::string("#ifndef VTKFX_CUTAWAY_FUNCTIONS\n#define VTKFX_CUTAWAY_FUNCTIONS\n") +
    vtkFXCutawayFunctions + "\n#endif\n" + this->CutterDeclarations(prefix) +
    this->CutFractionFunction(prefix);
}

//------------------------------------------------------------------------------
void vtkFXCutawayEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set(ActiveUniform, 0); // until the renderer's camera places the cutters
  u.Set(CullingUniform, this->Culling);
  for (int i = 0; i < this->GetNumberOfCutters(); ++i)
  {
    const double* c = this->Cutters[i].Parameters;
    if (this->Cutters[i].Shape == Box)
    {
      u.Set4(CutterUniform(i, 1), c[0], c[2], c[4], 0.0);
      u.Set4(CutterUniform(i, 2), c[1], c[3], c[5], 0.0);
    }
    else
    {
      u.Set4(CutterUniform(i, 1), c);
    }
  }
  if (this->Capping && actor)
  {
    vtkPolyData* input =
      actor->GetMapper() ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()) : nullptr;
    if (input != this->ClosedInput || (input && input->GetMTime() != this->ClosedTime))
    {
      this->ClosedInput = input;
      this->ClosedTime = input ? input->GetMTime() : 0;
      this->ClosedResult = IsClosed(input);
    }
    u.Set(CappingUniform, this->ClosedResult ? 1 : 0);
    u.Set3(CapColorUniform, this->CapColor);
    u.Set(CapHatchUniform, this->CapHatching);
    u.Set(KaUniform, actor->GetProperty()->GetAmbient());
    u.Set(KdUniform, actor->GetProperty()->GetDiffuse());
  }
  if (this->BackProperty)
  {
    if (prefix != this->Prefix) // the back style's prefix, made once
    {
      this->Prefix = prefix;
      this->BackPrefix = prefix + "b";
    }
    this->BackStyle.SetUniforms(program, this->BackPrefix, actor, this->BackProperty);
  }
}

//------------------------------------------------------------------------------
bool vtkFXCutawayEffect::PlaceCutter(
  const Cutter& c, vtkActor* actor, vtkMatrix4x4* place, double& determinant)
{
  // the cutter's frame in world coordinates: its prop's, the actor's (object
  // space) or the world's, then its own matrix
  place->Identity();
  if (c.Prop)
  {
    place->DeepCopy(c.Prop->GetMatrix());
  }
  else if (c.Space == ObjectSpace && actor)
  {
    place->DeepCopy(actor->GetMatrix());
  }
  if (c.Matrix)
  {
    vtkMatrix4x4::Multiply4x4(place, c.Matrix, place);
  }
  determinant = place->Determinant();
  return std::abs(determinant) > 0.0 && std::isfinite(determinant);
}

//------------------------------------------------------------------------------
void vtkFXCutawayEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  vtkCamera* camera = renderer->GetActiveCamera();
  // view coordinates back to world coordinates
  vtkNew<vtkMatrix4x4> worldFromView;
  vtkMatrix4x4::Invert(camera->GetViewTransformMatrix(), worldFromView);
  bool singular = false;
  for (int i = 0; i < this->GetNumberOfCutters(); ++i)
  {
    const Cutter& c = this->Cutters[i];
    vtkNew<vtkMatrix4x4> place;
    double det = 0.0;
    if (!PlaceCutter(c, actor, place, det))
    {
      singular = true;
      if (!this->ReportedSingular)
      {
        vtkErrorMacro(<< "cutaway on " << (actor ? actor->GetClassName() : "a prop") << " ("
                      << actor << "): cutter " << i << " (" << ShapeNames[c.Shape]
                      << ") is placed by a singular matrix (determinant " << det
                      << "): the actor is drawn uncut");
      }
      continue;
    }
    vtkNew<vtkMatrix4x4> frameFromView;
    vtkMatrix4x4::Invert(place, frameFromView);
    vtkMatrix4x4::Multiply4x4(frameFromView, worldFromView, frameFromView);
    this->Uniforms.SetMatrix(CutterUniform(i, 0), frameFromView);
  }
  this->ReportedSingular = singular;
  if (!singular)
  {
    this->Uniforms.Set(ActiveUniform, 1);
  }
}

//------------------------------------------------------------------------------
int vtkFXCutawayEffect::CutState(vtkActor* actor) const
{
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  if (!mapper || !mapper->GetInput())
  {
    return CutsSome;
  }
  double b[6];
  mapper->GetBounds(b);
  if (!(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]))
  {
    return CutsSome; // empty or NaN bounds: no judgement
  }
  // the corners of the mesh's bounds in world coordinates: their hull holds the mesh
  std::vector<std::array<double, 4>> world;
  for (int k = 0; k < 8; ++k)
  {
    const double model[4] = { b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)], 1.0 };
    std::array<double, 4> w;
    actor->GetMatrix()->MultiplyPoint(model, w.data());
    world.push_back(w);
  }
  // each cutter: does its region miss the hull, or hold all of it? (regions are convex)
  int misses = 0, holds = 0;
  for (const Cutter& c : this->Cutters)
  {
    vtkNew<vtkMatrix4x4> place;
    double det = 0.0;
    if (!PlaceCutter(c, actor, place, det))
    {
      return CutsSome; // drawn uncut, with an error: not idle
    }
    place->Invert();
    const double* p = c.Parameters;
    double lowest = VTK_DOUBLE_MAX, highest = -VTK_DOUBLE_MAX; // region distance over the corners
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    double margin = 0.0;
    for (const auto& w : world)
    {
      double q[4];
      place->MultiplyPoint(w.data(), q);
      double inside; // > 0 inside the region, as the shader's distances
      if (c.Shape == Plane)
      {
        inside = (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] - p[3]) /
          std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      }
      else if (c.Shape == Sphere)
      {
        inside = p[3] - std::sqrt(vtkMath::Distance2BetweenPoints(q, p));
      }
      else
      {
        inside = std::min(
          { q[0] - p[0], p[1] - q[0], q[1] - p[2], p[3] - q[1], q[2] - p[4], p[5] - q[2] });
      }
      lowest = std::min(lowest, inside);
      highest = std::max(highest, inside);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], q[a]);
        hi[a] = std::max(hi[a], q[a]);
      }
      // ten times the shader's margin (vtkfxCutTolerance), so the verdict is certain
      margin = std::max(margin, 1e-5 * (std::sqrt(vtkMath::Dot(q, q)) + std::abs(p[3])));
    }
    if (!std::isfinite(lowest) || !std::isfinite(highest))
    {
      return CutsSome;
    }
    bool miss = highest < -margin; // every corner outside: for planes, the hull is outside
    if (c.Shape == Sphere)
    {
      // the sphere misses the corners' box
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = std::max({ lo[a] - p[a], 0.0, p[a] - hi[a] });
        d2 += d * d;
      }
      miss = std::sqrt(d2) > p[3] + margin;
    }
    else if (c.Shape == Box)
    {
      miss = false;
      for (int a = 0; a < 3; ++a)
      {
        miss = miss || hi[a] < p[2 * a] - margin || lo[a] > p[2 * a + 1] + margin;
      }
    }
    misses += miss ? 1 : 0;
    holds += lowest > margin ? 1 : 0;
  }
  const int n = this->GetNumberOfCutters();
  // the region cut away: the union or intersection of the cutters', or its complement
  const bool regionMisses = this->Combination == Union ? misses == n : misses > 0;
  const bool regionHolds = this->Combination == Union ? holds > 0 : holds == n && n > 0;
  if (this->Invert)
  {
    return regionHolds ? CutsNothing : regionMisses ? CutsAll : CutsSome;
  }
  return regionMisses ? CutsNothing : regionHolds ? CutsAll : CutsSome;
}

//------------------------------------------------------------------------------
bool vtkFXCutawayEffect::IsIdle(vtkActor* actor)
{
  // culling, a back material and caps change pixels whatever the cutters do
  // (caps paint the back faces seen through a region in front of the actor)
  return this->Culling == NoCulling && !this->BackProperty && !this->Capping &&
    this->CutState(actor) == CutsNothing;
}

//------------------------------------------------------------------------------
bool vtkFXCutawayEffect::HidesActor(vtkActor* actor)
{
  return this->GetNumberOfCutters() > 0 && this->CutState(actor) == CutsAll;
}

//------------------------------------------------------------------------------
void vtkFXCutawayEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cutters: " << this->Cutters.size() << "\n";
  for (size_t i = 0; i < this->Cutters.size(); ++i)
  {
    const Cutter& c = this->Cutters[i];
    os << indent << "  " << i << ": " << ShapeNames[c.Shape] << " (";
    for (int k = 0; k < ParameterCounts[c.Shape]; ++k)
    {
      os << (k ? ", " : "") << c.Parameters[k];
    }
    os << ") in "
       << (c.Prop                     ? "a prop's frame"
              : c.Space == WorldSpace ? "world space"
                                      : "object space")
       << (c.Matrix ? ", placed by a matrix" : "") << "\n";
  }
  os << indent << "Combination: " << GetCombinationAsString(this->Combination) << "\n";
  os << indent << "Invert: " << (this->Invert ? "On" : "Off") << "\n";
  os << indent << "Culling: " << GetCullingAsString(this->Culling) << "\n";
  os << indent << "BackProperty: " << (this->BackProperty ? "set" : "(none)") << "\n";
  os << indent
     << "BackColoring: " << vtkFXSideMaterials::GetColoringAsString(this->GetBackColoring())
     << "\n";
  os << indent << "Capping: " << (this->Capping ? "On" : "Off") << "\n";
  os << indent << "CapColor: " << this->CapColor[0] << ", " << this->CapColor[1] << ", "
     << this->CapColor[2] << "\n";
  os << indent << "CapHatching: " << this->CapHatching << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
// Cutters: each one costs every fragment of the actor (measured: 50 planes 9 s, 200 planes
// 55 s a frame at 512x512 on llvmpipe); past this many a cutaway stops being interactive.
constexpr int MaximumCutters = 16;

vtkSmartPointer<vtkFXEffect> MakeCutaway(const NamedParameters& p, vtkProperty* front)
{
  auto cutaway = vtkSmartPointer<vtkFXCutawayEffect>::New();
  const int where = ChoiceOf(p, "space", "object") == "world" ? vtkFXCutawayEffect::WorldSpace
                                                              : vtkFXCutawayEffect::ObjectSpace;
  auto numbers = [&](const char* key, int group) {
    const std::string* v = p.Find(key);
    return v ? ParseNumbers(*v, key, -group, -1e30, 1e30) : std::vector<double>();
  };
  const std::vector<double> planes = numbers("plane", 4), spheres = numbers("sphere", 4),
                            boxes = numbers("box", 6);
  const size_t cutters = planes.size() / 4 + spheres.size() / 4 + boxes.size() / 6;
  if (cutters > static_cast<size_t>(MaximumCutters))
  {
    throw UsageError("--effect cutaway: " + std::to_string(cutters) + " cutters, at most " +
      std::to_string(MaximumCutters) + " (each costs every fragment)");
  }
  for (size_t i = 0; i + 3 < planes.size(); i += 4)
  {
    if (planes[i] == 0 && planes[i + 1] == 0 && planes[i + 2] == 0)
    {
      throw UsageError("--effect cutaway:plane: the normal must not be 0,0,0");
    }
    cutaway->AddPlane(planes[i], planes[i + 1], planes[i + 2], planes[i + 3], where);
  }
  for (size_t i = 0; i + 3 < spheres.size(); i += 4)
  {
    if (spheres[i + 3] < 0)
    {
      throw UsageError("--effect cutaway:sphere: the radius must be 0 or more");
    }
    cutaway->AddSphere(spheres[i], spheres[i + 1], spheres[i + 2], spheres[i + 3], where);
  }
  for (size_t i = 0; i + 5 < boxes.size(); i += 6)
  {
    if (boxes[i] > boxes[i + 1] || boxes[i + 2] > boxes[i + 3] || boxes[i + 4] > boxes[i + 5])
    {
      throw UsageError("--effect cutaway:box: each minimum must not exceed its maximum");
    }
    cutaway->AddBox(
      boxes[i], boxes[i + 1], boxes[i + 2], boxes[i + 3], boxes[i + 4], boxes[i + 5], where);
  }
  cutaway->SetCombination(
    ChoiceOf(p, "combine", vtkFXCutawayEffect::GetCombinationAsString(cutaway->GetCombination())) ==
        "intersection"
      ? vtkFXCutawayEffect::Intersection
      : vtkFXCutawayEffect::Union);
  cutaway->SetInvert(NumberOf(p, "invert", cutaway->GetInvert()) == 1);
  if (p.Has("back-color"))
  {
    auto back = vtkSmartPointer<vtkProperty>::New();
    back->DeepCopy(front);
    back->SetColor(VectorOf(p, "back-color", { 1, 1, 1 }).data());
    cutaway->SetBackProperty(back);
  }
  if (p.Has("back-coloring"))
  {
    cutaway->SetBackColoring(vtkFXSideMaterials::GetColoringFromString(*p.Find("back-coloring")));
  }
  if (p.Has("cap"))
  {
    cutaway->CappingOn();
    cutaway->SetCapColor(VectorOf(p, "cap", { 1, 1, 1 }).data());
  }
  cutaway->SetCapHatching(NumberOf(p, "hatch", cutaway->GetCapHatching()));
  const std::string culling =
    ChoiceOf(p, "culling", vtkFXCutawayEffect::GetCullingAsString(cutaway->GetCulling()));
  cutaway->SetCulling(culling == "none" ? vtkFXCutawayEffect::NoCulling
      : culling == "back"               ? vtkFXCutawayEffect::BackCulling
                                        : vtkFXCutawayEffect::FrontCulling);
  return cutaway;
}
}

Description CutawayDescription()
{
  return { "cutaway",
    "cutaways (book chapter 6): planes, spheres and boxes discard what they cut; caps",
    { Numbers("plane", "none",
        "NX,NY,NZ,D: cuts N.x > D (several: 4 numbers each; 16 cutters in all at most)", -4, -1e30,
        1e30, MaximumCutters)
        .Writes("NX,NY,NZ,D"),
      Numbers("sphere", "none", "X,Y,Z,R: cuts the inside (several: 4 numbers each)", -4, -1e30,
        1e30, MaximumCutters)
        .Writes("X,Y,Z,R"),
      Numbers("box", "none", "XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX: cuts the inside (several: 6 each)", -6,
        -1e30, 1e30, MaximumCutters)
        .Writes("XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX"),
      Choice("space", "object", "where the cutters live", { "object", "world" }),
      Choice("combine", "union", "what several cutters cut", { "union", "intersection" }),
      Flag("invert", "0", "1: keep what the cutters hold, cut the rest"),
      Color("back-color", "as VTK draws them", "the back faces' diffuse colour R,G,B"),
      Choice("back-coloring", "material",
        "with back-color, what the back of a scalar-coloured actor shows",
        { "material", "scalars", "tinted" }),
      Color("cap", "none", "caps on cut closed surfaces, in this colour R,G,B"),
      Number(
        "hatch", "0", "caps: a hatching line every this many pixels (0: none)", 0.0, 1000.0, 32),
      Choice("culling", "none", "which faces to discard (the mesh's front and back)",
        { "none", "back", "front" }) },
    MakeCutaway,
    // the defaults cut nothing: a plane through the top of the sphere, capped
    { "--source", "sphere:resolution=32", "--effect", "cutaway:plane=0,0,1,0.1,cap=1,0,0",
      "--camera-position", "1,1,2" } };
}
}
