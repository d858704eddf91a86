# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the paraview GUI (run_gui.sh: paraview --script=gui_view_test.py --exit, plugin on
PV_PLUGIN_PATH): the layout split into Render View | Render View (Software Phong) with their
cameras linked, a screenshot of both (the README's showcase, docs/software-phong-view.png), the
two halves compared, the link followed after a camera change, and a state file saved and
loaded back into a new session (the view type, its Shading property and its image). Writes the
findings and PASS or FAIL lines to $PHONGSHADING_GUI_MARKER; screenshots go beside it."""
import os
import sys

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm

# (paraview --script defines no __file__: run_gui.sh names the script's folder.)
sys.path.insert(0, os.environ["PHONGSHADING_SCRIPT_DIR"])
import view_scenes as vs  # noqa: E402 (the PNG reading and the comparison)

marker = os.environ["PHONGSHADING_GUI_MARKER"]
work = os.path.dirname(marker)
lines, failures = [], []
W, H = 480, 360
SHOT = [400, 300]  # each view's screenshot for the comparisons


def progress(step):
    """A trace beside the marker: where a GUI run that never finished stopped."""
    with open(marker + ".progress", "a") as f:
        f.write(step + "\n")


def style(view):
    """Render View's defaults as the GUI has them (FXAA on: the pass runs VTK's FXAA too)."""
    view.OrientationAxesVisibility = 1
    view.UseFXAA = 1
    view.UseColorPaletteForBackground = 0
    view.Background = vs.BACKGROUND


# The empty frame's chooser lists every proxy of the "views" group that has a prototype, by its
# XML label (pqStandardViewFrameActionsImplementation::availableViewTypes).
prototype = sm.ProxyManager().SMProxyManager.GetPrototypeProxy("views", "SoftwarePhongView")
label = prototype.GetXMLLabel() if prototype else None
lines.append("view type in the chooser: %s" % label)
if label != "Render View (Software Phong)":
    failures.append("SoftwarePhongView is not among the view types the chooser lists")

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0],
                  ComputeScalars=1)
elevation = Elevation(Input=contour, LowPoint=[0, -10, 0], HighPoint=[0, 10, 0])
elevation.UpdatePipeline()
lines.append("points %d" % elevation.GetDataInformation().GetNumberOfPoints())

progress('layout')
left = GetActiveViewOrCreate("RenderView")
style(left)
layout = GetLayout(left)
layout.SplitHorizontal(0, 0.5)
layout.SetSize(2 * W, H)
progress('create')
right = CreateView("SoftwarePhongView")
progress('assign')
# The GUI puts a new view into the layout's empty frame itself (as choosing it there does);
# elsewhere it is assigned by hand.
location = layout.GetViewLocation(right)
progress("location %d" % location)
if location < 0:
    AssignViewToLayout(view=right, layout=layout, hint=2)
lines.append("layout: the Software Phong view in frame %d, Render View in %d"
             % (layout.GetViewLocation(right), layout.GetViewLocation(left)))
style(right)
progress('shading')
right.Shading = "Phong"
progress('show')
for view in (left, right):
    d = Show(elevation, view)
    ColorBy(d, ("POINTS", "Elevation"))
    d.Specular = 0.5
    d.SetScalarBarVisibility(view, True)
progress('link')
style(left)  # (the GUI's own settings reach the first view after it is made)
style(right)
AddCameraLink(left, right, "phong")
left.CameraPosition = [30, 20, 45]
left.CameraFocalPoint = [0, 0, 0]
left.CameraViewUp = [0, 1, 0]
Render(left)
Render(right)
lines.append("cameras: left %s right %s" % (list(left.CameraPosition), list(right.CameraPosition)))
if max(abs(a - b) for a, b in zip(left.CameraPosition, right.CameraPosition)) > 1e-6:
    failures.append("the linked camera did not follow")

progress('screenshot')
both = os.path.join(work, "software-phong-view.png")
SaveScreenshot(both, layout, ImageResolution=[2 * W, H])  # the README's showcase
halves = []
for view, name in ((left, "left"), (right, "right")):
    path = os.path.join(work, "split_%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=SHOT)  # smaller than the view: no magnification
    halves.append(vs.screenshot_file(path))
for view in (left, right):
    obj = view.GetClientSideObject()
    lines.append("%s: FXAA %s/%s, tone mapping %s, pass %s" % (view.GetXMLName(), view.UseFXAA,
                 obj.GetRenderer().GetUseFXAA(), view.UseToneMapping,
                 obj.GetRenderer().GetPass().GetClassName() if obj.GetRenderer().GetPass() else None))
n, share, _ = vs.compare(halves[0], halves[1])
lines.append("split: Render View | Software Phong covered %d, within 2/255 %.4f" % (n, share))
if n < 0.1 * SHOT[0] * SHOT[1] or share < 0.99:
    failures.append("the two views of the split (Render View | Software Phong) differ")

# State: saved, a new session, loaded back: the view type, its property and its image.
before = os.path.join(work, "state_before.png")
SaveScreenshot(before, right, ImageResolution=SHOT)
state = os.path.join(work, "view.pvsm")
progress('save state')
SaveState(state)
progress('reset')
ResetSession()
progress('load state')
LoadState(state)
restored = [v for v in GetViews() if v.GetXMLName() == "SoftwarePhongView"]
lines.append("restored views: %s" % [v.GetXMLName() for v in GetViews()])
if len(restored) != 1:
    failures.append("the state did not restore one Software Phong view")
else:
    view = restored[0]
    lines.append("restored Shading %s, camera %s" % (view.Shading, list(view.CameraPosition)))
    if view.Shading != "Phong":
        failures.append("the restored view lost its Shading")
    after = os.path.join(work, "state_after.png")
    Render(view)
    GetLayout(view).SetSize(2 * W, H)
    SaveScreenshot(after, view, ImageResolution=SHOT)
    n, share, _ = vs.compare(vs.screenshot_file(before), vs.screenshot_file(after))
    lines.append("state reload: covered %d, within 2/255 %.4f" % (n, share))
    if n < 0.1 * SHOT[0] * SHOT[1] or share < 0.99:
        failures.append("the restored view draws another image")

progress('done')
lines += ["FAIL " + f for f in failures] or ["PASS"]
with open(marker, "w") as f:
    f.write("\n".join(lines) + "\n")
