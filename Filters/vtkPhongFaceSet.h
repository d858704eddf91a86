// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongFaceSet
 * @brief   The faces of a vtkPolyData as the VTK-free core wants them (not a vtkObject).
 *
 * Shared by vtkOpenMeshNormals and vtkPhongIntensityFilter so that both read polydata the same
 * way. Polygons are used in place (zero copy when vtkCellArray stores 64-bit ids and the points
 * are double); triangle strips are decomposed into triangles appended after the polygons, as
 * vtkPolyDataNormals does. Vertices and lines are not faces: they pass through.
 *
 * Face f of the view is output cell FirstFaceCell + f; its input cell is InputCell(f).
 *
 * @warning Extract() refuses (with a message) NaN/Inf points, out-of-range point ids and inputs
 * without polygons or strips.
 */
#ifndef vtkPhongFaceSet_h
#define vtkPhongFaceSet_h

#include "MeshNormals.h"               // for phong::PolygonMeshView
#include "phongshadingFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"           // for member
#include "vtkType.h"                   // for vtkIdType

#include <string> // for error text
#include <vector> // for storage

class vtkAlgorithm;
class vtkCellArray;
class vtkInformationVector;
class vtkPolyData;

class PHONGSHADINGFILTERS_EXPORT vtkPhongFaceSet
{
public:
  /// Reads the faces of `input`; false with `error` set when the input cannot be shaded.
  bool Extract(vtkPolyData* input, std::string& error);

  const phong::PolygonMeshView& View() const { return this->MeshView; }
  vtkIdType GetNumberOfFaces() const
  {
    return static_cast<vtkIdType>(this->MeshView.NumberOfFaces);
  }
  vtkIdType GetFirstFaceCell() const { return this->FirstFaceCell; }
  bool HasStrips() const { return !this->StripCell.empty(); }
  /// Input cell id of face f (a strip's id for each of its triangles).
  vtkIdType InputCell(vtkIdType f) const;

  /// Output = input's points, verts, lines and the faces as polygons; every point and cell array
  /// passes through (a strip's cell data go to each of its triangles). No normals yet.
  void CopyStructureAndData(vtkPolyData* input, vtkPolyData* output) const;

  /// The faces as one vtkCellArray (polygons, then strip triangles), `ids` optionally remapping
  /// every connectivity entry (crease splitting).
  vtkSmartPointer<vtkCellArray> MakeFaceCells(const long long* ids = nullptr) const;

  /// Pipeline helpers for data in pieces (MPI): ask upstream for one more ghost level when
  /// `needNeighbours` (vertex normals at a piece boundary need the faces across it), and drop
  /// the ghost cells from an output whose consumer asked for none.
  static void RequestGhostLevel(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector, bool needNeighbours);
  static void RemoveGhostCellsIfUnrequested(
    vtkInformationVector* outputVector, vtkPolyData* output);

  /// Whether `algorithm` should stop: vtkAlgorithm::CheckAbort where VTK has it (it also sees a
  /// container's and upstream aborts), else the AbortExecute flag alone (VTK 9.1, 9.2).
  static bool CheckAbort(vtkAlgorithm* algorithm);

private:
  phong::PolygonMeshView MeshView;
  vtkIdType FirstFaceCell = 0;
  vtkIdType NumberOfPolys = 0;
  std::vector<double> PointCopy;  ///< only when the points are not double
  std::vector<long long> Offsets; ///< only when copying is needed (strips, 32-bit storage)
  std::vector<long long> Connectivity;
  std::vector<vtkIdType> StripCell; ///< input cell of each strip triangle
};

#endif
