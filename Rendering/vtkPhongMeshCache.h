// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongMeshCache.h
 * \brief The software pass's per-mesh geometry, built once per polydata change.
 *
 * Private to PhongShading::Rendering (not installed). Points become floats once, relative to
 * the mesh's own centre (the middle of its bounds, in double): the shift VTK's
 * vtkOpenGLVertexBufferObject applies before its points become floats. Each frame folds the
 * centre into the double model-view-projection, so a mesh far from the origin (UTM metres,
 * 1e8) keeps float's relative precision and nothing is copied per frame.
 *
 * Faces that touch a non-finite point are left out (NumberOfSkippedFaces), the rest is drawn;
 * vtkPhongFaceSet itself (the filters) still refuses such input.
 */
#ifndef vtkPhongMeshCache_h
#define vtkPhongMeshCache_h

#include "BackFaceCones.h" // for phong::raster::NormalCone
#include "LightCulling.h"  // for phong::raster::ShadingCone
#include "MeshNormals.h"   // for phong::FaceGeometry
#include "Rasterizer.h"    // for phong::raster::Triangle
#include "vtkType.h"       // for vtkIdType, vtkMTimeType

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

class vtkPhongFaceSet;
class vtkPolyData;

namespace phong
{
namespace pass
{
/// Triangulated geometry of one polydata, kept while its MTime does not change.
struct MeshCache
{
  vtkMTimeType MTime = 0;
  std::vector<std::uint32_t> Corners;             ///< 3 input point ids per triangle
  std::vector<std::int32_t> FaceOf;               ///< face (vtkPhongFaceSet order) of each triangle
  std::vector<vtkIdType> CellOf;                  ///< input cell id of each face (for cell colours)
  std::vector<long long> FaceOffsets, FacePoints; ///< the faces' point ids (CSR)
  phong::FaceGeometry Faces;                      ///< object-space face normals and centroids
  glm::dvec3 Centre{ 0.0 };       ///< middle of the finite points' bounds (object space)
  std::vector<glm::vec3> Points;  ///< object space minus Centre, as floats
  std::vector<glm::vec3> Normals; ///< object space, as floats (if the data has them)
  /// Per face, its cell's normal (object space, as floats) when the data has cell normals (3
  /// components, a tuple per cell): VTK lights a surface with them where it has no point
  /// normals or the interpolation is flat.
  std::vector<glm::vec3> CellNormals;
  std::vector<raster::Triangle> Shared; ///< the triangles over shared point ids
  /// Bounds of each block of 2^Options::BlockShift consecutive triangles (in Points' frame),
  /// for skipping blocks outside the view frustum.
  std::vector<glm::vec3> BlockMin, BlockMax;
  /// And the range [first, last + 1) of the points each block's triangles use (2 per block), so
  /// that the rasteriser projects only the points of blocks it draws.
  std::vector<std::uint32_t> BlockVertices;
  std::vector<raster::NormalCone>
    Cones;                    ///< of Shared's blocks (in Points' frame), when ClosedOutward
  bool ClosedOutward = false; ///< closed, consistently outward (see isClosedAndOutward)
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< of the finite points, object space
  std::size_t NumberOfSkippedFaces = 0;    ///< faces touching a non-finite point: not drawn
  std::string Error;
  /// Vertex and line cells: points of polyvertices and segments of polylines (2 ids each),
  /// with their input cell ids; those touching a non-finite point or a bad id are left out.
  std::vector<std::uint32_t> VertexPoints, Segments;
  std::vector<vtkIdType> VertexCell, SegmentCell;
  std::vector<std::uint8_t> BadPoints; ///< 1 per non-finite point (empty when there is none)

  /// Rebuilds everything from `pd` (a polydata without polygons has no faces, no error).
  void Build(vtkPolyData* pd);
  /// The bytes its arrays hold (their capacities, the parts built on first use included).
  std::size_t Bytes() const;

  /// For the wireframe and points representations of the faces (built on first use): each
  /// drawn face's boundary edges (2 ids each; EdgeFace gives the face), and the points the
  /// drawn faces use.
  const std::vector<std::uint32_t>& PolygonEdges() const;
  const std::vector<std::uint32_t>& PolygonPoints() const;
  mutable std::vector<std::int32_t> EdgeFace;

  /// Without point normals VTK lights each fragment with its cell's normal (cell normals), else
  /// its triangle's own plane (dFdx × dFdy): per triangle, that normal in Points' frame
  /// (unnormalised; the face's for a degenerate triangle), and Shared with each triangle's own
  /// index as its face id, so that a fragment finds its normal with shared vertices (built on
  /// first use).
  const std::vector<glm::vec3>& TriangleNormals() const;
  const std::vector<raster::Triangle>& SharedByTriangle() const;
  /// Per block of Shared, the cone of the normals its fragments are lit with (the point
  /// normals, or the triangles' own) and its sphere, for leaving out lights (built on first use).
  const std::vector<raster::ShadingCone>& ShadingCones(bool pointNormals) const;

private:
  void BuildFaces(
    const vtkPhongFaceSet& faces, const std::vector<std::uint8_t>& bad, std::size_t nBad);
  void BuildPoints(
    const double* xyz, std::size_t n, const std::vector<std::uint8_t>& bad, std::size_t nBad);
  void BuildLines(vtkPolyData* pd, const std::vector<std::uint8_t>& bad);
  mutable std::vector<std::uint32_t> Edges, UsedPoints;
  mutable std::vector<glm::vec3> OwnNormals;
  mutable std::vector<raster::Triangle> ByTriangle;
  mutable std::vector<raster::ShadingCone> PointNormalCones, OwnNormalCones;
};

/// Back faces of a closed, outward surface are hidden when the whole surface lies beyond the
/// near plane (the eye is outside it and nothing is cut open) and the actor does not mirror it.
bool BackFacesHidden(const MeshCache& mesh, const glm::dmat4& model, const glm::dmat4& mvp);

} // namespace pass
} // namespace phong

#endif
