# SPDX-License-Identifier: BSD-3-Clause
"""Soak: a time series of distinct datasets through ParaView's "Render View (Software Phong)",
in pvbatch (the server is this process) or as a pvpython client of `mpirun -np N pvserver`
(run_soak_cs.sh), with the server's resident memory watched (soak_common.py).

Every frame a NEW dataset: a Sphere or a Superquadric (by turns, a cycle of --window frames
each; the resolution following the cycle between half and all of --cells triangles, the shape
and position changing with the frame) with an Elevation on it, and a small second Sphere whose
resolution changes too; ParaView delivers a new vtkPolyData to the view for each (the proxies
live for the whole run: see Scene). Per frame the view
changes its camera, its Shading (From Property, Flat, Gouraud, Phong, Adaptive), VTK
Compatible, the light kit (on/off, key light intensity and warmth), its additional lights
(added, moved, recoloured, removed); the displays their representation (Surface, Surface With
Edges, Wireframe, Points), colouring (Elevation, Normals, solid), interpolation and specular.

Memory watched: pvbatch, the process itself; client-server, every pvserver rank (found by the
port in its command line, /proc/<pid>/status read from this client on the same machine) and
the client itself (which, with this view, draws the geometry too: measured, it grows with a
leaking pass while the ranks stay flat). The 5% rule applies to each.

Run (needs X):
  PYTHONPATH=<build>/lib/python3.11/site-packages xvfb-run -a -s "-screen 0 1920x1080x24" \\
    pvbatch Testing/Soak/soak_view.py <PhongShading.so> [--frames N] [--cells N] [--view RenderView]
  Testing/Soak/run_soak_cs.sh mpirun 2 pvserver pvpython <PhongShading.so> [--frames N] ...
The long soak (run.sh soak): --frames 10000.
"""
import argparse
import math
import os
import sys
import time

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import soak_common as soak  # noqa: E402

REPRESENTATIONS = ("Surface", "Surface With Edges", "Wireframe", "Points")


