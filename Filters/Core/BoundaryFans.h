// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file BoundaryFans.h
 * \brief Vertex normals of a mesh split into pieces (MPI): each piece's share at its boundary,
 * and how the shares of all pieces join into the serial normals (no VTK, no MPI).
 *
 * A vertex on a piece's boundary sees only some of its faces. Its serial normal is the
 * normalised sum of weighted unit face normals over all of them, so each piece contributes its
 * partial sum and the sums of all pieces are added. With crease splitting the serial walk cuts
 * the ring of faces around the vertex into fans where neighbouring face normals differ by more
 * than the feature angle; a piece sees partial fans that end at its boundary edges. Two partial
 * fans continue each other exactly when they end at the same edge (same vertex, same neighbour
 * point) and their end faces — which live on two pieces — meet smoothly: the test the serial walk
 * makes for that edge. So each share carries, for each open end, the point across that edge and
 * the end face's normal.
 *
 * The caller moves the shares between pieces (vtkPhongBoundaryExchange: an all-gather) and
 * rewrites Point and Neighbour into keys common to all pieces (global ids or coordinates).
 */
#pragma once

#include <cstddef>
#include <vector>

namespace phong
{

/// One piece's share of a boundary vertex's normal: a fan (with splitting) or the vertex's
/// whole local ring (without).
struct BoundaryFan
{
  long long Point = -1;                ///< the vertex (input point id, or a common key)
  long long OutputPoint = -1;          ///< local output point this share's normal goes to
  long long Neighbour[2] = { -1, -1 }; ///< point across the open edge where the fan starts /
                                       ///< ends; −1 when closed by a crease (or no splitting)
  double Sum[3] = { 0, 0, 0 };         ///< weighted, unnormalised sum of unit face normals
  double EndNormal[6] = {};            ///< unit normals of the start and end faces
};

/// Joins the shares of all pieces as the serial mesh would: without splitting every share of a
/// point; with splitting those linked across an open edge that exactly two ends share and whose
/// faces meet within `featureAngleDegrees`. Returns 3 doubles per share: its group's total, summed
/// in the order of `fans` (so every piece gets the same bits for the same group).
std::vector<double> joinBoundaryFans(
  const std::vector<BoundaryFan>& fans, bool split, double featureAngleDegrees);

/// Keys for points given by position, equal for positions within `relativeTolerance` × the
/// extent of all `n` positions (xyz, 3 × n) of each other, chains included: the key is the
/// smallest index of the group. Pieces of one mesh should copy coordinates bit for bit, but
/// sources that split themselves recompute some (vtkSphereSource's last piece closes its seam at
/// 360°, where sin gives −1e−17 instead of 0); every rank gets the same keys from the same list.
std::vector<long long> positionKeys(const double* xyz, std::size_t n, double relativeTolerance);

} // namespace phong
