// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongBoundaryExchange.h"

#include "vtkAppendPolyData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace
{
/// A share on the wire: both kinds of key travel, the ranks pick one after the header.
struct WireShare
{
  double Position[3];
  double NeighbourPosition[2][3];
  long long Id;
  long long NeighbourId[2]; ///< −1: closed end
  double Sum[3];
  double EndNormal[6];
};

void PackShare(vtkPolyData* input, vtkDataArray* ids, const phong::BoundaryFan& f, WireShare& w)
{
  input->GetPoint(f.Point, w.Position);
  w.Id = ids ? static_cast<long long>(ids->GetTuple1(f.Point)) : f.Point;
  for (int e = 0; e < 2; ++e)
  {
    const long long n = f.Neighbour[e];
    w.NeighbourId[e] = n < 0 ? -1 : (ids ? static_cast<long long>(ids->GetTuple1(n)) : n);
    if (n >= 0)
    {
      input->GetPoint(n, w.NeighbourPosition[e]);
    }
    else
    {
      std::copy_n(w.Position, 3, w.NeighbourPosition[e]); // closed: no new position to match
    }
  }
  std::copy_n(f.Sum, 3, w.Sum);
  std::copy_n(f.EndNormal, 6, w.EndNormal);
}

/// The shares of all ranks with keys every rank computes alike from the same list: global ids,
/// or positions equal to 1e-12 of the boundary's extent (phong::positionKeys).
std::vector<phong::BoundaryFan> CommonKeys(const std::vector<WireShare>& all, bool byId)
{
  std::vector<double> xyz; // each share's point, then its two neighbours
  xyz.reserve(9 * all.size());
  for (const WireShare& w : all)
  {
    xyz.insert(xyz.end(), w.Position, w.Position + 3);
    xyz.insert(xyz.end(), &w.NeighbourPosition[0][0], &w.NeighbourPosition[0][0] + 6);
  }
  const std::vector<long long> key =
    byId ? std::vector<long long>() : phong::positionKeys(xyz.data(), 3 * all.size(), 1e-12);
  std::vector<phong::BoundaryFan> fans(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    const WireShare& w = all[i];
    phong::BoundaryFan& f = fans[i];
    f.Point = byId ? w.Id : key[3 * i];
    for (int e = 0; e < 2; ++e)
    {
      f.Neighbour[e] = w.NeighbourId[e] < 0 ? -1 : (byId ? w.NeighbourId[e] : key[3 * i + 1 + e]);
    }
    std::copy_n(w.Sum, 3, f.Sum);
    std::copy_n(w.EndNormal, 6, f.EndNormal);
  }
  return fans;
}
} // namespace

//------------------------------------------------------------------------------
namespace
{
/// The global controller when `request` is one piece per process (ParaView's parallel
/// pipeline); nullptr for anything else (serial, one rank running a filter on its own data,
/// streaming), which must not wait for other ranks.
vtkMultiProcessController* ParallelController(vtkInformation* request)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  if (!c || c->GetNumberOfProcesses() < 2 || !request ||
    !request->Has(SDDP::UPDATE_NUMBER_OF_PIECES()))
  {
    return nullptr;
  }
  const bool onePerProcess =
    request->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) == c->GetNumberOfProcesses() &&
    request->Get(SDDP::UPDATE_PIECE_NUMBER()) == c->GetLocalProcessId();
  return onePerProcess ? c : nullptr;
}
}

vtkMultiProcessController* vtkPhongBoundaryExchange::PieceController(vtkInformation* request)
{
  return ParallelController(request);
}

vtkSmartPointer<vtkPolyData> vtkPhongBoundaryExchange::GatherToFirstRank(
  vtkPolyData* piece, vtkInformation* request, bool* isFirst)
{
  vtkMultiProcessController* c = ParallelController(request);
  *isFirst = !c || c->GetLocalProcessId() == 0;
  if (!c)
  {
    return piece;
  }
  vtkNew<vtkPolyData> mine; // the owned cells only: ghosts would be drawn twice
  if (piece)
  {
    mine->ShallowCopy(piece);
    mine->RemoveGhostCells();
  }
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  c->Gather(mine, all, 0);
  if (!*isFirst)
  {
    return nullptr;
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& p : all)
  {
    auto* pd = vtkPolyData::SafeDownCast(p);
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      append->AddInputData(pd);
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return vtkSmartPointer<vtkPolyData>::New(); // every piece empty: an empty scene
  }
  append->Update();
  return append->GetOutput();
}

