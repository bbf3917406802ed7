#include "vtkFXOrderIndependentPass.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                    // Auto: the layers' colours
#include "vtkCellData.h"                 // ... scalars
#include "vtkDualDepthPeelingPass.h"     // the Peeling method
#include "vtkFXBlendingPass.h"           // Additive, Multiplicative, Book
#include "vtkFXEffectStack.h"            // ... effects change them
#include "vtkFXFrameReport.h"            // Auto: the budget, and what it chose
#include "vtkFXPerPixelListPass.h"       // PerPixelLists
#include "vtkFXPerPixelListStatistics.h" // its statistics
#include "vtkFXWeightedBlendPass.h"      // Weighted
#include "vtkMapper.h"                   // ... the mapper
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkPointData.h"                // ... scalars
#include "vtkPolyData.h"                 // ... the mapper's input
#include "vtkProperty.h"                 // ... the material
#include "vtkRenderState.h"              // the renderer
#include "vtkRenderWindow.h"             // multisampling
#include "vtkRenderer.h"                 // the window

#include <algorithm> // min, max
#include <cmath>     // HUGE_VAL
#include <cstring>   // strcmp
#include <sstream>   // Auto's reasons

vtkStandardNewMacro(vtkFXOrderIndependentPass);

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::vtkFXOrderIndependentPass()
{
  this->DualDepthPeeling->SetOcclusionRatio(0.0); // every peel, as NumberOfPeels says
}

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::~vtkFXOrderIndependentPass() = default;

//------------------------------------------------------------------------------
const char* vtkFXOrderIndependentPass::GetMethodAsString(int method)
{
  switch (method)
  {
    case Additive:
      return "additive";
    case Multiplicative:
      return "multiplicative";
    case Book:
      return "book";
    case Weighted:
      return "weighted";
    case Peeling:
      return "peeling";
    case Auto:
      return "auto";
    default:
      return "lists";
  }
}

