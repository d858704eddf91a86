// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongIntensityGeometry.h"

#include "MeshNormals.h"
#include "vtkOpenMeshNormals.h"
#include "vtkPhongFaceSet.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkPhongIntensityGeometry::vtkPhongIntensityGeometry(vtkAlgorithm* owner)
  : Owner(owner)
{
  // The inner normals filter reports into the first 70% of the owner's progress.
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(owner);
  forward->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* inner = static_cast<vtkAlgorithm*>(caller);
      auto* outer = static_cast<vtkAlgorithm*>(self);
      outer->UpdateProgress(0.7 * inner->GetProgress());
#ifndef PHONGSHADING_HAS_CONTAINER_ALGORITHM
      // Without vtkAlgorithm::SetContainerAlgorithm (VTK < 9.3) the inner filter sees only its own
      // flag: pass down an abort raised on us, typically by an observer of the progress just sent.
      if (outer->GetAbortExecute())
      {
        inner->SetAbortExecute(1);
      }
#endif
    });
  this->Normals->AddObserver(vtkCommand::ProgressEvent, forward);
#ifdef PHONGSHADING_HAS_CONTAINER_ALGORITHM
  this->Normals->SetContainerAlgorithm(owner); // its CheckAbort also asks the owner's
#endif
  // Its errors become the owner's, so observers of the owner (and ParaView) see the reason.
  vtkNew<vtkCallbackCommand> keep;
  keep->SetClientData(&this->NormalsError);
  keep->SetCallback(
    [](vtkObject*, unsigned long, void* error, void* text)
    {
      std::string message = text ? static_cast<const char*>(text) : "";
      const auto at = message.rfind("): ");
      *static_cast<std::string*>(error) =
        at == std::string::npos ? message : message.substr(at + 3);
    });
  this->Normals->AddObserver(vtkCommand::ErrorEvent, keep);
}

vtkPhongIntensityGeometry::~vtkPhongIntensityGeometry() = default;

//------------------------------------------------------------------------------
// Normals and topology: recomputed only when the input or a normals parameter changed.
bool vtkPhongIntensityGeometry::Update(
  vtkPolyData* input, const Keys& keys, int piece, int pieces, std::string& error, bool& computed)
{
  computed = false;
  error.clear();
  this->Piece = piece;
  this->Pieces = pieces;
  const Keys& c = this->Current;
  const bool flat = keys.Mode == 0;
  const bool sameKeys = this->Built && this->Input.GetPointer() == input &&
    this->InputMTime == input->GetMTime() && c.Mode == keys.Mode &&
    c.GhostLevels == keys.GhostLevels && c.NeedNormals == keys.NeedNormals &&
    (!keys.NeedNormals || flat ||
      (c.Weighting == keys.Weighting && c.Split == keys.Split &&
        (!keys.Split || c.Angle == keys.Angle)));
  // In pieces (MPI) a rank rebuilds only when the input or a setting changed, never because of
  // its own last outcome (a failure, an empty piece): so all ranks decide alike and take part in
  // the same boundary exchanges of the inner filter (vtkPhongBoundaryExchange).
  if (sameKeys && (this->Structure || pieces > 1))
  {
    if (!this->Structure && input->GetNumberOfPoints() > 0)
    {
      error = "Cannot shade: the last execution on this input failed.";
    }
    return this->Structure != nullptr;
  }
  this->Structure = nullptr;
  this->PositionCopy.clear();
  this->Input = input;
  this->InputMTime = input->GetMTime();
  this->Current = keys;
  this->Built = true;
  if (input->GetNumberOfPoints() == 0 && (flat || !keys.NeedNormals))
  {
    return false; // an empty piece: flat shading (or no normals) exchanges nothing
  }
  if (!keys.NeedNormals)
  {
    return this->PassStructure(input, error);
  }
  computed = this->Build(input, error);
  return computed;
}

bool vtkPhongIntensityGeometry::Build(vtkPolyData* input, std::string& error)
{
  return this->Current.Mode == 0 ? this->BuildFlat(input, error) : this->BuildGouraud(input, error);
}

