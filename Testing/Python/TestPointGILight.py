"""(i) The light properties take effect: GILightColor, GIShadows, GIShadowBias, and the
"Follow view's first spot light" mode.

The Plane scene of the PointGI Scene source (a 4 x 4 floor, albedo 0.5, and a 0.4 x 0.4
occluder square 0.5 above it at x = 0.6), lit by its own spot from (0, 2, 0) straight down,
seen obliquely from +x so the occluder's shadow on the floor (centred at x = 0.8: the
occluder's centre projected from the light) is in view. Tone mapping Clamp, so 8-bit values
decode back to linear radiance with the sRGB curve (t.srgb_to_linear).

- Light colour (1, 0.5, 0.25): the red channel is unchanged against white; green / red and
  blue / red in linear radiance are 0.5 and 0.25 (within 0.03); colour (1, 0, 0) leaves no
  green or blue at all.
- Shadows: with shadows the shadow's centre is dark (indirect light only: < 0.15 of the lit
  floor beside it); GIShadows off lights it like the floor beside it (> 0.8).
- Shadow bias: GIShadowBias 100 (the maximum, texels) lifts the shadow (> 0.8 of the lit
  floor); the default 1.5 keeps it.
- Follow mode, on the Cornell box: a positional spot added to the view (AddLight) where the
  scene's spot is gives the image of Explicit mode with the same light (mean |diff| < 0.5,
  and GILastLight reports the light's position, cone, and Intensity x GILightIntensity);
  moving it moves the GI light; dimming it darkens the image by the factor; its colour is
  used (GILightColor ignored); switched off, the GI light falls back to Automatic.
"""
import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

# ---------------------------------------------------------------- Plane scene
src = PointGIScene(Scene="Plane", NumberOfPoints=20000, Seed=1)
view = t.make_view()
view.CameraPosition = [3.0, 3.0, 0.0]
view.CameraFocalPoint = [0.5, 0.0, 0.0]
view.CameraViewUp = [-1.0, 1.0, 0.0]
view.CameraViewAngle = 45.0
display = Show(src, view)
t.explicit_spot_gi(display, [0.0, 2.0, 0.0], [0.0, 0.0, 0.0], 40.0, 25.0, 5.0)
display.GIToneMapping = "Clamp"

SHADOW = [0.8, 0.0, 0.0]   # centre of the occluder's shadow on the floor
BESIDE = [0.8, 0.0, 0.6]   # lit floor beside it, same distance from the light's axis
OPEN = [-0.5, 0.0, 0.0]    # lit floor on the other side


def lum(img, xyz):
    return float(t.srgb_to_linear(t.window(img, view, xyz)).mean())


white = t.grab(view, t.out_path(args, "light_white"))
t.check_lit(white, "Plane GI image", min_fraction=0.3, min_mean=10.0)
s0, b0 = lum(white, SHADOW), lum(white, BESIDE)
print("shadows on: shadow %.4f, beside %.4f (linear)" % (s0, b0))
t.check(b0 > 0.05 and s0 < 0.15 * b0,
        "with shadows the occluder's shadow is dark (%.4f < 0.15 x lit floor %.4f)" % (s0, b0))

# Light colour.
lit = (white.max(axis=2) > 20) & (white.max(axis=2) < 250)
t.check(lit.sum() > 2000, "enough unsaturated lit pixels to measure colour (%d)" % lit.sum())
display.GILightColor = [1.0, 0.5, 0.25]
col = t.grab(view, t.out_path(args, "light_color")).astype(float)
lw = t.srgb_to_linear(white[lit])
lc = t.srgb_to_linear(col[lit])
red_ratio = lc[:, 0].mean() / lw[:, 0].mean()
g_r = lc[:, 1].mean() / lc[:, 0].mean()
b_r = lc[:, 2].mean() / lc[:, 0].mean()
print("colour (1, 0.5, 0.25): red / white red %.4f, green / red %.4f, blue / red %.4f" % (red_ratio, g_r, b_r))
t.check(abs(red_ratio - 1.0) < 0.02, "the red channel is the white light's (ratio %.4f)" % red_ratio)
t.check(abs(g_r - 0.5) < 0.03, "green / red = 0.5 in linear radiance (%.4f)" % g_r)
t.check(abs(b_r - 0.25) < 0.03, "blue / red = 0.25 in linear radiance (%.4f)" % b_r)
display.GILightColor = [1.0, 0.0, 0.0]
red = t.grab(view, t.out_path(args, "light_red")).astype(float)
print("colour (1, 0, 0): channel maxima %s, red mean %.2f (white %.2f)"
      % (red.reshape(-1, 3).max(axis=0), red[:, :, 0].mean(), white[:, :, 0].mean()))
t.check(red[:, :, 1].max() == 0 and red[:, :, 2].max() == 0 and abs(red[:, :, 0].mean() - white[:, :, 0].mean()) < 0.5,
        "a red light leaves no green or blue and the red channel unchanged")
display.GILightColor = [1.0, 1.0, 1.0]

