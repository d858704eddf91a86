// SPDX-License-Identifier: BSD-3-Clause
#include "MeshNormals.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace phong
{
namespace
{
struct DoubleTraits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Mesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;
using Vec3d = OpenMesh::Vec3d;

constexpr std::size_t Grain = 2048;

template <typename F>
void parallelFor(std::size_t n, F&& body)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, Grain),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
      {
        body(i);
      }
    });
}

inline Vec3d load(const double* p, long long i)
{
  return Vec3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
}

inline void store(double* out, std::size_t i, const Vec3d& v)
{
  out[3 * i] = v[0];
  out[3 * i + 1] = v[1];
  out[3 * i + 2] = v[2];
}

inline Vec3d normalizedOrZero(const Vec3d& v)
{
  const double len = v.norm();
  return len > 0.0 ? v / len : Vec3d(0, 0, 0);
}
} // namespace

// ---------------------------------------------------------------------------------------------
void computeFaceGeometry(const PolygonMeshView& m, bool withCentroids, FaceGeometry& out)
{
  const std::size_t nf = m.NumberOfFaces;
  out.Normals.assign(3 * nf, 0.0);
  out.Areas.assign(nf, 0.0);
  out.Centroids.assign(withCentroids ? 3 * nf : 0, 0.0);
  parallelFor(nf,
    [&](std::size_t f)
    {
      const long long begin = m.Offsets[f], count = m.Offsets[f + 1] - begin;
      if (count <= 0)
      {
        return;
      }
      const long long* ids = m.Connectivity + begin;
      const Vec3d p0 = load(m.Points, ids[0]);
      // Newell's normal as a sum of cross products of positions relative to the first vertex:
      // equal to 2·area·n̂ for a planar polygon, least-squares plane normal otherwise.
      Vec3d newell(0, 0, 0), sum(0, 0, 0);
      double extent2 = 0.0;
      for (long long k = 0; k < count; ++k)
      {
        const Vec3d q = load(m.Points, ids[k]) - p0;
        const Vec3d qNext = load(m.Points, ids[(k + 1) % count]) - p0;
        newell += OpenMesh::cross(q, qNext);
        sum += q;
        extent2 = std::max(extent2, q.sqrnorm());
      }
      const double len = newell.norm();
      // Zero area relative to the face's own size: the direction is noise, say "no normal".
      if (count >= 3 && len > 1e-15 * extent2)
      {
        store(out.Normals.data(), f, newell / len);
        out.Areas[f] = 0.5 * len;
      }
      if (withCentroids)
      {
        store(out.Centroids.data(), f, p0 + sum / double(count));
      }
    });
  out.NumberOfDegenerateFaces =
    static_cast<std::size_t>(std::count(out.Areas.begin(), out.Areas.end(), 0.0));
}

// ---------------------------------------------------------------------------------------------
bool isClosedAndOutward(const PolygonMeshView& m)
{
  const std::size_t np = m.NumberOfPoints, nf = m.NumberOfFaces;
  if (nf == 0)
  {
    return false;
  }
  // Outgoing edges per vertex (CSR), then each edge must be unique with a unique reverse.
  std::vector<long long> first(np + 1, 0);
  for (std::size_t f = 0; f < nf; ++f)
  {
    for (long long k = m.Offsets[f]; k < m.Offsets[f + 1]; ++k)
    {
      ++first[m.Connectivity[k] + 1];
    }
  }
  for (std::size_t v = 0; v < np; ++v)
  {
    first[v + 1] += first[v];
  }
  std::vector<long long> fill(first.begin(), first.end() - 1),
    target(static_cast<std::size_t>(first[np]));
  for (std::size_t f = 0; f < nf; ++f)
  {
    const long long b = m.Offsets[f], n = m.Offsets[f + 1] - b;
    if (n < 3)
    {
      return false;
    }
    for (long long k = 0; k < n; ++k)
    {
      const long long from = m.Connectivity[b + k], to = m.Connectivity[b + (k + 1) % n];
      target[fill[from]++] = to;
    }
  }
  auto count = [&](long long from, long long to)
  { return std::count(target.begin() + first[from], target.begin() + first[from + 1], to); };
  std::atomic<bool> closed{ true };
  parallelFor(np,
    [&](std::size_t v)
    {
      for (long long e = first[v]; e < first[v + 1] && closed.load(std::memory_order_relaxed); ++e)
      {
        const long long to = target[e];
        if (to == static_cast<long long>(v) || count(v, to) != 1 || count(to, v) != 1)
        {
          closed = false;
        }
      }
    });
  if (!closed)
  {
    return false;
  }
  // Signed volume (divergence theorem over the faces' fans): positive when facing outward.
  long double volume = 0;
  for (std::size_t f = 0; f < nf; ++f)
  {
    const long long b = m.Offsets[f], n = m.Offsets[f + 1] - b;
    const Vec3d p0 = load(m.Points, m.Connectivity[b]);
    for (long long k = 1; k + 1 < n; ++k)
    {
      volume += OpenMesh::dot(p0,
        OpenMesh::cross(
          load(m.Points, m.Connectivity[b + k]), load(m.Points, m.Connectivity[b + k + 1])));
    }
  }
  return volume > 0;
}

