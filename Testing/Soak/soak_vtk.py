# SPDX-License-Identifier: BSD-3-Clause
"""Soak: a time series of distinct datasets through the software pass, Phong Software Image and
the intensity filter, in one process, with resident memory watched (soak_common.py).

Every frame builds a NEW vtkPolyData (a sphere, a torus or a twisted torus whose resolution
follows a cycle of --window frames between half and all of --cells triangles, whose shape and
position change with the frame, with two point scalar arrays, "height" and "wave") and drops
the previous one; it is then
  (a) drawn in a 640x480 offscreen vtkRenderWindow whose renderer has vtkSoftwarePhongPass
      (--renderer vtk: VTK's own OpenGL renderer instead, the control), with the camera's
      azimuth, a light's intensity, colour and position, a light added or removed now and
      then, scalar colouring on/off and its array, the property's interpolation, the pass's
      ShadingOverride (from property, flat, Gouraud, Phong, adaptive) and VTKCompatible changed;
  (b) rendered by vtkPhongSoftwareImageFilter (320x240) with its ShadingMode (0-3), camera and
      lights changed;
  (c) lit by vtkPhongIntensityFilter, flat and Gouraud in turn, then relit (a lighting change
      only: the normals must be reused) with a light changed, added or removed.
The process's VmRSS is sampled after every frame and printed every 10%; exit status 1 when it
grew more than --limit percent (5) after the warm-up.

Run (needs X):
  PYTHONPATH=<build>/lib/python3.11/site-packages xvfb-run -a -s "-screen 0 1920x1080x24" \\
    /usr/bin/python3 Testing/Soak/soak_vtk.py [--frames N] [--cells N] [--stages pass,image,intensity]
The long soak (run.sh soak): --frames 10000.
"""
import argparse
import math
import os
import sys
import time

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (object factories)
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer)

from phongshading import (vtkPhongIntensityFilter, vtkPhongOffscreenWindows,
                          vtkPhongSoftwareImageFilter, vtkSoftwarePhongPass)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import soak_common as soak  # noqa: E402

STAGES = ("pass", "image", "intensity")


def torus(triangles, frame, twisted):
    """A closed torus of ~`triangles` triangles, deformed by the frame (numpy, periodic grid)."""
    nu = max(8, int(round(math.sqrt(2.0 * triangles))))
    nv = max(4, int(triangles / (2 * nu)))
    u = np.linspace(0, 2 * np.pi, nu, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False)[None, :]
    phase = 0.37 * frame
    r = 0.35 + (0.12 * np.sin(3 * u + phase) if twisted else 0.05 * np.cos(phase))
    ring = 1.0 + r * np.cos(v)
    z = r * np.sin(v) + (0.3 * np.sin(2 * u + phase) if twisted else 0.0)
    xyz = np.stack(np.broadcast_arrays(ring * np.cos(u), ring * np.sin(u), z), -1)
    i = np.arange(nu)[:, None]
    j = np.arange(nv)[None, :]
    a, b = i * nv + j, (i + 1) % nu * nv + j
    c, d = (i + 1) % nu * nv + (j + 1) % nv, i * nv + (j + 1) % nv
    tris = np.stack(np.broadcast_arrays(a, b, c, a, c, d), -1).reshape(-1)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz.reshape(-1, 3).astype(np.float32), deep=True))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, tris.size + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(tris.astype(np.int64), deep=True))
    poly = vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(cells)
    return poly


