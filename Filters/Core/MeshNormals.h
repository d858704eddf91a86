// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file MeshNormals.h
 * \brief Face and vertex normals of a polygon mesh, on OpenMesh's halfedge structure (no VTK).
 *
 * The layering follows TTK: this is the algorithm on raw arrays; vtkOpenMeshNormals is the thin
 * VTK filter around it. Points are double precision; faces are given in CSR form (offsets into a
 * connectivity array), exactly as vtkCellArray stores them, so the VTK side passes pointers.
 *
 * - Face normals: Newell's method on points taken relative to the face's first vertex (robust for
 *   non-planar polygons and for small faces far from the origin). Zero-area faces get (0,0,0).
 * - Vertex normals: unit face normals summed with a weight (1, face area or corner angle), then
 *   normalised; a point in no face gets (0,0,0).
 * - Crease splitting: the faces around a vertex are walked in order and cut where the angle
 *   between neighbouring face normals exceeds the feature angle, or at a boundary; each fan gets
 *   its own output point (as vtkPolyDataNormals does with Splitting on).
 * - Non-manifold input: a face OpenMesh refuses (complex edge or vertex) is added with its own
 *   copies of its vertices, as OpenMesh's importer does; no face is dropped. Without splitting the
 *   copies are folded back, so every input point gets the normal of all its faces.
 *
 * Loops over faces and vertices run with oneTBB, each element written by one task only, so the
 * result does not depend on the number of threads.
 */
#pragma once

#include "BoundaryFans.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace phong
{

enum class VertexWeighting
{
  Unweighted = 0, ///< mean of the unit face normals (OpenMesh's calc_vertex_normal)
  Area = 1,       ///< weighted by face area (OpenMesh's calc_vertex_normal_correct on triangles)
  Angle = 2       ///< weighted by the face's corner angle at the vertex (Thürmer & Wüthrich 1998)
};

/// A read-only view of a polygon mesh: xyz points and CSR faces (vtkCellArray's layout).
struct PolygonMeshView
{
  const double* Points = nullptr; ///< 3 × NumberOfPoints
  std::size_t NumberOfPoints = 0;
  const long long* Offsets = nullptr; ///< NumberOfFaces + 1 entries
  const long long* Connectivity = nullptr;
  std::size_t NumberOfFaces = 0;
};

/// Per-face geometry that needs no topology: unit Newell normal, area and centroid.
struct FaceGeometry
{
  std::vector<double> Normals;   ///< 3 × faces, unit or zero
  std::vector<double> Areas;     ///< faces
  std::vector<double> Centroids; ///< 3 × faces (vertex average), filled only when asked for
  std::size_t NumberOfDegenerateFaces = 0; ///< zero area or fewer than 3 vertices
};

/// Computes face normals and areas (and centroids when `withCentroids`), in parallel.
void computeFaceGeometry(const PolygonMeshView& mesh, bool withCentroids, FaceGeometry& out);

/// True when the faces form closed, consistently oriented surfaces facing outward: every
/// directed edge a→b appears once and b→a once, and the enclosed signed volume is positive.
/// Seen from outside, such a surface's back faces are always hidden by its front faces, so a
/// renderer may skip them (the check runs in parallel, O(corners × valence)).
bool isClosedAndOutward(const PolygonMeshView& mesh);

/// What building the halfedge mesh had to do with the input.
struct BuildReport
{
  std::size_t NonManifoldFaces = 0;   ///< faces added with copies of their vertices
  std::size_t DuplicatedVertices = 0; ///< copies made for them
  std::size_t UnusableFaces = 0;      ///< fewer than 3 distinct vertices: not in the halfedge mesh
};

/// Result of crease splitting: a new point set and the faces' corners re-pointed into it.
struct SplitNormals
{
  std::vector<long long> CornerPoints; ///< per connectivity entry: output point id
  std::vector<long long> PointOrigin;  ///< per output point: input point id
  std::vector<double> Normals;         ///< 3 × output points
};

/// OpenMesh halfedge mesh built once from a PolygonMeshView, then asked for normals as often as
/// needed (e.g. with another weighting) without rebuilding the topology.
class MeshNormals
{
public:
  MeshNormals();
  ~MeshNormals();
  MeshNormals(const MeshNormals&) = delete;
  MeshNormals& operator=(const MeshNormals&) = delete;

  /// Builds the halfedge mesh (single-threaded: OpenMesh's add_face is sequential).
  BuildReport build(const PolygonMeshView& mesh);

  /// One normal per input point (no splitting). `faces` must come from the same mesh.
  /// With `boundary`, also each boundary point's unnormalised sum (the mesh as one piece of a
  /// larger one: see BoundaryFans.h); a boundary point is one on an edge with a single face.
  void vertexNormals(VertexWeighting weighting, const FaceGeometry& faces, double* out,
    std::vector<BoundaryFan>* boundary = nullptr) const;

  /// Crease-split vertex normals: fans separated where the dihedral angle between neighbouring
  /// faces exceeds `featureAngleDegrees`, and at boundaries and non-manifold copies. With
  /// `boundary`, also the fans of boundary vertices that end at a boundary edge.
  void splitVertexNormals(VertexWeighting weighting, double featureAngleDegrees,
    const FaceGeometry& faces, SplitNormals& out,
    std::vector<BoundaryFan>* boundary = nullptr) const;

  std::size_t numberOfHalfedgeVertices() const;
  std::size_t numberOfHalfedgeFaces() const;

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

} // namespace phong
