// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongMeshCache.h"

#include "vtkPhongFaceSet.h"

#include <glm/geometric.hpp>

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace pass
{
namespace
{
template <typename T>
std::size_t MarkNonFinite(const T* xyz, std::size_t n, std::vector<std::uint8_t>& bad)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool b = !(
      std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) && std::isfinite(xyz[3 * i + 2]));
    bad[i] = b;
    count += b;
  }
  return count;
}

/// bad[i] = 1 for the points with a NaN or infinite coordinate; returns how many. Float and
/// double points are read in place.
std::size_t FindNonFinitePoints(vtkPoints* points, std::vector<std::uint8_t>& bad)
{
  vtkDataArray* a = points->GetData();
  const std::size_t n = static_cast<std::size_t>(a->GetNumberOfTuples());
  bad.assign(n, 0);
  if (auto* d = vtkDoubleArray::FastDownCast(a))
  {
    return MarkNonFinite(d->GetPointer(0), n, bad);
  }
  if (auto* f = vtkFloatArray::FastDownCast(a))
  {
    return MarkNonFinite(f->GetPointer(0), n, bad);
  }
  std::vector<double> copy(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    a->GetTuple(static_cast<vtkIdType>(i), &copy[3 * i]);
  }
  return MarkNonFinite(copy.data(), n, bad);
}

/// A shallow copy of `pd` with the bad points moved to the origin: vtkPhongFaceSet (shared
/// with the filters, which must refuse them) then reads it; the faces using them are dropped.
vtkSmartPointer<vtkPolyData> WithFinitePoints(vtkPolyData* pd, const std::vector<std::uint8_t>& bad)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(bad.size()));
  for (std::size_t i = 0; i < bad.size(); ++i)
  {
    double p[3] = { 0, 0, 0 };
    if (!bad[i])
    {
      pd->GetPoint(static_cast<vtkIdType>(i), p);
    }
    points->SetPoint(static_cast<vtkIdType>(i), p);
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(pd);
  copy->SetPoints(points);
  return copy;
}
} // namespace

