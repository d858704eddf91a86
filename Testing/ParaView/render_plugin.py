# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch: render Phong Intensity with the default display (Show() picks the plugin's "Phong
Colors" representation: PhongColor unlit, no lookup table) and check the image against a
baseline, and that every covered pixel shows one of the cells' PhongColor values.

Run: pvbatch render_plugin.py <PhongShading.so> <baseline.png> <output.png>   (needs X)
"""
import os
import sys

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm
from vtkmodules.vtkIOImage import vtkPNGReader

from phongshading import vtkPhongImageDifference

plugin, baseline, output = sys.argv[1:4]
failures = []
LoadPlugin(plugin, ns=globals())
sphere = Sphere(ThetaResolution=24, PhiResolution=12)
shade = PhongIntensity(Input=sphere, ShadingMode="Flat", Specular=0.5, SpecularPower=16,
                       ViewerPosition=[0, 0, 3])
shade.LightType = [3, 3, 3, 3]
shade.LightPosition = [1, 1, 2, 0, 0, 1, 0, 0, 1, 0, 0, 1]
view = CreateRenderView()
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
view.UseToneMapping = 0
view.UseColorPaletteForBackground = 0
view.Background = [0, 0, 0]
display = Show(shade, view)  # the default display: the plugin's "Phong Colors" representation
representation = display.GetProperty("Representation").GetElement(0)
print("representation:", representation)
if representation != "Phong Colors":
    failures.append("Show() gave the %r representation, not Phong Colors" % representation)
view.CameraPosition = [0, 0, 3]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(output, view, ImageResolution=[400, 300])

reader = vtkPNGReader()
reader.SetFileName(output)
reader.Update()
image = reader.GetOutput()
pixels = image.GetPointData().GetScalars()
colors = sm.Fetch(shade).GetCellData().GetArray("PhongColor")
palette = {tuple(int(v) for v in colors.GetTuple3(i)) for i in range(colors.GetNumberOfTuples())}
covered = exact = 0
far = {}
for i in range(pixels.GetNumberOfTuples()):
    p = tuple(int(v) for v in pixels.GetTuple(i)[:3])
    if p != (0, 0, 0):
        covered += 1
        if p in palette:
            exact += 1
        else:
            d = min(max(abs(a - b) for a, b in zip(p, q)) for q in palette)
            far[d] = far.get(d, 0) + 1
share = exact / max(covered, 1)
print("covered pixels %d, showing a cell's PhongColor exactly: %.4f; others by distance: %s" % (covered, share, sorted(far.items())[:10]))
if covered < 20000 or share < 0.99:
    failures.append("pixels do not show the PhongColor values")

if os.path.exists(baseline):
    base = vtkPNGReader()
    base.SetFileName(baseline)
    base.Update()
    diff = vtkPhongImageDifference()
    diff.SetInputData(0, image)
    diff.SetInputData(1, base.GetOutput())
    diff.Update()
    print("against the baseline: %.4f within 2/255, max %d/255, coverage mismatches %d" % (
        diff.GetFractionWithinTolerance(), diff.GetMaximumDifference(), diff.GetNumberOfCoverageMismatches()))
    if diff.GetFractionWithinTolerance() < 0.999 or diff.GetNumberOfCoverageMismatches() > 20:
        failures.append("image differs from the baseline")
else:
    failures.append("no baseline at %s (new image: %s)" % (baseline, output))
print("\n".join("FAIL " + f for f in failures))
print("%d passed, %d failed" % (3 - len(failures), len(failures)))
sys.stdout.flush()
# sys.exit() in pvbatch with a render window open ends in a GLX error at teardown (seen with
# ParaView 5.11 on Xvfb); leave without the teardown.
os._exit(1 if failures else 0)
