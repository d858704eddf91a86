#include "vtkPhongMeshCache.h"

#include "vtkPhongFaceSet.h"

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
  std::vector<std::uint8_t> bad;
  const std::size_t nBad = pd->GetPoints() ? FindNonFinitePoints(pd->GetPoints(), bad) : 0;
  vtkSmartPointer<vtkPolyData> input =
    nBad ? WithFinitePoints(pd, bad) : vtkSmartPointer<vtkPolyData>(pd);
  vtkPhongFaceSet faces;
  if (!faces.Extract(input, this->Error))
  {
    return;
  }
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
  double* bounds = this->Bounds;
  bounds[0] = bounds[2] = bounds[4] = VTK_DOUBLE_MAX;
  bounds[1] = bounds[3] = bounds[5] = -VTK_DOUBLE_MAX;
  for (std::size_t i = 0; i < v.NumberOfPoints; ++i)
  {
    for (int k = 0; k < 3 && !(nBad && bad[i]); ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], v.Points[3 * i + k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], v.Points[3 * i + k]);
    }
  }
  if (bounds[0] > bounds[1])
  {
    std::fill(bounds, bounds + 6, 0.0);
  }
  // The middle of the bounds (not the mean): exact for a translated copy of the same mesh.
  this->Centre =
    glm::dvec3(bounds[0] + bounds[1], bounds[2] + bounds[3], bounds[4] + bounds[5]) * 0.5;
  this->Shared.resize(this->FaceOf.size());
  for (std::size_t t = 0; t < this->FaceOf.size(); ++t)
  {
    const std::uint32_t* c = &this->Corners[3 * t];
    this->Shared[t] = { { c[0], c[1], c[2] }, this->FaceOf[t] };
  }
  // Floats once per geometry change, relative to the centre: the per-frame loops read raw arrays.
  this->Points.resize(v.NumberOfPoints);
  for (std::size_t i = 0; i < v.NumberOfPoints; ++i)
  {
    const glm::dvec3 p(v.Points[3 * i], v.Points[3 * i + 1], v.Points[3 * i + 2]);
    this->Points[i] = (nBad && bad[i]) ? glm::vec3(0.f) : glm::vec3(p - this->Centre);
  }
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
  if (this->ClosedOutward)
  {
    this->Cones = phong::raster::buildNormalCones(this->Points.data(), this->Shared);
  }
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
