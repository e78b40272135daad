"""The sun through ParaView's properties (GILightMode "Sun and sky", GISunAzimuth,
GISunElevation, GISunIrradiance, GISunColor, GIUpDirection, GISunDate,
GILatitude, GILongitude), opened as a user does: the PointGI Scene source's
Plane (a 4 x 4 floor, albedo 0.5, and a 0.4 x 0.4 occluder square 0.5 above it
centred at x = 0.6, both facing +y), shown as "Point Cloud GI", direct light
only, tone mapping Clamp so that 8-bit values decode back to linear radiance.

With up +y, north is -z and east +x (vtkPointGIPass::SetSunAzimuth).
- Azimuth 90 (east), elevation 45, irradiance pi: the open floor has radiance
  rho / pi * DNI * sin(el) = 0.354 (within 4%: 8-bit quantisation); the
  occluder's shadow lies 0.5 / tan(45) = 0.5 west of it, at x = 0.1 (dark, < 5%
  of the open floor), and not east of it at x = 1.1 (lit).
- Azimuth 270 (west): the shadow moves to x = 1.1, and x = 0.1 is lit.
- Colour (1, 0.5, 0.25): green / red and blue / red are 0.5 and 0.25.
- GISunDate 2024-06-21T12:00+00:00 at latitude 0, longitude 0: the sun stands
  at 66.56 degrees (declination 23.44 north, azimuth near 0): the floor has
  radiance 0.5 sin(66.56 deg) = 0.459; the shadow lies 0.5 / tan(66.56) = 0.22
  south (+z) of the occluder (its centre's shadow; the window sits in the part
  of it that the occluder does not hide from the camera).
- A bad GISunDate is reported (an error), and the azimuth and elevation are used.
- GILightMode "Point lights": a point light of 2 W/sr at (0, 1, 0): the floor at
  (-0.5, 0, 0.5) has radiance rho / pi I cos / d^2 = 0.1733 (within 4%), and the
  occluder's shadow lies at x in [0.8, 1.6] (dark at (1.1, 0, 0)).
"""
import math

import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src = PointGIScene(Scene="Plane", NumberOfPoints=40000, Seed=1)
view = t.make_view()
view.CameraPosition = [0.6, 4.0, 0.6]
view.CameraFocalPoint = [0.6, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, -1.0]
view.CameraViewAngle = 45.0
display = Show(src, view)
display.Representation = "Point Cloud GI"
display.GIAlbedoArray = "albedo"  # the scene's albedo 0.5 (not the display's white)
display.GILightMode = "Sun and sky"
display.GIUpDirection = [0.0, 1.0, 0.0]
display.GISunAzimuth = 90.0
display.GISunElevation = 45.0
display.GISkyIrradiance = 0.0  # the sun alone (the sky: TestPointGISky)
display.GIBounces = 0
display.GIToneMapping = "Clamp"
display.GIExposure = 1.0  # linear read-back of the radiance

OPEN = [-1.0, 0.0, 0.8]
WEST = [0.1, 0.0, 0.0]
EAST = [1.1, 0.0, 0.0]


def lin(img, xyz):
    return t.srgb_to_linear(t.window(img, view, xyz)).mean(axis=0)


img = t.grab(view, t.out_path(args, "sun_east"))
expected = 0.5 * math.sin(math.radians(45.0))
o = lin(img, OPEN)
t.check(abs(o[0] / expected - 1.0) < 0.04,
        "sun at elevation 45: open floor radiance %.4f, expected rho/pi DNI sin(el) = %.4f" % (o[0], expected))
t.check(lin(img, WEST)[0] < 0.05 * o[0], "sun in the east: the shadow lies west of the occluder (%.4f)" % lin(img, WEST)[0])
t.check(lin(img, EAST)[0] > 0.9 * o[0], "sun in the east: east of the occluder is lit (%.4f)" % lin(img, EAST)[0])

display.GISunAzimuth = 270.0
img = t.grab(view, t.out_path(args, "sun_west"))
t.check(lin(img, EAST)[0] < 0.05 * o[0], "sun in the west: the shadow lies east of the occluder (%.4f)" % lin(img, EAST)[0])
t.check(lin(img, WEST)[0] > 0.9 * o[0], "sun in the west: west of the occluder is lit (%.4f)" % lin(img, WEST)[0])

display.GISunColor = [1.0, 0.5, 0.25]
img = t.grab(view, t.out_path(args, "sun_color"))
c = lin(img, OPEN)
t.check(abs(c[1] / c[0] - 0.5) < 0.03 and abs(c[2] / c[0] - 0.25) < 0.03,
        "sun colour (1, 0.5, 0.25): green/red %.3f, blue/red %.3f" % (c[1] / c[0], c[2] / c[0]))
display.GISunColor = [1.0, 1.0, 1.0]

display.GISunDate = "2024-06-21T12:00:00+00:00"
display.GILatitude = 0.0
display.GILongitude = 0.0
img = t.grab(view, t.out_path(args, "sun_date"))
el = 66.56
expected = 0.5 * math.sin(math.radians(el))
d = lin(img, OPEN)
t.check(abs(d[0] / expected - 1.0) < 0.04,
        "sun at 2024-06-21 12:00 UTC on the equator: floor radiance %.4f, expected %.4f" % (d[0], expected))
# The shadow spans z in [0.02, 0.42]; the occluder hides the floor up to z = 0.14 from the camera.
south = [0.6, 0.0, 0.5 / math.tan(math.radians(el)) + 0.07]
t.check(lin(img, south)[0] < 0.05 * d[0], "the noon sun north of the equator casts the shadow south (+z) (%.4f)" % lin(img, south)[0])
t.check(lin(img, WEST)[0] > 0.9 * d[0] and lin(img, EAST)[0] > 0.9 * d[0], "nothing is shadowed east or west at noon")

display.GISunDate = "2024-02-30T12:00+00:00"
img = t.grab(view, t.out_path(args, "sun_bad_date"))
t.check(lin(img, WEST)[0] > 0.9 * o[0] and lin(img, EAST)[0] < 0.05 * o[0],
        "a date that does not parse falls back to the azimuth (270) and elevation")

display.GISunDate = ""
display.GILightMode = "Point lights"
display.GIPointLightPosition = [0.0, 1.0, 0.0]
display.GIPointLightIntensity = 2.0
img = t.grab(view, t.out_path(args, "point_light"))
P = [-0.5, 0.0, 0.5]
d2 = 0.25 + 1.0 + 0.25
expected = 0.5 / math.pi * 2.0 * (1.0 / math.sqrt(d2)) / d2
p = lin(img, P)
t.check(abs(p[0] / expected - 1.0) < 0.04,
        "point light: floor radiance %.4f at (-0.5, 0, 0.5), expected rho/pi I cos/d^2 = %.4f" % (p[0], expected))
t.check(lin(img, EAST)[0] < 0.05 * p[0], "point light: the occluder's shadow at (1.1, 0, 0) (%.4f)" % lin(img, EAST)[0])

t.finish([display], [view], [src])