// ---------------------------------------------------------------------------------------------
struct MeshNormals::Internals
{
  Mesh M;
  std::size_t NumberOfPoints = 0;
  std::vector<long long> InputFace;        ///< halfedge-mesh face → input face
  std::vector<long long> CopyOrigin;       ///< (vertex − NumberOfPoints) → input point
  std::vector<long long> CornerOfHalfedge; ///< halfedge → connectivity index of its from-vertex
  std::vector<long long> Connectivity;     ///< copy of the input's, for unsplit corners

  long long origin(int v) const
  {
    return static_cast<std::size_t>(v) < NumberOfPoints ? v : CopyOrigin[v - NumberOfPoints];
  }

  /// Weight of face(h) at the from-vertex of the outgoing halfedge h.
  double weight(VertexWeighting w, Mesh::HalfedgeHandle h, const FaceGeometry& g) const
  {
    switch (w)
    {
      case VertexWeighting::Area:
        return g.Areas[InputFace[M.face_handle(h).idx()]];
      case VertexWeighting::Angle:
      {
        const Vec3d p = M.point(M.from_vertex_handle(h));
        const Vec3d e1 = M.point(M.to_vertex_handle(h)) - p;
        const Vec3d e2 = M.point(M.from_vertex_handle(M.prev_halfedge_handle(h))) - p;
        return std::atan2(OpenMesh::cross(e1, e2).norm(), OpenMesh::dot(e1, e2)); // stable angle
      }
      case VertexWeighting::Unweighted:
      default:
        return 1.0;
    }
  }

  Vec3d faceNormal(Mesh::FaceHandle f, const FaceGeometry& g) const
  {
    return load(g.Normals.data(), InputFace[f.idx()]);
  }

  /// Weighted, unnormalised sum over all faces around halfedge-mesh vertex v.
  Vec3d gather(VertexWeighting w, Mesh::VertexHandle v, const FaceGeometry& g) const
  {
    Vec3d sum(0, 0, 0);
    for (auto h : M.voh_range(v))
    {
      if (!M.is_boundary(h))
      {
        sum += weight(w, h, g) * faceNormal(M.face_handle(h), g);
      }
    }
    return sum;
  }

  /// Whether v has faces and an edge with only one of them: some of its ring may be elsewhere.
  bool onBoundary(Mesh::VertexHandle v) const
  {
    return M.halfedge_handle(v).is_valid() && M.is_boundary(v);
  }

  /// Each boundary point's sum (`sums`, copies already folded in) without splitting.
  void boundarySums(const double* sums, std::vector<BoundaryFan>& out) const
  {
    std::vector<char> mark(NumberOfPoints, 0);
    for (std::size_t v = 0; v < NumberOfPoints; ++v)
    {
      mark[v] = onBoundary(Mesh::VertexHandle(static_cast<int>(v)));
    }
    for (const long long o : CopyOrigin)
    {
      mark[o] = 1; // a non-manifold face's copy: its point may have faces in other pieces
    }
    out.clear();
    for (std::size_t v = 0; v < NumberOfPoints; ++v)
    {
      if (mark[v])
      {
        BoundaryFan f;
        f.Point = f.OutputPoint = static_cast<long long>(v);
        store(f.Sum, 0, load(sums, static_cast<long long>(v)));
        out.push_back(f);
      }
    }
  }

