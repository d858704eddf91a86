// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMPhongColorRepresentationProxy.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

#include <cstring>

vtkStandardNewMacro(vtkSMPhongColorRepresentationProxy);

vtkSMPhongColorRepresentationProxy::vtkSMPhongColorRepresentationProxy() = default;

vtkSMPhongColorRepresentationProxy::~vtkSMPhongColorRepresentationProxy()
{
  // The display owns this subproxy, so it is still alive here unless it is being destroyed
  // (then its observers go with it).
  if (this->Display && this->ObserverId)
  {
    this->Display->RemoveObserver(this->ObserverId);
  }
}

void vtkSMPhongColorRepresentationProxy::CreateVTKObjects()
{
  if (this->ObjectsCreated)
  {
    return;
  }
  this->Superclass::CreateVTKObjects();
  // The display (the parent) is complete by now: its VTK objects are created with ours.
  vtkSMProxy* display = this->GetParentProxy();
  if (display && !this->ObserverId && display->GetProperty("Representation"))
  {
    this->Display = display;
    this->ObserverId = display->AddObserver(vtkCommand::PropertyModifiedEvent, this,
      &vtkSMPhongColorRepresentationProxy::OnDisplayPropertyModified);
  }
}

void vtkSMPhongColorRepresentationProxy::OnDisplayPropertyModified(
  vtkObject*, unsigned long, void* name)
{
  const char* property = static_cast<const char*>(name);
  if (!property || strcmp(property, "Representation") != 0 || !this->Display)
  {
    return;
  }
  const char* value = vtkSMPropertyHelper(this->Display, "Representation").GetAsString(0);
  const std::string now = value ? value : "";
  if (now == this->LastRepresentation)
  {
    return;
  }
  this->LastRepresentation = now;
  if (now == RepresentationName)
  {
    vtkSMPhongColorRepresentationProxy::ShowPhongColor(this->Display);
  }
}

bool vtkSMPhongColorRepresentationProxy::ShowPhongColor(vtkSMProxy* display)
{
  if (!display || !display->GetProperty("Input") || !display->GetProperty("ColorArrayName"))
  {
    return false;
  }
  vtkSMPropertyHelper input(display, "Input", /*quiet=*/true);
  auto* source = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy(0));
  if (!source)
  {
    return false;
  }
  vtkPVDataInformation* info = source->GetDataInformation(input.GetOutputPort(0));
  if (!info)
  {
    return false;
  }
  // The array vtkPhongColorRepresentation draws: unsigned char, 3 or 4 components, cells first.
  const char* name = "PhongColor";
  int association = -1;
  for (int where :
    { vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkDataObject::FIELD_ASSOCIATION_POINTS })
  {
    vtkPVArrayInformation* array = info->GetArrayInformation(name, where);
    if (array && array->GetDataType() == VTK_UNSIGNED_CHAR &&
      (array->GetNumberOfComponents() == 3 || array->GetNumberOfComponents() == 4))
    {
      association = where;
      break;
    }
  }
  if (association < 0)
  {
    return false;
  }
  // As choosing the array in the colour toolbar does (ColorArrayName and its lookup table),
  // then direct colours: what the representation draws.
  vtkSMPVRepresentationProxy::SetScalarColoring(display, name, association);
  if (display->GetProperty("MapScalars"))
  {
    vtkSMPropertyHelper(display, "MapScalars").Set(0);
  }
  display->UpdateVTKObjects();
  return true;
}

void vtkSMPhongColorRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastRepresentation: " << this->LastRepresentation << "\n";
}
