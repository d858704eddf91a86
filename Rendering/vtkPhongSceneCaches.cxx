// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSceneCaches.h"

#include "vtkPhongActorDraw.h"
#include "vtkPhongDrawList.h"

#include <chrono>

#if defined(__GLIBC__)
#include <malloc.h> // malloc_trim
#endif

namespace phong
{
namespace pass
{
namespace
{
/// Freed cache bytes after which the heap's free pages go back to the system (glibc keeps
/// freed large blocks in its heap and hands them out again, in pieces: a session that draws
/// a new dataset each frame would otherwise keep the peak of every size it ever drew).
constexpr std::size_t ReturnAfterBytes = std::size_t(64) << 20;
}

void SceneCaches::BeginFrame(DrawList& draws)
{
  ++this->Current;
  this->Stats = CacheStatistics();
  const std::size_t before = this->Meshes.Bytes() + draws.SurfaceBytes();
  // The draw list first: a surface it frees takes its polydata's mesh cache with it.
  this->Stats.Pruned = draws.PruneDead();
  this->Stats.Pruned += this->Meshes.PruneDead() + this->Alphas.PruneDead();
  this->Freed += before - (this->Meshes.Bytes() + draws.SurfaceBytes());
}

void SceneCaches::ReturnFreedMemory()
{
  if (this->Freed < ReturnAfterBytes)
  {
    return;
  }
  this->Freed = 0;
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void SceneCaches::EndFrame(DrawList& draws, std::size_t limitBytes)
{
  const std::uint64_t now = this->Current;
  const std::size_t before = this->Meshes.Bytes() + draws.SurfaceBytes();
  std::size_t bytes = before;
  while (bytes > limitBytes)
  {
    // The least recently drawn of either kind; both at `now`: nothing idle is left.
    const std::uint64_t mesh = this->Meshes.OldestUse(now);
    const std::uint64_t surface = draws.OldestSurfaceUse(now);
    if (mesh == now && surface == now)
    {
      break;
    }
    const std::size_t freed =
      surface < mesh ? draws.EvictOldestSurface(now) : this->Meshes.EvictOldest(now);
    bytes -= std::min(bytes, freed);
    ++this->Stats.Evicted;
  }
  // An evicted surface takes its polydata with it: its mesh cache goes too.
  this->Stats.Evicted += this->Meshes.PruneDead();
  this->Stats.Meshes = this->Meshes.Size();
  this->Stats.Bytes = this->Meshes.Bytes() + draws.SurfaceBytes();
  this->Freed += before - this->Stats.Bytes;
  this->ReturnFreedMemory();
}

const MeshCache& SceneCaches::Mesh(vtkPolyData* pd, double& prepareMs)
{
  bool fresh = false;
  MeshCache& c = this->Meshes.Get(pd, this->Current, fresh);
  if (!fresh && c.MTime == pd->GetMTime() && c.MTime != 0)
  {
    return c;
  }
  const auto start = std::chrono::steady_clock::now();
  c = MeshCache(); // a rebuild starts from nothing: no capacity of the old mesh is kept
  c.Build(pd);
  prepareMs +=
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return c;
}

bool SceneCaches::TranslucentColors(const ScalarColors& colors, vtkPolyData* pd)
{
  if (!colors.Source)
  {
    return false;
  }
  bool fresh = false;
  Alpha& cached = this->Alphas.Get(colors.Source, this->Current, fresh);
  if (fresh || cached.MTime != colors.Source->GetMTime())
  {
    cached = { colors.Source->GetMTime(), colors.Translucent(pd) };
  }
  return cached.Translucent;
}

} // namespace pass
} // namespace phong
