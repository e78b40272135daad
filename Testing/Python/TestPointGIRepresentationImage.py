"""(a) The "Point Cloud GI" representation renders the Cornell scene like its baseline.

Loads the plugin, creates the built-in Cornell scene (PointGIScene source), shows it
with the Point Cloud GI representation and the scene's spot light, changes
properties (GIExposure, GILightIntensity, GIToneMapping) and compares a 200x150
screenshot with Testing/Data/Baseline/TestPointGIRepresentationImage.png.
GIClipSplatsAtEdges (advanced, on by default) reaches the pass: whole disks give another image.
"""
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src, view, display = t.cornell_scene()

# Every documented property is there and settable by name.
for name in ["GILightMode", "GILightPosition", "GILightFocalPoint", "GILightCutoffAngle",
             "GILightBeamAngle", "GILightIntensity", "GILightColor", "GIShadows",
             "GIShadowMapResolution", "GIShadowBias", "GIExposure", "GIToneMapping",
             "GIAlbedoArray", "GISplatScale", "GIRadiusArray"]:
    t.check(display.GetProperty(name) is not None, "property %s exists" % name)
t.check(display.GILightMode == "Explicit", "GILightMode takes enumeration text")

dim = t.grab(view, t.out_path(args, "gi_default"))
t.check_lit(dim, "GI image")
t.check(t.gi_pass_count(view) == 1, "one vtkPointGIPass in the view's chain: %s" % t.pass_chain(view))

display.GIExposure = 1.5
display.GILightIntensity = 14.0
bright = t.grab(view, t.out_path(args, "gi_brighter"))
t.check(float(bright.mean()) > float(dim.mean()) + 5.0,
        "more exposure and intensity give a brighter image (mean %.1f > %.1f)" % (bright.mean(), dim.mean()))
display.GIToneMapping = "Reinhard"
img = t.grab(view, t.out_path(args, "TestPointGIRepresentationImage"))
t.check_lit(img, "GI image after property changes")
t.check(abs(float(img.mean()) - float(bright.mean())) > 1.0,
        "the tone-mapping operator changes the image (mean %.1f vs %.1f)" % (img.mean(), bright.mean()))
t.compare_baseline(args, t.out_path(args, "TestPointGIRepresentationImage"),
                   "TestPointGIRepresentationImage")
t.check(display.GetProperty("GIClipSplatsAtEdges") is not None, "property GIClipSplatsAtEdges exists")
t.check(display.GIClipSplatsAtEdges == 1, "GIClipSplatsAtEdges defaults to on")
display.GIClipSplatsAtEdges = 0
whole = t.grab(view, t.out_path(args, "gi_whole_disks"))
t.check(whole.shape == img.shape and abs(whole.astype(float) - img.astype(float)).max() > 0,
        "GIClipSplatsAtEdges reaches the pass (whole disks give another image)")
display.GIClipSplatsAtEdges = 1

t.finish(displays=[display], views=[view], sources=[src])