  /// The fans of boundary vertex v that end at a boundary edge, their output points numbered as
  /// splitVertexNormals does (v's own id first, then `firstNew` on).
  void boundaryFans(VertexWeighting w, Mesh::VertexHandle v, double cosFeature,
    const FaceGeometry& g, long long firstNew, std::vector<Mesh::HalfedgeHandle>& ring,
    std::vector<BoundaryFan>& out) const
  {
    bool reuseInputId = static_cast<std::size_t>(v.idx()) < NumberOfPoints;
    forEachFan(v, cosFeature, g, ring,
      [&](const Mesh::HalfedgeHandle* b, const Mesh::HalfedgeHandle* e)
      {
        BoundaryFan f;
        f.Point = origin(v.idx());
        f.OutputPoint = reuseInputId ? v.idx() : firstNew++;
        reuseInputId = false;
        // Faces of ring[i-1] and ring[i] share edge(ring[i]); a missing face makes it open.
        const std::size_t k = ring.size(), ib = b - ring.data(), ie = (e - ring.data()) % k;
        if (M.is_boundary(ring[(ib + k - 1) % k]))
        {
          f.Neighbour[0] = origin(M.to_vertex_handle(*b).idx());
        }
        if (M.is_boundary(ring[ie]))
        {
          f.Neighbour[1] = origin(M.to_vertex_handle(ring[ie]).idx());
        }
        if (f.Neighbour[0] < 0 && f.Neighbour[1] < 0)
        {
          return; // closed by creases on both sides: complete here
        }
        Vec3d sum(0, 0, 0);
        for (const Mesh::HalfedgeHandle* h = b; h != e; ++h)
        {
          sum += weight(w, *h, g) * faceNormal(M.face_handle(*h), g);
        }
        store(f.Sum, 0, sum);
        store(f.EndNormal, 0, faceNormal(M.face_handle(*b), g));
        store(f.EndNormal, 1, faceNormal(M.face_handle(*(e - 1)), g));
        out.push_back(f);
      });
  }

  /// The fans around v: calls fan(begin, end) with ranges of outgoing halfedges (ccw order),
  /// each range one smooth group of faces. Returns the number of fans.
  template <typename FanFn>
  int forEachFan(Mesh::VertexHandle v, double cosFeature, const FaceGeometry& g,
    std::vector<Mesh::HalfedgeHandle>& ring, FanFn&& fan) const
  {
    ring.clear();
    const Mesh::HalfedgeHandle h0 = M.halfedge_handle(v);
    if (!h0.is_valid())
    {
      return 0;
    }
    Mesh::HalfedgeHandle h = h0;
    do
    {
      ring.push_back(h);
      h = M.ccw_rotated_halfedge_handle(h);
    } while (h != h0 && ring.size() <= M.n_halfedges());
    const std::size_t k = ring.size();
    // cut[i]: faces of ring[i] and ring[i+1] (which share edge(ring[i+1])) are not smooth.
    auto cut = [&](std::size_t i)
    {
      const Mesh::HalfedgeHandle a = ring[i], b = ring[(i + 1) % k];
      if (M.is_boundary(a) || M.is_boundary(b))
      {
        return true;
      }
      return OpenMesh::dot(faceNormal(M.face_handle(a), g), faceNormal(M.face_handle(b), g)) <
        cosFeature;
    };
    std::size_t start = 0;
    bool anyCut = false;
    for (std::size_t i = 0; i < k; ++i)
    {
      if (cut(i))
      {
        start = (i + 1) % k;
        anyCut = true;
        break;
      }
    }
    if (!anyCut)
    {
      fan(ring.data(), ring.data() + k);
      return 1;
    }
    // Rotate so the walk begins right after a cut, then emit maximal smooth runs.
    std::rotate(ring.begin(), ring.begin() + start, ring.end());
    int fans = 0;
    std::size_t runBegin = 0;
    for (std::size_t i = 0; i < k; ++i)
    {
      const bool face = !M.is_boundary(ring[i]);
      if (!face)
      {
        runBegin = i + 1;
        continue;
      }
      const bool endsHere = (i + 1 == k) || M.is_boundary(ring[i + 1]) ||
        OpenMesh::dot(faceNormal(M.face_handle(ring[i]), g),
          faceNormal(M.face_handle(ring[i + 1]), g)) < cosFeature;
      if (endsHere)
      {
        fan(ring.data() + runBegin, ring.data() + i + 1);
        ++fans;
        runBegin = i + 1;
      }
    }
    return fans;
  }
};

