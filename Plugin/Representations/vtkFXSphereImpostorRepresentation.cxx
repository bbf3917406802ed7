#include "vtkFXSphereImpostorRepresentation.h"

#include "vtkAppendPolyData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkFXSphereImpostorMapper.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVView.h" // REQUEST_RENDER, the delivered piece
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"

vtkStandardNewMacro(vtkFXSphereImpostorRepresentation);

vtkFXSphereImpostorRepresentation::vtkFXSphereImpostorRepresentation()
{
  this->Impostors->SetRadius(0.1);
}

vtkFXSphereImpostorRepresentation::~vtkFXSphereImpostorRepresentation() = default;

void vtkFXSphereImpostorRepresentation::SetRadius(double radius)
{
  this->Impostors->SetRadius(radius);
  this->Modified();
}

double vtkFXSphereImpostorRepresentation::GetRadius() const
{
  return this->Impostors->GetRadius();
}

void vtkFXSphereImpostorRepresentation::SetRadiusArray(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->RadiusArray)
  {
    this->RadiusArray = value;
    this->Impostors->SetRadiusArrayName(value);
    this->Modified();
  }
}

void vtkFXSphereImpostorRepresentation::SetRadiusScale(double scale)
{
  this->Impostors->SetRadiusScale(scale);
  this->Modified();
}

double vtkFXSphereImpostorRepresentation::GetRadiusScale() const
{
  return this->Impostors->GetRadiusScale();
}

int vtkFXSphereImpostorRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  // ParaView's own render request first: the piece delivered, the colouring set on its mapper
  const int result = this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // ParaView's colouring (array, lookup table, direct colours) on the impostors; the copy
    // takes the mapper's input too (vtkPolyDataMapper::ShallowCopy), replaced just after
    this->Impostors->ShallowCopy(this->Mapper);
    this->UpdateImpostorInput(vtkPVView::GetDeliveredPiece(inInfo, this));
    // the spheres in still and interactive renders alike
    this->Actor->SetMapper(this->Impostors);
    this->Actor->SetLODMapper(this->Impostors);
  }
  return result;
}

bool vtkFXSphereImpostorRepresentation::NeedsOrderedCompositing()
{
  // Opaque spheres write their depth per pixel: composited by depth, the data left where it is.
  // (ParaView's rule also counts colours not mapped through a lookup table, which the element
  // colours of a PDB file are; its redistribution then drops points no cell uses, and vertices
  // on a boundary between the ranks' regions.)
  return this->Property->GetOpacity() < 1.0;
}

void vtkFXSphereImpostorRepresentation::UpdateImpostorInput(vtkDataObject* delivered)
{
  if (auto* polydata = vtkPolyData::SafeDownCast(delivered))
  {
    this->Impostors->SetInputDataObject(polydata);
    return;
  }
  // a composite (ParaView delivers multiblocks): its polydata leaves, appended
  vtkNew<vtkAppendPolyData> append;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(delivered))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        append->AddInputData(leaf);
      }
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    vtkNew<vtkPolyData> empty;
    this->Impostors->SetInputDataObject(empty);
    return;
  }
  append->Update();
  this->Impostors->SetInputDataObject(append->GetOutput());
}

void vtkFXSphereImpostorRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->GetRadius() << "\n";
  os << indent << "RadiusArray: " << (this->RadiusArray.empty() ? "(none)" : this->RadiusArray)
     << "\n";
  os << indent << "RadiusScale: " << this->GetRadiusScale() << "\n";
  os << indent << "Spheres: "
     << (this->Impostors->GetInput() ? this->Impostors->GetInput()->GetNumberOfPoints() : 0)
     << "\n";
}
