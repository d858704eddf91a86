// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes → a vtkPolyData (points with NaN/Inf/huge/denormal
// coordinates; vertices, lines, polygons and strips with empty cells and out-of-range ids) →
// vtkOpenMeshNormals → vtkPhongIntensityFilter with random material, lights, viewer and modes,
// then relit with another ambient (the cached-geometry path). Must never crash (ASan, UBSan);
// errors are fine, but when the intensity filter succeeds no floating-point array of its
// output holds a NaN (no silent NaN; +Inf from overflowing products is the rounded answer).
#include "vtkOpenMeshNormals.h"
#include "vtkPhongIntensityFilter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
double Coordinate(FuzzedDataProvider& in)
{
  const std::uint8_t code = in.ConsumeIntegral<std::uint8_t>();
  switch (code)
  {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return std::numeric_limits<double>::infinity();
    case 2:
      return -std::numeric_limits<double>::infinity();
    case 3:
      return 1e300;
    case 4:
      return std::numeric_limits<double>::denorm_min();
    case 5:
      return -0.0;
    case 6:
      return in.ConsumeFloatingPoint<double>();
    default:
      return (static_cast<int>(code) - 128) /
        16.0; // small exact values: coincident points, flat fans
  }
}

/// Fills a cell array: cells of 0–9 ids, most in range, some out of it (negative, ≥ points).
void Cells(FuzzedDataProvider& in, vtkCellArray* cells, vtkIdType numberOfPoints)
{
  const int n = in.ConsumeIntegralInRange<int>(0, 24);
  std::vector<vtkIdType> ids;
  for (int c = 0; c < n && in.remaining_bytes() > 0; ++c)
  {
    ids.resize(static_cast<std::size_t>(in.ConsumeIntegralInRange<int>(0, 9)));
    for (vtkIdType& id : ids)
    {
      id = in.ConsumeIntegralInRange<vtkIdType>(-2, numberOfPoints + 1);
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
}

/// A parameter that is usually sensible and sometimes not (negative, NaN, Inf, huge).
double Parameter(FuzzedDataProvider& in, double lo, double hi)
{
  switch (in.ConsumeIntegralInRange<int>(0, 15))
  {
    case 0:
      return -1.0;
    case 1:
      return std::numeric_limits<double>::quiet_NaN();
    case 2:
      return std::numeric_limits<double>::infinity();
    case 3:
      return 1e300;
    case 4:
      return 0.0;
    default:
      return in.ConsumeFloatingPointInRange<double>(lo, hi);
  }
}

/// No float or double array of a point or cell data set holds a NaN (an overflow to ±Inf is
/// the correctly rounded answer of huge coefficients or attenuation, not an error).
bool NoNaN(vtkDataSetAttributes* attributes, const char*& bad)
{
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = attributes->GetArray(a);
    if (!array || !(array->GetDataType() == VTK_FLOAT || array->GetDataType() == VTK_DOUBLE))
    {
      continue;
    }
    for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    {
      for (int k = 0; k < array->GetNumberOfComponents(); ++k)
      {
        if (std::isnan(array->GetComponent(t, k)))
        {
          bad = array->GetName() ? array->GetName() : "(unnamed)";
          return false;
        }
      }
    }
  }
  return true;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = []
  {
    vtkObject::GlobalWarningDisplayOff(); // errors are expected; only crashes and NaN count
    return true;
  }();
  (void)quiet;
  FuzzedDataProvider in(data, size);

  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> points;
  points->SetDataType(in.ConsumeBool() ? VTK_DOUBLE : VTK_FLOAT);
  const vtkIdType numberOfPoints = in.ConsumeIntegralInRange<vtkIdType>(0, 48);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const double x = Coordinate(in), y = Coordinate(in), z = Coordinate(in);
    points->InsertNextPoint(x, y, z);
  }
  pd->SetPoints(points);
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  const std::uint8_t kinds = in.ConsumeIntegral<std::uint8_t>();
  Cells(in, polys, numberOfPoints);
  if (kinds & 1)
  {
    Cells(in, strips, numberOfPoints);
    pd->SetStrips(strips);
  }
  if (kinds & 2)
  {
    Cells(in, verts, numberOfPoints);
    pd->SetVerts(verts);
  }
  if (kinds & 4)
  {
    Cells(in, lines, numberOfPoints);
    pd->SetLines(lines);
  }
  pd->SetPolys(polys);

  vtkNew<vtkOpenMeshNormals> normals;
  normals->SetInputData(pd);
  normals->SetVertexNormalWeighting(in.ConsumeIntegralInRange<int>(0, 2));
  normals->SetComputeCellNormals(in.ConsumeBool());
  normals->SetComputePointNormals(in.ConsumeBool());
  normals->SetSplitting(in.ConsumeBool());
  normals->SetFeatureAngle(in.ConsumeFloatingPointInRange<double>(0, 180));

  vtkNew<vtkPhongIntensityFilter> phong;
  phong->SetInputConnection(normals->GetOutputPort());
  phong->SetShadingMode(in.ConsumeIntegralInRange<int>(0, 1));
  phong->SetSpecularModel(in.ConsumeIntegralInRange<int>(0, 1));
  phong->SetVTKCompatible(in.ConsumeBool());
  phong->SetLocalViewer(in.ConsumeBool());
  phong->SetVertexNormalWeighting(in.ConsumeIntegralInRange<int>(0, 2));
  phong->SetSplitting(in.ConsumeBool());
  phong->SetAmbient(Parameter(in, 0, 1));
  phong->SetDiffuse(Parameter(in, 0, 1));
  phong->SetSpecular(Parameter(in, 0, 1));
  phong->SetSpecularPower(Parameter(in, 0, 1e4));
  phong->SetDiffuseColor(Parameter(in, 0, 1), Parameter(in, 0, 1), Parameter(in, 0, 1));
  phong->SetViewerPosition(Coordinate(in), Coordinate(in), Coordinate(in));
  const int lights = in.ConsumeIntegralInRange<int>(0, 3);
  for (int i = 0; i < lights; ++i)
  {
    phong->SetLightType(i, in.ConsumeIntegralInRange<int>(0, 4));
    phong->SetLightSwitch(i, in.ConsumeIntegralInRange<int>(0, 3) != 0);
    phong->SetLightPositional(i, in.ConsumeBool());
    phong->SetLightPosition(i, Coordinate(in), Coordinate(in), Coordinate(in));
    phong->SetLightFocalPoint(i, Coordinate(in), Coordinate(in), Coordinate(in));
    phong->SetLightIntensity(i, Parameter(in, 0, 2));
    phong->SetLightAttenuation(i, Parameter(in, 0, 1), Parameter(in, 0, 1), Parameter(in, 0, 1));
    phong->SetLightConeAngle(i, Parameter(in, 0, 180));
    phong->SetLightExponent(i, Parameter(in, 0, 10));
  }

  for (int run = 0; run < 2; ++run)
  {
    const int ok = phong->GetExecutive()->Update();
    vtkPolyData* out = phong->GetOutput();
    const char* bad = nullptr;
    if (ok && out && (!NoNaN(out->GetPointData(), bad) || !NoNaN(out->GetCellData(), bad)))
    {
      std::fprintf(
        stderr, "FuzzPolyData: the filter succeeded with a NaN in %s (run %d)\n", bad, run);
      if (std::getenv("FUZZ_VERBOSE")) // the scene, for the report
      {
        phong->Print(std::cerr);
        pd->Print(std::cerr);
        for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
        {
          double x[3];
          pd->GetPoint(i, x);
          std::fprintf(
            stderr, "point %lld: %.17g %.17g %.17g\n", static_cast<long long>(i), x[0], x[1], x[2]);
        }
      }
      std::abort();
    }
    phong->SetAmbient(0.25); // relight: no new normals, same topology
  }
  return 0;
}