MeshNormals::MeshNormals()
  : I(new Internals)
{
}

MeshNormals::~MeshNormals() = default;

std::size_t MeshNormals::numberOfHalfedgeVertices() const
{
  return I->M.n_vertices();
}

std::size_t MeshNormals::numberOfHalfedgeFaces() const
{
  return I->M.n_faces();
}

BuildReport MeshNormals::build(const PolygonMeshView& m)
{
  I.reset(new Internals);
  Internals& in = *I;
  Mesh& M = in.M;
  BuildReport report;
  in.NumberOfPoints = m.NumberOfPoints;
  const long long nCorners = m.NumberOfFaces ? m.Offsets[m.NumberOfFaces] : 0;
  in.Connectivity.assign(m.Connectivity, m.Connectivity + nCorners);
  M.reserve(m.NumberOfPoints, m.NumberOfPoints + m.NumberOfFaces, m.NumberOfFaces);
  for (std::size_t i = 0; i < m.NumberOfPoints; ++i)
  {
    M.add_vertex(load(m.Points, static_cast<long long>(i)));
  }
  in.InputFace.reserve(m.NumberOfFaces);

  // OpenMesh reports every refused face on omerr; we count them instead.
  const bool wasEnabled = omerr().is_enabled();
  omerr().disable();
  std::vector<Mesh::VertexHandle> vh;
  for (std::size_t f = 0; f < m.NumberOfFaces; ++f)
  {
    const long long begin = m.Offsets[f], count = m.Offsets[f + 1] - begin;
    vh.clear();
    for (long long k = 0; k < count; ++k)
    {
      vh.push_back(Mesh::VertexHandle(static_cast<int>(m.Connectivity[begin + k])));
    }
    std::vector<Mesh::VertexHandle> sorted(vh);
    std::sort(sorted.begin(), sorted.end());
    if (count < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      ++report.UnusableFaces; // repeated or missing corners: no halfedge face can hold it
      continue;
    }
    Mesh::FaceHandle fh = M.add_face(vh);
    if (!fh.is_valid())
    {
      // Complex edge or vertex: give the face its own copies of its vertices, like
      // OpenMesh's importer; remembered so normals fold back onto the input points.
      for (auto& v : vh)
      {
        in.CopyOrigin.push_back(v.idx());
        const Vec3d p = M.point(v); // a copy: add_vertex may reallocate the point storage
        v = M.add_vertex(p);
      }
      report.DuplicatedVertices += vh.size();
      ++report.NonManifoldFaces;
      fh = M.add_face(vh);
    }
    in.InputFace.push_back(static_cast<long long>(f));
    if (in.CornerOfHalfedge.size() < M.n_halfedges())
    {
      in.CornerOfHalfedge.resize(
        std::max<std::size_t>(M.n_halfedges(), 2 * in.CornerOfHalfedge.size()), -1);
    }
    for (auto h : M.fh_range(fh))
    {
      const auto from = M.from_vertex_handle(h);
      const auto at = std::find(vh.begin(), vh.end(), from) - vh.begin();
      in.CornerOfHalfedge[h.idx()] = begin + at;
    }
  }
  if (wasEnabled)
  {
    omerr().enable();
  }
  return report;
}