//------------------------------------------------------------------------------
void MeshCache::Build(vtkPolyData* pd)
{
  *this = MeshCache();
  this->MTime = pd->GetMTime();
  vtkPoints* points = pd->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return; // nothing to draw (not an error: an empty actor)
  }
  std::vector<std::uint8_t> bad;
  const std::size_t nBad = FindNonFinitePoints(points, bad);
  vtkSmartPointer<vtkPolyData> input =
    nBad ? WithFinitePoints(pd, bad) : vtkSmartPointer<vtkPolyData>(pd);
  vtkPhongFaceSet faces;
  const bool surface = pd->GetNumberOfPolys() + pd->GetNumberOfStrips() > 0;
  if (surface && !faces.Extract(input, this->Error))
  {
    return;
  }
  std::vector<double> copy;
  const double* xyz = surface ? faces.View().Points : nullptr;
  if (!surface)
  {
    copy.resize(3 * static_cast<std::size_t>(points->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      input->GetPoint(i, &copy[3 * static_cast<std::size_t>(i)]);
    }
    xyz = copy.data();
  }
  if (surface)
  {
    this->BuildFaces(faces, bad, nBad);
  }
  this->BuildPoints(xyz, static_cast<std::size_t>(points->GetNumberOfPoints()), bad, nBad);
  if (vtkDataArray* n = pd->GetPointData()->GetNormals())
  {
    this->Normals.resize(static_cast<std::size_t>(n->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      double t[3];
      n->GetTuple(i, t);
      this->Normals[i] = glm::vec3(float(t[0]), float(t[1]), float(t[2]));
    }
  }
  vtkDataArray* cellNormals = pd->GetCellData()->GetNormals();
  if (surface && cellNormals && cellNormals->GetNumberOfComponents() == 3 &&
    cellNormals->GetNumberOfTuples() >= pd->GetNumberOfCells())
  {
    this->CellNormals.resize(this->CellOf.size());
    for (std::size_t f = 0; f < this->CellOf.size(); ++f)
    {
      double t[3];
      cellNormals->GetTuple(this->CellOf[f], t);
      this->CellNormals[f] = glm::vec3(float(t[0]), float(t[1]), float(t[2]));
    }
  }
  this->BuildLines(pd, bad);
  if (nBad)
  {
    this->BadPoints = std::move(bad);
  }
  if (this->ClosedOutward)
  {
    this->Cones = phong::raster::buildNormalCones(this->Points.data(), this->Shared);
  }
  const std::size_t block = std::size_t(1) << raster::Options::BlockShift;
  for (std::size_t b = 0; b < this->Shared.size(); b += block)
  {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    std::uint32_t first = std::numeric_limits<std::uint32_t>::max(), last = 0;
    for (std::size_t t = b; t < std::min(b + block, this->Shared.size()); ++t)
    {
      for (std::uint32_t v : this->Shared[t].Index)
      {
        lo = glm::min(lo, this->Points[v]);
        hi = glm::max(hi, this->Points[v]);
        first = std::min(first, v);
        last = std::max(last, v);
      }
    }
    this->BlockMin.push_back(lo);
    this->BlockMax.push_back(hi);
    this->BlockVertices.push_back(first);
    this->BlockVertices.push_back(last + 1);
  }
}

void MeshCache::BuildFaces(
  const vtkPhongFaceSet& faces, const std::vector<std::uint8_t>& bad, std::size_t nBad)
{
  const phong::PolygonMeshView& v = faces.View();
  phong::computeFaceGeometry(v, true, this->Faces);
  this->FaceOffsets.assign(v.Offsets, v.Offsets + v.NumberOfFaces + 1);
  this->FacePoints.assign(v.Connectivity, v.Connectivity + v.Offsets[v.NumberOfFaces]);
  for (std::size_t f = 0; f < v.NumberOfFaces; ++f)
  {
    const long long b = v.Offsets[f], n = v.Offsets[f + 1] - b;
    bool finite = true;
    for (long long k = 0; nBad && k < n; ++k)
    {
      finite = finite && !bad[static_cast<std::size_t>(v.Connectivity[b + k])];
    }
    this->NumberOfSkippedFaces += !finite;
    for (long long k = 1; finite && k + 1 < n; ++k) // fan, as VTK's OpenGL mapper does for polygons
    {
      this->Corners.insert(this->Corners.end(),
        { std::uint32_t(v.Connectivity[b]), std::uint32_t(v.Connectivity[b + k]),
          std::uint32_t(v.Connectivity[b + k + 1]) });
      this->FaceOf.push_back(static_cast<std::int32_t>(f));
    }
    this->CellOf.push_back(faces.InputCell(static_cast<vtkIdType>(f)));
  }
  // With faces left out the surface is open: its back faces may show.
  this->ClosedOutward = this->NumberOfSkippedFaces == 0 && phong::isClosedAndOutward(v);
  this->Shared.resize(this->FaceOf.size());
  for (std::size_t t = 0; t < this->FaceOf.size(); ++t)
  {
    const std::uint32_t* c = &this->Corners[3 * t];
    this->Shared[t] = { { c[0], c[1], c[2] }, this->FaceOf[t] };
  }
}

void MeshCache::BuildPoints(
  const double* xyz, std::size_t n, const std::vector<std::uint8_t>& bad, std::size_t nBad)
{
  double* bounds = this->Bounds;
  bounds[0] = bounds[2] = bounds[4] = VTK_DOUBLE_MAX;
  bounds[1] = bounds[3] = bounds[5] = -VTK_DOUBLE_MAX;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3 && !(nBad && bad[i]); ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], xyz[3 * i + k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], xyz[3 * i + k]);
    }
  }
  if (bounds[0] > bounds[1])
  {
    std::fill(bounds, bounds + 6, 0.0);
  }
  // The middle of the bounds (not the mean): exact for a translated copy of the same mesh.
  this->Centre =
    glm::dvec3(bounds[0] + bounds[1], bounds[2] + bounds[3], bounds[4] + bounds[5]) * 0.5;
  // Floats once per geometry change, relative to the centre: the per-frame loops read raw arrays.
  this->Points.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const glm::dvec3 p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    this->Points[i] = (nBad && bad[i]) ? glm::vec3(0.f) : glm::vec3(p - this->Centre);
  }
}

