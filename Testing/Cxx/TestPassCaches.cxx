// SPDX-License-Identifier: BSD-3-Clause
// Long sessions (issue 24): what the pass, the software image filter and the intensity filter
// keep between frames lives no longer than its data, is never reused by new data at a dead
// object's address, and stays within the pass's byte limit; two passes in two windows drawn
// alternately give each one's images alone.
#include "PassTestUtil.h"
#include "vtkPhongIntensityFilter.h"
#include "vtkPhongObjectCache.h"
#include "vtkPhongSoftwareImageFilter.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkConeSource.h"
#include "vtkDataSetMapper.h"
#include "vtkDoubleArray.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <cstring>
#include <new>

namespace
{
/// A polydata that is always allocated at one address (one at a time): what a freed dataset
/// and the next one allocated often share, made certain.
alignas(std::max_align_t) unsigned char Arena[4096];
class ArenaPolyData : public vtkPolyData
{
public:
  vtkTypeMacro(ArenaPolyData, vtkPolyData);
  static ArenaPolyData* New()
  {
    auto* p = new ArenaPolyData;
    p->InitializeObjectBase();
    return p;
  }
  static void* operator new(std::size_t n)
  {
    static_assert(sizeof(ArenaPolyData) <= sizeof(Arena), "the arena holds one");
    return n <= sizeof(Arena) ? Arena : throw std::bad_alloc();
  }
  static void operator delete(void*) {}
};

/// A sphere or a cone (with an elevation scalar), copied into `into`.
void MakeShape(vtkPolyData* into, bool cone, int resolution, double shift = 0.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetCenter(shift, 0, 0);
  vtkNew<vtkConeSource> coneSource;
  coneSource->SetResolution(resolution);
  coneSource->SetCenter(shift, 0, 0);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(cone ? coneSource->GetOutputPort() : sphere->GetOutputPort());
  elevation->Update();
  into->DeepCopy(elevation->GetOutput());
}

vtkSmartPointer<vtkPolyData> Shape(bool cone, int resolution, double shift = 0.0)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  MakeShape(pd, cone, resolution, shift);
  return pd;
}

vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  return grab->GetOutput();
}

/// Bytes that differ between two images of the same size (-1: not the same size).
long long DifferingBytes(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  if (x->GetNumberOfValues() != y->GetNumberOfValues())
  {
    return -1;
  }
  const auto* p = static_cast<const unsigned char*>(x->GetVoidPointer(0));
  const auto* q = static_cast<const unsigned char*>(y->GetVoidPointer(0));
  long long n = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
  {
    n += p[i] != q[i];
  }
  return n;
}

/// One window with the pass and one actor whose input a test swaps.
struct PassWindow
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkSoftwarePhongPass> Pass;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  double Prepared = 0; ///< the pass's LastPreparationTime in the last Draw
  PassWindow()
  {
    vtkPhongOffscreenWindows::UseSharedDisplay(this->Window);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(W, H);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetPass(this->Pass);
    this->Renderer->SetBackground(0.1, 0.15, 0.2);
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetSpecular(0.4);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->GetActiveCamera()->SetPosition(0, 0, 4);
  }
  vtkSmartPointer<vtkImageData> Draw(vtkPolyData* pd)
  {
    this->Mapper->SetInputData(pd);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
    this->Prepared = this->Pass->GetLastPreparationTime(); // (the grab renders again)
    return Grab(this->Window);
  }
};

class PassCaches : public RenderTest
{
};
} // namespace

//------------------------------------------------------------------------------
TEST(ObjectCache, AnEntryDiesWithItsObjectAndIsNeverReusedAtItsAddress)
{
  struct Value
  {
    int Built = 0;
    std::size_t Bytes() const { return 100; }
  };
  phong::pass::ObjectCache<vtkPolyData, Value> cache;
  bool fresh = false;
  ArenaPolyData* a = ArenaPolyData::New();
  cache.Get(a, 1, fresh).Built = 1;
  EXPECT_TRUE(fresh);
  EXPECT_EQ(cache.Get(a, 2, fresh).Built, 1);
  EXPECT_FALSE(fresh);
  a->Delete();
  ArenaPolyData* b = ArenaPolyData::New(); // the same address, before any pruning
  ASSERT_EQ(static_cast<void*>(a), static_cast<void*>(b));
  EXPECT_EQ(cache.Get(b, 3, fresh).Built, 0) << "the dead object's entry was reused";
  EXPECT_TRUE(fresh);
  EXPECT_EQ(cache.PruneDead(), 0u); // b's entry is alive
  b->Delete();
  EXPECT_EQ(cache.PruneDead(), 1u);
  EXPECT_EQ(cache.Size(), 0u);
}

