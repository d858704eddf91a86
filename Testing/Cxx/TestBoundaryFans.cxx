// SPDX-License-Identifier: BSD-3-Clause
// Vertex normals of a mesh cut into pieces (the MPI case, without MPI): each piece's boundary
// shares, joined with joinBoundaryFans, give the serial normals at every corner.
#include "BoundaryFans.h"
#include "MeshNormals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace
{
struct Mesh
{
  std::vector<double> pts;
  std::vector<long long> off{ 0 }, conn;
  phong::PolygonMeshView view() const
  {
    return { pts.data(), pts.size() / 3, off.data(), conn.data(), off.size() - 1 };
  }
};

/// A jittered closed sphere of quads and triangles: uneven faces (the weightings differ) and
/// dihedral angles on both sides of 20°, so splitting cuts some edges and not others.
Mesh lumpySphere(int nTheta, int nPhi)
{
  Mesh m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const double pi = std::acos(-1.0);
  m.pts = { 0, 0, 1 };
  for (int i = 1; i < nPhi; ++i)
  {
    for (int j = 0; j < nTheta; ++j)
    {
      const double phi = pi * (i + jitter(rng)) / nPhi, th = 2 * pi * (j + jitter(rng)) / nTheta;
      const double r = 1 + 0.15 * jitter(rng);
      m.pts.insert(m.pts.end(),
        { r * std::sin(phi) * std::cos(th), r * std::sin(phi) * std::sin(th), r * std::cos(phi) });
    }
  }
  m.pts.insert(m.pts.end(), { 0, 0, -1 });
  const long long south = static_cast<long long>(m.pts.size() / 3 - 1);
  auto id = [&](int i, int j) { return 1 + (i - 1) * nTheta + (j % nTheta); };
  auto face = [&](std::initializer_list<long long> ids)
  {
    m.conn.insert(m.conn.end(), ids);
    m.off.push_back(static_cast<long long>(m.conn.size()));
  };
  for (int j = 0; j < nTheta; ++j)
  {
    face({ 0, id(1, j), id(1, j + 1) });
    face({ south, id(nPhi - 1, j + 1), id(nPhi - 1, j) });
    for (int i = 1; i + 1 < nPhi; ++i)
    {
      face({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

/// The faces of `whole` for which owner(face) == piece, with compact points; `global` maps
/// local point ids back (the key all pieces agree on) and `faces` local faces back.
struct Piece
{
  Mesh mesh;
  std::vector<long long> global, faces;
};

template <typename Owner>
Piece cut(const Mesh& whole, int piece, Owner owner)
{
  Piece p;
  std::map<long long, long long> local;
  for (std::size_t f = 0; f + 1 < whole.off.size(); ++f)
  {
    if (owner(f) != piece)
    {
      continue;
    }
    for (long long k = whole.off[f]; k < whole.off[f + 1]; ++k)
    {
      const long long g = whole.conn[k];
      auto it = local.emplace(g, static_cast<long long>(p.global.size())).first;
      if (it->second == static_cast<long long>(p.global.size()))
      {
        p.global.push_back(g);
        p.mesh.pts.insert(p.mesh.pts.end(), &whole.pts[3 * g], &whole.pts[3 * g + 3]);
      }
      p.mesh.conn.push_back(it->second);
    }
    p.mesh.off.push_back(static_cast<long long>(p.mesh.conn.size()));
    p.faces.push_back(static_cast<long long>(f));
  }
  return p;
}

/// Per corner of `m`: the normal its point gets (split or not), `boundary` filled too.
std::vector<double> cornerNormals(const Mesh& m, phong::VertexWeighting w, bool split,
  std::vector<phong::BoundaryFan>* boundary, std::vector<double>* pointNormals = nullptr,
  std::vector<long long>* cornerPoints = nullptr)
{
  phong::FaceGeometry g;
  phong::computeFaceGeometry(m.view(), false, g);
  phong::MeshNormals mesh;
  mesh.build(m.view());
  std::vector<double> normals;
  std::vector<long long> corners(m.conn);
  if (split)
  {
    phong::SplitNormals s;
    mesh.splitVertexNormals(w, 20.0, g, s, boundary);
    normals = s.Normals;
    corners = s.CornerPoints;
  }
  else
  {
    normals.resize(m.pts.size());
    mesh.vertexNormals(w, g, normals.data(), boundary);
  }
  if (pointNormals)
  {
    *pointNormals = normals;
    *cornerPoints = corners;
  }
  std::vector<double> out;
  for (long long c : corners)
  {
    out.insert(out.end(), &normals[3 * c], &normals[3 * c + 3]);
  }
  return out;
}

/// The pieces' corners after the exchange, against the serial corners.
double worstPieceError(const Mesh& whole, const std::vector<Piece>& pieces,
  phong::VertexWeighting w, bool split, std::size_t* shared)
{
  const std::vector<double> serial = cornerNormals(whole, w, split, nullptr);
  std::vector<std::vector<double>> normals(pieces.size());
  std::vector<std::vector<long long>> corners(pieces.size());
  std::vector<phong::BoundaryFan> all;
  std::vector<std::size_t> firstFan;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    std::vector<phong::BoundaryFan> fans;
    cornerNormals(pieces[p].mesh, w, split, &fans, &normals[p], &corners[p]);
    firstFan.push_back(all.size());
    for (phong::BoundaryFan f : fans) // the "exchange": keys common to all pieces
    {
      f.Point = pieces[p].global[f.Point];
      for (long long& n : f.Neighbour)
      {
        n = n < 0 ? n : pieces[p].global[n];
      }
      all.push_back(f);
    }
  }
  firstFan.push_back(all.size());
  *shared = all.size();
  const std::vector<double> total = phong::joinBoundaryFans(all, split, 20.0);
  double worst = 0.0;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    for (std::size_t i = firstFan[p]; i < firstFan[p + 1]; ++i)
    {
      const double* t = &total[3 * i];
      const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
      for (int c = 0; c < 3; ++c)
      {
        normals[p][3 * all[i].OutputPoint + c] = t[c] / len;
      }
    }
    const Mesh& m = pieces[p].mesh;
    for (std::size_t f = 0; f + 1 < m.off.size(); ++f)
    {
      const long long wf = whole.off[pieces[p].faces[f]];
      for (long long k = m.off[f]; k < m.off[f + 1]; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double ours = normals[p][3 * corners[p][k] + c];
          worst = std::max(worst, std::abs(ours - serial[3 * (wf + k - m.off[f]) + c]));
        }
      }
    }
  }
  return worst;
}
} // namespace

TEST(BoundaryFans, PiecesJoinToTheSerialNormals)
{
  const Mesh whole = lumpySphere(24, 12);
  const std::size_t nf = whole.off.size() - 1;
  {
    // Splitting at 20° must cut some edges and keep others, or it tests nothing.
    std::vector<double> normals;
    std::vector<long long> corners;
    cornerNormals(whole, phong::VertexWeighting::Angle, true, nullptr, &normals, &corners);
    EXPECT_GT(normals.size() / 3, 3 * (whole.pts.size() / 3) / 2);
    EXPECT_LT(normals.size() / 3, corners.size() / 2);
  }
  // Wedges (straight piece boundaries) and a scatter (jagged ones, vertices touching pieces
  // only at a corner, points shared by three pieces).
  auto wedge = [&](std::size_t f)
  {
    const long long c = whole.conn[whole.off[f]];
    return static_cast<int>((std::atan2(whole.pts[3 * c + 1], whole.pts[3 * c]) + 3.2) / 2.14);
  };
  auto scatter = [](std::size_t f) { return static_cast<int>((f * 2654435761u) % 3); };
  for (int layout = 0; layout < 2; ++layout)
  {
    std::vector<Piece> pieces;
    for (int p = 0; p < 3; ++p)
    {
      pieces.push_back(layout == 0 ? cut(whole, p, wedge) : cut(whole, p, scatter));
    }
    ASSERT_EQ(pieces[0].faces.size() + pieces[1].faces.size() + pieces[2].faces.size(), nf);
    for (int w = 0; w < 3; ++w)
    {
      for (bool split : { false, true })
      {
        std::size_t shared = 0;
        const double worst =
          worstPieceError(whole, pieces, static_cast<phong::VertexWeighting>(w), split, &shared);
        EXPECT_LE(worst, 1e-12) << "layout " << layout << " weighting " << w << " split " << split;
        EXPECT_GT(shared, 20u);
      }
    }
  }
}

TEST(BoundaryFans, WithoutExchangeThePiecesDiffer)
{
  // The test above would pass trivially if pieces needed nothing from each other.
  const Mesh whole = lumpySphere(24, 12);
  std::vector<Piece> pieces;
  for (int p = 0; p < 2; ++p)
  {
    pieces.push_back(cut(whole, p, [&](std::size_t f) { return f % 5 < 2 ? 0 : 1; }));
  }
  const std::vector<double> serial =
    cornerNormals(whole, phong::VertexWeighting::Area, false, nullptr);
  const std::vector<double> alone =
    cornerNormals(pieces[0].mesh, phong::VertexWeighting::Area, false, nullptr);
  double worst = 0.0;
  for (std::size_t f = 0; f < pieces[0].faces.size(); ++f)
  {
    const long long wf = whole.off[pieces[0].faces[f]];
    for (long long k = pieces[0].mesh.off[f]; k < pieces[0].mesh.off[f + 1]; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(
          worst, std::abs(alone[3 * k + c] - serial[3 * (wf + k - pieces[0].mesh.off[f]) + c]));
      }
    }
  }
  EXPECT_GT(worst, 1e-3);
}

TEST(BoundaryFans, JoinRulesOnAHandMadeEdge)
{
  // Two shares of point 5 meeting at edge (5, 9): joined when smooth, not across a crease,
  // and never without a shared edge; without splitting every share of a point is summed.
  phong::BoundaryFan a, b;
  a.Point = b.Point = 5;
  a.Neighbour[1] = b.Neighbour[0] = 9;
  a.Sum[0] = 1;
  b.Sum[1] = 2;
  a.EndNormal[3 + 2] = 1;                                         // a ends with a face facing +z
  b.EndNormal[0] = std::sin(0.3), b.EndNormal[2] = std::cos(0.3); // b starts 17° away
  auto joined = [&](double angle, bool split) {
    return phong::joinBoundaryFans({ a, b }, split, angle)[1] == 2.0;
  };
  EXPECT_TRUE(joined(20.0, true));
  EXPECT_FALSE(joined(15.0, true));
  EXPECT_TRUE(joined(15.0, false));
  b.Neighbour[0] = 8;
  EXPECT_FALSE(joined(20.0, true));
}
