# SPDX-License-Identifier: BSD-3-Clause
"""mpirun -np N pvbatch --mpi mpi_pipelines.py <PhongShading.so> <scratch folder>: Phong Intensity
and Phong Normals on the pipelines users run, which deliver no ghost cells, equal the serial
filters at every corner of every face (1e-12), for the three weightings, with and without crease
splitting; Phong Software Image gives the serial image. Prints the table of issue 15: max
|parallel - serial| of Gouraud intensities before the boundary exchange (each piece alone, what
the plugin gave before) and after.

Pipelines: Sphere() (the source splits itself), Sphere() -> RedistributeDataSet ->
ExtractSurface, a PLY file (written here from a clean super-ellipsoid) read by ParaView's reader
-> RedistributeDataSet -> ExtractSurface, the same -> D3 -> ExtractSurface (D3 delivers ghost
cells: the ghost path, no exchange), and the file straight into the filter (rank 0 has it all,
the others an empty piece, which must still take part). The serial references are the wrapped
VTK filters on the whole mesh, run on rank 0 only (one piece: no exchange)."""
import builtins
import os
import sys
import time

import numpy as np

from paraview.simple import *  # noqa: F403  (shadows max/min/abs with numpy's: use builtins)
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkSphereSource
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricSuperEllipsoid
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter

import phongshading  # noqa: F401  (wraps the client-side objects)
from phongshading import vtkOpenMeshNormals, vtkPhongIntensityFilter, vtkPhongSoftwareImageFilter

started = time.time()
LoadPlugin(sys.argv[1], ns=globals())
ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
SPHERE = dict(ThetaResolution=64, PhiResolution=32)  # the sphere
SHADE = dict(ShadingMode="Gouraud", Specular=0.5, ViewerPosition=[0, -3, 1])
failures = []
checks = []


