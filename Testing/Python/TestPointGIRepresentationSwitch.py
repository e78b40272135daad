"""(b) Switching the representation type away from "Point Cloud GI" restores the view's passes.

Also: a non-GI representation in the same view is untouched (still drawn by
ParaView while GI is on), and hiding / re-showing re-installs the pass.
"""
import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src = t.cornell_source()
view = t.make_view()
t.cornell_camera(view)
original = t.pass_chain(view)
print("original chain:", original)

# A plain (non-GI) red sphere inside the room, in front of the camera.
sphere = Sphere(Center=[0.55, 1.35, 0.2], Radius=0.12, ThetaResolution=24, PhiResolution=24)
sdisp = Show(sphere, view)
sdisp.DiffuseColor = [1.0, 0.0, 0.0]
sdisp.AmbientColor = [1.0, 0.0, 0.0]

display = Show(src, view)
t.cornell_gi(display)
gi = t.grab(view, t.out_path(args, "switch_gi"))
chain_gi = t.pass_chain(view)
print("GI chain:", chain_gi)
t.check(chain_gi.count("vtkPointGIPass") == 1 and chain_gi[-1] == "vtkPointGIPass",
        "GI pass sits right under the camera pass")
t.check_lit(gi, "GI image")
red = (gi[:, :, 0] > 120) & (gi[:, :, 1] < 60) & (gi[:, :, 2] < 60)
t.check(red.sum() > 50, "the non-GI sphere is still drawn while GI is on (%d red pixels)" % red.sum())

display.SetRepresentationType("Surface")
surf = t.grab(view, t.out_path(args, "switch_surface"))
chain_surf = t.pass_chain(view)
print("Surface chain:", chain_surf)
t.check("vtkPointGIPass" not in chain_surf, "no vtkPointGIPass after switching to Surface")
t.check(chain_surf == original, "the view's own chain is back (%s)" % chain_surf)
delta = float(np.abs(surf.astype(float) - gi.astype(float)).mean())
t.check(delta > 5.0, "the Surface image differs from the GI image (mean |diff| %.1f)" % delta)

display.SetRepresentationType("Point Cloud GI")
again = t.grab(view, t.out_path(args, "switch_gi_again"))
t.check(t.gi_pass_count(view) == 1, "switching back re-installs exactly one GI pass")
delta2 = float(np.abs(again.astype(float) - gi.astype(float)).mean())
t.check(delta2 < 1.0, "switching back gives the same GI image (mean |diff| %.2f)" % delta2)

Hide(src, view)
Render(view)
t.check(t.gi_pass_count(view) == 0, "hiding the GI representation removes the pass")
Show(src, view)
Render(view)
t.check(t.gi_pass_count(view) == 1, "showing it again re-installs the pass")

t.finish(displays=[display, sdisp], views=[view], sources=[src, sphere])