def dataset(frame, cells, window):
    """A new polydata of about cells * cycle_scale(frame) triangles, its shape set by `frame`:
    a sphere (vtkSphereSource, with its normals), a torus or a twisted torus (numpy, no
    normals: the pass and the filters compute them), each closed and manifold."""
    triangles = cells * soak.cycle_scale(frame, window)
    kind = (frame // window) % 3
    phase = 0.37 * frame
    if kind == 0:
        source = vtkSphereSource()
        phi = max(8, int(math.sqrt(triangles / 4.0)))
        source.SetThetaResolution(2 * phi)
        source.SetPhiResolution(phi + 2)
        source.SetRadius(1.0 + 0.2 * math.sin(phase))
        source.SetCenter(0.1 * math.cos(phase), 0.1 * math.sin(phase), 0.0)
        source.Update()
        poly = vtkPolyData()
        poly.DeepCopy(source.GetOutput())  # the source (and its output) die here
    else:
        poly = torus(triangles, frame, twisted=kind == 2)
    xyz = vtk_to_numpy(poly.GetPoints().GetData())
    height = numpy_to_vtk(np.ascontiguousarray(xyz[:, 2], dtype=np.float32), deep=True)
    height.SetName("height")
    wave = numpy_to_vtk(np.ascontiguousarray(np.sin(4 * xyz[:, 0] + phase) *
                                             np.cos(3 * xyz[:, 1]), dtype=np.float64), deep=True)
    wave.SetName("wave")
    poly.GetPointData().AddArray(height)
    poly.GetPointData().AddArray(wave)
    return poly


def light_at(frame, k):
    """A scene light placed and coloured by the frame (k: which of the lights)."""
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    set_light(light, frame, k)
    return light


def set_light(light, frame, k):
    a = 0.21 * frame + 1.7 * k
    light.SetPosition(4 * math.cos(a), 3 * math.sin(0.5 * a), 4 * math.sin(a))
    light.SetFocalPoint(0, 0, 0)
    light.SetIntensity(0.4 + 0.5 * (0.5 + 0.5 * math.sin(a)))
    light.SetColor(0.7 + 0.3 * math.sin(a), 0.7 + 0.3 * math.cos(a), 0.8)
    light.SetPositional(frame % 5 == 0 and k == 0)
    if light.GetPositional():
        light.SetConeAngle(60)


class PassStage:
    """(a): one window and renderer for the whole run; the dataset changes every frame."""

    def __init__(self, renderer_kind):
        self.renderer = vtkRenderer()
        self.software = None
        if renderer_kind == "pass":
            self.software = vtkSoftwarePhongPass()
            self.renderer.SetPass(self.software)
        self.renderer.AutomaticLightCreationOff()
        self.renderer.SetBackground(0.1, 0.15, 0.2)
        self.window = vtkRenderWindow()
        if not vtkPhongOffscreenWindows.UseSharedDisplay(self.window):
            raise RuntimeError("no X display (run under xvfb-run -a)")
        self.window.SetMultiSamples(0)
        self.window.SetSize(640, 480)
        self.window.AddRenderer(self.renderer)
        self.mapper = vtkPolyDataMapper()
        self.actor = vtkActor()
        self.actor.SetMapper(self.mapper)
        self.actor.GetProperty().SetSpecular(0.4)
        self.actor.GetProperty().SetSpecularPower(30)
        self.renderer.AddActor(self.actor)
        self.head = vtkLight()
        self.head.SetLightTypeToHeadlight()
        self.head.SetIntensity(0.5)
        self.renderer.AddLight(self.head)
        self.lights = [light_at(0, 0)]
        self.renderer.AddLight(self.lights[0])
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(0, 0, 6)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetViewUp(0, 1, 0)

    def frame(self, f, poly):
        self.mapper.SetInputData(poly)
        coloured = f % 3 != 0
        self.mapper.SetScalarVisibility(coloured)
        if coloured:
            self.mapper.SetScalarModeToUsePointFieldData()
            self.mapper.SelectColorArray("height" if f % 2 else "wave")
            self.mapper.SetScalarRange(poly.GetPointData().GetArray(
                "height" if f % 2 else "wave").GetRange())
        prop = self.actor.GetProperty()
        (prop.SetInterpolationToFlat, prop.SetInterpolationToGouraud,
         prop.SetInterpolationToPhong)[f % 3]()
        prop.SetColor(0.5 + 0.5 * math.sin(0.1 * f), 0.7, 0.5 + 0.5 * math.cos(0.1 * f))
        if self.software is not None:
            self.software.SetShadingOverride(f % 5 - 1)  # FROM_PROPERTY, FLAT .. ADAPTIVE
            self.software.SetVTKCompatible(f % 7 != 3)
        camera = self.renderer.GetActiveCamera()
        camera.Azimuth(7.0)
        camera.Elevation(3.0 * math.sin(0.05 * f))
        camera.OrthogonalizeViewUp()
        for k, light in enumerate(self.lights):
            set_light(light, f, k)
        self.head.SetSwitch(f % 11 != 5)
        if f % 6 == 0 and len(self.lights) < 4:
            self.lights.append(light_at(f, len(self.lights)))
            self.renderer.AddLight(self.lights[-1])
        elif f % 9 == 0 and len(self.lights) > 1:
            self.renderer.RemoveLight(self.lights.pop(0))
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        if self.software is not None and self.software.GetLastNumberOfTriangles() <= 0:
            raise RuntimeError("frame %d: the pass drew no triangles" % f)


class ImageStage:
    """(b): one vtkPhongSoftwareImageFilter; its input, camera, mode and lights change."""

    def __init__(self):
        self.filter = vtkPhongSoftwareImageFilter()
        self.filter.SetWidth(320)
        self.filter.SetHeight(240)
        self.filter.SetSpecular(0.4)

    def frame(self, f, poly):
        fi = self.filter
        fi.SetInputData(poly)
        fi.SetShadingMode(f % 4)
        fi.SetVTKCompatible(f % 5 == 2)
        a = 0.13 * f
        fi.SetCameraPosition(6 * math.sin(a), 1.5 * math.sin(0.3 * a), 6 * math.cos(a))
        fi.SetLightType(0, 3)
        fi.SetLightPosition(0, 4 * math.cos(2 * a), 3, 4 * math.sin(2 * a))
        fi.SetLightColor(0, 1.0, 0.8 + 0.2 * math.sin(a), 0.9)
        fi.SetLightIntensity(0, 0.6 + 0.3 * math.cos(a))
        fi.SetLightType(1, 1)
        fi.SetLightSwitch(1, f % 4 < 2)  # a headlight on, then off
        fi.SetLightIntensity(1, 0.5)
        fi.Update()
        image = fi.GetOutput()
        if image.GetDimensions()[:2] != (320, 240) or fi.GetLastNumberOfTriangles() <= 0:
            raise RuntimeError("frame %d: Phong Software Image drew nothing" % f)


class IntensityStage:
    """(c): one vtkPhongIntensityFilter, flat and Gouraud in turn, each then relit only."""

    def __init__(self):
        self.filter = vtkPhongIntensityFilter()
        self.filter.SetSpecular(0.3)
        self.lights = [light_at(0, 0)]
        self.filter.AddLight(self.lights[0])

    def frame(self, f, poly):
        fi = self.filter
        fi.SetInputData(poly)
        fi.SetShadingMode(fi.GOURAUD if f % 2 else fi.FLAT)
        fi.SetViewerPosition(6 * math.sin(0.1 * f), 0, 6 * math.cos(0.1 * f))
        fi.Update()
        computed = fi.GetNumberOfNormalComputations()
        # The relight-only step: light changes, a light added or removed now and then.
        for k, light in enumerate(self.lights):
            set_light(light, f + 3, k)
        if f % 5 == 0 and len(self.lights) < 3:
            self.lights.append(light_at(f, len(self.lights)))
            fi.AddLight(self.lights[-1])
        elif f % 7 == 0 and len(self.lights) > 1:
            fi.RemoveLight(self.lights.pop())
        fi.Update()
        if fi.GetNumberOfNormalComputations() != computed or not fi.GetLastNormalsReused():
            raise RuntimeError("frame %d: the relight step recomputed the normals" % f)
        out = fi.GetOutput()
        data = out.GetPointData() if f % 2 else out.GetCellData()
        if data.GetArray("PhongColor") is None:
            raise RuntimeError("frame %d: no PhongColor" % f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    soak.add_arguments(parser, frames=200, cells=100_000)
    parser.add_argument("--stages", default=",".join(STAGES),
                        help="which of pass,image,intensity run (default: all)")
    parser.add_argument("--renderer", choices=("pass", "vtk"), default="pass",
                        help="stage (a) through the software pass or VTK's own renderer (control)")
    args = parser.parse_args()
    stages = [s for s in args.stages.split(",") if s]
    if not stages or any(s not in STAGES for s in stages):
        parser.error("--stages: a comma-separated subset of %s" % ",".join(STAGES))
    run = []
    if "pass" in stages:
        run.append(PassStage(args.renderer))
    if "image" in stages:
        run.append(ImageStage())
    if "intensity" in stages:
        run.append(IntensityStage())
    label = "soak_vtk[%s%s]" % ("+".join(stages), "" if args.renderer == "pass" else ", VTK's renderer")
    monitor = soak.Monitor(args.frames, {"process": "self"}, warm_up=args.warm_up,
                           window=args.window, limit=args.limit, abort=args.abort, label=label)
    monitor.print("%d frames, datasets of %d-%d triangles (a cycle of %d frames), warm-up %d "
                  "frames, pid %d" % (args.frames, args.cells // 2, args.cells, monitor.window,
                                      monitor.warm_up, os.getpid()))
    for f in range(1, args.frames + 1):
        t0 = time.perf_counter()
        poly = dataset(f, args.cells, monitor.window)
        if f == 1:
            monitor.print("first dataset: %d points, %d triangles"
                          % (poly.GetNumberOfPoints(), poly.GetNumberOfCells()))
        for stage in run:
            stage.frame(f, poly)
        del poly  # the stages still hold it until the next frame's SetInputData
        if args.trim:
            soak.trim()
        if not monitor.sample(f, time.perf_counter() - t0):
            break
    return monitor.finish()


if __name__ == "__main__":
    sys.exit(main())
