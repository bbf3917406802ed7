#include "vtkFXOrderIndependentPass.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkDualDepthPeelingPass.h"     // the Peeling method
#include "vtkFXBlendingPass.h"           // Additive, Multiplicative, Book
#include "vtkFXPerPixelListPass.h"       // PerPixelLists
#include "vtkFXPerPixelListStatistics.h" // its statistics
#include "vtkFXWeightedBlendPass.h"      // Weighted
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkRenderState.h"              // the renderer
#include "vtkRenderWindow.h"             // multisampling
#include "vtkRenderer.h"                 // the window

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
    default:
      return "lists";
  }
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
  vtkRenderPass* pass = this->PassFor(s);
  pass->Render(s);
  this->NumberOfRenderedProps = pass->GetNumberOfRenderedProps();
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
        "how translucent layers combine (lists: per-pixel lists, sorted; exact: its former name)",
        { "additive", "multiplicative", "book", "weighted", "peeling", "lists", "exact" }),
      Choice("weight", "7", "weighted: McGuire and Bavoil 2013's weight equation, 0 for w = 1",
        { "0", "7", "8", "9", "10" }),
      Integer("peels", "16", "peeling: maximum number of peels", 1, 10000, 64) },
    nullptr };
}
}
