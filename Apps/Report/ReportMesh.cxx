// SPDX-License-Identifier: BSD-3-Clause
#include "ReportMesh.h"

#include "vtkOpenMeshNormals.h"

#include "vtkAlgorithm.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkQuadricDecimation.h"
#include "vtkSTLReader.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace phong
{
namespace report
{
namespace
{
template <typename Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vtp")
    reader = MakeReader<vtkXMLPolyDataReader>(path);
  else if (ext == ".vtk")
    reader = MakeReader<vtkPolyDataReader>(path);
  else if (ext == ".ply")
    reader = MakeReader<vtkPLYReader>(path);
  else if (ext == ".stl")
    reader = MakeReader<vtkSTLReader>(path);
  else if (ext == ".obj")
    reader = MakeReader<vtkOBJReader>(path);
  else
  {
    error = "unsupported mesh type '" + ext + "' (use .vtp .vtk .ply .stl .obj)";
    return nullptr;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = "no such file: " + path;
    return nullptr;
  }
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkSmartPointer<vtkPolyData> out = triangles->GetOutput();
  if (!out || out->GetNumberOfPolys() == 0)
  {
    error = "could not read any polygons from " + path;
    return nullptr;
  }
  return out;
}

vtkSmartPointer<vtkPolyData> DecimatedLevel(vtkPolyData* triangles, int percent)
{
  vtkNew<vtkOpenMeshNormals> normals;
  normals->SetVertexNormalWeightingToAngle();
  normals->SplittingOff();
  vtkNew<vtkQuadricDecimation> decimate;
  if (percent >= 100)
  {
    normals->SetInputData(triangles);
  }
  else
  {
    decimate->SetInputData(triangles);
    decimate->SetTargetReduction(std::clamp(1.0 - percent / 100.0, 0.0, 0.999));
    decimate->VolumePreservationOn();
    normals->SetInputConnection(decimate->GetOutputPort());
  }
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
  return out;
}

} // namespace report
} // namespace phong
