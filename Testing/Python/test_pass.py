# SPDX-License-Identifier: BSD-3-Clause
"""vtkSoftwarePhongPass driven from /usr/bin/python3 (needs X: run under xvfb-run -a)."""
import os
import unittest

import vtkmodules.vtkRenderingFreeType  # noqa: F401  (object factories)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)

from phongshading import vtkPhongImageDifference, vtkPhongOffscreenWindows, vtkSoftwarePhongPass


def render(pass_=None, intensity=1.0):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(0.3, 0.8, 0.5)
    prop.SetSpecular(0.5)
    prop.SetSpecularPower(40)
    prop.SetInterpolationToPhong()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToHeadlight()
    light.SetIntensity(intensity)
    renderer.AddLight(light)
    window = vtkRenderWindow()
    vtkPhongOffscreenWindows.UseSharedDisplay(window)  # one X connection per process
    window.SetMultiSamples(0)
    window.SetSize(200, 160)
    window.AddRenderer(renderer)
    if pass_ is not None:
        renderer.SetPass(pass_)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    return grab.GetOutput()


@unittest.skipUnless(os.environ.get("DISPLAY"), "needs an X server (xvfb-run -a)")
class PassTests(unittest.TestCase):
    def test_matches_vtk_and_exposes_hdr(self):
        reference = render()
        software = vtkSoftwarePhongPass()
        self.assertTrue(software.GetVTKCompatible())
        ours = render(software)
        diff = vtkPhongImageDifference()
        diff.SetInputData(0, ours)
        diff.SetInputData(1, reference)
        diff.Update()
        self.assertGreater(diff.GetNumberOfCoveredPixels(), 5000)
        self.assertGreaterEqual(diff.GetFractionWithinTolerance(), 0.99)
        self.assertLessEqual(diff.GetMaximumInteriorDifference(), 8)
        hdr = software.GetHDRImage()
        self.assertEqual(hdr.GetDimensions(), (200, 160, 1))
        self.assertEqual(hdr.GetPointData().GetScalars().GetNumberOfComponents(), 3)
        self.assertGreater(software.GetLastNumberOfTriangles(), 2000)

    def test_hdr_is_unclamped(self):
        software = vtkSoftwarePhongPass()
        render(software, intensity=4.0)
        rgb = software.GetHDRImage().GetPointData().GetScalars()
        self.assertGreater(max(rgb.GetRange(c)[1] for c in range(3)), 1.5)
        depth = software.GetDepthImage().GetPointData().GetScalars()
        self.assertEqual(depth.GetRange(0)[1], 1.0)  # background
        self.assertLess(depth.GetRange(0)[0], 1.0)   # the sphere


if __name__ == "__main__":
    unittest.main()
