// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: normals + Phong intensities on UV spheres of ~20K, ~200K and ~1M triangles, with
// vtkPolyDataNormals and OpenMesh's own add_face + update_normals timed in the same run.
// Prints a table of milliseconds (best of N runs) and the ratios. Not a pass/fail test.
#include "vtkPhongIntensityFilter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

/// Best of `reps` runs of `body` (after `setup`, untimed), in milliseconds.
double Best(int reps, const std::function<void()>& setup, const std::function<void()>& body)
{
  double best = 1e300;
  for (int r = 0; r < reps; ++r)
  {
    setup();
    const auto t0 = Clock::now();
    body();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return best;
}

struct DoubleTraits : OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

struct Row
{
  vtkIdType triangles;
  double cold1, cold2, relight1, relight2, flatCold, flatRelight, vtkNormals, omBuild, omNormals;
  double ambientCold, diffuseCold, writeOnly; ///< Gouraud, a new filter each run; the arrays alone
};

/// Gouraud from a new filter (nothing cached), ambient-only (kd = ks = 0) or with diffuse on.
double NewFilterGouraud(int reps, vtkPolyData* sphere, bool ambientOnly)
{
  vtkSmartPointer<vtkPhongIntensityFilter> filter;
  return Best(
    reps,
    [&]
    {
      filter = vtkSmartPointer<vtkPhongIntensityFilter>::New();
      filter->SetInputData(sphere);
      filter->SetShadingModeToGouraud();
      filter->SetDiffuse(ambientOnly ? 0.0 : 0.7);
      filter->SetSpecular(ambientOnly ? 0.0 : 0.2);
    },
    [&] { filter->Update(); });
}

/// The floor of an ambient-only run: the input's structure and the two arrays, written.
double WriteArraysOnly(int reps, vtkPolyData* sphere)
{
  return Best(
    reps, [] {},
    [&]
    {
      vtkNew<vtkPolyData> out;
      out->ShallowCopy(sphere);
      const vtkIdType n = sphere->GetNumberOfPoints();
      vtkNew<vtkDoubleArray> intensity;
      intensity->SetNumberOfComponents(3);
      intensity->SetNumberOfTuples(n);
      vtkNew<vtkUnsignedCharArray> color;
      color->SetNumberOfComponents(3);
      color->SetNumberOfTuples(n);
      double* I = intensity->GetPointer(0);
      unsigned char* C = color->GetPointer(0);
      tbb::parallel_for(tbb::blocked_range<vtkIdType>(0, 3 * n, 3072),
        [&](const tbb::blocked_range<vtkIdType>& r)
        {
          for (vtkIdType i = r.begin(); i != r.end(); ++i)
          {
            I[i] = 0.1;
            C[i] = 26;
          }
        });
      out->GetPointData()->AddArray(intensity);
      out->GetPointData()->AddArray(color);
    });
}
}

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  const std::vector<int> thetas =
    quick ? std::vector<int>{ 100 } : std::vector<int>{ 100, 316, 708 };
  const int reps = quick ? 1 : 3;
  std::printf("PhongShading benchmark (best of %d; %u hardware threads; ParaView's VTK is -O0)\n",
    reps, std::thread::hardware_concurrency());
  std::vector<Row> rows;
  for (int theta : thetas)
  {
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(theta);
    source->SetPhiResolution(theta + 1 - (theta > 500 ? 2 : 0));
    source->Update();
    vtkNew<vtkPolyData> sphere;
    sphere->CopyStructure(source->GetOutput()); // geometry only: no source normals
    Row row{};
    row.triangles = sphere->GetNumberOfPolys();

    vtkNew<vtkPhongIntensityFilter> filter;
    filter->SetInputData(sphere);
    auto cold = [&] { sphere->Modified(); };
    auto relightSetup = [&] { filter->SetAmbient(filter->GetAmbient() == 0.1 ? 0.11 : 0.1); };
    for (int threads : { 1, 2 })
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      filter->SetShadingModeToGouraud();
      const double c = Best(reps, cold, [&] { filter->Update(); });
      const double r = Best(reps + 2, relightSetup, [&] { filter->Update(); });
      (threads == 1 ? row.cold1 : row.cold2) = c;
      (threads == 1 ? row.relight1 : row.relight2) = r;
    }
    filter->SetShadingModeToFlat();
    row.flatCold = Best(reps, cold, [&] { filter->Update(); });
    row.flatRelight = Best(reps + 2, relightSetup, [&] { filter->Update(); });

    vtkNew<vtkPolyDataNormals> reference;
    reference->SetInputData(sphere);
    reference->ConsistencyOff();
    reference->SplittingOff();
    reference->ComputeCellNormalsOff();
    row.vtkNormals = Best(
      reps, [&] { reference->Modified(); }, [&] { reference->Update(); });

    // OpenMesh's floor: add every face, then its own update_normals (single-threaded).
    vtkTypeInt64Array* conn = sphere->GetPolys()->GetConnectivityArray64();
    const vtkIdType nPts = sphere->GetNumberOfPoints();
    std::vector<TriMesh> meshes(reps);
    int which = 0;
    row.omBuild = Best(
      reps, [] {},
      [&]
      {
        TriMesh& m = meshes[which++];
        m.reserve(nPts, 3 * row.triangles / 2, row.triangles);
        for (vtkIdType i = 0; i < nPts; ++i)
        {
          double p[3];
          sphere->GetPoint(i, p);
          m.add_vertex(TriMesh::Point(p[0], p[1], p[2]));
        }
        const vtkTypeInt64* c = conn->GetPointer(0);
        for (vtkIdType f = 0; f < row.triangles; ++f)
        {
          m.add_face(TriMesh::VertexHandle(int(c[3 * f])), TriMesh::VertexHandle(int(c[3 * f + 1])),
            TriMesh::VertexHandle(int(c[3 * f + 2])));
        }
      });
    which = 0;
    row.omNormals = Best(
      reps, [] {},
      [&]
      {
        TriMesh& m = meshes[which++];
        m.request_face_normals();
        m.request_vertex_normals();
        m.update_normals();
      });
    row.ambientCold = NewFilterGouraud(reps, sphere, true);
    row.diffuseCold = NewFilterGouraud(reps, sphere, false);
    row.writeOnly = WriteArraysOnly(reps + 2, sphere);
    rows.push_back(row);
  }

  std::printf("\n%10s | %9s %9s | %9s %9s | %9s %9s | %12s | %9s %9s | %8s %8s\n", "triangles",
    "cold 1T", "cold 2T", "relit 1T", "relit 2T", "flat cold", "flat relit", "vtkPDNormals",
    "OM build", "OM norm", "cold/vtk", "cold/OM");
  for (const Row& r : rows)
  {
    std::printf(
      "%10lld | %9.1f %9.1f | %9.2f %9.2f | %9.1f %9.2f | %12.1f | %9.1f %9.1f | %8.2f %8.2f\n",
      static_cast<long long>(r.triangles), r.cold1, r.cold2, r.relight1, r.relight2, r.flatCold,
      r.flatRelight, r.vtkNormals, r.omBuild, r.omNormals, r.cold2 / r.vtkNormals,
      r.cold2 / (r.omBuild + r.omNormals));
  }
  std::printf(
    "\ncold = Gouraud intensity filter from scratch (conversion + OpenMesh build + vertex\n"
    "normals + intensities under the default headlight); relit = lighting changed\n"
    "only; vtkPDNormals = vtkPolyDataNormals, Consistency and Splitting off; OM = OpenMesh\n"
    "add_face for every face of a TriMesh and its update_normals. Ratios use the\n"
    "2-thread cold run.\n");

  std::printf("\n%10s | %13s %13s %11s | %13s %14s\n", "triangles", "ambient cold", "diffuse cold",
    "arrays only", "ambient/arrays", "ambient/diffuse");
  for (const Row& r : rows)
  {
    std::printf("%10lld | %13.2f %13.1f %11.2f | %13.2f %14.3f\n",
      static_cast<long long>(r.triangles), r.ambientCold, r.diffuseCold, r.writeOnly,
      r.ambientCold / r.writeOnly, r.ambientCold / r.diffuseCold);
  }
  std::printf(
    "\nGouraud from a new intensity filter (nothing cached), all threads: ambient-only (kd = ks\n"
    "= 0: no normals computed) and with diffuse on (kd 0.7, ks 0.2: vertex normals + lighting);\n"
    "arrays only = shallow copy of the input plus PhongIntensity and PhongColor allocated and\n"
    "written (the floor of an ambient-only run).\n");
  return 0;
}
