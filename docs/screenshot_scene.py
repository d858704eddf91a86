# SPDX-License-Identifier: BSD-3-Clause
# The scene of docs/paraview-phong-intensity.png: run in the GUI with
#   PV_PLUGIN_PATH=<build>/lib/paraview-plugins/PhongShading paraview --script=docs/screenshot_scene.py
# (welcome dialog off: GeneralSettings.ShowWelcomeDialog=0 in ~/.config/ParaView/ParaView5.11.0.ini)
# under Xvfb, then `xwd -root | convert xwd:- png:-` (x11-apps, imagemagick).
from paraview.simple import *
sphere = Sphere(ThetaResolution=48, PhiResolution=24)
torus = Superquadric(Toroidal=1, Thickness=0.4, Center=[1.3, 0, 0], Scale=[0.6, 0.6, 0.6], ThetaResolution=64, PhiResolution=32)
both = AppendGeometry(Input=[sphere, torus])
shade = PhongIntensity(Input=both, ShadingMode="Gouraud", Specular=0.5, SpecularPower=24, ViewerPosition=[0.6, -4, 2], ViewerFocalPoint=[0.6, 0, 0])
shade.LightType = [3, 3, 3, 3]
shade.LightOn = [1, 1, 0, 0]
shade.LightPosition = [-2, -3, 4, 3, -2, 1, 0, 0, 1, 0, 0, 1]
shade.LightColor = [1, 0.92, 0.8, 0.6, 0.7, 1, 1, 1, 1, 1, 1, 1]
shade.LightIntensity = [0.9, 0.6, 1, 1]
view = GetActiveViewOrCreate("RenderView")
d = Show(shade, view)  # the default display (Phong Colors): what Apply shows
view.OrientationAxesVisibility = 0
view.CameraPosition = [0.6, -4, 2]
view.CameraFocalPoint = [0.6, 0, 0]
view.CameraViewUp = [0, 0, 1]
SetActiveSource(shade)
Render()
