# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the plugin's proxies against the Python-wrapped VTK filters (1e-12), re-execution on
property changes, relight without recomputing normals, bad input without a crash, and what the
colour toolbar reads under the Phong Colors representation (PhongColor, direct).

Run: PYTHONPATH=<build>/lib/python3.11/site-packages pvpython test_plugin.py <PhongShading.so>
"""
import builtins
import sys

from paraview.simple import *  # noqa: F403  (shadows max/min/abs with numpy's: use builtins)
from paraview import servermanager as sm
from vtkmodules.vtkFiltersSources import vtkSphereSource

from phongshading import vtkOpenMeshNormals, vtkPhongIntensityFilter, vtkPhongSoftwareImageFilter

LoadPlugin(sys.argv[1], ns=globals())
failures = []
checked = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    checked.append(message)
    if not condition:
        failures.append(message)


def max_difference(a, b):
    if a is None or b is None or a.GetNumberOfTuples() != b.GetNumberOfTuples():
        return float("inf")
    n = a.GetNumberOfComponents()
    return builtins.max(builtins.abs(a.GetComponent(i, c) - b.GetComponent(i, c))
               for i in range(a.GetNumberOfTuples()) for c in range(n))


# The same pipeline twice: ParaView proxies, and the wrapped VTK classes directly.
sphere = Sphere(ThetaResolution=40, PhiResolution=20)
normals = PhongNormalsOpenMesh(Input=sphere, Splitting=0, VertexNormalWeighting="Angle")
shade = PhongIntensity(Input=normals, ShadingMode="Gouraud", Specular=0.5, SpecularPower=20,
                       ViewerPosition=[0, -3, 2])
shade.LightType = [3, 3, 3, 3]
shade.LightOn = [1, 1, 0, 0]
shade.LightPosition = [1, 1, 1, -2, 0, 1, 0, 0, 1, 0, 0, 1]
shade.LightPositional = [0, 1, 0, 0]
shade.LightConeAngle = [30, 60, 30, 30]
shade.LightColor = [1, 0.9, 0.8, 0.3, 0.5, 1, 1, 1, 1, 1, 1, 1]

source = vtkSphereSource()
source.SetThetaResolution(40)
source.SetPhiResolution(20)
vn = vtkOpenMeshNormals()
vn.SetInputConnection(source.GetOutputPort())
vn.SetSplitting(False)
vn.SetVertexNormalWeightingToAngle()
vf = vtkPhongIntensityFilter()
vf.SetInputConnection(vn.GetOutputPort())
vf.SetShadingModeToGouraud()
vf.SetSpecular(0.5)
vf.SetSpecularPower(20)
vf.SetViewerPosition(0, -3, 2)
for i in range(4):
    vf.SetLightType(i, 3)
vf.SetLightSwitch(0, 1)
vf.SetLightSwitch(1, 1)
vf.SetLightSwitch(2, 0)
vf.SetLightSwitch(3, 0)
vf.SetLightPosition(0, 1, 1, 1)
vf.SetLightPosition(1, -2, 0, 1)
vf.SetLightPositional(1, 1)
vf.SetLightConeAngle(1, 60)
vf.SetLightColor(0, 1, 0.9, 0.8)
vf.SetLightColor(1, 0.3, 0.5, 1)
vf.Update()

fetched = sm.Fetch(shade)
ours, reference = fetched.GetPointData(), vf.GetOutput().GetPointData()
check(fetched.GetNumberOfPoints() == vf.GetOutput().GetNumberOfPoints(), "same number of points")
d = max_difference(ours.GetArray("PhongIntensity"), reference.GetArray("PhongIntensity"))
check(d <= 1e-12, "PhongIntensity equals the wrapped filter's (max difference %g)" % d)
d = max_difference(ours.GetArray("PhongColor"), reference.GetArray("PhongColor"))
check(d == 0, "PhongColor equals the wrapped filter's")
d = max_difference(sm.Fetch(normals).GetPointData().GetArray("Normals"), vn.GetOutput().GetPointData().GetArray("Normals"))
check(d <= 1e-12, "Phong Normals equal vtkOpenMeshNormals' (max difference %g)" % d)

# A lighting change re-executes, and reuses normals and topology.
shade.UpdatePipeline()
shade.UpdatePropertyInformation()
before = shade.GetProperty("NumberOfNormalComputations").GetElement(0)
shade.Ambient = 0.4
vf.SetAmbient(0.4)
vf.Update()
relit = sm.Fetch(shade)
d = max_difference(relit.GetPointData().GetArray("PhongIntensity"), reference.GetArray("PhongIntensity"))
check(d <= 1e-12, "after Ambient = 0.4 the values follow (max difference %g)" % d)
shade.UpdatePropertyInformation()
check(shade.GetProperty("NumberOfNormalComputations").GetElement(0) == before,
      "relight did not recompute normals (%d computations)" % before)

# Sphere and rectangle lights: Light Shape / Radius / Axes on the proxy, as the direct filter
# computes them (light 1 a rectangle facing the sphere, light 2 a sphere whose cone is not used).
point_lit = relit.GetPointData().GetArray("PhongIntensity")
shade.LightPositional = [1, 1, 0, 0]
shade.LightShape = [2, 1, 0, 0]
shade.LightRadius = [0.5, 0.3, 0.5, 0.5]
shade.LightAxes = [-0.4, 0, 0.3, 0, 0.6, 0] + [0.5, 0, 0, 0, 0.5, 0] * 3
vf.SetLightPositional(0, 1)
vf.SetLightShape(0, 2)
vf.SetLightAxes(0, -0.4, 0, 0.3, 0, 0.6, 0)
vf.SetLightShape(1, 1)
vf.SetLightRadius(1, 0.3)
vf.Update()
shaped = sm.Fetch(shade)
d = max_difference(shaped.GetPointData().GetArray("PhongIntensity"),
                   vf.GetOutput().GetPointData().GetArray("PhongIntensity"))
check(d <= 1e-12, "shaped lights: PhongIntensity equals the wrapped filter's (max difference %g)" % d)
d = max_difference(shaped.GetPointData().GetArray("PhongIntensity"), point_lit)
check(d > 1e-3, "shaped lights change the output (max difference to the point lights %g)" % d)
shade.UpdatePropertyInformation()
exact = shade.GetProperty("LastNumberOfExactShapeEvaluations").GetElement(0)
point = shade.GetProperty("LastNumberOfPointPathEvaluations").GetElement(0)
check(exact + point == 2 * vf.GetOutput().GetNumberOfPoints()
      and (exact, point) == (vf.GetLastNumberOfExactShapeEvaluations(),
                             vf.GetLastNumberOfPointPathEvaluations()),
      "shaped light evaluations counted as the direct filter does (%d exact, %d point path)"
      % (exact, point))
shade.LightShapeTolerance = 0
vf.SetLightShapeTolerance(0)
vf.Update()
d = max_difference(sm.Fetch(shade).GetPointData().GetArray("PhongIntensity"),
                   vf.GetOutput().GetPointData().GetArray("PhongIntensity"))
check(d <= 1e-12, "Light Shape Tolerance 0: the exact shapes, as the direct filter (max difference %g)" % d)
shade.LightShape = [0, 0, 0, 0]
shade.LightPositional = [0, 1, 0, 0]

# Flat: values on cells.
shade.ShadingMode = "Flat"
flat = sm.Fetch(shade)
check(flat.GetCellData().GetArray("PhongIntensity") is not None, "Flat puts PhongIntensity on cells")

# Bad input: an error, not a crash; the pipeline recovers.
shade.SpecularPower = -1
shade.UpdatePipeline()
check(shade.GetDataInformation().GetNumberOfPoints() == 0, "negative shininess gives no output")
shade.SpecularPower = 20
shade.UpdatePipeline()
check(shade.GetDataInformation().GetNumberOfPoints() > 0, "valid again after the fix")

# A NaN point upstream (a Calculator moving points through sqrt of a negative): every proxy
# gives an error and no output, or draws the rest; none crashes or emits NaN.
bad = Calculator(Input=sphere, CoordinateResults=1, ReplaceInvalidResults=0,
                 Function="coords*sqrt(coordsX+0.45)")
bad_normals = PhongNormalsOpenMesh(Input=bad)
bad_normals.UpdatePipeline()
check(bad_normals.GetDataInformation().GetNumberOfPoints() == 0, "a NaN point: no normals output")
bad_shade = PhongIntensity(Input=bad, ShadingMode="Flat")
bad_shade.UpdatePipeline()
check(bad_shade.GetDataInformation().GetNumberOfPoints() == 0, "a NaN point: no intensity output")
bad_image = PhongSoftwareImage(Input=bad, Width=64, Height=48)
bad_image.UpdatePipeline()
hdr = sm.Fetch(bad_image).GetPointData().GetArray("PhongIntensity")
finite = hdr is not None and builtins.all(
    builtins.abs(hdr.GetValue(i)) < float("inf") for i in range(hdr.GetNumberOfValues()))
check(finite, "a NaN point: the software image draws the rest, finite")

# Phong Software Image: the proxy's image equals the wrapped filter's.
image = PhongSoftwareImage(Input=sphere, Width=160, Height=120, ShadingMode="Phong",
                           CameraPosition=[0, -2, 1.5], CameraViewUp=[0, 0, 1])
image.LightOn = [1, 1, 0, 0]
image.LightType = [1, 3, 3, 3]
image.LightPosition = [0, 0, 1, -2, 0, 1, 0, 0, 1, 0, 0, 1]
vi = vtkPhongSoftwareImageFilter()
vi.SetInputConnection(source.GetOutputPort())
vi.SetWidth(160)
vi.SetHeight(120)
vi.SetCameraPosition(0, -2, 1.5)
vi.SetCameraViewUp(0, 0, 1)
vi.SetLightType(0, 1)
vi.SetLightPosition(1, -2, 0, 1)
for i in (2, 3):
    vi.SetLightSwitch(i, 0)
vi.Update()
pv_image = sm.Fetch(image)
check(pv_image.GetDimensions() == (160, 120, 1), "Phong Software Image is 160x120")
for name in ("PhongIntensity", "PhongColor", "Depth"):
    d = max_difference(pv_image.GetPointData().GetArray(name), vi.GetOutput().GetPointData().GetArray(name))
    check(d == 0, "Phong Software Image %s equals the wrapped filter's (max difference %g)" % (name, d))
covered = builtins.sum(1 for i in range(160 * 120) if pv_image.GetPointData().GetArray("Depth").GetValue(i) < 1)
check(covered > 3000, "the sphere covers %d pixels" % covered)

# Adaptive (ShadingMode 3) through the proxy: within its tolerance of Phong's image.
image.ShadingMode = "Adaptive"
image.AdaptiveTolerance = 0.5 / 255
adaptive = sm.Fetch(image).GetPointData().GetArray("PhongIntensity")
d = max_difference(adaptive, pv_image.GetPointData().GetArray("PhongIntensity"))
check(d <= 0.5 / 255, "Adaptive is within 0.5/255 of Phong (max difference %g)" % d)

# The colour toolbar under Phong Colors (Phong Intensity's default display): it shows the
# display's ColorArrayName, and the representation draws PhongColor directly, so the display
# must colour by PhongColor (on cells for Flat, on points for Gouraud) with Map Scalars off.
def colouring(display):
    name = display.ColorArrayName
    return (display.Representation, name[0], name[1], display.MapScalars,
            sm.vtkSMPVRepresentationProxy.GetUsingScalarColoring(display.SMProxy))


for mode, where in (("Flat", "CELLS"), ("Gouraud", "POINTS")):
    colored = PhongIntensity(Input=Sphere(), ShadingMode=mode)
    toolbar_view = CreateRenderView()
    display = Show(colored, toolbar_view)
    got = colouring(display)
    check(got == ("Phong Colors", where, "PhongColor", 0, True),
          "%s: the Phong Colors display colours by %s PhongColor, Map Scalars off (%s)" % (mode, where, got))
    # Away and back, after the user picked Solid Color: Phong Colors shows PhongColor again.
    display.Representation = "Surface"
    ColorBy(display, None)
    display.Representation = "Phong Colors"
    got = colouring(display)
    check(got == ("Phong Colors", where, "PhongColor", 0, True),
          "%s: choosing Phong Colors again colours by PhongColor (%s)" % (mode, got))
    Delete(display)
    Delete(toolbar_view)
# Without the array (a plain sphere) Phong Colors leaves the colouring alone.
plain_view = CreateRenderView()
plain = Show(Sphere(), plain_view)
plain.Representation = "Phong Colors"
check(plain.ColorArrayName[1] == "" and plain.MapScalars == 1,
      "no PhongColor: the colouring stays Solid Color (%s)" % (list(plain.ColorArrayName),))

print("%d passed, %d failed" % (len(checked) - len(failures), len(failures)))
sys.exit(1 if failures else 0)
