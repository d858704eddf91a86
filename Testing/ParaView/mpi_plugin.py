# SPDX-License-Identifier: BSD-3-Clause
"""mpirun -np 2|3 pvbatch --mpi mpi_plugin.py <PhongShading.so>: the ghost-cell path. Phong
Intensity on data split over the ranks equals the serial result. The source gives each rank a
wedge of a sphere and, when a filter asks for ghost levels, a ring of ghost cells around it (as a
ghost-aware reader would): Gouraud values at piece boundaries must then equal the serial ones
(1e-12) with no boundary exchange; flat values are piece-invariant; Phong Normals' point normals
equal the serial ones. The serial references are the wrapped VTK filters on the whole sphere.

(Most of ParaView 5.11's pipelines deliver no ghost cells to polydata filters: mpi_pipelines.py
tests those, where the filters exchange their boundary normals instead.)"""
import builtins
import sys

from paraview.simple import *  # noqa: F403  (shadows max/min/abs with numpy's: use builtins)
from paraview import servermanager as sm
from vtkmodules.vtkFiltersSources import vtkSphereSource

import phongshading  # noqa: F401  (wraps the client-side objects)
from phongshading import vtkOpenMeshNormals, vtkPhongIntensityFilter

LoadPlugin(sys.argv[1], ns=globals())
RESOLUTION = (40, 20)

wedges = ProgrammableSource(OutputDataSetType="vtkPolyData")
wedges.ScriptRequestInformation = """
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
"""
wedges.Script = """
import builtins  # ParaView's script namespace shadows any/min with numpy's
import math
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataSetAttributes, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersSources import vtkSphereSource
info = self.GetOutputInformation(0)
piece = info.Get(SDDP.UPDATE_PIECE_NUMBER())
pieces = info.Get(SDDP.UPDATE_NUMBER_OF_PIECES())
ghost_levels = info.Get(SDDP.UPDATE_NUMBER_OF_GHOST_LEVELS())
s = vtkSphereSource(); s.SetRadius(1); s.SetThetaResolution(%d); s.SetPhiResolution(%d); s.Update()
full = s.GetOutput()
def wedge(c):
    b = full.GetCell(c).GetBounds()
    a = math.atan2(b[2] + b[3], b[0] + b[1]) %% (2 * math.pi)
    return builtins.min(int(a / (2 * math.pi) * pieces), pieces - 1)
owned = [wedge(c) == piece for c in range(full.GetNumberOfCells())]
owned_points = set()
for c in range(full.GetNumberOfCells()):
    if owned[c]:
        ids = full.GetCell(c).GetPointIds()
        owned_points.update(ids.GetId(k) for k in range(ids.GetNumberOfIds()))
polys = vtkCellArray()
ghosts = vtkUnsignedCharArray(); ghosts.SetName(vtkDataSetAttributes.GhostArrayName())
for c in range(full.GetNumberOfCells()):
    ids = full.GetCell(c).GetPointIds()
    touches = builtins.any(ids.GetId(k) in owned_points for k in range(ids.GetNumberOfIds()))
    if owned[c] or (ghost_levels > 0 and touches):
        polys.InsertNextCell(ids)
        ghosts.InsertNextValue(0 if owned[c] else vtkDataSetAttributes.DUPLICATECELL)
out = self.GetOutput()
out.SetPoints(full.GetPoints()); out.SetPolys(polys); out.GetCellData().AddArray(ghosts)
""" % RESOLUTION

failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def owned_cells(data):
    """Cells that are not ghosts (ParaView may ask for a ghost level of its own)."""
    ghosts = data.GetCellData().GetArray("vtkGhostType")
    return [c for c in range(data.GetNumberOfCells()) if ghosts is None or ghosts.GetValue(c) == 0]