TEST(ObjectCache, EvictsTheLeastRecentlyUsedButNeverTheCurrentFrames)
{
  struct Value
  {
    std::size_t Bytes() const { return 1000; }
  };
  phong::pass::ObjectCache<vtkPolyData, Value> cache;
  std::vector<vtkSmartPointer<vtkPolyData>> objects;
  bool fresh = false;
  for (int frame = 1; frame <= 4; ++frame)
  {
    objects.push_back(vtkSmartPointer<vtkPolyData>::New());
    cache.Get(objects.back(), frame, fresh);
  }
  cache.Get(objects[0], 5, fresh); // used again: now the most recent
  EXPECT_EQ(cache.OldestUse(5), 2u);
  EXPECT_GT(cache.EvictOldest(5), 1000u); // objects[1], last used at frame 2
  EXPECT_EQ(cache.OldestUse(5), 3u);
  cache.EvictOldest(5);
  cache.EvictOldest(5);
  EXPECT_EQ(cache.EvictOldest(5), 0u) << "the current frame's entry was evicted";
  EXPECT_EQ(cache.Size(), 1u);
  cache.Get(objects[0], 5, fresh);
  EXPECT_FALSE(fresh);
}

//------------------------------------------------------------------------------
// The loop: rounds of new datasets, each freed before the next; the caches hold only
// what is alive.
TEST_F(PassCaches, FreedDatasetsLeaveNothingCached)
{
  PassWindow w;
  vtkNew<vtkPolyDataMapper> stillMapper; // a second actor whose data stays
  vtkNew<vtkActor> still;
  stillMapper->SetInputData(Shape(true, 24, 1.5));
  still->SetMapper(stillMapper);
  w.Renderer->AddActor(still);
  vtkIdType freed = 0;
  double peak = 0;
  for (int round = 0; round < 3; ++round)
  {
    for (int i = 0; i < 10; ++i)
    {
      w.Draw(Shape(i % 2 == 1, 40 + i)); // only the mapper holds it: freed by the next Draw
      freed += w.Pass->GetLastNumberOfCacheEntriesFreed();
      peak = std::max(peak, w.Pass->GetLastCacheMemory());
      EXPECT_EQ(w.Pass->GetLastNumberOfCachedMeshes(), 2) << "round " << round << ", " << i;
    }
  }
  EXPECT_GE(freed, 29) << "each dataset's entry is freed at the frame after it died";
  w.Mapper->SetInputData(Shape(false, 8));
  w.Window->Render(); // the last dataset freed, a small one drawn
  EXPECT_EQ(w.Pass->GetLastNumberOfCachedMeshes(), 2);
  EXPECT_LT(w.Pass->GetLastCacheMemory(), 0.5 * peak);
  std::printf("30 datasets drawn and freed: %lld entries freed, peak cache %.2f MiB, after %.2f\n",
    static_cast<long long>(freed), peak, w.Pass->GetLastCacheMemory());
}

