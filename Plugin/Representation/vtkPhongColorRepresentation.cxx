// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongColorRepresentation.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkMapper.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"

vtkStandardNewMacro(vtkPhongColorRepresentation);

namespace
{
/// An array usable as direct colours: unsigned char with 3 or 4 components.
bool IsColorArray(vtkDataArray* a)
{
  return a && a->GetDataType() == VTK_UNSIGNED_CHAR &&
    (a->GetNumberOfComponents() == 3 || a->GetNumberOfComponents() == 4);
}

/// Where `name` is in `data` (cells first: flat shading's place), or -1.
int FindAssociation(vtkDataObject* data, const char* name)
{
  if (!data || !name)
  {
    return -1;
  }
  int found = -1;
  auto visit = [&](vtkDataSet* ds)
  {
    if (!ds || found == vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      return;
    }
    if (IsColorArray(ds->GetCellData()->GetArray(name)))
    {
      found = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    }
    else if (found < 0 && IsColorArray(ds->GetPointData()->GetArray(name)))
    {
      found = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    }
  };
  if (auto cd = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      visit(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    visit(vtkDataSet::SafeDownCast(data));
  }
  return found;
}

void ShowDirect(vtkMapper* mapper, const char* name, int association)
{
  if (!mapper)
  {
    return;
  }
  mapper->SetScalarVisibility(1);
  mapper->SelectColorArray(name);
  mapper->SetScalarMode(association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
      : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  mapper->SetColorModeToDirectScalars();
}
}

vtkPhongColorRepresentation::vtkPhongColorRepresentation()
{
  this->SetPhongColorArrayName("PhongColor");
}

vtkPhongColorRepresentation::~vtkPhongColorRepresentation()
{
  this->SetPhongColorArrayName(nullptr);
}

void vtkPhongColorRepresentation::UpdateColoringParameters()
{
  // ParaView's own settings first (representation type, edges, user's colouring) ...
  this->Superclass::UpdateColoringParameters();

  // ... then, when the rendered data has the colour array, show it as it is.
  this->LastAssociation =
    FindAssociation(this->Mapper->GetInputDataObject(0, 0), this->PhongColorArrayName);
  if (this->LastAssociation < 0)
  {
    this->Superclass::SetMapScalars(this->MapScalars);
    this->Property->SetLighting(true);
    return;
  }
  ShowDirect(this->Mapper, this->PhongColorArrayName, this->LastAssociation);
  // The decimated geometry shown while interacting may keep the array elsewhere, or not at all.
  const int lod =
    FindAssociation(this->LODMapper->GetInputDataObject(0, 0), this->PhongColorArrayName);
  ShowDirect(this->LODMapper, this->PhongColorArrayName, lod < 0 ? this->LastAssociation : lod);
  // Unlit: the fragment is ambient + diffuse colour; with ambient 0 and diffuse 1 that is the
  // scalar colour itself, whatever the display's Ambient/Diffuse/Specular say.
  this->Property->SetLighting(false);
  this->Property->SetAmbient(0.0);
  this->Property->SetDiffuse(1.0);
  this->Property->SetSpecular(0.0);
}

void vtkPhongColorRepresentation::SetMapScalars(int val)
{
  this->MapScalars = val;
  this->Superclass::SetMapScalars(val);
}

void vtkPhongColorRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PhongColorArrayName: "
     << (this->PhongColorArrayName ? this->PhongColorArrayName : "(none)") << "\n";
  os << indent << "LastAssociation: " << this->LastAssociation << "\n";
}