//------------------------------------------------------------------------------
// Flat needs face normals and centroids only: no halfedge mesh, no vertex normals.
bool vtkPhongIntensityGeometry::BuildFlat(vtkPolyData* input, std::string& error)
{
  vtkPhongFaceSet faces;
  if (!faces.Extract(input, error))
  {
    error = "Cannot shade: " + error + ".";
    return false;
  }
  phong::FaceGeometry geometry;
  phong::computeFaceGeometry(faces.View(), true, geometry);
  this->Structure = vtkSmartPointer<vtkPolyData>::New();
  faces.CopyStructureAndData(input, this->Structure);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(faces.GetFirstFaceCell() + faces.GetNumberOfFaces());
  std::fill_n(normals->GetPointer(0), 3 * faces.GetFirstFaceCell(), 0.0);
  std::copy(geometry.Normals.begin(), geometry.Normals.end(),
    normals->GetPointer(3 * faces.GetFirstFaceCell()));
  this->Structure->GetCellData()->SetNormals(normals);
  this->PositionCopy = std::move(geometry.Centroids);
  this->Positions = this->PositionCopy.data();
  this->ElementNormals = normals->GetPointer(3 * faces.GetFirstFaceCell());
  this->FirstElement = faces.GetFirstFaceCell();
  this->NumberOfElements = faces.GetNumberOfFaces();
  return true;
}

//------------------------------------------------------------------------------
// Gouraud: the inner vtkOpenMeshNormals (vertex normals, optional crease splitting).
bool vtkPhongIntensityGeometry::BuildGouraud(vtkPolyData* input, std::string& error)
{
  vtkOpenMeshNormals* normals = this->Normals;
  normals->SetVertexNormalWeighting(this->Current.Weighting);
  normals->SetSplitting(this->Current.Split);
  normals->SetFeatureAngle(this->Current.Angle);
  normals->SetComputePointNormals(true);
  normals->SetComputeCellNormals(false);
  normals->SetInputData(input);
  this->NormalsError.clear();
  // Keep the ghost levels our consumer asked for; the extra one is dropped at the end. The
  // piece request tells it whether to exchange boundary normals with the other ranks (MPI).
  normals->UpdatePiece(this->Piece, this->Pieces, this->Current.GhostLevels);
  normals->SetInputData(nullptr);
  if (vtkPhongFaceSet::CheckAbort(this->Owner))
  {
    this->Input = nullptr; // not a result: the next execution rebuilds
    return false;          // aborted, not failed: the owner leaves the output empty
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return false; // an empty piece: it ran only to take part in the other ranks' exchange
  }
  vtkPolyData* out = normals->GetOutput();
  auto* pointNormals = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetNormals());
  if (!pointNormals || normals->GetErrorCode() || out->GetNumberOfPoints() == 0)
  {
    error = "Cannot shade: " +
      (this->NormalsError.empty() ? std::string("no vertex normals") : this->NormalsError);
    return false;
  }
  this->Structure = vtkSmartPointer<vtkPolyData>::New();
  this->Structure->ShallowCopy(out);
  vtkDataArray* points = this->Structure->GetPoints()->GetData();
  if (auto* d = vtkDoubleArray::FastDownCast(points))
  {
    this->Positions = d->GetPointer(0);
  }
  else
  {
    const auto range = vtk::DataArrayValueRange<3>(points);
    this->PositionCopy.assign(range.begin(), range.end());
    this->Positions = this->PositionCopy.data();
  }
  this->ElementNormals = pointNormals->GetPointer(0);
  this->FirstElement = 0;
  this->NumberOfElements = this->Structure->GetNumberOfPoints();
  return true;
}

//------------------------------------------------------------------------------
// Nothing reads normals: the input's structure and arrays as they are, every element ambient.
bool vtkPhongIntensityGeometry::PassStructure(vtkPolyData* input, std::string& error)
{
  const vtkIdType faces = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (faces == 0)
  {
    error = "Cannot shade: the input has no polygons or triangle strips.";
    return false;
  }
  this->Structure = vtkSmartPointer<vtkPolyData>::New();
  this->Structure->ShallowCopy(input);
  this->Positions = this->ElementNormals = nullptr;
  const bool flat = this->Current.Mode == 0;
  this->FirstElement = flat ? input->GetNumberOfVerts() + input->GetNumberOfLines() : 0;
  this->NumberOfElements = flat ? faces : input->GetNumberOfPoints();
  return true;
}
