// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongBoundaryExchange
 * @brief   Makes vertex normals at piece boundaries equal the serial ones under MPI when no
 *          ghost cells arrive (not a vtkObject).
 *
 * vtkOpenMeshNormals computes each piece's normals alone, so a point on a piece boundary misses
 * the faces of the other pieces. When the request is for one piece per process of
 * vtkMultiProcessController::GetGlobalController() (ParaView's pvbatch/pvserver with --mpi) and
 * the piece has no ghost cells, the filter hands this class its boundary shares
 * (phong::BoundaryFan, from the Core kernel); they are all-gathered — a few hundred bytes per
 * boundary point, none for interior points — matched by global point ids when every piece has
 * them and by coordinates otherwise (equal to 1e-12 of the boundary's extent: some sources that
 * split themselves recompute the points they share, see phong::positionKeys), and joined as the
 * serial walk would (phong::joinBoundaryFans), crease splitting included. Coincident points are
 * one point to coordinate matching (a seam with duplicated points is closed where it meets a
 * piece boundary): give such data global point ids.
 *
 * With ghost cells today's path stands: the neighbours' faces are already there and only one
 * small header (three integers per rank) is all-gathered so that every rank agrees (a rank with
 * ghost cells sends no shares, so a mix of ranks with and without them is exact on the former
 * only; ParaView's pipelines give all ranks or none ghost cells); a serial run,
 * or a request for a single piece (e.g. a VTK filter run on one rank inside an MPI job), does no
 * communication at all.
 *
 * Every rank of the job must execute the filter together (as ParaView does); a rank that returns
 * early (empty piece, an error, an abort) still takes part, with nothing, from the destructor.
 */
#ifndef vtkPhongBoundaryExchange_h
#define vtkPhongBoundaryExchange_h

#include "BoundaryFans.h"              // for phong::BoundaryFan
#include "phongshadingFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"           // for the gathered mesh
#include "vtkType.h"                   // for vtkIdType

#include <vector> // for the shares

class vtkInformation;
class vtkMultiProcessController;
class vtkPolyData;

class PHONGSHADINGFILTERS_EXPORT vtkPhongBoundaryExchange
{
public:
  /// `outInfo` is the filter's output request; `needed` false (no point normals) disables it.
  vtkPhongBoundaryExchange(vtkInformation* outInfo, bool needed);
  ~vtkPhongBoundaryExchange();
  vtkPhongBoundaryExchange(const vtkPhongBoundaryExchange&) = delete;
  vtkPhongBoundaryExchange& operator=(const vtkPhongBoundaryExchange&) = delete;

  /// Whether this piece should collect its boundary shares: a parallel request and no ghost
  /// cells in `input`. Call once, before Exchange.
  bool WantsShares(vtkPolyData* input);

  /// Collective over all ranks when the request is parallel (else nothing). Writes each share's
  /// joined normal, normalised, into `normals` (3 per output point) at its OutputPoint. Returns
  /// the number of shares all ranks sent (0: no exchange, e.g. ghost cells everywhere).
  vtkIdType Exchange(vtkPolyData* input, const std::vector<phong::BoundaryFan>& shares, bool split,
    double featureAngle, double* normals);

  /// Whether any cell of `input` is a ghost (a duplicate of a neighbour piece's cell).
  static bool HasGhostCells(vtkPolyData* input);

  /// The global controller when `request` is one piece per process (ParaView's parallel
  /// pipeline); nullptr otherwise (serial, streaming, one rank on its own data).
  static vtkMultiProcessController* PieceController(vtkInformation* request);

  /// For filters whose single output needs all the data (Phong Software Image draws one image):
  /// when `request` (the input's) is one piece per process, the pieces without their ghost cells
  /// appended on rank 0 (`*isFirst` true) and nullptr elsewhere; else `piece` itself. Collective.
  static vtkSmartPointer<vtkPolyData> GatherToFirstRank(
    vtkPolyData* piece, vtkInformation* request, bool* isFirst);

private:
  enum Status : vtkIdType
  {
    NOTHING = 0,
    GHOSTS = 1,
    SHARES = 2
  };
  vtkMultiProcessController* Controller = nullptr; ///< set only when the request is parallel
  vtkIdType State = NOTHING;
  bool Done = false;
};

#endif
