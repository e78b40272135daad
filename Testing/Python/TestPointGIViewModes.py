"""(k) View modes the GI pass cannot run under: GI steps aside with a warning and comes back.

The GI pass sits between ParaView's camera pass and its default pass. When the view's chain
is another one, the representation leaves GI off in that view, prints one warning naming
the pass it found, and lets ParaView draw the points as plain points; once the chain is
back, GI is back. Checked through the view's value pass (vtkPVRenderView's
BeginValuePassForRendering, ParaView's value capture, which replaces the camera pass's
delegate): the warning text is printed once, the chain holds no GI pass, GIPassState reports
the pass not installed, and after EndValuePassForRendering the GI image is the first one
again. (The value image itself lacks the GI points: vtkValuePass skips a composite mapper
that has never drawn, see the note below.)

ParaView 5.11's ambient occlusion (view UseAmbientOcclusion) is the renderer's SSAO inside
the default pass, so it does not change the chain: GI stays on, the GI pixels are unchanged
and only the non-GI sphere gets ambient occlusion; no GI warning. Ray tracing
(EnableRayTracing): in a ParaView without OSPRay (Debian's) ParaView refuses it with its own
warning and GI stays on; with OSPRay the chain has no camera pass and GI must warn and step
aside (checked when available).
"""
import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

GI_WARNING = "Point Cloud GI: global illumination is off in this view"

src, view, display = t.cornell_scene()
sphere = Sphere(Center=[0.55, 1.35, 0.2], Radius=0.12, ThetaResolution=24, PhiResolution=24)
sdisp = Show(sphere, view)
sdisp.DiffuseColor = [0.0, 0.0, 1.0]
sdisp.AmbientColor = [0.0, 0.0, 1.0]
with t.CaptureOutput() as out:
    gi = t.grab(view, t.out_path(args, "modes_gi")).astype(float)
t.check(GI_WARNING not in out.text, "no GI warning in the plain view")
t.check_lit(gi, "GI image")
t.check(t.pass_chain(view) == ["vtkCameraPass", "vtkPointGIPass"], "GI pass in the chain: %s" % t.pass_chain(view))
blue = gi[:, :, 2] - np.maximum(gi[:, :, 0], gi[:, :, 1]) > 20
t.check(50 < blue.sum() < 2000, "the blue non-GI sphere shows (%d blue pixels)" % blue.sum())
# The sphere's pixels, grown by 3 pixels: SSAO darkens around its silhouette too.
ys, xs = blue.nonzero()
near = np.zeros(blue.shape, bool)
near[max(ys.min() - 3, 0):ys.max() + 4, max(xs.min() - 3, 0):xs.max() + 4] = True

# ---------------------------------------------------------------- ambient occlusion
with t.CaptureOutput() as out:
    view.UseAmbientOcclusion = 1
    ao = t.grab(view, t.out_path(args, "modes_ao")).astype(float)
st = t.pass_state(display)
chain = t.pass_chain(view)
dgi = float(np.abs(ao - gi)[~near].max())
dsphere = float(np.abs(ao - gi)[near].mean())
print("ambient occlusion on: chain %s, pass state %s; max |diff| off the sphere %.1f, mean |diff| on it %.2f"
      % (chain, st, dgi, dsphere))
t.check(GI_WARNING not in out.text, "ambient occlusion on: no GI warning (5.11's SSAO runs inside the default pass)")
t.check(chain[-1] == "vtkPointGIPass" and st["installed"] == 1 and st["ran_gi"] == 1,
        "ambient occlusion on: GI stays on")
t.check(dgi == 0, "ambient occlusion on: the GI pixels are unchanged (max |diff| %.1f)" % dgi)
t.check(dsphere > 0.5, "ambient occlusion on: it does apply to the non-GI sphere (mean |diff| %.2f)" % dsphere)
view.UseAmbientOcclusion = 0
back = t.grab(view, t.out_path(args, "modes_ao_off")).astype(float)
t.check(np.abs(back - gi).max() == 0, "ambient occlusion off: the first image again")

# ---------------------------------------------------------------- ray tracing
with t.CaptureOutput() as out:
    view.EnableRayTracing = 1
    rt = t.grab(view, t.out_path(args, "modes_raytracing")).astype(float)
    chain = t.pass_chain(view)
    st = t.pass_state(display)
text = out.text
print("ray tracing on: chain %s, pass state %s; output: %s" % (chain, st, text.strip().replace("\n", " | ")))
if "Refusing to enable OSPRay" in text:
    print("note: this ParaView has no OSPRay; ray tracing is refused by ParaView itself")
    t.check(GI_WARNING not in text and chain[-1] == "vtkPointGIPass" and np.abs(rt - gi).max() == 0,
            "ray tracing refused by ParaView: GI stays on with the same image")
else:
    t.check(text.count(GI_WARNING) == 1, "ray tracing on: one GI warning")
    t.check("vtkPointGIPass" not in chain and st["installed"] == 0, "ray tracing on: no GI pass in the chain")
    t.check(np.abs(rt - gi).mean() > 1.0, "ray tracing on: the image is not the GI image")
view.EnableRayTracing = 0
back = t.grab(view, t.out_path(args, "modes_raytracing_off")).astype(float)
t.check(t.pass_chain(view)[-1] == "vtkPointGIPass" and np.abs(back - gi).max() == 0,
        "ray tracing off: GI and the first image again")

# ---------------------------------------------------------------- value pass
pv = view.GetClientSideObject()
with t.CaptureOutput() as out:
    began = pv.BeginValuePassForRendering(0, "albedo", 0)  # 0: point data
    Render(view)
    chain = t.pass_chain(view)
    st = t.pass_state(display)
    values = pv.GrabValuePassResult()
    Render(view)  # a second frame: no second warning
text = out.text
print("value pass: chain %s, pass state %s" % (chain, st))
print("output: %s" % text.strip().replace("\n", " | "))
t.check(began, "BeginValuePassForRendering")
t.check(text.count(GI_WARNING) == 1 and "vtkValuePass" in text,
        "value pass: one warning naming the pass found (%d)" % text.count(GI_WARNING))
t.check(chain == ["vtkCameraPass", "vtkValuePass"] and st["installed"] == 0,
        "value pass: GI is out of the chain")
from vtkmodules.util.numpy_support import vtk_to_numpy
v = vtk_to_numpy(values) if values is not None else np.zeros(0)
fin = v[np.isfinite(v)]
print("value image: %d values, %d finite, range [%.3f, %.3f]" % (v.size, fin.size,
      fin.min() if fin.size else 0, fin.max() if fin.size else 0))
# Not asserted: the GI points are missing from the value image (0 finite values here, 27,350
# of 30,000 for the same points shown as Points). vtkValuePass reads the array from the
# composite mapper's last rendered blocks, and the GI actor's mapper has never drawn (the GI
# pass drew its points), so vtkValuePass skips the actor. A known limitation (report, issue 15).
print("note: value image of the GI points: %d finite values (known limitation, see comment)" % fin.size)
pv.EndValuePassForRendering()
with t.CaptureOutput() as out:
    after = t.grab(view, t.out_path(args, "modes_value_pass_ended")).astype(float)
st = t.pass_state(display)
t.check(GI_WARNING not in out.text and st["installed"] == 1 and t.pass_chain(view)[-1] == "vtkPointGIPass",
        "value pass ended: GI back in the chain")
t.check(np.abs(after - gi).max() == 0, "value pass ended: the first GI image again")

t.finish(displays=[display, sdisp], views=[view], sources=[src, sphere])
