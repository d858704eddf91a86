# SPDX-License-Identifier: BSD-3-Clause
"""Scenes and image comparison shared by the Software Phong view's pvbatch tests.

The same scene is shown in ParaView's own Render View and in the plugin's "Render View
(Software Phong)" with one camera, FXAA and tone mapping off in both (their defaults differ
between pvbatch and the GUI, and FXAA blurs edges differently on the two images), and the
screenshots are compared pixel by pixel: a pixel is covered when either image differs from the
background there, and matches when no channel differs by more than 2/255.
"""
import os

from paraview.simple import *  # noqa: F403
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

SIZE = [640, 480]
BACKGROUND = [0.1, 0.15, 0.2]


def configure(view):
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 1
    view.UseFXAA = 0
    view.UseToneMapping = 0
    view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUND


def surfaces_scene():
    """A scalar-coloured contour, a Gouraud sphere with specular shown as Surface With Edges,
    a scalar bar and a text source: the sources, and a function that shows them in a view."""
    wavelet = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
    contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[130.0, 200.0],
                      ComputeScalars=1)
    elevation = Elevation(Input=contour, LowPoint=[0, -10, 0], HighPoint=[0, 10, 0])
    sphere = Sphere(Center=[14, 0, 0], Radius=5, ThetaResolution=48, PhiResolution=24)
    text = Text(Text="Software Phong")

    def show(view):
        d = Show(elevation, view)
        ColorBy(d, ("POINTS", "Elevation"))
        d.SetScalarBarVisibility(view, True)
        s = Show(sphere, view)
        s.SetRepresentationType("Surface With Edges")
        s.Interpolation = "Gouraud"
        s.Specular = 0.6
        s.SpecularPower = 30
        s.AmbientColor = s.DiffuseColor = [1.0, 0.7, 0.4]
        t = Show(text, view)
        t.FontSize = 24
        return [elevation, sphere]

    return show


def volume_scene():
    """A volume and an image slice (ParaView's Slice representation) beside and through
    surfaces: what VTK draws for the pass, depth-tested against the pass's surfaces."""
    wavelet = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
    shifted = Wavelet(WholeExtent=[12, 32, -10, 10, -10, 10])  # image data: x from 12 to 32
    sphere = Sphere(Center=[0, 0, 8], Radius=6, ThetaResolution=48, PhiResolution=24)
    cone = Cone(Center=[22, 0, 0], Height=14, Radius=5, Resolution=48)

    def show(view):
        v = Show(wavelet, view)
        v.SetRepresentationType("Volume")
        ColorBy(v, ("POINTS", "RTData"))
        s = Show(shifted, view)
        s.SetRepresentationType("Slice")
        ColorBy(s, ("POINTS", "RTData"))
        Show(sphere, view)
        Show(cone, view)
        return [sphere, cone]

    return show


def representations_scene():
    """Wireframe, Points and a surface coloured through a colour map with opacity mapping
    (translucent colours), under a Light Inspector light added to the light kit."""
    left = Sphere(Center=[-12, 0, 0], Radius=5, ThetaResolution=24, PhiResolution=12)
    middle = Sphere(Center=[0, 0, 0], Radius=5, ThetaResolution=24, PhiResolution=12)
    right = Elevation(Input=Sphere(Center=[12, 0, 0], Radius=5, ThetaResolution=48,
                                   PhiResolution=24), LowPoint=[0, -5, 0], HighPoint=[0, 5, 0])

    def show(view):
        w = Show(left, view)
        w.SetRepresentationType("Wireframe")
        p = Show(middle, view)
        p.SetRepresentationType("Points")
        p.PointSize = 4
        s = Show(right, view)
        ColorBy(s, ("POINTS", "Elevation"))
        lut = GetColorTransferFunction("Elevation")
        lut.EnableOpacityMapping = 1
        opacity = GetOpacityTransferFunction("Elevation")
        opacity.Points = [0.0, 0.2, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
        light = AddLight(view=view)
        light.Coords = "Scene"
        light.Position = [0, 20, 20]
        light.Intensity = 0.4
        return [left, middle, right]

    return show


def set_camera(view, position, focal):
    view.CameraPosition = position
    view.CameraFocalPoint = focal
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 30


def screenshot(view, path):
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return screenshot_file(path)


def screenshot_file(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels[:, :3].astype(int)


def compare(a, b):
    """(covered pixels, fraction within 2/255, pixels off by more than 2/255)."""
    background = [int(round(255 * c)) for c in BACKGROUND]
    differs_from_bg = lambda p: (abs(p - background) > 2).any(axis=1)  # noqa: E731
    covered = differs_from_bg(a) | differs_from_bg(b)
    far = (abs(a - b) > 2).any(axis=1) & covered
    n = int(covered.sum())
    return n, (1.0 - float(far.sum()) / n) if n else 0.0, int(far.sum())


def count_differing(a, background_region):
    """Pixels of `a` in the (x0, y0, x1, y1) region, rows from the top, not the background."""
    x0, y0, x1, y1 = background_region
    w, h = SIZE
    img = a.reshape(h, w, 3)[::-1]  # vtkPNGReader gives bottom row first
    background = [int(round(255 * c)) for c in BACKGROUND]
    region = img[y0:y1, x0:x1]
    return int((abs(region - background) > 2).any(axis=2).sum())


def temporary(name):
    folder = os.environ.get("PHONGSHADING_VIEW_IMAGES", "/tmp")
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)
