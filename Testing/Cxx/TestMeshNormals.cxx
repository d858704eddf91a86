// SPDX-License-Identifier: BSD-3-Clause
// The OpenMesh normals kernels (no VTK) against OpenMesh's own normals and analytic values.
#include "MeshNormals.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

namespace
{
struct Soup
{
  std::vector<double> pts;
  std::vector<long long> off{ 0 }, conn;
  void face(std::initializer_list<long long> ids)
  {
    conn.insert(conn.end(), ids);
    off.push_back(static_cast<long long>(conn.size()));
  }
  long long point(double x, double y, double z)
  {
    pts.insert(pts.end(), { x, y, z });
    return static_cast<long long>(pts.size() / 3 - 1);
  }
  phong::PolygonMeshView view() const
  {
    return { pts.data(), pts.size() / 3, off.data(), conn.data(), off.size() - 1 };
  }
};

/// A bumpy closed sphere of triangles with uneven sizes, so the weightings differ.
Soup bumpySphere(int nTheta, int nPhi, unsigned seed)
{
  Soup s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double pi = std::acos(-1.0);
  s.point(0, 0, 1);
  for (int i = 1; i < nPhi; ++i)
  {
    for (int j = 0; j < nTheta; ++j)
    {
      const double phi = pi * (i + 0.5 * jitter(rng)) / nPhi;
      const double th = 2 * pi * (j + jitter(rng)) / nTheta;
      const double r = 1 + 0.1 * jitter(rng);
      s.point(
        r * std::sin(phi) * std::cos(th), r * std::sin(phi) * std::sin(th), r * std::cos(phi));
    }
  }
  const long long south = s.point(0, 0, -1);
  auto id = [&](int i, int j) { return 1 + (i - 1) * nTheta + (j % nTheta); };
  for (int j = 0; j < nTheta; ++j)
  {
    s.face({ 0, id(1, j), id(1, j + 1) });
    s.face({ south, id(nPhi - 1, j + 1), id(nPhi - 1, j) });
  }
  for (int i = 1; i + 1 < nPhi; ++i)
  {
    for (int j = 0; j < nTheta; ++j)
    {
      s.face({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.face({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return s;
}

/// Unit cube as 6 quads, outward.
Soup cube()
{
  Soup s;
  for (int k = 0; k < 8; ++k)
  {
    s.point(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  s.face({ 0, 2, 3, 1 }); // z=0
  s.face({ 4, 5, 7, 6 }); // z=1
  s.face({ 0, 1, 5, 4 }); // y=0
  s.face({ 2, 6, 7, 3 }); // y=1
  s.face({ 0, 4, 6, 2 }); // x=0
  s.face({ 1, 3, 7, 5 }); // x=1
  return s;
}

/// Angle between a (unit, from the code under test) and b; a zero `a` counts as wrong (pi).
double angleBetween(const double* a, const OpenMesh::Vec3d& b)
{
  const OpenMesh::Vec3d x(a[0], a[1], a[2]);
  if (std::fabs(x.norm() - 1.0) > 1e-12)
  {
    return std::acos(-1.0);
  }
  return std::atan2(OpenMesh::cross(x, b).norm(), OpenMesh::dot(x, b));
}
} // namespace

TEST(MeshNormals, NewellNormalsAndAreas)
{
  Soup s = cube();
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), true, g);
  const double expected[6][3] = { { 0, 0, -1 }, { 0, 0, 1 }, { 0, -1, 0 }, { 0, 1, 0 },
    { -1, 0, 0 }, { 1, 0, 0 } };
  for (int f = 0; f < 6; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(g.Normals[3 * f + c], expected[f][c]) << "face " << f;
      EXPECT_EQ(g.Centroids[3 * f + c], expected[f][c] == 0 ? 0.5 : (expected[f][c] > 0 ? 1 : 0));
    }
    EXPECT_DOUBLE_EQ(g.Areas[f], 1.0);
  }
  EXPECT_EQ(g.NumberOfDegenerateFaces, 0u);
}

TEST(MeshNormals, TinyFaceFarFromOriginKeepsItsNormal)
{
  // A 1e-4 triangle at 1e6 from the origin, tilted: a naive Newell sum cancels catastrophically.
  Soup s;
  const double ox = 1e6 + 0.123, oy = -2e6 + 0.456, oz = 3e6 + 0.789, h = 1e-4;
  s.point(ox, oy, oz);
  s.point(ox + h, oy, oz + h);
  s.point(ox, oy + h, oz);
  s.face({ 0, 1, 2 });
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  const OpenMesh::Vec3d exact = OpenMesh::Vec3d(-1, 0, 1).normalized();
  EXPECT_LT(angleBetween(g.Normals.data(), exact), 1e-5);
}

TEST(MeshNormals, DegenerateFacesGetZeroNormal)
{
  Soup s;
  s.point(0, 0, 0);
  s.point(1, 0, 0);
  s.point(2, 0, 0); // collinear
  s.face({ 0, 1, 2 });
  s.face({ 0, 1 }); // two corners only
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  EXPECT_EQ(g.NumberOfDegenerateFaces, 2u);
  for (double v : g.Normals)
  {
    EXPECT_EQ(v, 0.0);
  }
  phong::MeshNormals mesh;
  const auto report = mesh.build(s.view());
  EXPECT_EQ(report.UnusableFaces, 1u);
  std::vector<double> n(9, -1);
  mesh.vertexNormals(phong::VertexWeighting::Area, g, n.data());
  for (double v : n)
  {
    EXPECT_EQ(v, 0.0); // defined result: no normal, never NaN
  }
}

TEST(MeshNormals, MatchOpenMeshOwnVertexNormals)
{
  Soup s = bumpySphere(40, 20, 3);
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  phong::MeshNormals mesh;
  mesh.build(s.view());
  std::vector<double> unweighted(s.pts.size()), area(s.pts.size());
  mesh.vertexNormals(phong::VertexWeighting::Unweighted, g, unweighted.data());
  mesh.vertexNormals(phong::VertexWeighting::Area, g, area.data());

  // Reference: OpenMesh's TriMesh with its own update_normals / calc_vertex_normal_correct.
  struct T : OpenMesh::DefaultTraits
  {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
  };
  OpenMesh::TriMesh_ArrayKernelT<T> om;
  for (size_t i = 0; i < s.pts.size() / 3; ++i)
  {
    om.add_vertex({ s.pts[3 * i], s.pts[3 * i + 1], s.pts[3 * i + 2] });
  }
  for (size_t f = 0; f + 1 < s.off.size(); ++f)
  {
    om.add_face(OpenMesh::VertexHandle(int(s.conn[s.off[f]])),
      OpenMesh::VertexHandle(int(s.conn[s.off[f] + 1])),
      OpenMesh::VertexHandle(int(s.conn[s.off[f] + 2])));
  }
  om.request_face_normals();
  om.request_vertex_normals();
  om.update_normals();
  double worstU = 0, worstA = 0, differ = 0;
  for (auto v : om.vertices())
  {
    OpenMesh::Vec3d correct;
    om.calc_vertex_normal_correct(v, correct);
    worstU = std::max(worstU, angleBetween(&unweighted[3 * v.idx()], om.normal(v)));
    worstA = std::max(worstA, angleBetween(&area[3 * v.idx()], correct));
    differ = std::max(differ, angleBetween(&unweighted[3 * v.idx()], correct));
  }
  EXPECT_LT(worstU, 1e-12);
  EXPECT_LT(worstA, 1e-12);
  EXPECT_GT(differ, 1e-3) << "the bumpy mesh should make the weightings differ";
}

TEST(MeshNormals, AngleWeightingIgnoresTriangulation)
{
  // Cube corner 7 = (1,1,1) with the x=1 face split into two triangles: unweighted normals lean
  // towards the split face, angle-weighted ones stay on the diagonal (Thürmer & Wüthrich).
  Soup s = cube();
  s.conn.resize(s.off[5]);
  s.off.resize(6);
  s.face({ 1, 3, 7 });
  s.face({ 1, 7, 5 });
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  phong::MeshNormals mesh;
  mesh.build(s.view());
  std::vector<double> unweighted(24), angle(24);
  mesh.vertexNormals(phong::VertexWeighting::Unweighted, g, unweighted.data());
  mesh.vertexNormals(phong::VertexWeighting::Angle, g, angle.data());
  const OpenMesh::Vec3d diagonal = OpenMesh::Vec3d(1, 1, 1).normalized();
  EXPECT_LT(angleBetween(&angle[3 * 7], diagonal), 1e-14);
  // Unweighted: (2,1,1)/sqrt6 at corner 7.
  EXPECT_LT(angleBetween(&unweighted[3 * 7], OpenMesh::Vec3d(2, 1, 1).normalized()), 1e-14);
}

TEST(MeshNormals, CreaseSplittingOnACube)
{
  Soup s = cube();
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  phong::MeshNormals mesh;
  mesh.build(s.view());
  phong::SplitNormals sharp, smooth;
  mesh.splitVertexNormals(phong::VertexWeighting::Unweighted, 30, g, sharp);
  ASSERT_EQ(sharp.PointOrigin.size(), 24u);
  // Every corner's point carries exactly its face's normal.
  for (size_t f = 0; f < 6; ++f)
  {
    for (long long k = s.off[f]; k < s.off[f + 1]; ++k)
    {
      const long long p = sharp.CornerPoints[k];
      EXPECT_EQ(sharp.PointOrigin[p], s.conn[k]);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(sharp.Normals[3 * p + c], g.Normals[3 * f + c], 1e-15);
      }
    }
  }
  mesh.splitVertexNormals(phong::VertexWeighting::Unweighted, 100, g, smooth);
  EXPECT_EQ(smooth.PointOrigin.size(), 8u);
  EXPECT_EQ(smooth.CornerPoints, s.conn);
}

TEST(MeshNormals, NonManifoldFinKeepsAllFaces)
{
  // Three triangles on one edge (0,1): a complex edge OpenMesh refuses.
  Soup s;
  s.point(0, 0, 0);
  s.point(1, 0, 0);
  s.point(0.5, 1, 0);
  s.point(0.5, -1, 0);
  s.point(0.5, 0, 1);
  s.face({ 0, 1, 2 });
  s.face({ 1, 0, 3 });
  s.face({ 0, 1, 4 });
  phong::FaceGeometry g;
  phong::computeFaceGeometry(s.view(), false, g);
  phong::MeshNormals mesh;
  const auto report = mesh.build(s.view());
  EXPECT_EQ(report.NonManifoldFaces, 1u);
  EXPECT_EQ(report.DuplicatedVertices, 3u);
  EXPECT_EQ(mesh.numberOfHalfedgeFaces(), 3u);
  std::vector<double> n(15);
  mesh.vertexNormals(phong::VertexWeighting::Unweighted, g, n.data());
  // Point 0 sees all three faces: (0,0,1) twice and (0,-1,0) once.
  EXPECT_LT(angleBetween(&n[0], OpenMesh::Vec3d(0, -1, 2).normalized()), 1e-14);
}

TEST(MeshNormals, SameBitsForOneAndTwoThreads)
{
  Soup s = bumpySphere(300, 150, 11);
  auto run = [&](int threads)
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    phong::FaceGeometry g;
    phong::computeFaceGeometry(s.view(), true, g);
    phong::MeshNormals mesh;
    mesh.build(s.view());
    std::vector<double> n(s.pts.size());
    mesh.vertexNormals(phong::VertexWeighting::Angle, g, n.data());
    phong::SplitNormals split;
    mesh.splitVertexNormals(phong::VertexWeighting::Area, 20, g, split);
    n.insert(n.end(), split.Normals.begin(), split.Normals.end());
    return n;
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(MeshNormals, ClosedOutwardSurfacesAreRecognised)
{
  Soup closed = cube();
  EXPECT_TRUE(phong::isClosedAndOutward(closed.view()));
  EXPECT_TRUE(phong::isClosedAndOutward(bumpySphere(24, 12, 5).view()));
  Soup open = cube();
  open.conn.resize(open.off[5]); // drop the x=1 face: a hole
  open.off.resize(6);
  EXPECT_FALSE(phong::isClosedAndOutward(open.view()));
  Soup inward = cube();
  for (size_t f = 0; f + 1 < inward.off.size(); ++f)
  {
    std::reverse(inward.conn.begin() + inward.off[f], inward.conn.begin() + inward.off[f + 1]);
  }
  EXPECT_FALSE(phong::isClosedAndOutward(inward.view())) << "closed, but facing inward";
  Soup flipped = cube();
  std::reverse(flipped.conn.begin(), flipped.conn.begin() + 4); // one face against the others
  EXPECT_FALSE(phong::isClosedAndOutward(flipped.view()));
}