def server_ranks(port):
    """{rank label: pid} of the pvserver processes listening on `port` (not mpirun)."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/comm" % entry) as f:
                comm = f.read().strip()
            with open("/proc/%s/cmdline" % entry, "rb") as f:
                argv = f.read().split(b"\0")
        except OSError:
            continue
        if comm == "pvserver" and ("--server-port=%s" % port).encode() in argv:
            found.append(int(entry))
    return {"pvserver rank %d" % i: pid for i, pid in enumerate(sorted(found))}


class Scene:
    """Long-lived proxies whose data changes every frame (a new vtkPolyData reaches the view
    each time: ParaView delivers a new data object per update); a pipeline made and deleted per
    frame would measure ParaView's own per-proxy growth (~20 KB a proxy pair, measured on the
    Render View alone), not the view's."""

    def __init__(self, view, cells, window):
        self.view, self.cells, self.window = view, cells, window
        self.software = view.GetProperty("Shading") is not None  # not the control's Render View
        self.lights = []
        self.sphere = Sphere()
        self.superquadric = Superquadric(Scale=[1, 1, 1])
        self.shapes = []
        for source in (self.sphere, self.superquadric):
            elevation = Elevation(Input=source, LowPoint=[0, -1, 0], HighPoint=[0, 1, 0])
            self.shapes.append((elevation, Show(elevation, view)))
        self.steady = Sphere(Radius=0.5, Center=[2.2, 0, 0])
        self.steady_display = Show(self.steady, view)
        self.frame_shown = None

    def change_data(self, f):
        """This frame's dataset: the sphere or the superquadric, its size in the cycle."""
        triangles = self.cells * soak.cycle_scale(f, self.window)
        phase = 0.37 * f
        which = (f // self.window) % 2
        if which == 0:
            phi = max(8, int(math.sqrt(triangles / 4.0)))
            s = self.sphere
            s.ThetaResolution = 2 * phi
            s.PhiResolution = phi + 2
            s.Radius = 1.0 + 0.2 * math.sin(phase)
            s.Center = [0.1 * math.cos(phase), 0.1 * math.sin(phase), 0.0]
        else:
            res = max(8, int(math.sqrt(triangles / 2.0)))
            q = self.superquadric
            q.ThetaResolution = res
            q.PhiResolution = res
            q.Toroidal = int(f % 3 == 0)
            q.Thickness = 0.3 + 0.1 * math.sin(phase)
            q.ThetaRoundness = 0.5 + 0.4 * math.sin(phase)
            q.PhiRoundness = 0.5 + 0.4 * math.cos(phase)
        for k, (elevation, display) in enumerate(self.shapes):
            display.Visibility = int(k == which)
        return self.shapes[which]

    def frame(self, f):
        view = self.view
        elevation, display = self.change_data(f)
        self.frame_shown = elevation
        display.SetRepresentationType(REPRESENTATIONS[(f // 2) % len(REPRESENTATIONS)])
        colouring = f % 3
        if colouring == 0:
            ColorBy(display, None)
            display.DiffuseColor = [0.5 + 0.5 * math.sin(0.1 * f), 0.7, 0.6]
        else:
            ColorBy(display, ("POINTS", "Elevation" if colouring == 1 else "Normals"))
            display.RescaleTransferFunctionToDataRange(False, True)
        display.Interpolation = "Flat" if f % 4 == 1 else "Gouraud"
        display.Specular = 0.2 * (f % 4)
        display.SpecularPower = 20 + f % 30
        phi = 16 + (f * 5) % 96
        self.steady.ThetaResolution = 2 * phi
        self.steady.PhiResolution = phi
        self.steady_display.Interpolation = "Flat" if f % 2 else "Gouraud"

        if self.software:
            view.Shading = f % 5 - 1
            view.VTKCompatible = int(f % 7 != 3)
        view.UseLight = int(f % 5 != 2)
        view.KeyLightIntensity = 0.6 + 0.2 * math.sin(0.2 * f)
        view.KeyLightWarmth = 0.5 + 0.1 * math.cos(0.3 * f)
        if f % 6 == 0 and len(self.lights) < 3:
            self.lights.append(AddLight(view=view))
        elif f % 9 == 0 and self.lights:
            RemoveLight(self.lights.pop(0))
        for k, light in enumerate(self.lights):
            a = 0.21 * f + 1.7 * k
            light.Coords = "Scene"
            light.Position = [4 * math.cos(a), 3 * math.sin(0.5 * a), 4 * math.sin(a)]
            light.FocalPoint = [0, 0, 0]
            light.Intensity = 0.3 + 0.2 * math.sin(a)
            light.DiffuseColor = [0.8 + 0.2 * math.sin(a), 0.8 + 0.2 * math.cos(a), 1.0]
        a = math.radians(7.0 * f)
        view.CameraPosition = [7 * math.sin(a), 2 * math.sin(0.05 * f), 7 * math.cos(a)]
        view.CameraFocalPoint = [0.5, 0, 0]
        view.CameraViewUp = [0, 1, 0]
        Render(view)


def main():
    argv = [a for a in sys.argv[1:]]
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("plugin", help="PhongShading.so")
    soak.add_arguments(parser, frames=100, cells=60_000)
    parser.add_argument("--view", default="SoftwarePhongView",
                        help="the view type (RenderView: ParaView's own, the control)")
    parser.add_argument("--connect", metavar="HOST:PORT",
                        help="a pvserver to connect to (client-server; run_soak_cs.sh)")
    parser.add_argument("--size", default="640x480", help="view size (default %(default)s)")
    args = parser.parse_args(argv)

    if args.connect:
        host, port = args.connect.split(":")
        Connect(host, int(port))
        LoadPlugin(args.plugin, remote=True, ns=globals())
        LoadPlugin(args.plugin, remote=False, ns=globals())
        processes = server_ranks(port)
        processes["client"] = "self"
        ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
        if len(processes) != ranks + 1:
            raise RuntimeError("found %d pvserver processes on port %s for %d ranks"
                               % (len(processes) - 1, port, ranks))
        where = "client-server, %d pvserver ranks" % ranks
    else:
        LoadPlugin(args.plugin, remote=False, ns=globals())
        processes = {"pvbatch": "self"}
        where = "pvbatch"
    view = CreateView(args.view)
    view.ViewSize = [int(v) for v in args.size.split("x")]
    view.OrientationAxesVisibility = 1
    view.RemoteRenderThreshold = 0  # render on the server (client-server)
    scene = Scene(view, args.cells, args.window)
    label = "soak_view[%s, %s]" % (args.view, where)
    monitor = soak.Monitor(args.frames, processes, warm_up=args.warm_up, window=args.window,
                           limit=args.limit, abort=args.abort, label=label)
    monitor.print("%d frames, datasets of %d-%d triangles (a cycle of %d frames), warm-up %d "
                  "frames; watching %s" % (args.frames, args.cells // 2, args.cells, monitor.window,
                                           monitor.warm_up, ", ".join(
                                               "%s (pid %s)" % (n, os.getpid() if p == "self" else p)
                                               for n, p in processes.items())))
    for f in range(1, args.frames + 1):
        t0 = time.perf_counter()
        scene.frame(f)
        if f == 1:
            monitor.print("first frame: %d cells shown" % (
                scene.frame_shown.GetDataInformation().GetNumberOfCells()))
        if not monitor.sample(f, time.perf_counter() - t0):
            break
    status = monitor.finish()
    if args.connect:
        Disconnect()
    return status


if __name__ == "__main__":
    status = main()
    sys.stdout.flush()
    # sys.exit() in pvbatch / pvpython with a render window open crashes in ParaView 5.11's
    # teardown (SIGSEGV, also with ParaView's own Render View alone): leave without it, as
    # Testing/ParaView/render_plugin.py does.
    os._exit(status)
