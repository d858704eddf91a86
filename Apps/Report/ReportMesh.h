// SPDX-License-Identifier: BSD-3-Clause
// Mesh files for the report: read one, and the decimation levels that stand in for
// tessellation levels when there is no analytic surface.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace phong
{
namespace report
{

/// Reads .vtp .vtk .ply .stl .obj into triangles; nullptr with a message for anything else.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error);

/// The mesh decimated to about `percent` % of its triangles (vtkQuadricDecimation; 100 keeps
/// it), with angle-weighted point normals from vtkOpenMeshNormals (as the filters compute them).
vtkSmartPointer<vtkPolyData> DecimatedLevel(vtkPolyData* triangles, int percent);

} // namespace report
} // namespace phong
