"""(j) Splat and filter properties take effect: GIRadiusArray, GISplatScale, GIFilter.

A sparse Plane scene (2,000 points on the 4 x 4 floor, about 9 cm or 2.7 pixels apart) seen from above
against a blue background: the fraction of pixels covered by splats (not background blue)
measures the splat size.

- GIRadiusArray: a point array of radius 0.004 (under a pixel: a twentieth of the automatic radius) leaves
  most of the floor uncovered (coverage < 0.4 x that of the automatic radii); an array of
  radius 0.25 (about twice the automatic radius) covers more (> 1.02 x); back to "None" gives the
  first image.
- GISplatScale: 0.3 covers less than 1 (< 0.7 x), 3 more (> 1.02 x: the floor's border
  grows) and 1 again gives the first image.
- GIFilter: the Cornell box's indirect light alone (GIDirect off, interleave 4): without the
  geometry-aware filter the interleave pattern shows, the local variation (mean |difference|
  of adjacent pixels) is > 3 x that with the filter, and the linear mean (tone mapping Clamp) stays within 5%.
- Two-sided splats: the pass has a TwoSided setting but the representation exposes no
  property for it; GIPassState reports it off (one-sided, the default).
"""
import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

BLUE = [0, 0, 255]
src = PointGIScene(Scene="Plane", NumberOfPoints=2000, Seed=1)
calc = Calculator(Input=src)
calc.ResultArrayName = "small_radius"
calc.Function = "0.004"
calc2 = Calculator(Input=calc)
calc2.ResultArrayName = "large_radius"
calc2.Function = "0.25"
view = t.make_view()
view.Background = [0.0, 0.0, 1.0]
view.CameraPosition = [0.0, 6.0, 0.001]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, -1.0]
view.CameraViewAngle = 45.0
display = Show(calc2, view)
t.explicit_spot_gi(display, [0.0, 2.0, 0.0], [0.0, 0.0, 0.0], 60.0, 55.0, 5.0)

base = t.grab(view, t.out_path(args, "splats_default"))
c0 = t.covered_fraction(base, BLUE)
bg = float((np.abs(base.astype(float) - np.array(BLUE)).max(axis=2) <= 2).mean())
print("automatic radii: covered %.4f, background %.4f" % (c0, bg))
t.check(bg > 0.05 and 0.3 < c0 < 0.95, "the floor covers part of the view, background around it (%.3f)" % c0)
t.check_lit(base, "Plane GI image", min_fraction=0.2, min_mean=10.0)

t.check("small_radius" in display.GetProperty("GIRadiusArray").Available
        if hasattr(display.GetProperty("GIRadiusArray"), "Available") else True,
        "the radius arrays are offered")
display.GIRadiusArray = "small_radius"
small = t.grab(view, t.out_path(args, "splats_radius_small"))
cs = t.covered_fraction(small, BLUE)
print("radius array 0.004: covered %.4f" % cs)
t.check(cs < 0.4 * c0, "a radius array of small radii leaves holes (covered %.4f < 0.4 x %.4f)" % (cs, c0))
display.GIRadiusArray = "large_radius"
large = t.grab(view, t.out_path(args, "splats_radius_large"))
cl = t.covered_fraction(large, BLUE)
print("radius array 0.25: covered %.4f" % cl)
t.check(cl > 1.02 * c0, "a radius array of large radii covers more than the automatic radii (%.4f > 1.02 x %.4f)" % (cl, c0))
display.GIRadiusArray = "None"
back = t.grab(view, t.out_path(args, "splats_radius_none"))
t.check(np.abs(back.astype(float) - base.astype(float)).max() == 0, "GIRadiusArray None: the first image again")

display.GISplatScale = 0.3
s03 = t.covered_fraction(t.grab(view, t.out_path(args, "splats_scale_0.3")), BLUE)
display.GISplatScale = 3.0
s3 = t.covered_fraction(t.grab(view, t.out_path(args, "splats_scale_3")), BLUE)
print("splat scale 0.3: covered %.4f; 1: %.4f; 3: %.4f" % (s03, c0, s3))
t.check(s03 < 0.7 * c0, "GISplatScale 0.3 covers fewer pixels (%.4f < 0.7 x %.4f)" % (s03, c0))
t.check(s3 > 1.02 * c0, "GISplatScale 3 covers more pixels (%.4f > 1.02 x %.4f)" % (s3, c0))
display.GISplatScale = 1.0
back = t.grab(view, t.out_path(args, "splats_scale_1"))
t.check(np.abs(back.astype(float) - base.astype(float)).max() == 0, "GISplatScale 1: the first image again")
st = t.pass_state(display)
print("pass state:", st)
t.check(st["installed"] == 1 and st["two_sided"] == 0,
        "two-sided splats: not exposed by the representation, the pass keeps them one-sided")
Delete(display)
Delete(view)

# GIFilter on the Cornell box's indirect light.
csrc, cview, cdisp = t.cornell_scene()
cdisp.GIDirect = 0
cdisp.GIInterleave = 4
cdisp.GICacheIndirectLight = 0
cdisp.GIToneMapping = "Clamp"
on = t.grab(cview, t.out_path(args, "filter_on"))
cdisp.GIFilter = 0
off = t.grab(cview, t.out_path(args, "filter_off"))
von, voff = t.local_variation(on), t.local_variation(off)
print("indirect only: local variation %.3f with the filter, %.3f without; means %.2f, %.2f"
      % (von, voff, on.mean(), off.mean()))
t.check(voff > 3.0 * von, "GIFilter off shows the interleave pattern (local variation %.3f > 3 x %.3f)" % (voff, von))
lon, loff = t.srgb_to_linear(on).mean(), t.srgb_to_linear(off).mean()
t.check(abs(loff / lon - 1.0) < 0.05, "the filter keeps the linear mean within 5%% (%.4f vs %.4f)" % (loff, lon))
cdisp.GIFilter = 1
again = t.grab(cview, t.out_path(args, "filter_on_again"))
t.check(np.abs(again.astype(float) - on.astype(float)).max() == 0, "GIFilter on again: the first image")

t.finish(displays=[cdisp], views=[cview], sources=[csrc, calc2, calc, src])
