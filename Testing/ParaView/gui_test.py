"""Run inside the paraview GUI (paraview --test-script=gui_test.py --exit, plugin on
PV_PLUGIN_PATH): the plugin's filters are in the GUI's proxy definitions and apply."""
import os

from paraview.simple import *  # noqa: F403

sphere = Sphere()
shade = PhongIntensity(Input=sphere, ShadingMode="Gouraud")
Show(shade)
Render()
points = shade.GetDataInformation().GetNumberOfPoints()
with open(os.environ["PHONGSHADING_GUI_MARKER"], "w") as f:
    f.write("points %d\n" % points)
