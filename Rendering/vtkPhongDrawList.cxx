// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongDrawList.h"

#include "vtkActor.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeRange.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

namespace phong
{
namespace pass
{
namespace
{
/// What VTK's own passes draw for the pass, and why: a prop the rasteriser does not draw itself
/// (a volume, an image slice, splats, a mapper that is not a polydata/dataset mapper, a 3D
/// prop that is not an actor); empty when the pass draws it.
std::string LeftToVTK(vtkProp* prop)
{
  const std::string name = prop->GetClassName();
  if (prop->IsA("vtkVolume"))
  {
    return name + " (volume rendering)";
  }
  if (prop->IsA("vtkImageSlice"))
  {
    return name + " (an image slice)";
  }
  if (prop->IsA("vtkAssembly"))
  {
    return std::string(); // its parts are walked, each drawn by the pass or named
  }
  auto* actor = vtkActor::SafeDownCast(prop);
  if (!actor)
  {
    return prop->IsA("vtkProp3D") ? name + " (not a vtkActor)" : std::string();
  }
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper)
  {
    return std::string(); // a plain actor without a mapper draws nothing, in VTK too
  }
  if (mapper->IsA("vtkPointGaussianMapper"))
  {
    return name + " with a vtkPointGaussianMapper (splats)";
  }
  if (!mapper->IsA("vtkPolyDataMapper") && !mapper->IsA("vtkDataSetMapper"))
  {
    return name + " with a " + mapper->GetClassName();
  }
  return std::string();
}
} // namespace

glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c); // VTK is row-major, GLM column-major
    }
  }
  return g;
}

DrawList::DrawList() = default;
DrawList::~DrawList() = default;

void DrawList::Gather(vtkRenderer* renderer, std::uint64_t frame)
{
  this->Frame = frame;
  this->Draws.clear();
  this->Skips.clear();
  this->VTKProps.clear();
  this->VTKReasons.clear();
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    if (!prop->GetVisibility())
    {
      continue;
    }
    const std::string why = LeftToVTK(prop);
    if (!why.empty())
    {
      this->VTKProps.push_back(prop); // drawn whole by VTK's passes
      this->VTKReasons.push_back(why);
      continue;
    }
    // VTK's paths: a plain prop is its own path; assemblies give one path per part, with the
    // part's matrix composed with its parents' (as vtkAssembly pokes it before rendering).
    prop->InitPathTraversal();
    while (vtkAssemblyPath* path = prop->GetNextPath())
    {
      vtkAssemblyNode* node = path->GetLastNode();
      vtkProp* part = node ? node->GetViewProp() : nullptr;
      if (part && part->GetVisibility())
      {
        this->AddPath(part, node->GetMatrix());
      }
    }
  }
}

void DrawList::AddPath(vtkProp* prop, vtkMatrix4x4* matrix)
{
  const std::string why = LeftToVTK(prop);
  if (!why.empty())
  {
    // A part of an assembly: VTK would need the assembly's matrix poked around each of its
    // passes; the assembly's other parts are drawn, this one is named.
    this->Skips.push_back(why + " inside an assembly");
    return;
  }
  auto* actor = vtkActor::SafeDownCast(prop);
  if (!actor || !actor->GetMapper())
  {
    return; // 2D props (text, scalar bars, 2D actors) are the overlay pass's
  }
  this->AddActor(actor, ToGlm(matrix ? matrix : actor->GetMatrix()));
}

/// What an actor asks for that the pass does not draw: named, the rest of the actor drawn.
void DrawList::NoteUnsupported(vtkActor* actor)
{
  vtkProperty* p = actor->GetProperty();
  const std::string name = actor->GetClassName();
  if (actor->GetTexture() || p->GetNumberOfTextures() > 0)
  {
    this->Skips.push_back(name + "'s textures (drawn untextured)");
  }
  if (p->GetRenderPointsAsSpheres() || p->GetRenderLinesAsTubes())
  {
    this->Skips.push_back(name + "'s spheres/tubes rendering (drawn as flat points and lines)");
  }
  if (p->GetInterpolation() == VTK_PBR)
  {
    this->Skips.push_back(name + "'s PBR interpolation (drawn with Phong's equation)");
  }
}

void DrawList::AddActor(vtkActor* actor, const glm::dmat4& model)
{
  vtkMapper* mapper = actor->GetMapper();
  mapper->Update();
  this->NoteUnsupported(actor);
  vtkDataObject* input = mapper->GetInputDataObject(0, 0);
  if (vtkCompositeDataSet::SafeDownCast(input))
  {
    BlockState root;
    root.Opacity = actor->GetProperty()->GetOpacity();
    this->AddBlock(actor, model, input, root);
    return;
  }
  auto* data = vtkDataSet::SafeDownCast(input);
  auto* pd = vtkPolyData::SafeDownCast(input);
  if (data && !pd)
  {
    pd = this->Surface(data); // vtkDataSetMapper draws the surface of its dataset
  }
  if (!pd)
  {
    this->Skips.push_back(std::string(actor->GetClassName()) + " with " +
      (input ? input->GetClassName() : "no") + " input (not a dataset)");
    return;
  }
  DrawItem item;
  item.Actor = actor;
  item.Mapper = mapper;
  item.Data = pd;
  item.Property = actor->GetProperty();
  item.Model = model;
  item.Opacity = item.Property->GetOpacity();
  this->Draws.push_back(item);
}