/// Vertex and line cells (VTK's cell order: verts, lines, polys, strips): polyvertices split
/// into points, polylines into segments; those touching a bad id or point are left out.
void MeshCache::BuildLines(vtkPolyData* pd, const std::vector<std::uint8_t>& bad)
{
  const vtkIdType np = pd->GetNumberOfPoints();
  auto usable = [&](vtkIdType id)
  { return id >= 0 && id < np && (bad.empty() || !bad[static_cast<std::size_t>(id)]); };
  vtkIdType cell = 0, npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* verts = pd->GetVerts();
  for (vtkIdType c = 0; verts && c < verts->GetNumberOfCells(); ++c, ++cell)
  {
    verts->GetCellAtId(c, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      if (usable(pts[k]))
      {
        this->VertexPoints.push_back(static_cast<std::uint32_t>(pts[k]));
        this->VertexCell.push_back(cell);
      }
    }
  }
  vtkCellArray* lines = pd->GetLines();
  for (vtkIdType c = 0; lines && c < lines->GetNumberOfCells(); ++c, ++cell)
  {
    lines->GetCellAtId(c, npts, pts);
    for (vtkIdType k = 0; k + 1 < npts; ++k)
    {
      if (usable(pts[k]) && usable(pts[k + 1]))
      {
        this->Segments.push_back(static_cast<std::uint32_t>(pts[k]));
        this->Segments.push_back(static_cast<std::uint32_t>(pts[k + 1]));
        this->SegmentCell.push_back(cell);
      }
    }
  }
}

namespace
{
template <typename T>
std::size_t Held(const std::vector<T>& v)
{
  return v.capacity() * sizeof(T);
}
template <typename T, typename... More>
std::size_t Held(const std::vector<T>& v, const More&... more)
{
  return Held(v) + Held(more...);
}
} // namespace

std::size_t MeshCache::Bytes() const
{
  return sizeof(*this) + this->Error.capacity() +
    Held(this->Corners, this->FaceOf, this->CellOf, this->FaceOffsets, this->FacePoints) +
    Held(this->Faces.Normals, this->Faces.Areas, this->Faces.Centroids) +
    Held(this->Points, this->Normals, this->CellNormals, this->Shared, this->BlockMin,
      this->BlockMax, this->BlockVertices, this->Cones) +
    Held(this->VertexPoints, this->Segments, this->VertexCell, this->SegmentCell, this->BadPoints,
      this->EdgeFace) +
    Held(this->Edges, this->UsedPoints, this->OwnNormals, this->ByTriangle, this->PointNormalCones,
      this->OwnNormalCones);
}

const std::vector<std::uint32_t>& MeshCache::PolygonEdges() const
{
  if (this->Edges.empty() && !this->FaceOf.empty())
  {
    // Every drawn face's boundary, as VTK's wireframe draws each polygon's outline.
    for (std::size_t f = 0; f + 1 < this->FaceOffsets.size(); ++f)
    {
      const long long b = this->FaceOffsets[f], e = this->FaceOffsets[f + 1];
      bool finite = e - b >= 2;
      for (long long k = b; finite && !this->BadPoints.empty() && k < e; ++k)
      {
        finite = !this->BadPoints[static_cast<std::size_t>(this->FacePoints[k])];
      }
      if (!finite)
      {
        continue; // (a face left out is not outlined either)
      }
      for (long long k = b; k < e; ++k)
      {
        this->Edges.push_back(static_cast<std::uint32_t>(this->FacePoints[k]));
        this->Edges.push_back(static_cast<std::uint32_t>(this->FacePoints[k + 1 < e ? k + 1 : b]));
        this->EdgeFace.push_back(static_cast<std::int32_t>(f));
      }
    }
  }
  return this->Edges;
}