void MeshNormals::vertexNormals(VertexWeighting weighting, const FaceGeometry& faces, double* out,
  std::vector<BoundaryFan>* boundary) const
{
  const Internals& in = *I;
  const std::size_t np = in.NumberOfPoints;
  parallelFor(np,
    [&](std::size_t v)
    { store(out, v, in.gather(weighting, Mesh::VertexHandle(static_cast<int>(v)), faces)); });
  // Copies made for non-manifold faces add their faces to the input point they came from.
  for (std::size_t c = 0; c < in.CopyOrigin.size(); ++c)
  {
    const Vec3d s = in.gather(weighting, Mesh::VertexHandle(static_cast<int>(np + c)), faces);
    const long long o = in.CopyOrigin[c];
    store(out, o, load(out, o) + s);
  }
  if (boundary)
  {
    in.boundarySums(out, *boundary);
  }
  parallelFor(np, [&](std::size_t v) { store(out, v, normalizedOrZero(load(out, v))); });
}

void MeshNormals::splitVertexNormals(VertexWeighting weighting, double featureAngleDegrees,
  const FaceGeometry& faces, SplitNormals& out, std::vector<BoundaryFan>* boundary) const
{
  const Internals& in = *I;
  const std::size_t np = in.NumberOfPoints, nv = in.M.n_vertices();
  const double cosFeature = std::cos(featureAngleDegrees * M_PI / 180.0);

  // Pass 1: how many new points each halfedge-mesh vertex needs (input vertices keep their id
  // for their first fan; copies need one per fan).
  std::vector<long long> firstNew(nv + 1, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, Grain),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      std::vector<Mesh::HalfedgeHandle> ring;
      for (std::size_t v = r.begin(); v != r.end(); ++v)
      {
        const int fans = in.forEachFan(Mesh::VertexHandle(static_cast<int>(v)), cosFeature, faces,
          ring, [](const Mesh::HalfedgeHandle*, const Mesh::HalfedgeHandle*) {});
        firstNew[v + 1] = v < np ? std::max(fans - 1, 0) : fans;
      }
    });
  for (std::size_t v = 0; v < nv; ++v) // prefix sum, in order: deterministic ids
  {
    firstNew[v + 1] += firstNew[v];
  }
  const std::size_t nOut = np + static_cast<std::size_t>(firstNew[nv]);
  out.PointOrigin.resize(nOut);
  out.Normals.assign(3 * nOut, 0.0);
  out.CornerPoints = in.Connectivity; // corners of unusable faces keep their input point
  for (std::size_t v = 0; v < np; ++v)
  {
    out.PointOrigin[v] = static_cast<long long>(v);
  }

  // Pass 2: each fan's normal and corners; every corner belongs to exactly one vertex task.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, Grain),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      std::vector<Mesh::HalfedgeHandle> ring;
      for (std::size_t v = r.begin(); v != r.end(); ++v)
      {
        long long next = np + firstNew[v];
        bool reuseInputId = v < np;
        in.forEachFan(Mesh::VertexHandle(static_cast<int>(v)), cosFeature, faces, ring,
          [&](const Mesh::HalfedgeHandle* b, const Mesh::HalfedgeHandle* e)
          {
            const long long id = reuseInputId ? static_cast<long long>(v) : next++;
            reuseInputId = false;
            Vec3d sum(0, 0, 0);
            for (const Mesh::HalfedgeHandle* h = b; h != e; ++h)
            {
              sum += in.weight(weighting, *h, faces) * in.faceNormal(in.M.face_handle(*h), faces);
              out.CornerPoints[in.CornerOfHalfedge[h->idx()]] = id;
            }
            out.PointOrigin[id] = in.origin(static_cast<int>(v));
            store(out.Normals.data(), id, normalizedOrZero(sum));
          });
      }
    });
  if (boundary)
  {
    // Boundary vertices only (few): walked again, in order, so the list is deterministic.
    boundary->clear();
    std::vector<Mesh::HalfedgeHandle> ring;
    for (std::size_t v = 0; v < nv; ++v)
    {
      const Mesh::VertexHandle vh(static_cast<int>(v));
      if (in.onBoundary(vh))
      {
        in.boundaryFans(weighting, vh, cosFeature, faces, static_cast<long long>(np) + firstNew[v],
          ring, *boundary);
      }
    }
  }
}

} // namespace phong