// Many datasets alive, one drawn at a time: the byte limit keeps the most recent; an evicted
// one drawn again is rebuilt to the same image; the current frame's are never evicted.
TEST_F(PassCaches, ByteLimitKeepsTheMostRecentlyDrawn)
{
  std::vector<vtkSmartPointer<vtkPolyData>> alive;
  for (int i = 0; i < 8; ++i)
  {
    alive.push_back(Shape(i % 2 == 1, 60 + 2 * i));
  }
  PassWindow w;
  const vtkSmartPointer<vtkImageData> first = w.Draw(alive[0]);
  const double one = w.Pass->GetLastCacheMemory();
  ASSERT_GT(one, 0.05);
  // A limit three meshes hold (in whole MiB, so make the meshes count: at least 3 MiB).
  w.Pass->SetCacheMemoryLimit(static_cast<vtkIdType>(std::ceil(3.5 * one)));
  const double limit = double(w.Pass->GetCacheMemoryLimit());
  for (auto& pd : alive)
  {
    w.Draw(pd);
    EXPECT_LE(w.Pass->GetLastCacheMemory(), limit);
  }
  const vtkIdType kept = w.Pass->GetLastNumberOfCachedMeshes();
  EXPECT_LT(kept, 8);
  EXPECT_GE(kept, 1);
  const vtkSmartPointer<vtkImageData> again = w.Draw(alive[0]); // evicted long ago: rebuilt
  EXPECT_GT(w.Prepared, 0.0);
  EXPECT_EQ(DifferingBytes(first, again), 0);
  w.Draw(alive[7]); // among the most recent: kept
  EXPECT_EQ(w.Prepared, 0.0);

  w.Pass->SetCacheMemoryLimit(0); // keeps only what the frame draws
  w.Draw(alive[3]);
  EXPECT_EQ(w.Pass->GetLastNumberOfCachedMeshes(), 1);
  // A scene larger than the limit is drawn and kept whole.
  for (std::size_t i = 0; i < alive.size(); ++i)
  {
    if (i == 3)
    {
      continue; // w's own actor draws it
    }
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputData(alive[i]);
    vtkNew<vtkActor> a;
    a->SetMapper(m);
    w.Renderer->AddActor(a);
  }
  w.Window->Render();
  EXPECT_EQ(w.Pass->GetLastNumberOfCachedMeshes(), 8);
  EXPECT_EQ(w.Pass->GetLastNumberOfTriangles() > 0, true);
  w.Window->Render();
  EXPECT_EQ(w.Pass->GetLastPreparationTime(), 0.0) << "the current frame's meshes were evicted";
}

// A dataset freed and a new one at its address: drawn as itself, never as the old one.
TEST_F(PassCaches, NewDataAtAFreedDatasetsAddressIsDrawnAsItself)
{
  PassWindow w;
  ArenaPolyData* a = ArenaPolyData::New();
  MakeShape(a, false, 48);
  const vtkSmartPointer<vtkImageData> sphere = w.Draw(a);
  vtkWeakPointer<vtkPolyData> gone = a;
  w.Mapper->SetInputData(nullptr);
  a->Delete();
  ASSERT_EQ(gone.GetPointer(), nullptr) << "something still holds the first dataset";
  ArenaPolyData* b = ArenaPolyData::New();
  ASSERT_EQ(static_cast<void*>(a), static_cast<void*>(b));
  MakeShape(b, true, 48);
  const vtkSmartPointer<vtkImageData> cone = w.Draw(b);
  EXPECT_GT(w.Prepared, 0.0);
  PassWindow fresh;
  const vtkSmartPointer<vtkImageData> reference = fresh.Draw(b);
  EXPECT_EQ(DifferingBytes(cone, reference), 0);
  EXPECT_GT(DifferingBytes(cone, sphere), 1000) << "the test cannot tell the shapes apart";
  w.Mapper->SetInputData(nullptr);
  fresh.Mapper->SetInputData(nullptr);
  vtkWeakPointer<vtkPolyData> last = b;
  b->Delete();
  ASSERT_EQ(last.GetPointer(), nullptr);
}

// vtkDataSetMapper's surfaces go with their datasets too.
TEST_F(PassCaches, SurfacesOfFreedDatasetsAreFreed)
{
  PassWindow w;
  vtkNew<vtkDataSetMapper> mapper;
  w.Actor->SetMapper(mapper);
  for (int i = 0; i < 6; ++i)
  {
    vtkNew<vtkUnstructuredGrid> grid;
    vtkNew<vtkSphereSource> s;
    s->SetThetaResolution(20 + i);
    s->Update();
    grid->SetPoints(s->GetOutput()->GetPoints());
    grid->SetCells(VTK_TRIANGLE, s->GetOutput()->GetPolys());
    mapper->SetInputData(grid);
    w.Window->Render();
    EXPECT_EQ(w.Pass->GetLastNumberOfCachedMeshes(), 1) << i;
    EXPECT_GT(w.Pass->GetLastNumberOfTriangles(), 0);
  }
}