def check(ok, message):
    checks.append(message)
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def write_mesh(path):
    """A rounded box: smooth faces and rounded edges; 10 degrees cuts some edges only."""
    shape = vtkParametricSuperEllipsoid()
    shape.SetN1(0.4)
    shape.SetN2(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(shape)
    source.SetUResolution(40)
    source.SetVResolution(24)
    clean = vtkCleanPolyData()  # the seam's duplicated points merged: one point per position
    clean.SetInputConnection(source.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    writer = vtkPLYWriter()
    writer.SetInputConnection(triangles.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


_reducer = []


def fetch(proxy):
    """sm.Fetch for polydata, with one reduction filter for all calls (Fetch makes three proxies
    and asks for data information each time: a third of a second). In pvbatch rank 0's
    client-side object is the reduction's own, which holds all pieces appended."""
    if not _reducer:
        _reducer.append(sm.filters.ReductionFilter(Input=proxy, PostGatherHelperName="vtkAppendPolyData"))
    _reducer[0].Input = proxy
    _reducer[0].UpdatePipeline()
    out = vtkPolyData()
    out.ShallowCopy(_reducer[0].GetClientSideObject().GetOutputDataObject(0))
    return out


def corner_table(data, name):
    """Per corner of the non-ghost triangles (in threes): rounded position and the value of
    point array `name`. Rounded: Sphere()'s last piece closes the seam at 360 degrees, with
    y = -1e-17 where the serial sphere has 0."""
    points = np.round(vtk_to_numpy(data.GetPoints().GetData()).astype(float), 9) + 0.0
    offsets = vtk_to_numpy(data.GetPolys().GetOffsetsArray())
    assert (np.diff(offsets) == 3).all(), "triangles only"
    faces = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    ghosts = data.GetCellData().GetArray("vtkGhostType")
    if ghosts is not None:
        first = data.GetNumberOfVerts() + data.GetNumberOfLines()
        faces = faces[vtk_to_numpy(ghosts)[first:first + len(faces)] == 0]
    return points[faces.ravel()], vtk_to_numpy(data.GetPointData().GetArray(name))[faces.ravel()]


def difference(parallel, serial, name):
    """Max |parallel - serial| over every corner of every face, a corner known by its position
    and its face's set of positions; None when the two do not hold the same corners."""
    tables = [corner_table(d, name) for d in (parallel, serial)]
    ids = np.unique(np.vstack([t[0] for t in tables]), axis=0, return_inverse=True)[1].ravel()
    sorted_tables = []
    for (_, values), corner_ids in zip(tables, np.split(ids, [len(tables[0][0])])):
        face_ids = np.sort(corner_ids.reshape(-1, 3), axis=1).repeat(3, axis=0)
        key = np.column_stack([face_ids, corner_ids])
        order = np.lexsort(key.T[::-1])
        sorted_tables.append((key[order], values[order]))
    (k1, v1), (k2, v2) = sorted_tables
    if k1.shape != k2.shape or (k1 != k2).any():
        return None
    return float(np.abs(v1 - v2).max())


def shared_points(data):
    """Positions held by more than one point of the fetched pieces: the piece boundaries."""
    points = np.round(vtk_to_numpy(data.GetPoints().GetData()).astype(float), 9) + 0.0
    return len(points) - len(np.unique(points, axis=0))


def configure(f, settings):
    for key, value in settings.items():
        setter = getattr(f, "Set" + key)
        setter(*value) if isinstance(value, tuple) else setter(value)


def serial(kind, reference_source, **settings):
    f = vtkPhongIntensityFilter() if kind == "intensity" else vtkOpenMeshNormals()
    f.SetInputConnection(reference_source.GetOutputPort())
    configure(f, settings)
    f.Update()
    return f.GetOutput()


def pieces_alone(source_proxy, reference_settings):
    """What the filter gave before the exchange: each piece shaded on its own (the fetched
    pieces keep their own points, so the serial filter on all of them sees each one alone)."""
    f = vtkPhongIntensityFilter()
    f.SetInputData(fetch(source_proxy))
    configure(f, reference_settings)
    f.Update()
    return f.GetOutput()


INTENSITY_REF = dict(ShadingMode=1, Specular=0.5, ViewerPosition=(0, -3, 1))
ALL_CASES = [(w, s) for s in (0, 1) for w in (0, 1, 2)]  # (weighting, splitting)
table = []


def check_pipeline(label, source_proxy, reference_source, feature_angle, path, cases=ALL_CASES,
                   normals_cases=((2, 0), (1, 1))):
    """Gouraud intensities for `cases` and Phong Normals for `normals_cases` against serial;
    `path` is what the boundary needs: "exchange", "ghost cells" or "none" (no shared points)."""
    shade = PhongIntensity(Input=source_proxy, FeatureAngle=feature_angle, **SHADE)
    before = difference(pieces_alone(source_proxy, INTENSITY_REF), serial("intensity", reference_source,
        **INTENSITY_REF), "PhongIntensity")
    worst = []
    for weighting, splitting in cases:
        shade.VertexNormalWeighting = weighting
        shade.Splitting = splitting
        out = fetch(shade)
        ref = serial("intensity", reference_source, VertexNormalWeighting=weighting, Splitting=splitting,
            FeatureAngle=feature_angle, **INTENSITY_REF)
        worst.append(difference(out, ref, "PhongIntensity"))
        if (weighting, splitting) == (0, 0):
            shared = shared_points(out)
            table.append([label, before, worst[-1]])
            shade.Specular = 0.4  # a relight reuses the normals on every rank: no exchange, no hang
            fetch(shade)
            shade.Specular = 0.5
    worst = None if None in worst else builtins.max(worst)
    check(worst is not None and worst <= 1e-12 and (shared > 10) == (path != "none"),
          "%s: Phong Intensity (Gouraud) equals serial for (weighting, splitting) in %s: max %s "
          "(%d points on several ranks)" % (label, list(cases), worst, shared))
    normals = PhongNormalsOpenMesh(Input=source_proxy, FeatureAngle=feature_angle)
    for weighting, splitting in normals_cases:
        normals.VertexNormalWeighting = weighting
        normals.Splitting = splitting
        out = fetch(normals)
        ref = serial("normals", reference_source, VertexNormalWeighting=weighting, Splitting=splitting,
            FeatureAngle=feature_angle)
        d = difference(out, ref, "Normals")
        # Splitting must cut some edges and keep others, or it tests nothing.
        points = reference_source.GetOutput().GetNumberOfPoints()
        cuts = not splitting or points < ref.GetNumberOfPoints() < 3 * points
        check(d is not None and d <= 1e-12 and cuts, "%s: Phong Normals equal serial (weighting %d, "
              "splitting %d: %d -> %d points): max %s" % (label, weighting, splitting, points,
                                                         ref.GetNumberOfPoints(), d))
    shares = normals.GetClientSideObject().GetNumberOfExchangedShares()
    check((shares > 0) == (path == "exchange"), "%s: %s (%d boundary shares all-gathered)" % (label, path, shares))
    table[-1].append("%d shares all-gathered" % shares if shares else path)


def check_image(source_proxy, reference_source):
    """Phong Software Image (per-pixel Phong) under MPI: each rank draws its piece, the images
    are depth-composited on rank 0 (VTK's vtkTreeCompositer): nothing is gathered."""
    camera = dict(Width=96, Height=72, CameraPosition=[0.4, -1.2, 2.6], Specular=0.5)
    image = PhongSoftwareImage(Input=source_proxy, **camera)
    ours = sm.Fetch(image)
    drawn_here = image.GetClientSideObject().GetLastNumberOfTriangles()
    total = source_proxy.GetDataInformation().GetNumberOfCells()
    check(0 < drawn_here < total, "Phong Software Image: rank 0 drew only its piece (%d of %d "
          "triangles)" % (drawn_here, total))
    ref = vtkPhongSoftwareImageFilter()
    ref.SetInputConnection(reference_source.GetOutputPort())
    configure(ref, {k: tuple(v) if isinstance(v, list) else v for k, v in camera.items()})
    ref.Update()
    a, b = (vtk_to_numpy(d.GetPointData().GetArray("PhongColor")) for d in (ours, ref.GetOutput()))
    drawn = int((b.max(axis=1) > 0).sum())
    check(ours.GetDimensions() == ref.GetOutput().GetDimensions() and (a == b).all() and drawn > 1000,
          "Phong Software Image equals the serial image (%d of %d pixels differ; %d drawn)"
          % (int((a != b).any(axis=1).sum()), len(b), drawn))


sphere = Sphere(**SPHERE)
reference_sphere = vtkSphereSource()
reference_sphere.SetThetaResolution(SPHERE["ThetaResolution"])
reference_sphere.SetPhiResolution(SPHERE["PhiResolution"])
# 5 degrees cuts the sphere's latitude edges (5.6 degrees), keeps its diagonals and most
# longitude edges (1922 -> 4994 points).
check_pipeline("Sphere()", sphere, reference_sphere, 5.0, "exchange")
check_pipeline("Sphere() -> RedistributeDataSet -> ExtractSurface",
    ExtractSurface(Input=RedistributeDataSet(Input=sphere)), reference_sphere, 5.0, "exchange")

mesh_file = os.path.join(sys.argv[2], "superellipsoid_np%d.ply" % ranks)  # one per test: ctest -j
write_mesh(mesh_file)
reader = PLYReader(FileNames=[mesh_file])
reference_reader = vtkPLYReader()
reference_reader.SetFileName(mesh_file)
check_pipeline("PLY file -> RedistributeDataSet -> ExtractSurface",
    ExtractSurface(Input=RedistributeDataSet(Input=reader)), reference_reader, 10.0, "exchange",
    cases=((0, 0), (1, 0), (2, 1)), normals_cases=((1, 1),))
check_pipeline("PLY file -> D3 -> ExtractSurface", ExtractSurface(Input=D3(Input=reader)), reference_reader,
    10.0, "ghost cells", cases=((0, 0), (2, 1)), normals_cases=((1, 1),))
check_pipeline("PLY file (rank 0 has it all, the others an empty piece)", reader, reference_reader, 10.0,
    "none", cases=((0, 0), (2, 1)), normals_cases=((1, 1),))
check_image(sphere, reference_sphere)

print("\nmax |parallel - serial| of Gouraud PhongIntensity at shared points, %d ranks "
      "(unweighted, ks 0.5):" % ranks)
print("| pipeline | before (each piece alone) | after | path |")
print("|---|---:|---:|---|")
for label, before, after, path in table:
    print("| %s | %.3g | %.3g | %s |" % (label, before, after, path))
print("\n%d passed, %d failed in %.1f s" % (len(checks) - len(failures), len(failures), time.time() - started))
if failures:
    # An exception makes pvbatch exit non-zero after a clean MPI shutdown.
    raise RuntimeError("; ".join(failures))
