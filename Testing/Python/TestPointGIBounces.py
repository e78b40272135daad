"""(g) Bounces through ParaView: GIBounces, GIBounceThreshold, GIPreviousVPLOnly.

Shows the Cornell scene with the Point Cloud GI representation, indirect light only
(GIDirect off), and checks that the properties reach the pass: more bounces give a
brighter image (bounce 1 < 2 < 3), the direct + previous transport gives about the same
image as the default previous-VPL-only chain (within 10% of the mean), and values out of
the documented range are clamped (GIBounces 20 renders as 8). GICacheIndirectLight (on by
default) reaches the pass: per-point and per-pixel indirect light differ pixel by pixel but
agree in the mean within 2%.
"""
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src, view, display = t.cornell_scene()
for name in ["GIBounces", "GIBounceThreshold", "GIPreviousVPLOnly"]:
    t.check(display.GetProperty(name) is not None, "property %s exists" % name)
t.check(display.GIBounces == 3, "GIBounces defaults to 3 (got %s)" % display.GIBounces)
t.check(display.GIPreviousVPLOnly == 1, "GIPreviousVPLOnly defaults to on")
display.GIDirect = 0
display.GIBounceThreshold = 0.0
means = []
for k in (1, 2, 3):
    display.GIBounces = k
    img = t.grab(view, t.out_path(args, "bounces%d" % k))
    means.append(float(img.mean()))
t.check(means[0] < means[1] < means[2],
        "more bounces give more indirect light (image means %s)" % ", ".join("%.1f" % m for m in means))
display.GIPreviousVPLOnly = 0
full = float(t.grab(view, t.out_path(args, "bounces3_full")).mean())
t.check(abs(full / means[2] - 1.0) < 0.10,
        "direct + previous transport agrees with the chain (mean %.1f vs %.1f)" % (full, means[2]))
display.GIPreviousVPLOnly = 1
display.GIBounces = 8
eight = t.grab(view, t.out_path(args, "bounces8"))
display.GIBounces = 20
twenty = t.grab(view, t.out_path(args, "bounces20"))
t.check(eight.shape == twenty.shape and abs(eight.astype(float) - twenty.astype(float)).max() == 0,
        "GIBounces 20 renders exactly as 8 (the representation clamps to the documented 0-8)")
display.GIBounces = 3
t.check(display.GetProperty("GICacheIndirectLight") is not None, "property GICacheIndirectLight exists")
t.check(display.GICacheIndirectLight == 1, "GICacheIndirectLight defaults to on")
perPoint = t.grab(view, t.out_path(args, "cache_on")).astype(float)
display.GICacheIndirectLight = 0
perPixel = t.grab(view, t.out_path(args, "cache_off")).astype(float)
t.check(abs(perPoint - perPixel).max() > 0, "GICacheIndirectLight reaches the pass (the images differ)")
t.check(abs(perPoint.mean() / perPixel.mean() - 1.0) < 0.02,
        "per-point and per-pixel indirect light agree in the mean (%.2f vs %.2f)"
        % (perPoint.mean(), perPixel.mean()))
t.finish(displays=[display], views=[view], sources=[src])