//------------------------------------------------------------------------------
// Two passes in two windows of one process, drawn alternately: each gives its images alone.
TEST_F(PassCaches, TwoPassesInTwoWindowsDrawAsEachAlone)
{
  auto setUp = [](PassWindow& w, int which)
  {
    if (which == 1)
    {
      w.Pass->SetShadingOverride(vtkSoftwarePhongPass::GOURAUD);
      w.Actor->GetProperty()->SetOpacity(0.6);
      vtkNew<vtkLight> light;
      light->SetPosition(2, 3, 1);
      light->SetColor(1, 0.6, 0.4);
      w.Renderer->AddLight(light);
    }
    else
    {
      w.Pass->SetShadingOverride(vtkSoftwarePhongPass::PHONG);
    }
  };
  const int frames = 4;
  auto shape = [](int which, int frame) { return Shape(which == 1, 30 + 7 * frame + which); };
  auto turn = [](PassWindow& w) { w.Renderer->GetActiveCamera()->Azimuth(20); };
  std::vector<vtkSmartPointer<vtkImageData>> alone[2];
  for (int which = 0; which < 2; ++which)
  {
    PassWindow w;
    setUp(w, which);
    for (int f = 0; f < frames; ++f)
    {
      alone[which].push_back(w.Draw(shape(which, f)));
      turn(w);
    }
  }
  PassWindow both[2];
  setUp(both[0], 0);
  setUp(both[1], 1);
  for (int f = 0; f < frames; ++f)
  {
    for (int which = 0; which < 2; ++which)
    {
      const vtkSmartPointer<vtkImageData> image = both[which].Draw(shape(which, f));
      EXPECT_EQ(DifferingBytes(image, alone[which][f]), 0) << "window " << which << ", frame " << f;
      turn(both[which]);
    }
  }
  EXPECT_GT(DifferingBytes(alone[0][0], alone[1][0]), 1000) << "the two scenes are alike";
}

//------------------------------------------------------------------------------
// The filters: a new input at a freed input's address is shaded as itself.
TEST(FilterCaches, NewInputAtAFreedInputsAddressIsShadedAsItself)
{
  for (int mode : { vtkPhongIntensityFilter::FLAT, vtkPhongIntensityFilter::GOURAUD })
  {
    vtkNew<vtkPhongIntensityFilter> filter;
    filter->SetShadingMode(mode);
    ArenaPolyData* a = ArenaPolyData::New();
    MakeShape(a, false, 30);
    filter->SetInputData(a);
    filter->Update();
    vtkWeakPointer<vtkPolyData> gone = a;
    filter->SetInputData(nullptr);
    a->Delete();
    ASSERT_EQ(gone.GetPointer(), nullptr) << "something still holds the first input";
    ArenaPolyData* b = ArenaPolyData::New();
    ASSERT_EQ(static_cast<void*>(a), static_cast<void*>(b));
    MakeShape(b, true, 30);
    filter->SetInputData(b);
    filter->Update();
    vtkNew<vtkPhongIntensityFilter> reference;
    reference->SetShadingMode(mode);
    reference->SetInputData(b);
    reference->Update();
    vtkPolyData* out = filter->GetOutput();
    vtkPolyData* ref = reference->GetOutput();
    ASSERT_EQ(out->GetNumberOfCells(), ref->GetNumberOfCells());
    vtkDataArray* x = (mode == vtkPhongIntensityFilter::FLAT
        ? static_cast<vtkDataSetAttributes*>(out->GetCellData())
        : out->GetPointData())
                        ->GetArray("PhongIntensity");
    vtkDataArray* y = (mode == vtkPhongIntensityFilter::FLAT
        ? static_cast<vtkDataSetAttributes*>(ref->GetCellData())
        : ref->GetPointData())
                        ->GetArray("PhongIntensity");
    ASSERT_TRUE(x && y);
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues());
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(x->GetVariantValue(i).ToDouble(), y->GetVariantValue(i).ToDouble()) << i;
    }
    filter->SetInputData(nullptr);
    reference->SetInputData(nullptr);
    vtkWeakPointer<vtkPolyData> last = b;
    b->Delete();
    ASSERT_EQ(last.GetPointer(), nullptr);
  }
}
