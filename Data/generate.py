# SPDX-License-Identifier: BSD-3-Clause
"""Writes the small meshes in Data/ (run with /usr/bin/python3; the outputs are committed).

- nonmanifold_fin.vtp: three triangles on one edge (a complex edge for OpenMesh).
- cube_quads.obj: unit cube, 8 shared points, 6 outward quads (crease splitting -> 24 points).
- plane_strips.vtp: a 4x3 plane as triangle strips, with a cell array per strip.
"""
import os

from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkStripper, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))


def write_vtp(data, name):
    w = vtkXMLPolyDataWriter()
    w.SetDataModeToAscii()
    w.SetFileName(os.path.join(HERE, name))
    w.SetInputData(data)
    w.Write()


def fin():
    pts = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)]:
        pts.InsertNextPoint(p)
    polys = vtkCellArray()
    for tri in [(0, 1, 2), (1, 0, 3), (0, 1, 4)]:
        polys.InsertNextCell(3, tri)
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    write_vtp(pd, "nonmanifold_fin.vtp")


def cube():
    lines = ["# unit cube, 6 outward quads sharing 8 points"]
    for k in range(8):
        lines.append("v %d %d %d" % (k & 1, (k >> 1) & 1, (k >> 2) & 1))
    for q in [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]:
        lines.append("f " + " ".join(str(i + 1) for i in q))
    with open(os.path.join(HERE, "cube_quads.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")


def strips():
    plane = vtkPlaneSource()
    plane.SetResolution(4, 3)
    tri = vtkTriangleFilter()
    tri.SetInputConnection(plane.GetOutputPort())
    stripper = vtkStripper()
    stripper.SetInputConnection(tri.GetOutputPort())
    stripper.Update()
    pd = vtkPolyData()
    pd.DeepCopy(stripper.GetOutput())
    pd.GetPointData().Initialize()
    tag = vtkIntArray()
    tag.SetName("strip")
    for c in range(pd.GetNumberOfCells()):
        tag.InsertNextValue(c)
    pd.GetCellData().AddArray(tag)
    write_vtp(pd, "plane_strips.vtp")


if __name__ == "__main__":
    fin()
    cube()
    strips()
