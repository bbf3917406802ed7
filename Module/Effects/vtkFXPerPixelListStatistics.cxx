#include "vtkFXPerPixelListStatistics.h"

#include "vtkObjectFactory.h" // for vtkStandardNewMacro

vtkStandardNewMacro(vtkFXPerPixelListStatistics);

//------------------------------------------------------------------------------
vtkFXPerPixelListStatistics::vtkFXPerPixelListStatistics() = default;
vtkFXPerPixelListStatistics::~vtkFXPerPixelListStatistics() = default;

//------------------------------------------------------------------------------
void vtkFXPerPixelListStatistics::SetFallback(const std::string& reason)
{
  if (reason != this->FallbackReason)
  {
    this->FallbackReason = reason;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListStatistics::Reset()
{
  this->Fragments = this->NodeCapacity = this->PixelsSorted = 0;
  this->DeepestPixel = this->PixelsOverSortLimit = 0;
  this->WeightedErrorBound = -1.0;
  this->FallbackReason.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListStatistics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Fragments: " << this->Fragments << "\n";
  os << indent << "NodeCapacity: " << this->NodeCapacity << "\n";
  os << indent << "NodesUsed: " << this->GetNodesUsed() << "\n";
  os << indent << "PixelsSorted: " << this->PixelsSorted << "\n";
  os << indent << "DeepestPixel: " << this->DeepestPixel << "\n";
  os << indent << "PixelsOverSortLimit: " << this->PixelsOverSortLimit << "\n";
  os << indent << "SortLimit: " << this->SortLimit << "\n";
  os << indent << "WeightedErrorBound: " << this->WeightedErrorBound << "\n";
  os << indent << "FellBack: " << (this->GetFellBack() ? "yes: " : "no") << this->FallbackReason
     << "\n";
  os << indent << "Exact: " << (this->IsExact() ? "yes" : "no") << "\n";
}
