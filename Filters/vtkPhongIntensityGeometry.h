// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongIntensityGeometry
 * @brief   vtkPhongIntensityFilter's geometry cache: what a relight reuses (private to the module).
 *
 * Per execution, Update() makes sure the output's structure, the shaded elements' positions and
 * their normals are those of the input and the settings: built again only when the input or a
 * normals setting (mode, weighting, splitting, feature angle, ghost levels, whether normals are
 * needed) changed, else kept, so a change of material, lights or camera only relights.
 * - Flat: the faces (vtkPhongFaceSet), their Newell normals and centroids (no halfedge mesh);
 * - Gouraud: an inner vtkOpenMeshNormals (vertex normals, optional crease splitting), which
 *   reports into the first 70% of the owner's progress and whose errors become the owner's;
 * - no normals needed: the input's structure as it is (nothing reads points or normals).
 * In pieces (MPI) a rebuild is decided by the input and the settings only, never by a rank's own
 * last outcome, so that all ranks take part in the same boundary exchanges.
 */
#ifndef vtkPhongIntensityGeometry_h
#define vtkPhongIntensityGeometry_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkOpenMeshNormals;
class vtkPolyData;

class vtkPhongIntensityGeometry
{
public:
  /// What decides the normals and the topology.
  struct Keys
  {
    int Mode = 0; ///< 0 flat, 1 Gouraud
    int Weighting = 0;
    bool Split = false;
    double Angle = 30.0;
    int GhostLevels = 0;
    bool NeedNormals = true; ///< false: the input's structure, no normals (nothing reads them)
  };

  /// `owner` gets the inner filter's progress and abort (Gouraud).
  explicit vtkPhongIntensityGeometry(vtkAlgorithm* owner);
  ~vtkPhongIntensityGeometry();

  /// Up to date for `input` and `keys`, requested as piece `piece` of `pieces`. False when there
  /// is nothing to shade: `error` says why, or is empty (an empty piece; aborted: then the next
  /// Update() rebuilds). `computed` tells whether normals and topology were built now.
  bool Update(vtkPolyData* input, const Keys& keys, int piece, int pieces, std::string& error,
    bool& computed);

  /// Drops the result (a failed execution).
  void Clear() { this->Structure = nullptr; }

  vtkSmartPointer<vtkPolyData> Structure; ///< output minus the intensity arrays
  const double* Positions = nullptr;      ///< centroids (flat) or points (Gouraud), xyz
  const double* ElementNormals = nullptr; ///< their normals (unit or zero)
  vtkIdType FirstElement = 0;             ///< output tuples before the shaded ones (verts, lines)
  vtkIdType NumberOfElements = 0;         ///< shaded tuples (faces or points)

private:
  vtkPhongIntensityGeometry(const vtkPhongIntensityGeometry&) = delete;
  void operator=(const vtkPhongIntensityGeometry&) = delete;

  bool Build(vtkPolyData* input, std::string& error);
  bool BuildFlat(vtkPolyData* input, std::string& error);
  bool BuildGouraud(vtkPolyData* input, std::string& error);
  bool PassStructure(vtkPolyData* input, std::string& error);

  vtkAlgorithm* Owner;
  vtkNew<vtkOpenMeshNormals> Normals;
  std::string NormalsError;         ///< the inner filter's last error, repeated in ours
  std::vector<double> PositionCopy; ///< centroids (flat) or non-double points (Gouraud)
  /// Weak: the cache dies with its input at the next execution, and a new input allocated at
  /// a destroyed one's address is never taken for it.
  vtkWeakPointer<vtkPolyData> Input;
  vtkMTimeType InputMTime = 0;
  Keys Current;
  bool Built = false; ///< Current holds the keys of a build (successful or not)
  int Piece = 0, Pieces = 1;
};

#endif
