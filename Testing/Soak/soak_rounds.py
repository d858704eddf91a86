# SPDX-License-Identifier: BSD-3-Clause
"""Issue 24's loop, as a new user would try it: three rounds of 20 new ~180K-triangle polydata
drawn through vtkSoftwarePhongPass (one window, one pass for the whole run), each round's
datasets freed before the next; the process's RSS after each round.

Each round makes 20 distinct polydata (spheres of ~180K triangles, moved and resized, with a
point scalar array), draws each of them alone in a frame, then draws the 20 together, and drops
them all (the actors and mappers too); RSS is read once they are gone. With no cache outliving
its dataset, rounds 2 and 3 end where round 1 did. --renderer vtk runs the same loop through
VTK's own OpenGL renderer (the control).

Run (needs X):
  PYTHONPATH=<build>/lib/python3.11/site-packages xvfb-run -a -s "-screen 0 1920x1080x24" \\
    /usr/bin/python3 Testing/Soak/soak_rounds.py [--renderer pass|vtk] [--rounds 3] [--datasets 20]
Exit status 1 when the last round ends more than --limit percent (5) above the first.
"""
import argparse
import math
import os
import sys

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (object factories)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer

from phongshading import vtkPhongOffscreenWindows, vtkSoftwarePhongPass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import soak_common as soak  # noqa: E402


def sphere(i, triangles):
    source = vtkSphereSource()
    phi = int(math.sqrt(triangles / 4.0))
    source.SetThetaResolution(2 * phi)
    source.SetPhiResolution(phi + 2)
    source.SetCenter(1.5 * (i % 5) - 3, 1.5 * (i // 5) - 2.25, 0)
    source.SetRadius(0.5 + 0.02 * i)
    source.Update()
    poly = vtkPolyData()
    poly.DeepCopy(source.GetOutput())
    z = vtk_to_numpy(poly.GetPoints().GetData())[:, 2]
    height = numpy_to_vtk(np.ascontiguousarray(z, dtype=np.float32), deep=True)
    height.SetName("height")
    poly.GetPointData().SetScalars(height)
    return poly


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--renderer", choices=("pass", "vtk"), default="pass")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--datasets", type=int, default=20)
    parser.add_argument("--triangles", type=int, default=180_000)
    parser.add_argument("--limit", type=float, default=5.0)
    args = parser.parse_args()

    renderer = vtkRenderer()
    if args.renderer == "pass":
        software = vtkSoftwarePhongPass()
        renderer.SetPass(software)
    window = vtkRenderWindow()
    if not vtkPhongOffscreenWindows.UseSharedDisplay(window):
        raise RuntimeError("no X display (run under xvfb-run -a)")
    window.SetMultiSamples(0)
    window.SetSize(800, 600)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, 14)
    camera.SetFocalPoint(0, 0, 0)

    label = "soak_rounds[%s]" % ("vtkSoftwarePhongPass" if args.renderer == "pass"
                                 else "VTK's renderer")
    after = []
    for r in range(1, args.rounds + 1):
        datasets = [sphere(i + 100 * r, args.triangles) for i in range(args.datasets)]
        actors = []
        for poly in datasets:
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(poly)
            actor = vtkActor()
            actor.SetMapper(mapper)
            actor.GetProperty().SetInterpolationToPhong()
            actors.append(actor)
        for actor in actors:  # each alone
            renderer.AddActor(actor)
            renderer.ResetCameraClippingRange()
            window.Render()
            renderer.RemoveActor(actor)
        for actor in actors:  # all together
            renderer.AddActor(actor)
        renderer.ResetCameraClippingRange()
        window.Render()
        peak_in_round = soak.proc_status()[0]
        renderer.RemoveAllViewProps()
        window.Render()  # a frame without them (a cache pruned at the next frame is pruned)
        triangles = sum(p.GetNumberOfCells() for p in datasets)
        del datasets, actors, mapper, actor, poly
        rss, hwm = soak.proc_status()
        after.append(rss)
        print("%s: round %d: %d datasets (%d triangles) drawn and freed; RSS %.0f MiB (%.0f "
              "while they were alive), peak %.0f MiB"
              % (label, r, args.datasets, triangles, rss / soak.MiB, peak_in_round / soak.MiB,
                 hwm / soak.MiB), flush=True)
    growth = 100.0 * (after[-1] - after[0]) / after[0]
    print("%s: RSS after each round: %s MiB; last over first %+.1f%% (limit %.0f%%)"
          % (label, " -> ".join("%.0f" % (a / soak.MiB) for a in after), growth, args.limit))
    ok = growth <= args.limit
    print("%s: %s" % (label, "PASSED" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
