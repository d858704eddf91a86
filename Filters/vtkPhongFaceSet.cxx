// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongFaceSet.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"

#include <cmath>
#include <sstream>

namespace
{
/// Appends the cells of `cells` in CSR form (used when in-place access is not possible).
void AppendCells(vtkCellArray* cells, std::vector<long long>& offsets, std::vector<long long>& conn)
{
  const vtkIdType n = cells->GetNumberOfCells();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType c = 0; c < n; ++c)
  {
    cells->GetCellAtId(c, npts, pts);
    conn.insert(conn.end(), pts, pts + npts);
    offsets.push_back(static_cast<long long>(conn.size()));
  }
}
}

bool vtkPhongFaceSet::Extract(vtkPolyData* input, std::string& error)
{
  *this = vtkPhongFaceSet();
  vtkPoints* points = input->GetPoints();
  const vtkIdType np = input->GetNumberOfPoints();
  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  const vtkIdType nPolys = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType nStrips = strips ? strips->GetNumberOfCells() : 0;
  if (!points || nPolys + nStrips == 0)
  {
    error = "the input has no polygons or triangle strips (only vertices and/or lines, or "
            "nothing); there is no surface to compute normals for";
    return false;
  }

  // Points: double, finite.
  vtkDataArray* pdata = points->GetData();
  if (auto* d = vtkDoubleArray::FastDownCast(pdata))
  {
    this->MeshView.Points = d->GetPointer(0);
  }
  else
  {
    this->PointCopy.resize(3 * static_cast<size_t>(np));
    const auto range = vtk::DataArrayValueRange<3>(pdata);
    std::copy(range.begin(), range.end(), this->PointCopy.begin());
    this->MeshView.Points = this->PointCopy.data();
  }
  this->MeshView.NumberOfPoints = static_cast<size_t>(np);
  for (vtkIdType i = 0; i < 3 * np; ++i)
  {
    if (!std::isfinite(this->MeshView.Points[i]))
    {
      std::ostringstream s;
      s << "point " << i / 3 << " has a non-finite coordinate (NaN or Inf); fix or remove it "
        << "(e.g. with vtkCleanPolyData after thresholding) before shading";
      error = s.str();
      return false;
    }
  }

  // Faces: in place when possible, else a CSR copy with the strips as triangles.
  this->FirstFaceCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->NumberOfPolys = nPolys;
  if (nStrips == 0 && polys->IsStorage64Bit())
  {
    this->MeshView.Offsets = polys->GetOffsetsArray64()->GetPointer(0);
    this->MeshView.Connectivity = polys->GetConnectivityArray64()->GetPointer(0);
  }
  else
  {
    this->Offsets.reserve(nPolys + 1);
    this->Offsets.push_back(0);
    if (nPolys)
    {
      AppendCells(polys, this->Offsets, this->Connectivity);
    }
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (vtkIdType s = 0; s < nStrips; ++s)
    {
      strips->GetCellAtId(s, npts, pts);
      for (vtkIdType i = 0; i + 2 < npts; ++i)
      {
        // vtkTriangleStrip's order: every other triangle flips to keep one orientation.
        const bool odd = (i % 2) != 0;
        this->Connectivity.push_back(pts[odd ? i + 1 : i]);
        this->Connectivity.push_back(pts[odd ? i : i + 1]);
        this->Connectivity.push_back(pts[i + 2]);
        this->Offsets.push_back(static_cast<long long>(this->Connectivity.size()));
        this->StripCell.push_back(this->FirstFaceCell + nPolys + s);
      }
    }
    this->MeshView.Offsets = this->Offsets.data();
    this->MeshView.Connectivity = this->Connectivity.data();
  }
  this->MeshView.NumberOfFaces = static_cast<size_t>(nPolys) + this->StripCell.size();

  const long long nCorners = this->MeshView.Offsets[this->MeshView.NumberOfFaces];
  for (long long k = 0; k < nCorners; ++k)
  {
    const long long id = this->MeshView.Connectivity[k];
    if (id < 0 || id >= np)
    {
      std::ostringstream s;
      s << "a face refers to point " << id << " but the input has " << np << " points";
      error = s.str();
      return false;
    }
  }
  return true;
}

vtkIdType vtkPhongFaceSet::InputCell(vtkIdType f) const
{
  return f < this->NumberOfPolys ? this->FirstFaceCell + f
                                 : this->StripCell[static_cast<size_t>(f - this->NumberOfPolys)];
}

vtkSmartPointer<vtkCellArray> vtkPhongFaceSet::MakeFaceCells(const long long* ids) const
{
  const size_t nf = this->MeshView.NumberOfFaces;
  const long long nCorners = this->MeshView.Offsets[nf];
  vtkNew<vtkTypeInt64Array> offsets, conn;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(nf + 1));
  conn->SetNumberOfValues(nCorners);
  std::copy(this->MeshView.Offsets, this->MeshView.Offsets + nf + 1, offsets->GetPointer(0));
  const long long* src = ids ? ids : this->MeshView.Connectivity;
  std::copy(src, src + nCorners, conn->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  return cells;
}

void vtkPhongFaceSet::CopyStructureAndData(vtkPolyData* input, vtkPolyData* output) const
{
  output->ShallowCopy(input);
  if (!this->HasStrips())
  {
    return; // same cells, same cell data
  }
  output->SetPolys(this->MakeFaceCells());
  output->SetStrips(nullptr);
  // Cell data: verts, lines, polys keep their ids; each strip triangle copies its strip.
  vtkCellData* inCD = input->GetCellData();
  vtkNew<vtkCellData> outCD;
  const vtkIdType nOut = this->FirstFaceCell + this->GetNumberOfFaces();
  outCD->CopyAllocate(inCD, nOut);
  for (vtkIdType c = 0; c < this->FirstFaceCell + this->NumberOfPolys; ++c)
  {
    outCD->CopyData(inCD, c, c);
  }
  for (vtkIdType f = this->NumberOfPolys; f < this->GetNumberOfFaces(); ++f)
  {
    outCD->CopyData(inCD, this->InputCell(f), this->FirstFaceCell + f);
  }
  output->GetCellData()->ShallowCopy(outCD);
}

void vtkPhongFaceSet::RequestGhostLevel(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, bool needNeighbours)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = out->Get(SDDP::UPDATE_NUMBER_OF_PIECES());
  const int ghosts = out->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS());
  in->Set(SDDP::UPDATE_PIECE_NUMBER(), out->Get(SDDP::UPDATE_PIECE_NUMBER()));
  in->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
  in->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + (needNeighbours && pieces > 1 ? 1 : 0));
}

void vtkPhongFaceSet::RemoveGhostCellsIfUnrequested(
  vtkInformationVector* outputVector, vtkPolyData* output)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()) == 0 &&
    output->GetCellGhostArray())
  {
    output->RemoveGhostCells(); // new cell arrays: the cached structure is not touched
  }
}

bool vtkPhongFaceSet::CheckAbort(vtkAlgorithm* algorithm)
{
#ifdef PHONGSHADING_HAS_CONTAINER_ALGORITHM
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}
