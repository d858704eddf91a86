// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenMeshNormals.h"

#include "MeshNormals.h"
#include "vtkPhongBoundaryExchange.h"
#include "vtkPhongFaceSet.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <numeric>

vtkStandardNewMacro(vtkOpenMeshNormals);

namespace
{
vtkSmartPointer<vtkDoubleArray> NewNormals(vtkIdType n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName("Normals");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  return a;
}

/// Replaces the output's points and point data by the split point set (copies of input points).
void ApplySplit(vtkPolyData* input, const vtkPhongFaceSet& faces, const phong::SplitNormals& split,
  vtkPolyData* output)
{
  const vtkIdType nOut = static_cast<vtkIdType>(split.PointOrigin.size());
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(nOut);
  to->SetNumberOfIds(nOut);
  std::copy(split.PointOrigin.begin(), split.PointOrigin.end(), from->GetPointer(0));
  std::iota(to->GetPointer(0), to->GetPointer(0) + nOut, vtkIdType(0));

  vtkDataArray* inPts = input->GetPoints()->GetData();
  vtkSmartPointer<vtkDataArray> outPts = vtk::TakeSmartPointer(inPts->NewInstance());
  outPts->SetNumberOfComponents(3);
  outPts->SetNumberOfTuples(nOut);
  inPts->GetTuples(from, outPts);
  vtkNew<vtkPoints> points;
  points->SetData(outPts);
  output->SetPoints(points);

  vtkNew<vtkPointData> pd;
  pd->CopyAllocate(input->GetPointData(), nOut);
  pd->CopyData(input->GetPointData(), from, to);
  output->GetPointData()->ShallowCopy(pd);
  output->SetPolys(faces.MakeFaceCells(split.CornerPoints.data()));

  vtkSmartPointer<vtkDoubleArray> normals = NewNormals(nOut);
  std::copy(split.Normals.begin(), split.Normals.end(), normals->GetPointer(0));
  output->GetPointData()->SetNormals(normals);
}
}

//------------------------------------------------------------------------------
vtkOpenMeshNormals::vtkOpenMeshNormals()
  : VertexNormalWeighting(UNWEIGHTED)
  , ComputePointNormals(1)
  , ComputeCellNormals(1)
  , Splitting(1)
  , FeatureAngle(30.0)
{
}

vtkOpenMeshNormals::~vtkOpenMeshNormals() = default;

//------------------------------------------------------------------------------
int vtkOpenMeshNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfNonManifoldFaces = this->NumberOfDegenerateFaces = this->NumberOfUnusableFaces = 0;
  this->NumberOfExchangedShares = 0;
  // Under MPI without ghost cells, boundary normals need the other pieces' faces; created first
  // so that a rank returning early still takes part (its destructor).
  vtkPhongBoundaryExchange exchange(
    outputVector->GetInformationObject(0), this->ComputePointNormals != 0);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkDebugMacro("Empty input: nothing to compute.");
    return 1;
  }

  vtkPhongFaceSet faces;
  std::string error;
  if (!faces.Extract(input, error))
  {
    vtkErrorMacro("Cannot compute normals: " << error << ".");
    return 0;
  }
  this->UpdateProgress(0.1);

  phong::FaceGeometry geometry;
  phong::computeFaceGeometry(faces.View(), false, geometry);
  this->NumberOfDegenerateFaces = static_cast<vtkIdType>(geometry.NumberOfDegenerateFaces);
  faces.CopyStructureAndData(input, output);
  this->UpdateProgress(0.3);
  if (vtkPhongFaceSet::CheckAbort(this))
  {
    return 1;
  }

  if (this->ComputePointNormals)
  {
    phong::MeshNormals mesh;
    const phong::BuildReport report = mesh.build(faces.View());
    ++this->NumberOfMeshBuilds;
    this->NumberOfNonManifoldFaces = static_cast<vtkIdType>(report.NonManifoldFaces);
    this->NumberOfUnusableFaces = static_cast<vtkIdType>(report.UnusableFaces);
    this->UpdateProgress(0.7);
    const auto weighting = static_cast<phong::VertexWeighting>(this->VertexNormalWeighting);
    std::vector<phong::BoundaryFan> shares;
    std::vector<phong::BoundaryFan>* boundary = exchange.WantsShares(input) ? &shares : nullptr;
    if (this->Splitting)
    {
      phong::SplitNormals split;
      mesh.splitVertexNormals(weighting, this->FeatureAngle, geometry, split, boundary);
      this->NumberOfExchangedShares =
        exchange.Exchange(input, shares, true, this->FeatureAngle, split.Normals.data());
      ApplySplit(input, faces, split, output);
    }
    else
    {
      vtkSmartPointer<vtkDoubleArray> normals = NewNormals(input->GetNumberOfPoints());
      mesh.vertexNormals(weighting, geometry, normals->GetPointer(0), boundary);
      this->NumberOfExchangedShares =
        exchange.Exchange(input, shares, false, this->FeatureAngle, normals->GetPointer(0));
      output->GetPointData()->SetNormals(normals);
    }
    if (report.NonManifoldFaces)
    {
      vtkWarningMacro(<< report.NonManifoldFaces << " face(s) touch non-manifold edges or vertices;"
                      << " they were kept with " << report.DuplicatedVertices
                      << " duplicated vertices (OpenMesh importer semantics).");
    }
  }

  if (this->ComputeCellNormals)
  {
    const vtkIdType first = faces.GetFirstFaceCell();
    vtkSmartPointer<vtkDoubleArray> normals = NewNormals(first + faces.GetNumberOfFaces());
    double* out = normals->GetPointer(0);
    std::fill(out, out + 3 * first, 0.0); // vertices and lines have no normal
    std::copy(geometry.Normals.begin(), geometry.Normals.end(), out + 3 * first);
    output->GetCellData()->SetNormals(normals);
  }

  if (this->NumberOfDegenerateFaces || this->NumberOfUnusableFaces)
  {
    vtkWarningMacro(<< this->NumberOfDegenerateFaces << " zero-area face(s) got a zero normal"
                    << (this->NumberOfUnusableFaces ? " (" : "")
                    << (this->NumberOfUnusableFaces ? std::to_string(this->NumberOfUnusableFaces) +
                             " with repeated points, left out of the vertex normals)"
                                                    : std::string())
                    << ".");
  }
  vtkPhongFaceSet::RemoveGhostCellsIfUnrequested(outputVector, output);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkOpenMeshNormals::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPhongFaceSet::RequestGhostLevel(inputVector, outputVector, this->ComputePointNormals != 0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenMeshNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* weightings[] = { "Unweighted", "Area", "Angle" };
  os << indent << "VertexNormalWeighting: " << weightings[this->VertexNormalWeighting] << "\n";
  os << indent << "ComputePointNormals: " << (this->ComputePointNormals ? "On" : "Off") << "\n";
  os << indent << "ComputeCellNormals: " << (this->ComputeCellNormals ? "On" : "Off") << "\n";
  os << indent << "Splitting: " << (this->Splitting ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfNonManifoldFaces: " << this->NumberOfNonManifoldFaces << "\n";
  os << indent << "NumberOfDegenerateFaces: " << this->NumberOfDegenerateFaces << "\n";
  os << indent << "NumberOfUnusableFaces: " << this->NumberOfUnusableFaces << "\n";
  os << indent << "NumberOfMeshBuilds: " << this->NumberOfMeshBuilds << "\n";
  os << indent << "NumberOfExchangedShares: " << this->NumberOfExchangedShares << "\n";
}