# Shadows off.
display.GIShadows = 0
noshadow = t.grab(view, t.out_path(args, "light_noshadow"))
s1, b1 = lum(noshadow, SHADOW), lum(noshadow, BESIDE)
print("shadows off: shadow %.4f, beside %.4f" % (s1, b1))
t.check(s1 > 0.8 * b1 and s1 > 5 * max(s0, 1e-3),
        "GIShadows off lights the shadowed floor (%.4f, lit floor %.4f, with shadows %.4f)" % (s1, b1, s0))
t.check(abs(lum(noshadow, OPEN) / lum(white, OPEN) - 1.0) < 0.02,
        "GIShadows off leaves the open floor as it was")
display.GIShadows = 1

# Shadow bias.
display.GIShadowBias = 100.0
biased = t.grab(view, t.out_path(args, "light_bias100"))
s2, b2 = lum(biased, SHADOW), lum(biased, BESIDE)
print("shadow bias 100: shadow %.4f, beside %.4f" % (s2, b2))
t.check(s2 > 0.8 * b2, "GIShadowBias 100 texels lifts the shadow off the floor (%.4f vs %.4f)" % (s2, b2))
display.GIShadowBias = 1.5
again = t.grab(view, t.out_path(args, "light_bias_default"))
t.check(abs(again.astype(float) - white.astype(float)).max() == 0,
        "back to bias 1.5: the first image again")
Delete(display)
Delete(view)

# ---------------------------------------------------------------- Follow mode (Cornell)
FOLLOW = "Follow view's first spot light"
csrc, cview, cdisp = t.cornell_scene()
cdisp.GIToneMapping = "Clamp"
explicit = t.grab(cview, t.out_path(args, "follow_explicit")).astype(float)
t.check_lit(explicit, "Cornell, explicit light")
L = t.CORNELL_LIGHT

light = AddLight(view=cview)
light.Type = "Positional"
light.Coords = "Scene"
light.Position = L["position"]
light.FocalPoint = L["focal"]
light.ConeAngle = L["cutoff"]
light.Intensity = 1.0
light.DiffuseColor = [1.0, 1.0, 1.0]
cdisp.GILightMode = FOLLOW
cdisp.GILightIntensity = L["intensity"]  # Follow mode: a factor on the light's Intensity
cdisp.GILightColor = [0.0, 0.0, 1.0]     # ignored in Follow mode
follow = t.grab(cview, t.out_path(args, "follow_same")).astype(float)
got = t.last_light(cdisp)
want = list(L["position"]) + list(L["focal"]) + [L["cutoff"], L["beam"], L["intensity"]]
print("follow: GILastLight %s (want %s)" % (["%.3f" % v for v in got], want))
t.check(np.allclose(got, want, atol=1e-6), "Follow takes the view light's position, aim, cone and intensity")
d = float(np.abs(follow - explicit).mean())
t.check(d < 0.5, "Follow with the scene's spot gives the Explicit image (mean |diff| %.3f)" % d)

light.Position = [0.5, 1.9, 0.4]
moved = t.grab(cview, t.out_path(args, "follow_moved")).astype(float)
got = t.last_light(cdisp)
dm = float(np.abs(moved - follow).mean())
print("moved: GILastLight position %s, mean |diff| %.2f" % (got[:3], dm))
t.check(np.allclose(got[:3], [0.5, 1.9, 0.4], atol=1e-6) and dm > 2.0,
        "moving the view's light moves the GI light (mean |diff| %.2f)" % dm)
light.Position = L["position"]

light.Intensity = 0.5
dim = t.grab(cview, t.out_path(args, "follow_dim")).astype(float)
ratio = t.srgb_to_linear(dim).mean() / t.srgb_to_linear(follow).mean()
print("dimmed to 0.5: linear mean ratio %.3f, GILastLight intensity %.3f" % (ratio, t.last_light(cdisp)[8]))
t.check(abs(t.last_light(cdisp)[8] - 0.5 * L["intensity"]) < 1e-6 and abs(ratio - 0.5) < 0.05,
        "dimming the view's light to 0.5 halves the GI image (linear mean ratio %.3f)" % ratio)
light.Intensity = 1.0

light.DiffuseColor = [1.0, 0.0, 0.0]
redf = t.grab(cview, t.out_path(args, "follow_red")).astype(float)
print("red view light: channel means %s" % redf.reshape(-1, 3).mean(axis=0))
t.check(redf[:, :, 1].max() == 0 and redf[:, :, 2].max() == 0 and redf[:, :, 0].mean() > 10,
        "Follow uses the view light's colour (red: no green, no blue) and ignores GILightColor")
light.DiffuseColor = [1.0, 1.0, 1.0]

light.Enable = 0
off = t.grab(cview, t.out_path(args, "follow_light_off")).astype(float)
got = t.last_light(cdisp)
print("view light switched off: GILastLight %s" % ["%.3f" % v for v in got])
t.check(not np.allclose(got[:3], L["position"], atol=1e-3) and np.abs(off - follow).mean() > 1.0,
        "with the view's light off, Follow falls back to the automatic light")
t.check_lit(off, "Follow fallback image", min_fraction=0.1, min_mean=5.0)

t.finish(displays=[cdisp], views=[cview], sources=[csrc, src])
