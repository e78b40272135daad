"""(d) Two render views side by side each get their own GI pass and both render lit images.

Also: two GI representations in one view share one pass, and removing the GI
representation from one view leaves the other view's pass working.
"""
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src = t.cornell_source()
layout = CreateLayout("PointGI two views")
v1 = t.make_view()
v2 = t.make_view()
AssignViewToLayout(view=v1, layout=layout, hint=0)
AssignViewToLayout(view=v2, layout=layout, hint=0)
for v in (v1, v2):
    t.cornell_camera(v)
# A different viewpoint in the second view.
v2.CameraPosition = [0.3, 1.2, 1.4]

d1 = Show(src, v1)
t.cornell_gi(d1)
d2 = Show(src, v2)
t.cornell_gi(d2)
d2.GIExposure = 2.0

i1 = t.grab(v1, t.out_path(args, "twoviews_1"))
i2 = t.grab(v2, t.out_path(args, "twoviews_2"))
t.check_lit(i1, "view 1")
t.check_lit(i2, "view 2")
t.check(t.gi_pass_count(v1) == 1 and t.gi_pass_count(v2) == 1, "each view has one GI pass")
r1 = v1.GetClientSideObject().GetRenderer()
r2 = v2.GetClientSideObject().GetRenderer()
p1 = r1.GetPass()
while p1.GetClassName() != "vtkCameraPass":
    p1 = p1.GetDelegatePass()
p2 = r2.GetPass()
while p2.GetClassName() != "vtkCameraPass":
    p2 = p2.GetDelegatePass()
t.check(p1.GetDelegatePass().GetAddressAsString("vtkObject") != p2.GetDelegatePass().GetAddressAsString("vtkObject"),
        "the two views' GI passes are different objects")

# Two GI representations in one view share one pass.
src2 = PointGIScene(Scene="Sphere", NumberOfPoints=5000)
xf = Transform(Input=src2)
xf.Transform.Scale = [0.2, 0.2, 0.2]
xf.Transform.Translate = [0.45, 0.9, 0.15]
d3 = Show(xf, v1)
# The most recently shown GI representation's light settings drive the
# shared pass: give it the room's spot (the automatic light of the combined
# bounds would sit outside the closed room).
t.cornell_gi(d3)
both = t.grab(v1, t.out_path(args, "twoviews_1_two_reps"))
t.check(t.gi_pass_count(v1) == 1, "two GI representations in one view share one GI pass")
t.check_lit(both, "view 1 with two GI representations")
Delete(d3)
Render(v1)
t.check(t.gi_pass_count(v1) == 1, "removing one of the two keeps the shared pass")

# Removing the GI representation from view 1 leaves view 2 working.
Delete(d1)
Render(v1)
t.check(t.gi_pass_count(v1) == 0, "view 1 has no GI pass after its GI representation is deleted")
again = t.grab(v2, t.out_path(args, "twoviews_2_after"))
t.check(t.gi_pass_count(v2) == 1, "view 2 keeps its GI pass")
t.check_lit(again, "view 2 after view 1's representation is deleted")

Delete(xf)
Delete(src2)
t.finish(displays=[d2], views=[v1, v2], sources=[src])