/// vtkCompositePolyDataMapper2::BuildRenderValues: overrides inherited down the tree.
void DrawList::AddBlock(
  vtkActor* actor, const glm::dmat4& model, vtkDataObject* block, BlockState state)
{
  auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(actor->GetMapper());
  vtkCompositeDataDisplayAttributes* cda =
    composite ? composite->GetCompositeDataDisplayAttributes() : nullptr;
  if (cda && cda->HasBlockVisibility(block))
  {
    state.Visible = cda->GetBlockVisibility(block);
  }
  if (cda && cda->HasBlockOpacity(block))
  {
    state.Opacity = cda->GetBlockOpacity(block);
  }
  if (cda && cda->HasBlockColor(block))
  {
    state.HasColor = true;
    cda->GetBlockColor(block, state.Color);
  }
  if (auto* tree = vtkDataObjectTree::SafeDownCast(block))
  {
    for (vtkDataObject* child : vtk::Range(tree, vtk::DataObjectTreeOptions::None))
    {
      if (child)
      {
        this->AddBlock(actor, model, child, state);
      }
    }
    return;
  }
  auto* pd = vtkPolyData::SafeDownCast(block);
  if (!pd || !state.Visible)
  {
    if (!pd && block && state.Visible)
    {
      // vtkCompositePolyDataMapper2 ignores non-polydata leaves; named, not dropped silently.
      this->Skips.push_back(std::string("a ") + block->GetClassName() +
        " block (the composite mapper draws polydata leaves only)");
    }
    return;
  }
  DrawItem item;
  item.Actor = actor;
  item.Mapper = actor->GetMapper();
  item.Data = pd;
  item.Property = this->BlockProperty(actor, block, state);
  item.Model = model;
  item.Opacity = state.Opacity;
  this->Draws.push_back(item);
}

/// The actor's property, or (when a block overrides its colour or opacity) a copy of it.
vtkProperty* DrawList::BlockProperty(vtkActor* actor, vtkDataObject* block, const BlockState& state)
{
  vtkProperty* property = actor->GetProperty();
  if (!state.HasColor && state.Opacity == property->GetOpacity())
  {
    return property;
  }
  BlockCopy& entry = this->BlockProperties[{ actor, block }];
  if (!entry.Property || entry.Actor.GetPointer() != actor || entry.Block.GetPointer() != block)
  {
    entry = { actor, block, vtkSmartPointer<vtkProperty>::New() }; // new, or a reused address
  }
  vtkProperty* copy = entry.Property;
  copy->DeepCopy(property);
  if (state.HasColor)
  {
    copy->SetAmbientColor(state.Color[0], state.Color[1], state.Color[2]);
    copy->SetDiffuseColor(state.Color[0], state.Color[1], state.Color[2]);
  }
  copy->SetOpacity(state.Opacity);
  return copy;
}

/// vtkDataSetMapper's geometry: vtkDataSetSurfaceFilter's output, rebuilt when the data changes.
vtkPolyData* DrawList::Surface(vtkDataSet* data)
{
  bool fresh = false;
  SurfaceCache& cache = this->Surfaces.Get(data, this->Frame, fresh);
  if (!cache.Surface || cache.MTime != data->GetMTime())
  {
    vtkNew<vtkDataSetSurfaceFilter> filter;
    filter->SetInputData(data);
    filter->Update();
    cache.Surface = vtkSmartPointer<vtkPolyData>::New(); // a new object: a new mesh cache
    cache.Surface->ShallowCopy(filter->GetOutput());
    cache.MTime = data->GetMTime();
  }
  return cache.Surface;
}

std::size_t DrawList::SurfaceCache::Bytes() const
{
  // vtkDataObject counts in kibibytes.
  return this->Surface ? 1024 * std::size_t(this->Surface->GetActualMemorySize()) : 0;
}

std::size_t DrawList::PruneDead()
{
  std::size_t n = this->Surfaces.PruneDead();
  for (auto it = this->BlockProperties.begin(); it != this->BlockProperties.end();)
  {
    const bool dead = !it->second.Actor || !it->second.Block;
    it = dead ? this->BlockProperties.erase(it) : std::next(it);
    n += dead;
  }
  return n;
}

} // namespace pass
} // namespace phong
