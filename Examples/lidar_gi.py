"""Open a LiDAR tile, estimate normals, turn PointGI on (issue 7).
  xvfb-run -a pvpython Examples/lidar_gi.py [PLUGIN.so] [TILE.laz] [OUT.png]
Defaults: build/'s plugin, laspy's autzen_trim.laz test tile, lidar_gi.png."""
import sys

import paraview.simple as pvs
from paraview.simple import (CreateView, Delete, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot, Show)

plugin = sys.argv[1] if len(sys.argv) > 1 else "build/lib/paraview-5.11/plugins/PointGI/PointGI.so"
tile = sys.argv[2] if len(sys.argv) > 2 else "Testing/Data/LiDAR/autzen_trim.laz"
out = sys.argv[3] if len(sys.argv) > 3 else "lidar_gi.png"
LoadPlugin(plugin, remote=False, ns=globals())

reader = OpenDataFile(tile)  # the PointGI LAS/LAZ reader (laspy + lazrs)
normals = PointGIEstimateNormals(Input=reader, NumberOfNeighbors=16,
                                 Orientation="Up (+Z)", AlbedoFrom="RGB")
normals.UpdatePipeline()
(x0, x1, y0, y1, z0, z1) = normals.GetDataInformation().GetBounds()
cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)

view = CreateView("RenderView")
view.ViewSize = [800, 500]
pvs._DisableFirstRenderCameraReset()
view.CameraPosition = [cx, cy - 900, z1 + 900]  # georeferenced coordinates are fine
view.CameraFocalPoint = [cx, cy, z0]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 40
display = Show(normals, view)
display.SetRepresentationType("Point Cloud GI")
display.GIAlbedoArray = "albedo"
display.GIRadiusArray = "radius"
display.GILightMode = "Explicit"
display.GILightPosition = [cx - 300, cy - 300, z1 + 1400]
display.GILightFocalPoint = [cx, cy, z0]
display.GILightCutoffAngle = 35
display.GILightBeamAngle = 28
display.GILightIntensity = 2.5e6  # W/sr at ~1500 ft
Render(view)
SaveScreenshot(out, view, ImageResolution=[800, 500])
print("wrote", out)
Delete(display)
Delete(view)