//------------------------------------------------------------------------------
vtkPhongBoundaryExchange::vtkPhongBoundaryExchange(vtkInformation* outInfo, bool needed)
  : Controller(needed ? ParallelController(outInfo) : nullptr)
{
}

vtkPhongBoundaryExchange::~vtkPhongBoundaryExchange()
{
  if (this->Controller && !this->Done)
  {
    this->State = NOTHING; // an early return: take part with nothing, so no rank waits forever
    this->Exchange(nullptr, {}, false, 0.0, nullptr);
  }
}

bool vtkPhongBoundaryExchange::HasGhostCells(vtkPolyData* input)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  if (!ghosts)
  {
    return false;
  }
  const unsigned char* g = ghosts->GetPointer(0);
  const vtkIdType n = ghosts->GetNumberOfValues();
  return std::any_of(
    g, g + n, [](unsigned char v) { return (v & vtkDataSetAttributes::DUPLICATECELL) != 0; });
}

bool vtkPhongBoundaryExchange::WantsShares(vtkPolyData* input)
{
  if (!this->Controller)
  {
    return false;
  }
  this->State = HasGhostCells(input) ? GHOSTS : SHARES;
  return this->State == SHARES;
}

vtkIdType vtkPhongBoundaryExchange::Exchange(vtkPolyData* input,
  const std::vector<phong::BoundaryFan>& shares, bool split, double featureAngle, double* normals)
{
  if (!this->Controller || this->Done)
  {
    return 0;
  }
  this->Done = true;
  vtkMultiProcessController* c = this->Controller;
  const int ranks = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  vtkDataArray* ids = input ? input->GetPointData()->GetGlobalIds() : nullptr;
  const bool sending = this->State == SHARES;

  // Header: what each rank has, so all take the same branch below.
  const vtkIdType header[3] = { this->State, sending ? static_cast<vtkIdType>(shares.size()) : 0,
    ids ? 1 : 0 };
  std::vector<vtkIdType> headers(3 * ranks);
  c->AllGather(header, headers.data(), 3);
  std::vector<vtkIdType> lengths(ranks), offsets(ranks);
  vtkIdType total = 0;
  bool byId = true, anyShares = false;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[r] = total * static_cast<vtkIdType>(sizeof(WireShare));
    lengths[r] = headers[3 * r + 1] * static_cast<vtkIdType>(sizeof(WireShare));
    total += headers[3 * r + 1];
    if (headers[3 * r] == SHARES)
    {
      anyShares = true;
      byId = byId && headers[3 * r + 2] != 0;
    }
  }
  if (!anyShares)
  {
    return 0; // ghost cells (or nothing) everywhere: today's path
  }

  std::vector<WireShare> mine(sending ? shares.size() : 0), all(total);
  for (std::size_t i = 0; i < mine.size(); ++i)
  {
    PackShare(input, ids, shares[i], mine[i]);
  }
  c->AllGatherV(reinterpret_cast<const char*>(mine.data()), reinterpret_cast<char*>(all.data()),
    lengths[me], lengths.data(), offsets.data());
  if (!sending)
  {
    return total;
  }

  const std::vector<double> joined =
    phong::joinBoundaryFans(CommonKeys(all, byId), split, featureAngle);
  const std::size_t first = static_cast<std::size_t>(offsets[me] / sizeof(WireShare));
  for (std::size_t i = 0; i < shares.size(); ++i)
  {
    const double* t = &joined[3 * (first + i)];
    const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    double* n = normals + 3 * shares[i].OutputPoint;
    for (int k = 0; k < 3; ++k)
    {
      n[k] = len > 0.0 ? t[k] / len : 0.0;
    }
  }
  return total;
}