int vtkFXOrderIndependentPass::GetMethodFromString(const char* name)
{
  for (int m = Additive; name && m <= Auto; ++m)
  {
    if (std::strcmp(name, GetMethodAsString(m)) == 0)
    {
      return m;
    }
  }
  return name && std::strcmp(name, "exact") == 0 ? PerPixelLists : -1; // the former name
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetTranslucentPass(vtkRenderPass* pass)
{
  this->Superclass::SetTranslucentPass(pass);
  this->Blending->SetTranslucentPass(pass);
  this->WeightedBlend->SetTranslucentPass(pass);
  this->DualDepthPeeling->SetTranslucentPass(pass);
  this->PerPixelList->SetTranslucentPass(pass);
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetWeightFunction(int function)
{
  this->WeightedBlend->SetWeightFunction(function); // checks it
  this->PerPixelList->GetFallbackPass()->SetWeightFunction(this->GetWeightFunction());
  this->Modified();
}

int vtkFXOrderIndependentPass::GetWeightFunction()
{
  return this->WeightedBlend->GetWeightFunction();
}

void vtkFXOrderIndependentPass::SetMaximumNumberOfNodes(vtkIdType nodes)
{
  this->PerPixelList->SetMaximumNumberOfNodes(nodes);
  this->Modified();
}

vtkIdType vtkFXOrderIndependentPass::GetMaximumNumberOfNodes()
{
  return this->PerPixelList->GetMaximumNumberOfNodes();
}

//------------------------------------------------------------------------------
vtkFXPerPixelListStatistics* vtkFXOrderIndependentPass::GetLastFrameStatistics()
{
  return this->PerPixelList->GetLastFrameStatistics();
}

vtkIdType vtkFXOrderIndependentPass::GetNodeCapacity()
{
  return this->PerPixelList->GetNodeCapacity();
}

int vtkFXOrderIndependentPass::GetNumberOfOverflows()
{
  return this->PerPixelList->GetNumberOfOverflows();
}

vtkIdType vtkFXOrderIndependentPass::GetLastNumberOfFragments()
{
  return this->GetLastFrameStatistics()->GetFragments();
}

vtkIdType vtkFXOrderIndependentPass::GetLastNumberOfDeepPixels()
{
  return this->GetLastFrameStatistics()->GetPixelsOverSortLimit();
}

//------------------------------------------------------------------------------
vtkFXBlendingPass* vtkFXOrderIndependentPass::GetBlendingPass()
{
  return this->Blending;
}

vtkFXWeightedBlendPass* vtkFXOrderIndependentPass::GetWeightedBlendPass()
{
  return this->WeightedBlend;
}

vtkDualDepthPeelingPass* vtkFXOrderIndependentPass::GetPeelingPass()
{
  return this->DualDepthPeeling;
}

vtkFXPerPixelListPass* vtkFXOrderIndependentPass::GetPerPixelListPass()
{
  return this->PerPixelList;
}

//------------------------------------------------------------------------------
vtkRenderPass* vtkFXOrderIndependentPass::PassFor(const vtkRenderState* s)
{
  switch (this->Method)
  {
    case Weighted:
      this->WeightedBlend->MeasureErrorBoundOff(); // Auto's alone
      return this->WeightedBlend;
    case Peeling:
    {
      const int samples = s->GetRenderer()->GetRenderWindow()->GetMultiSamples();
      if (samples <= 1)
      {
        this->DualDepthPeeling->SetMaximumNumberOfPeels(this->NumberOfPeels);
        return this->DualDepthPeeling;
      }
      // VTK 9.1's vtkDualDepthPeelingPass draws wrong pixels inside surfaces
      // with multisampling (plain VTK as well: Testing/Unit/TestWindowChanges.cxx)
      if (!this->WarnedPeelingMultisampled)
      {
        vtkWarningMacro(<< "the peeling method does not work with multisampling (VTK 9.1's dual "
                           "depth peeling); drawing with per-pixel lists while the window has "
                        << samples << " samples");
        this->WarnedPeelingMultisampled = true;
      }
      return this->PerPixelList;
    }
    case PerPixelLists:
      return this->PerPixelList;
    default:
      this->Blending->SetMode(this->Method); // the blending modes are the first methods
      return this->Blending;
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::Render(const vtkRenderState* s)
{
  if (!this->ShouldRender(s))
  {
    return; // no delegate (warned), or no translucent geometry: no work
  }
  if (this->Method == Auto)
  {
    this->RenderAuto(s);
    return;
  }
  vtkRenderPass* pass = this->PassFor(s);
  pass->Render(s);
  this->NumberOfRenderedProps = pass->GetNumberOfRenderedProps();
  // the frame's report: the lists know whether they were exact; the others
  // measure nothing
  if (vtkFXFrameReport* report = vtkFXFrameReport::For(s->GetRenderer()))
  {
    const bool lists = pass == this->PerPixelList.GetPointer();
    const bool exact = lists && this->GetLastFrameStatistics()->IsExact();
    report->Record(this, "oit", lists ? "lists" : GetMethodAsString(this->Method),
      lists ? (exact ? "method fixed; the lists sorted every pixel exactly"
                     : "method fixed; the lists were not exact this frame")
            : "method fixed; its error is not measured",
      exact ? 0.0 : HUGE_VAL, vtkFXFrameReport::ToleranceFor(s->GetRenderer()));
  }
}

//------------------------------------------------------------------------------
namespace
{
// The largest channel range of the translucent layers' colours where the
// scene fixes them (else -1): every translucent prop an unlit vtkActor drawn
// by VTK's own polydata mapper, not colouring by scalars, without textures,
// edges, vertices, a back-face property, spheres or tubes, PBR or vtkfx
// effects. VTK 9.1 to 9.7 draw each fragment of such an actor in
// Ka Ca + Kd Cd (the "no lighting" case of vtkOpenGLPolyDataMapper's
// shader), so no pixel's layers can differ by more than these colours do.
double FixedColourRange(const vtkRenderState* s)
{
  double lowest[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL };
  double highest[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (!prop->HasTranslucentPolygonalGeometry())
    {
      continue;
    }
    auto* actor = vtkActor::SafeDownCast(prop);
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    auto* input = mapper ? vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0)) : nullptr;
    vtkProperty* p = actor ? actor->GetProperty() : nullptr;
    vtkFXEffectStack* effects = actor ? vtkFXEffectStack::Find(actor) : nullptr;
    const bool scalars = mapper && mapper->GetScalarVisibility() &&
      (!input || mapper->GetScalarMode() != VTK_SCALAR_MODE_DEFAULT ||
        input->GetPointData()->GetScalars() || input->GetCellData()->GetScalars());
    if (!mapper || std::strcmp(mapper->GetClassName(), "vtkOpenGLPolyDataMapper") != 0 || scalars ||
      p->GetLighting() || actor->GetTexture() || p->GetNumberOfTextures() > 0 ||
      p->GetEdgeVisibility() || p->GetVertexVisibility() || actor->GetBackfaceProperty() ||
      p->GetRenderPointsAsSpheres() || p->GetRenderLinesAsTubes() ||
      p->GetInterpolation() == VTK_PBR || (effects && effects->GetNumberOfEffects() > 0))
    {
      return -1.0;
    }
    if (p->GetOpacity() <= 0.0)
    {
      continue; // no colour of it shows
    }
    double ambient[3], diffuse[3];
    p->GetAmbientColor(ambient);
    p->GetDiffuseColor(diffuse);
    for (int c = 0; c < 3; ++c)
    {
      const double colour = p->GetAmbient() * ambient[c] + p->GetDiffuse() * diffuse[c];
      lowest[c] = std::min(lowest[c], colour);
      highest[c] = std::max(highest[c], colour);
    }
  }
  double range = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    range = std::max(range, highest[c] - lowest[c]);
  }
  // the shader's float arithmetic: equal colours stay equal, others may
  // differ by a few float roundings more
  return range > 0.0 ? range + 1e-6 : 0.0;
}
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderAuto(const vtkRenderState* s)
{
  // 1. choose from the last measurement: blending where its bound was
  // within the budget, else the lists (and at the first frame)
  vtkRenderer* renderer = s->GetRenderer();
  const double tolerance = vtkFXFrameReport::ToleranceFor(renderer);
  const double fixed = FixedColourRange(s);
  const double last = this->LastWeightedBound;
  const bool blend = (fixed >= 0.0 && fixed <= tolerance) || (last >= 0.0 && last <= tolerance);
  std::ostringstream why;
  double bound = HUGE_VAL;
  // 2. draw, measuring this frame's bound for the next (unless the actors'
  // colours bound it)
  if (blend && fixed >= 0.0 && fixed <= tolerance)
  {
    this->WeightedBlend->MeasureErrorBoundOff();
    this->WeightedBlend->Render(s);
    this->NumberOfRenderedProps = this->WeightedBlend->GetNumberOfRenderedProps();
    bound = this->LastWeightedBound = fixed;
    why << "every translucent actor is unlit in one colour of its own, and those colours differ "
           "by at most "
        << fixed << ": weighted blending's bound";
  }
  else if (blend)
  {
    this->WeightedBlend->MeasureErrorBoundOn();
    this->WeightedBlend->Render(s);
    this->NumberOfRenderedProps = this->WeightedBlend->GetNumberOfRenderedProps();
    bound = this->WeightedBlend->GetLastErrorBound();
    this->LastWeightedBound = bound < 0.0 ? -1.0 : bound;
    why << "the last frame's layers allowed weighted blending (bound " << last
        << "); this frame's layers differ in colour by at most " << (bound < 0.0 ? HUGE_VAL : bound)
        << " where they overlap";
    bound = bound < 0.0 ? HUGE_VAL : bound;
  }
  else
  {
    this->PerPixelList->Render(s);
    this->NumberOfRenderedProps = this->PerPixelList->GetNumberOfRenderedProps();
    vtkFXPerPixelListStatistics* statistics = this->PerPixelList->GetLastFrameStatistics();
    this->LastWeightedBound = statistics->GetWeightedErrorBound();
    bound = statistics->IsExact() ? 0.0 : HUGE_VAL;
    if (last < 0.0)
    {
      why << "no measurement yet: the lists are exact and measure the layers";
    }
    else
    {
      why << "weighted blending's bound " << last << " exceeds the tolerance";
    }
    if (!statistics->IsExact())
    {
      why << "; not exact this frame: "
          << (statistics->GetFellBack() ? statistics->GetFallbackReason()
                                        : "pixels over the sort limit");
    }
  }
  // 3. the frame's report
  if (vtkFXFrameReport* report = vtkFXFrameReport::For(renderer))
  {
    report->Record(this, "oit", blend ? "weighted" : "lists", why.str(), bound, tolerance);
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->Blending->ReleaseGraphicsResources(w);
  this->WeightedBlend->ReleaseGraphicsResources(w);
  this->DualDepthPeeling->ReleaseGraphicsResources(w);
  this->PerPixelList->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodAsString(this->Method) << "\n";
  os << indent << "LastWeightedBound: " << this->LastWeightedBound << "\n";
  os << indent << "WeightFunction: " << this->GetWeightFunction() << "\n";
  os << indent << "NumberOfPeels: " << this->NumberOfPeels << "\n";
  os << indent << "MaximumNumberOfNodes: " << this->GetMaximumNumberOfNodes() << "\n";
  os << indent << "NodeCapacity: " << this->GetNodeCapacity() << "\n";
  os << indent << "NumberOfOverflows: " << this->GetNumberOfOverflows() << "\n";
  os << indent << "LastFrameStatistics:\n";
  this->GetLastFrameStatistics()->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
Description OrderIndependentDescription()
{
  return { "oit", "vtkfx's order-independent translucency (vtkFXOrderIndependentPass)",
    { Choice("method", "weighted",
        "how translucent layers combine (lists: per-pixel lists, sorted; exact: its former name; "
        "auto: weighted where its bound is within the tolerance, else lists)",
        { "additive", "multiplicative", "book", "weighted", "peeling", "lists", "exact", "auto" }),
      Choice("weight", "7", "weighted: McGuire and Bavoil 2013's weight equation, 0 for w = 1",
        { "0", "7", "8", "9", "10" }),
      Integer("peels", "16", "peeling: maximum number of peels", 1, 10000, 64) },
    nullptr };
}
}
