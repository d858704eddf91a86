// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenMeshNormals
 * @brief   Face and vertex normals of polygonal data, computed on an OpenMesh halfedge mesh.
 *
 * Converts the input's polygons and triangle strips into an OpenMesh mesh with double-precision
 * points and computes
 * - cell normals ("Normals" on cell data): Newell's method, unit length;
 * - point normals ("Normals" on point data, set as the active normals): the unit face normals
 *   around each point summed unweighted (OpenMesh's default), weighted by face area (OpenMesh's
 *   "correct" normals) or weighted by the corner angle, then normalised;
 * - optionally crease splitting: with Splitting on, points are duplicated where the angle between
 *   neighbouring faces exceeds FeatureAngle (and along boundaries), like vtkPolyDataNormals.
 *
 * Triangle strips are decomposed into triangles (their cell data copied to each triangle);
 * vertices and lines pass through, with zero cell normals. Every input point and cell array
 * passes through (duplicated points copy their point data). Faces are used as oriented in the
 * input: there is no consistency reordering.
 *
 * Non-manifold edges and vertices: the offending faces are kept, with their own copies of their
 * vertices, as OpenMesh's importer does; a warning gives the count. Without splitting the copies
 * are folded back, so every input point's normal uses all of its faces. Zero-area faces get a zero
 * normal and do not contribute; a point used by no face gets a zero normal.
 *
 * Point normals need the halfedge mesh; cell normals alone do not build it. The loops run with
 * oneTBB; results do not depend on the number of threads.
 *
 * In parallel (one piece per MPI rank) point normals at piece boundaries equal the serial ones:
 * with ghost cells from the level RequestUpdateExtent asks for, without them by exchanging the
 * boundary points' partial sums with the other ranks (vtkPhongBoundaryExchange); all ranks must
 * execute the filter together, as ParaView does.
 *
 * @warning Input with NaN/Inf points, point ids out of range, or no polygons and strips is an
 * error (RequestData returns 0). An empty input (no points) gives an empty output.
 *
 * @sa vtkPolyDataNormals vtkPhongIntensityFilter
 */
#ifndef vtkOpenMeshNormals_h
#define vtkOpenMeshNormals_h

#include "phongshadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PHONGSHADINGFILTERS_EXPORT vtkOpenMeshNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkOpenMeshNormals* New();
  vtkTypeMacro(vtkOpenMeshNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Weighting
  {
    UNWEIGHTED = 0,
    AREA = 1,
    ANGLE = 2
  };

  ///@{
  /// How face normals are weighted into a vertex normal. The default value is UNWEIGHTED.
  vtkSetClampMacro(VertexNormalWeighting, int, UNWEIGHTED, ANGLE);
  vtkGetMacro(VertexNormalWeighting, int);
  void SetVertexNormalWeightingToUnweighted() { this->SetVertexNormalWeighting(UNWEIGHTED); }
  void SetVertexNormalWeightingToArea() { this->SetVertexNormalWeighting(AREA); }
  void SetVertexNormalWeightingToAngle() { this->SetVertexNormalWeighting(ANGLE); }
  ///@}

  ///@{
  /// Compute point normals. The default value is On.
  vtkSetMacro(ComputePointNormals, vtkTypeBool);
  vtkGetMacro(ComputePointNormals, vtkTypeBool);
  vtkBooleanMacro(ComputePointNormals, vtkTypeBool);
  ///@}

  ///@{
  /// Compute cell normals. The default value is On.
  vtkSetMacro(ComputeCellNormals, vtkTypeBool);
  vtkGetMacro(ComputeCellNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeCellNormals, vtkTypeBool);
  ///@}

  ///@{
  /// Duplicate points along creases sharper than FeatureAngle. The default value is On.
  vtkSetMacro(Splitting, vtkTypeBool);
  vtkGetMacro(Splitting, vtkTypeBool);
  vtkBooleanMacro(Splitting, vtkTypeBool);
  ///@}

  ///@{
  /// Angle (degrees) between neighbouring face normals above which an edge is a crease.
  /// The default value is 30.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Diagnostics of the last execution: faces that needed duplicated vertices (non-manifold),
  /// zero-area faces, faces with fewer than three distinct points, and how often the halfedge
  /// mesh has been built by this instance.
  vtkGetMacro(NumberOfNonManifoldFaces, vtkIdType);
  vtkGetMacro(NumberOfDegenerateFaces, vtkIdType);
  vtkGetMacro(NumberOfUnusableFaces, vtkIdType);
  vtkGetMacro(NumberOfMeshBuilds, vtkIdType);
  ///@}

  /// Under MPI (one piece per process, no ghost cells): the boundary shares all ranks sent in
  /// the last execution so that boundary normals equal the serial ones (0: no exchange, as in a
  /// serial run or with ghost cells). See vtkPhongBoundaryExchange.
  vtkGetMacro(NumberOfExchangedShares, vtkIdType);

protected:
  vtkOpenMeshNormals();
  ~vtkOpenMeshNormals() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// One more ghost level for point normals on data in pieces, as vtkPPolyDataNormals does.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VertexNormalWeighting;
  vtkTypeBool ComputePointNormals;
  vtkTypeBool ComputeCellNormals;
  vtkTypeBool Splitting;
  double FeatureAngle;

  vtkIdType NumberOfNonManifoldFaces = 0;
  vtkIdType NumberOfDegenerateFaces = 0;
  vtkIdType NumberOfUnusableFaces = 0;
  vtkIdType NumberOfMeshBuilds = 0;
  vtkIdType NumberOfExchangedShares = 0;

private:
  vtkOpenMeshNormals(const vtkOpenMeshNormals&) = delete;
  void operator=(const vtkOpenMeshNormals&) = delete;
};

#endif
