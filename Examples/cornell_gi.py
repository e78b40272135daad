"""Render the built-in Cornell scene with PointGI from pvpython (or pvbatch).

    xvfb-run -a pvpython Examples/cornell_gi.py build/lib/paraview-5.11/plugins/PointGI/PointGI.so out.png

(`./pointgi setup` builds the plugin; xvfb-run only when there is no display.)
"""
import sys

import paraview.simple as pvs
from paraview.simple import (CreateView, Delete, LoadPlugin, Render, SaveScreenshot, Show)

plugin = sys.argv[1] if len(sys.argv) > 1 else "build/lib/paraview-5.11/plugins/PointGI/PointGI.so"
out = sys.argv[2] if len(sys.argv) > 2 else "cornell_gi.png"
LoadPlugin(plugin, remote=False, ns=globals())

scene = PointGIScene(Scene="Cornell", NumberOfPoints=100000)  # noqa: F821 (from the plugin)
view = CreateView("RenderView")
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
pvs._DisableFirstRenderCameraReset()  # keep the camera set below
view.CameraPosition = [0, 1.6, 1.45]
view.CameraFocalPoint = [0, 0.6, -1]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 55

display = Show(scene, view)
display.SetRepresentationType("Point Cloud GI")
display.GIAlbedoArray = "albedo"
display.GILightMode = "Explicit"
display.GILightPosition = [0, 1.95, 0]
display.GILightFocalPoint = [0, 0, 0]
display.GILightCutoffAngle = 50
display.GILightBeamAngle = 40
display.GILightIntensity = 10.0  # W/sr
display.GIExposure = 1.0
Render(view)
SaveScreenshot(out, view, ImageResolution=[800, 600])
print("wrote", out)

Delete(display)
Delete(view)
