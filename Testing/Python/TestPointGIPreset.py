"""(f) GIPreset: the Fast / Balanced / Quality presets reach the view's GI pass with the values
documented in Rendering/vtkPointGIPreset.h; while a preset is chosen it wins over the
individual properties it covers, and Custom hands them back. Also: the Cornell Glossy scene
of the PointGI Scene source carries the per-point specular and shininess arrays.
"""
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

# The documented table (vtkPointGIPreset.h): Bounces, VPLs, Interleave, ISM, PullPush, ShadowMap
PRESETS = {
    "Fast": (1, 64, 4, 32, 2, 512),
    "Balanced": (2, 256, 4, 32, 2, 1024),
    "Quality": (3, 1024, 4, 64, 2, 1024),
}


def applied(display):
    """The preset-covered settings as the view's GI pass holds them (information-only property
    GIAppliedSettings of the Point Cloud GI sub-representation)."""
    display.UpdatePropertyInformation()
    return tuple(int(v) for v in display.GetPropertyValue("GIAppliedSettings"))


src = PointGIScene(Scene="Cornell", NumberOfPoints=20000, Seed=1)
view = t.make_view([120, 90])
t.cornell_camera(view)
display = Show(src, view)
t.cornell_gi(display)
display.GIVPLs = 32
display.GIBounces = 1
display.GIInterleave = 2
Render(view)
t.check(display.GIPreset == "Custom", "GIPreset defaults to Custom")
t.check(applied(display)[:3] == (1, 32, 2), "Custom: the individual properties apply %s" % (applied(display),))

for name, want in PRESETS.items():
    display.GIPreset = name
    img = t.grab(view, t.out_path(args, "preset_" + name.lower()))
    got = applied(display)
    t.check(got == want, "%s sets Bounces, VPLs, Interleave, ISM, PullPush, ShadowMap = %s (got %s)" % (name, want, got))
    t.check_lit(img, "GI image with preset %s" % name)

# A preset wins over the properties it covers; Custom gives them back.
display.GIPreset = "Fast"
display.GIVPLs = 512
Render(view)
t.check(applied(display)[1] == 64, "with Fast, GIVPLs = 512 does not fight the preset")
display.GIPreset = "Custom"
Render(view)
t.check(applied(display)[:3] == (1, 512, 2), "back to Custom: the individual properties apply again %s"
        % (applied(display),))

glossy = PointGIScene(Scene="Cornell Glossy", NumberOfPoints=5000, Seed=1)
glossy.UpdatePipeline()
pd = glossy.PointData
t.check("specular" in pd.keys() and "shininess" in pd.keys(), "Cornell Glossy has specular and shininess arrays")
t.check(abs(pd["specular"].GetRange()[1] - 0.5) < 1e-6 and abs(pd["shininess"].GetRange()[1] - 30) < 1e-6,
        "glossy box ks 0.5, shininess 30 (ranges %s, %s)" % (pd["specular"].GetRange(), pd["shininess"].GetRange()))

t.finish(displays=[display], views=[view], sources=[glossy, src])
