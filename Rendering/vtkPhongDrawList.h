// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongDrawList.h
 * \brief What the software pass draws in one frame: the renderer's props walked as VTK walks
 *        them, down to one (actor, polydata, matrix, property) per draw, and what it skips.
 *
 * Private to PhongShading::Rendering (not installed). The walk is VTK's own: every visible
 * prop's assembly paths (vtkAssembly and vtkPropAssembly parts with their composed matrices,
 * vtkProp::InitPathTraversal, as vtkAssembly::RenderOpaqueGeometry pokes them), then the
 * mapper's input:
 * - vtkPolyData: drawn as it is;
 * - any other vtkDataSet (vtkDataSetMapper): its surface, from vtkDataSetSurfaceFilter as
 *   vtkDataSetMapper extracts it, kept while the dataset's MTime holds;
 * - a composite dataset (vtkCompositePolyDataMapper2): each polydata leaf, with the block
 *   visibility, opacity and colour of vtkCompositeDataDisplayAttributes inherited down the
 *   tree as vtkCompositePolyDataMapper2::BuildRenderValues does (a colour sets ambient and
 *   diffuse colours).
 * Everything else a visible 3D prop can be (a volume, an image slice, point-Gaussian splats, an
 * actor whose mapper is neither a polydata nor a dataset mapper, a 3D prop that is not an actor)
 * is listed in ForVTK(), for VTK's own passes to draw into the same frame; what cannot be drawn
 * by either (features of drawn actors, such parts inside an assembly) is named in Skipped().
 *
 * What it keeps between frames (the surfaces of non-polydata datasets, the blocks' property
 * copies) lives no longer than the objects it was made for (PruneDead), and the surfaces count
 * in the pass's cache budget (least recently drawn first out).
 */
#ifndef vtkPhongDrawList_h
#define vtkPhongDrawList_h

#include "vtkPhongObjectCache.h" // for phong::pass::ObjectCache
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

class vtkActor;
class vtkDataObject;
class vtkDataSet;
class vtkDataSetSurfaceFilter;
class vtkMapper;
class vtkMatrix4x4;
class vtkPolyData;
class vtkProp;
class vtkProperty;
class vtkRenderer;

namespace phong
{
namespace pass
{
/// A VTK matrix (row-major) as GLM's (column-major).
glm::dmat4 ToGlm(vtkMatrix4x4* m);

/// One draw: an actor's polydata with the matrix and property it is drawn with.
struct DrawItem
{
  vtkActor* Actor = nullptr;
  vtkMapper* Mapper = nullptr; ///< maps the scalars (the actor's mapper)
  vtkPolyData* Data = nullptr;
  vtkProperty* Property = nullptr; ///< the actor's, or a block's copy with its colour/opacity
  glm::dmat4 Model{ 1.0 };         ///< object → world (the path's composed matrix)
  double Opacity = 1.0;            ///< property opacity × block opacity
};

class DrawList
{
public:
  DrawList();
  ~DrawList();
  DrawList(const DrawList&) = delete;
  DrawList& operator=(const DrawList&) = delete;

  /// Walks `renderer`'s visible props (updating their mappers) into Items() and Skipped();
  /// the surfaces it uses are marked used at `frame`.
  void Gather(vtkRenderer* renderer, std::uint64_t frame);

  /// Frees what was kept for datasets, actors and blocks since destroyed; returns how many.
  std::size_t PruneDead();
  /// The surfaces kept (vtkDataSetMapper's inputs): their bytes, the frame the least recently
  /// used one not used at `frame` was used in (`frame`: none), and evicting that one (returns
  /// its bytes; 0: none).
  std::size_t SurfaceBytes() const { return this->Surfaces.Bytes(); }
  std::uint64_t OldestSurfaceUse(std::uint64_t frame) const
  {
    return this->Surfaces.OldestUse(frame);
  }
  std::size_t EvictOldestSurface(std::uint64_t frame) { return this->Surfaces.EvictOldest(frame); }

  const std::vector<DrawItem>& Items() const { return this->Draws; }
  /// One line per prop (or block) not drawn, or feature of a drawn actor left out:
  /// "vtkActor's textures (drawn untextured)".
  const std::vector<std::string>& Skipped() const { return this->Skips; }
  /// The top-level props VTK's passes draw for the pass, and why, one line each
  /// ("vtkVolume (volume rendering)"); valid until the next Gather().
  const std::vector<vtkProp*>& ForVTK() const { return this->VTKProps; }
  const std::vector<std::string>& ForVTKReasons() const { return this->VTKReasons; }

private:
  void AddPath(vtkProp* prop, vtkMatrix4x4* matrix);
  void AddActor(vtkActor* actor, const glm::dmat4& model);
  void NoteUnsupported(vtkActor* actor);
  vtkPolyData* Surface(vtkDataSet* data);
  /// What a composite block inherits from its parents (vtkCompositeDataDisplayAttributes).
  struct BlockState
  {
    bool Visible = true;
    double Opacity = 1.0;
    bool HasColor = false;
    double Color[3] = { 1, 1, 1 };
  };
  void AddBlock(vtkActor* actor, const glm::dmat4& model, vtkDataObject* block, BlockState state);
  vtkProperty* BlockProperty(vtkActor* actor, vtkDataObject* block, const BlockState& state);

  /// The surface alone (no filter kept): nothing of ours holds the dataset, so the entry can
  /// die with it.
  struct SurfaceCache
  {
    vtkMTimeType MTime = 0;
    vtkSmartPointer<vtkPolyData> Surface;
    std::size_t Bytes() const;
  };
  /// A block's copy of its actor's property, while both live.
  struct BlockCopy
  {
    vtkWeakPointer<vtkActor> Actor;
    vtkWeakPointer<vtkDataObject> Block;
    vtkSmartPointer<vtkProperty> Property;
  };
  std::vector<DrawItem> Draws;
  std::vector<std::string> Skips;
  std::vector<vtkProp*> VTKProps;
  std::vector<std::string> VTKReasons;
  std::uint64_t Frame = 0;
  ObjectCache<vtkDataSet, SurfaceCache> Surfaces;
  std::map<std::pair<vtkActor*, vtkDataObject*>, BlockCopy> BlockProperties;
};

} // namespace pass
} // namespace phong

#endif
