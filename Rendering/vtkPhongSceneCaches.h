// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongSceneCaches.h
 * \brief What the software renderer keeps between frames, bounded: per polydata its mesh
 *        cache, per colour array whether it is translucent, and (in the draw list) the
 *        surfaces of other datasets.
 *
 * Private to PhongShading::Rendering (not installed). Every entry lives no longer than the
 * object it was made for (vtkPhongObjectCache.h: freed at the start of the next frame, never
 * reused by a new object at the same address). Beyond that, the entries a frame did not draw
 * are kept only while all entries together hold at most the byte limit: at the end of each
 * frame the least recently drawn go first. What the current frame drew is never evicted, so a
 * scene larger than the limit is still drawn (and kept) whole. Once 64 MiB of entries have
 * been freed, the end of a frame hands the heap's free pages back to the system (glibc's
 * malloc_trim), as VTK's own renderer in effect does by keeping its meshes in GL buffers.
 */
#ifndef vtkPhongSceneCaches_h
#define vtkPhongSceneCaches_h

#include "vtkPhongMeshCache.h"   // for phong::pass::MeshCache
#include "vtkPhongObjectCache.h" // for phong::pass::ObjectCache

#include "vtkDataArray.h" // for the weak pointers of ObjectCache
#include "vtkPolyData.h"  // for the weak pointers of ObjectCache

#include <cstddef>
#include <cstdint>

namespace phong
{
namespace pass
{
class DrawList;
struct ScalarColors;

/// What the caches held after a frame, and what the frame freed.
struct CacheStatistics
{
  std::size_t Meshes = 0;  ///< polydata with a mesh cache
  std::size_t Bytes = 0;   ///< held by the mesh caches and the draw list's surfaces
  std::size_t Pruned = 0;  ///< entries freed because their object was destroyed
  std::size_t Evicted = 0; ///< entries evicted to stay within the limit
};

class SceneCaches
{
public:
  /// 1 GiB: what idle entries may hold before the least recently drawn are evicted.
  static constexpr std::size_t DefaultLimit = std::size_t(1) << 30;

  /// Starts frame `Frame() + 1`: frees the entries of destroyed objects (also the draw list's).
  void BeginFrame(DrawList& draws);
  /// Ends the frame: evicts the least recently drawn entries (meshes and surfaces alike) that
  /// this frame did not use until all hold at most `limitBytes`.
  void EndFrame(DrawList& draws, std::size_t limitBytes);
  std::uint64_t Frame() const { return this->Current; }
  const CacheStatistics& Statistics() const { return this->Stats; }

  /// `pd`'s mesh cache, (re)built when it is new or `pd` changed (`prepareMs` adds the time).
  const MeshCache& Mesh(vtkPolyData* pd, double& prepareMs);
  /// ScalarColors::Translucent() of `colors`' array, kept while the array's MTime holds (it
  /// scans every colour: not once per frame).
  bool TranslucentColors(const ScalarColors& colors, vtkPolyData* pd);

private:
  struct Alpha
  {
    vtkMTimeType MTime = 0;
    bool Translucent = false;
    std::size_t Bytes() const { return 0; }
  };
  void ReturnFreedMemory();
  ObjectCache<vtkPolyData, MeshCache> Meshes;
  ObjectCache<vtkDataArray, Alpha> Alphas;
  std::uint64_t Current = 0;
  std::size_t Freed = 0; ///< bytes of entries freed since the heap was last trimmed
  CacheStatistics Stats;
};

} // namespace pass
} // namespace phong

#endif
