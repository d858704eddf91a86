# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch [--mpi]: ParaView's Render View against the plugin's Render View (Software Phong) on
a ~1M-triangle sphere at 1920x1080 with ParaView's default lights (its light kit), side by side
in one run: the median whole-frame time of each (Render(view), the camera reset to the
sphere and turned by half a degree between frames, so that nothing is cached as an image), the pass's own CPU time and upload, and
the pass's share of the frame. Under --mpi the sphere is split over the ranks (each draws its
piece; IceT composites). Prints a Markdown table.

Run: pvbatch [--mpi] bench_view.py <PhongShading.so> [--triangles N] [--frames N] [--size WxH]
"""
import argparse
import statistics
import sys
import time

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm
import phongshading  # noqa: F401 (the view's class: GetSoftwarePass())

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("--triangles", type=int, default=1000000)
parser.add_argument("--frames", type=int, default=11)
parser.add_argument("--size", default="1920x1080")
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())
width, height = (int(v) for v in args.size.split("x"))
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

# A UV sphere of theta x phi segments has 2 theta (phi - 1) triangles: phi = theta / 2.
theta = int(round((args.triangles) ** 0.5))
sphere = Sphere(ThetaResolution=theta, PhiResolution=max(theta // 2, 3), Radius=1.0)
sphere.UpdatePipeline()
cells = sphere.GetDataInformation().GetNumberOfCells()


def frame_times(view, software=None, fxaa=1, light_kit=1):
    """Median whole-frame time over args.frames renders, and the pass's medians."""
    Show(sphere, view)
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = fxaa
    view.UseLight = light_kit  # ParaView's light kit; off: one headlight (Light Inspector's)
    if not light_kit:
        AddLight(view=view).Coords = "Headlight"  # (AddLight's default is a scene light)
    Render(view)  # first frame: geometry delivered, caches built
    view.ResetCamera()
    Render(view)
    times, cpu, upload = [], [], []
    camera = view.GetActiveCamera()  # as the plain window's below: reset, then turned a little
    for k in range(args.frames):
        camera.Azimuth(0.5 if k % 2 else -0.5)
        t0 = time.perf_counter()
        Render(view)
        times.append(1000.0 * (time.perf_counter() - t0))
        if software is not None:
            cpu.append(software.GetLastCPUTime())
            upload.append(software.GetLastUploadTime())
    median = statistics.median
    return median(times), (median(cpu) if cpu else None), (median(upload) if upload else None)


def plain_window(light_kit):
    """The same sphere in a plain VTK window with the pass: its CPU time (median)."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer
    from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer  # noqa: F401 (factories)
    from vtkmodules.vtkRenderingCore import vtkLightKit
    source = vtkSphereSource()
    source.SetThetaResolution(theta)
    source.SetPhiResolution(max(theta // 2, 3))
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    if light_kit:
        kit = vtkLightKit()
        kit.AddLightsToRenderer(renderer)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    software = phongshading.vtkSoftwarePhongPass()
    renderer.SetPass(software)
    renderer.ResetCamera()
    window.Render()
    cpu, frames = [], []
    for k in range(args.frames):
        renderer.GetActiveCamera().Azimuth(0.5 if k % 2 else -0.5)
        t0 = time.perf_counter()
        window.Render()
        frames.append(1000.0 * (time.perf_counter() - t0))
        cpu.append(software.GetLastCPUTime())
    lights = renderer.GetLights().GetNumberOfItems()
    return statistics.median(frames), statistics.median(cpu), lights


results = {}
for fxaa in (1, 0):
    render_view = CreateView("RenderView")
    results[("rv", fxaa)] = frame_times(render_view, fxaa=fxaa)
    Delete(render_view)
    view = CreateView("SoftwarePhongView")
    software = view.GetClientSideObject().GetSoftwarePass()
    results[("sv", fxaa)] = frame_times(view, software, fxaa=fxaa)
    lights = view.GetClientSideObject().GetRenderer().GetLights().GetNumberOfItems()
    Delete(view)
view = CreateView("SoftwarePhongView")
software = view.GetClientSideObject().GetSoftwarePass()
results["sv headlight"] = frame_times(view, software, fxaa=0, light_kit=0)
Delete(view)

print("\n## Render View vs Render View (Software Phong), %d rank(s)\n" % ranks)
print("%d triangles (sphere %d x %d), %dx%d, ParaView's default lights (light kit: %d lights), "
      "median of %d frames, ms. FXAA (Render View's default) costs both views the same on "
      "llvmpipe.\n" % (cells, theta, max(theta // 2, 3), width, height, lights, args.frames))
print("| ranks | FXAA | Render View frame | Software Phong frame | speed-up | pass CPU (rank 0) | "
      "upload | pass share of frame |")
print("|---:|---|---:|---:|---:|---:|---:|---:|")
for fxaa in (1, 0):
    rv, sv = results[("rv", fxaa)], results[("sv", fxaa)]
    print("| %d | %s | %.1f | %.1f | %.2fx | %.1f | %.1f | %.0f%% |"
          % (ranks, "on" if fxaa else "off", rv[0], sv[0], rv[0] / sv[0], sv[1], sv[2],
             100.0 * (sv[1] + sv[2]) / sv[0]))
if ranks == 1:
    kit = plain_window(True)
    head = plain_window(False)
    sv, svh = results[("sv", 0)], results["sv headlight"]
    print("\nThe pass's CPU time in the view and in a plain VTK window with the same lights "
          "(median, ms):\n")
    print("| lights | view | plain window | view / window |")
    print("|---|---:|---:|---:|")
    print("| light kit (view %d, window %d lights) | %.1f | %.1f | %.2f |"
          % (lights, kit[2], sv[1], kit[1], sv[1] / kit[1]))
    print("| headlight | %.1f | %.1f | %.2f |" % (svh[1], head[1], svh[1] / head[1]))
sys.stdout.flush()
