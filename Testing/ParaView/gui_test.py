# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the paraview GUI (run_gui.sh: paraview --script=gui_test.py --exit, plugin on
PV_PLUGIN_PATH): Phong Intensity applies, its default display is the "Phong Colors"
representation, and a screenshot shows the computed colours exactly: flat, after a change of
lighting (the view re-colours), and Gouraud (colours from the points). Writes the findings and
PASS or FAIL lines to $PHONGSHADING_GUI_MARKER; screenshots go beside it."""
import os

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm
from vtkmodules.vtkIOImage import vtkPNGReader

marker = os.environ["PHONGSHADING_GUI_MARKER"]
work = os.path.dirname(marker)
lines, failures = [], []


def screenshot(name):
    path = os.path.join(work, name)
    SaveScreenshot(path, view, ImageResolution=[400, 300])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = reader.GetOutput().GetPointData().GetScalars()
    return [tuple(int(v) for v in pixels.GetTuple(i)[:3]) for i in range(pixels.GetNumberOfTuples())]


def palette(association):
    data = sm.Fetch(shade)
    colors = (data.GetCellData() if association == "cells" else data.GetPointData()).GetArray("PhongColor")
    return {tuple(int(v) for v in colors.GetTuple3(i)) for i in range(colors.GetNumberOfTuples())}


def check_exact(label, image, colors):
    covered = [p for p in image if p != (0, 0, 0)]
    share = sum(p in colors for p in covered) / max(len(covered), 1)
    lines.append("%s: covered %d, showing a cell's PhongColor exactly %.4f" % (label, len(covered), share))
    if len(covered) < 20000 or share < 0.99:
        failures.append("%s: the pixels are not the cells' PhongColor" % label)


sphere = Sphere(ThetaResolution=24, PhiResolution=12)
shade = PhongIntensity(Input=sphere, ShadingMode="Flat", Specular=0.5, SpecularPower=16,
                       ViewerPosition=[0, 0, 3])
shade.LightType = [3, 3, 3, 3]
shade.LightPosition = [1, 1, 2, 0, 0, 1, 0, 0, 1, 0, 0, 1]
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
view.UseToneMapping = 0
view.UseColorPaletteForBackground = 0
view.Background = [0, 0, 0]
display = Show(shade, view)  # what Apply does: the default display, no settings
view.CameraPosition = [0, 0, 3]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
Render(view)
lines.append("points %d" % shade.GetDataInformation().GetNumberOfPoints())
representation = display.GetProperty("Representation").GetElement(0)
lines.append("representation %s" % representation)
if representation != "Phong Colors":
    failures.append("the default display is %r, not Phong Colors" % representation)

flat = palette("cells")
check_exact("flat", screenshot("gui_flat.png"), flat)

# Relight: a warm light and more ambient; the view must show the new colours.
shade.LightColor = [1, 0.6, 0.3, 1, 1, 1, 1, 1, 1, 1, 1, 1]
shade.Ambient = 0.3
Render(view)
relit = palette("cells")
check_exact("relit", screenshot("gui_relit.png"), relit)
if relit == flat:
    failures.append("relit: the filter's colours did not change")

# Gouraud: PhongColor moves to the points; the view follows without display changes. The pixel
# at the pole (a vertex, at the view centre) is that point's colour up to interpolation.
shade.ShadingMode = "Gouraud"
Render(view)
image = screenshot("gui_gouraud.png")
data = sm.Fetch(shade)
pole = data.FindPoint(0, 0, 0.5)
want = tuple(int(v) for v in data.GetPointData().GetArray("PhongColor").GetTuple3(pole))
got = image[150 * 400 + 200]
diff = max(abs(a - b) for a, b in zip(got, want))
covered = sum(p != (0, 0, 0) for p in image)
lines.append("gouraud: covered %d, pole pixel %s, pole point %s" % (covered, got, want))
if covered < 20000 or diff > 3:
    failures.append("gouraud: the view does not show the points' PhongColor")

lines += ["FAIL " + f for f in failures] or ["PASS"]
with open(marker, "w") as f:
    f.write("\n".join(lines) + "\n")
