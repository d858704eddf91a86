# SPDX-License-Identifier: BSD-3-Clause
"""The wrapped filters driven from Debian's /usr/bin/python3 with ParaView's vtkmodules.

Run: PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 -m unittest test_filters
"""
import math
import os
import unittest

from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

from phongshading import vtkOpenMeshNormals, vtkPhongIntensityFilter, vtkPhongLightShape

DATA = os.environ.get("PHONGSHADING_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))


class ErrorCatcher:
    """Collects error messages of one VTK object instead of printing them."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self.messages.append(text or "")

        self._observer = on_error  # keep it alive
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)


def sphere(theta=48, phi=24):
    s = vtkSphereSource()
    s.SetRadius(1.0)
    s.SetThetaResolution(theta)
    s.SetPhiResolution(phi)
    s.Update()
    return s.GetOutput()


class FilterTests(unittest.TestCase):
    def test_flat_cube_by_hand(self):
        cube = vtkCubeSource()
        f = vtkPhongIntensityFilter()
        f.SetInputConnection(cube.GetOutputPort())
        f.SetAmbient(0.2)
        f.SetDiffuse(0.5)
        f.SetSpecular(0.0)
        light = vtkLight()
        light.SetPosition(0, 0, 1)
        light.SetFocalPoint(0, 0, 0)
        light.SetDiffuseColor(1.0, 0.5, 0.0)
        f.AddLight(light)
        f.Update()
        out = f.GetOutput()
        intensity = out.GetCellData().GetArray("PhongIntensity")
        normals = out.GetCellData().GetNormals()
        for c in range(out.GetNumberOfCells()):
            nz = normals.GetTuple3(c)[2]
            lit = max(nz, 0.0)
            expected = (0.2 + 0.5 * lit * 1.0, 0.2 + 0.5 * lit * 0.5, 0.2)
            for k in range(3):
                self.assertAlmostEqual(intensity.GetComponent(c, k), expected[k], places=14)

    def test_gouraud_sphere_against_analytic_diffuse(self):
        f = vtkPhongIntensityFilter()
        f.SetInputData(sphere(96, 48))
        f.SetShadingModeToGouraud()
        f.SetVertexNormalWeightingToAngle()
        f.SetSpecular(0.0)
        f.SetAmbient(0.0)
        f.SetDiffuse(1.0)
        light = vtkLight()
        light.SetPosition(1, 1, 1)
        light.SetFocalPoint(0, 0, 0)
        f.AddLight(light)
        f.Update()
        out = f.GetOutput()
        intensity = out.GetPointData().GetArray("PhongIntensity")
        s3 = math.sqrt(3.0)
        worst = 0.0
        for i in range(out.GetNumberOfPoints()):
            x, y, z = out.GetPoint(i)
            r = math.sqrt(x * x + y * y + z * z)
            exact = max((x + y + z) / (r * s3), 0.0)  # N = p/|p|, L = (1,1,1)/sqrt3
            worst = max(worst, abs(intensity.GetComponent(i, 0) - exact))
        self.assertLess(worst, 1e-3)  # 0.045 degree normal error at most

    def test_normals_filter_and_pass_through(self):
        data = sphere(16, 8)
        temperature = vtkDoubleArray()
        temperature.SetName("temperature")
        for i in range(data.GetNumberOfPoints()):
            temperature.InsertNextValue(10.0 * i)
        data.GetPointData().AddArray(temperature)
        n = vtkOpenMeshNormals()
        n.SetInputData(data)
        n.SetSplitting(False)
        n.SetVertexNormalWeightingToArea()
        n.Update()
        out = n.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), data.GetNumberOfPoints())
        t = out.GetPointData().GetArray("temperature")
        self.assertIsNotNone(t)
        self.assertEqual([t.GetValue(i) for i in range(t.GetNumberOfTuples())],
                         [10.0 * i for i in range(data.GetNumberOfPoints())])
        north = out.GetPointData().GetNormals().GetTuple3(0)  # vtkSphereSource's first point
        self.assertAlmostEqual(north[2], 1.0, places=12)

    def test_bad_input_reports_errors(self):
        f = vtkPhongIntensityFilter()
        errors = ErrorCatcher(f)
        f.SetInputData(sphere(8, 4))
        f.SetSpecularPower(-3)
        f.Update()
        self.assertEqual(len(errors.messages), 1)
        self.assertIn("SpecularPower", errors.messages[0])
        f.SetSpecularPower(3)
        f.SetInputData(vtkPolyData())
        f.Update()  # empty input: empty output, no error
        self.assertEqual(len(errors.messages), 1)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)

    def test_relight_only_and_camera(self):
        cam = vtkCamera()
        cam.SetPosition(0, 0, 5)
        f = vtkPhongIntensityFilter()
        f.SetInputData(sphere())
        f.SetShadingModeToGouraud()
        f.SetCamera(cam)
        f.Update()
        f.SetSpecularModelToBlinnPhong()
        f.SetSpecularColor(0.0, 1.0, 0.0)
        f.Update()
        self.assertEqual(f.GetNumberOfNormalComputations(), 1)
        colors = f.GetOutput().GetPointData().GetArray("PhongColor")
        self.assertEqual(colors.GetNumberOfComponents(), 3)
        self.assertEqual(colors.GetDataTypeAsString(), "unsigned char")
        # North pole under the default headlight: ka + kd + ks*Cs = (0.8, 1.0, 0.8)
        self.assertEqual(colors.GetTuple3(0), (204.0, 255.0, 204.0))

    def test_light_shape_on_a_vtklight_equals_the_by_number_api(self):
        """vtkPhongLightShape on a vtkLight and SetLightShape/Radius/Axes give the same output."""
        def shaded(configure):
            f = vtkPhongIntensityFilter()
            f.SetInputData(sphere(32, 16))
            f.SetShadingModeToGouraud()
            f.SetViewerPosition(0, -1, 4)
            configure(f)
            f.Update()
            a = f.GetOutput().GetPointData().GetArray("PhongIntensity")
            values = [a.GetValue(i) for i in range(a.GetNumberOfValues())]
            return f, values

        def on_a_light(shape):
            def configure(f):
                light = vtkLight()
                light.SetPositional(True)
                light.SetPosition(1.2, 0.8, 1.5)
                light.SetDiffuseColor(1.0, 0.8, 0.5)
                light.SetIntensity(2.0)
                if shape == 1:
                    vtkPhongLightShape.SetSphere(light, 0.5)
                elif shape == 2:
                    vtkPhongLightShape.SetRectangle(light, (0.0, 0.5, -0.3), (0.6, 0.0, 0.0))
                f.AddLight(light)
                f._light = light  # keep it alive with the filter
            return configure

        def by_number(shape):
            def configure(f):
                # Shape first, axes and radius after: the order does not matter.
                f.SetLightShape(0, shape)
                f.SetLightType(0, 3)
                f.SetLightPositional(0, 1)
                f.SetLightPosition(0, 1.2, 0.8, 1.5)
                f.SetLightColor(0, 1.0, 0.8, 0.5)
                f.SetLightIntensity(0, 2.0)
                f.SetLightAxes(0, 0.0, 0.5, -0.3, 0.6, 0.0, 0.0)
                f.SetLightRadius(0, 0.5)
            return configure

        _, point = shaded(on_a_light(0))
        for shape in (1, 2):
            f, light = shaded(on_a_light(shape))
            g, number = shaded(by_number(shape))
            self.assertEqual(light, number)
            self.assertGreater(max(abs(x - y) for x, y in zip(light, point)), 1e-3)
            n = f.GetOutput().GetNumberOfPoints()
            evaluations = (f.GetLastNumberOfPointPathEvaluations()
                           + f.GetLastNumberOfExactShapeEvaluations())
            self.assertEqual(evaluations, n)
            self.assertEqual(vtkPhongLightShape.GetShape(g.GetLight(0)), shape)
        # A shaped light must be positional: an error with the reason.
        f = vtkPhongIntensityFilter()
        errors = ErrorCatcher(f)
        f.SetInputData(sphere(8, 4))
        f.SetLightShape(0, 1)
        f.Update()
        self.assertEqual(len(errors.messages), 1)
        self.assertIn("must be positional", errors.messages[0])

    def test_shipped_mesh(self):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(DATA, "nonmanifold_fin.vtp"))
        n = vtkOpenMeshNormals()
        n.SetInputConnection(reader.GetOutputPort())
        n.SetSplitting(False)
        n.SetGlobalWarningDisplay(False)
        n.Update()
        self.assertEqual(n.GetNumberOfNonManifoldFaces(), 1)
        self.assertEqual(n.GetOutput().GetNumberOfPolys(), 3)


if __name__ == "__main__":
    unittest.main()