def by_position(data, association, name="PhongIntensity"):
    """Values of array `name` keyed by point position (points) or cell centre (cells), over the
    points and cells of non-ghost cells."""
    values = {}
    if association == "points":
        arr = data.GetPointData().GetArray(name)
        used = set()
        for c in owned_cells(data):
            ids = data.GetCell(c).GetPointIds()
            used.update(ids.GetId(k) for k in range(ids.GetNumberOfIds()))
        for i in used:
            values.setdefault(tuple(round(x, 9) for x in data.GetPoint(i)), []).append(arr.GetTuple3(i))
    else:
        arr = data.GetCellData().GetArray(name)
        for c in owned_cells(data):
            ids = data.GetCell(c).GetPointIds()
            n = ids.GetNumberOfIds()
            centre = [builtins.sum(data.GetPoint(ids.GetId(j))[k] for j in range(n)) / n for k in range(3)]
            values.setdefault(tuple(round(x, 9) for x in centre), []).append(arr.GetTuple3(c))
    return values


for mode, association in (("Gouraud", "points"), ("Flat", "cells")):
    shade = PhongIntensity(Input=wedges, ShadingMode=mode, Specular=0.5, ViewerPosition=[0, -3, 1])
    parallel = sm.Fetch(shade)
    serial_sphere = vtkSphereSource()
    serial_sphere.SetRadius(1)
    serial_sphere.SetThetaResolution(RESOLUTION[0])
    serial_sphere.SetPhiResolution(RESOLUTION[1])
    reference = vtkPhongIntensityFilter()
    reference.SetInputConnection(serial_sphere.GetOutputPort())
    reference.SetShadingMode(0 if mode == "Flat" else 1)
    reference.SetSpecular(0.5)
    reference.SetViewerPosition(0, -3, 1)
    reference.Update()
    truth = by_position(reference.GetOutput(), association)
    ours = by_position(parallel, association)
    worst = builtins.max(builtins.max(builtins.abs(a - b) for a, b in zip(v, truth[k][0])) for k, vs in ours.items() for v in vs)
    shared = builtins.sum(1 for vs in ours.values() if len(vs) > 1)
    owned = len(owned_cells(parallel))
    check(owned == reference.GetOutput().GetNumberOfCells(),
          "%s: %d non-ghost cells over the ranks, as serial (%d ghost cells kept for ParaView)" % (
              mode, owned, parallel.GetNumberOfCells() - owned))
    check(worst <= 1e-12, "%s: parallel equals serial (max difference %g; %d boundary %s on both ranks)" % (
        mode, worst, shared, association))
    if mode == "Gouraud":
        check(shared > 10, "the data really were split (%d points on both ranks)" % shared)

# Phong Normals: point normals at piece boundaries equal the serial ones too.
normals = PhongNormalsOpenMesh(Input=wedges, Splitting=0, VertexNormalWeighting="Angle")
parallel = sm.Fetch(normals)
serial_sphere = vtkSphereSource()
serial_sphere.SetRadius(1)
serial_sphere.SetThetaResolution(RESOLUTION[0])
serial_sphere.SetPhiResolution(RESOLUTION[1])
reference = vtkOpenMeshNormals()
reference.SetInputConnection(serial_sphere.GetOutputPort())
reference.SetSplitting(False)
reference.SetVertexNormalWeightingToAngle()
reference.Update()


truth = by_position(reference.GetOutput(), "points", "Normals")
ours = by_position(parallel, "points", "Normals")
worst = builtins.max(builtins.max(builtins.abs(a - b) for a, b in zip(v, truth[k][0])) for k, vs in ours.items() for v in vs)
check(worst <= 1e-12, "Phong Normals: parallel equals serial (max difference %g)" % worst)
shares = normals.GetClientSideObject().GetNumberOfExchangedShares()
check(shares == 0, "ghost cells arrived: no boundary exchange (%d shares)" % shares)

print("%d passed, %d failed" % (7 - len(failures), len(failures)))
if failures:
    # An exception makes pvbatch exit non-zero after a clean MPI shutdown (sys.exit or
    # os._exit on rank 0 would leave the other rank waiting).
    raise RuntimeError("; ".join(failures))