const std::vector<std::uint32_t>& MeshCache::PolygonPoints() const
{
  if (this->Corners.empty() || !this->UsedPoints.empty())
  {
    return this->UsedPoints;
  }
  std::vector<std::uint8_t> used(this->Points.size(), 0);
  for (std::uint32_t p : this->Corners)
  {
    used[p] = 1;
  }
  for (std::size_t i = 0; i < used.size(); ++i)
  {
    if (used[i])
    {
      this->UsedPoints.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return this->UsedPoints;
}

const std::vector<glm::vec3>& MeshCache::TriangleNormals() const
{
  if (this->OwnNormals.size() != this->FaceOf.size())
  {
    this->OwnNormals.resize(this->FaceOf.size());
    const glm::vec3* P = this->Points.data();
    for (std::size_t t = 0; t < this->FaceOf.size(); ++t)
    {
      if (!this->CellNormals.empty()) // as VTK's shader: the cell's normal, as it is
      {
        this->OwnNormals[t] = this->CellNormals[static_cast<std::size_t>(this->FaceOf[t])];
        continue;
      }
      const std::uint32_t* c = &this->Corners[3 * t];
      glm::vec3 own = glm::cross(P[c[1]] - P[c[0]], P[c[2]] - P[c[0]]);
      if (!(glm::dot(own, own) > 0.f))
      {
        const double* fn = &this->Faces.Normals[3 * static_cast<std::size_t>(this->FaceOf[t])];
        own = glm::vec3(float(fn[0]), float(fn[1]), float(fn[2]));
      }
      this->OwnNormals[t] = own;
    }
  }
  return this->OwnNormals;
}

const std::vector<raster::Triangle>& MeshCache::SharedByTriangle() const
{
  if (this->ByTriangle.size() != this->Shared.size())
  {
    this->ByTriangle = this->Shared;
    for (std::size_t t = 0; t < this->ByTriangle.size(); ++t)
    {
      this->ByTriangle[t].Face = static_cast<std::int32_t>(t);
    }
  }
  return this->ByTriangle;
}

const std::vector<raster::ShadingCone>& MeshCache::ShadingCones(bool pointNormals) const
{
  std::vector<raster::ShadingCone>& cones =
    pointNormals ? this->PointNormalCones : this->OwnNormalCones;
  if (cones.empty() && !this->Shared.empty() &&
    (!pointNormals || this->Normals.size() == this->Points.size()))
  {
    cones = pointNormals
      ? raster::buildShadingCones(this->Points.data(), this->Normals.data(), nullptr, this->Shared)
      : raster::buildShadingCones(
          this->Points.data(), nullptr, this->TriangleNormals().data(), this->Shared);
  }
  return cones;
}

//------------------------------------------------------------------------------
bool BackFacesHidden(const MeshCache& mesh, const glm::dmat4& model, const glm::dmat4& mvp)
{
  if (!mesh.ClosedOutward || glm::determinant(glm::dmat3(model)) <= 0.0)
  {
    return false;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(mesh.Bounds[corner & 1], mesh.Bounds[2 + ((corner >> 1) & 1)],
      mesh.Bounds[4 + ((corner >> 2) & 1)], 1.0);
    const glm::dvec4 c = mvp * p;
    if (!(c.w > 0.0) || !(c.z > -c.w))
    {
      return false;
    }
  }
  return true;
}

} // namespace pass
} // namespace phong
