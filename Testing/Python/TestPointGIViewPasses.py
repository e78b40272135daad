"""(e) The view's FXAA and tone-mapping toggles keep working with Point Cloud GI.

ParaView rebuilds its pass chain (vtkPVSynchronizedRenderer::SetupPasses) when
FXAA or tone mapping is toggled; the GI pass must be re-inserted under the new
camera pass each time and the image must stay lit. With the view's tone mapping
on, the GI pass hands over linear radiance (its own tone mapping off) so the
image is tone-mapped once.
"""
import numpy as np
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src, view, display = t.cornell_scene()

plain = t.grab(view, t.out_path(args, "passes_plain"))
t.check_lit(plain, "GI image")

view.UseFXAA = 1
fxaa = t.grab(view, t.out_path(args, "passes_fxaa"))
chain = t.pass_chain(view)
print("FXAA chain:", chain)
# ParaView 5.11 (builtin) applies FXAA alone through the renderer's own FXAA
# filter (after the pass chain), and as a vtkOpenGLFXAAPass at the top of the
# chain when an image-processing pass (tone mapping) is on.
ren = view.GetClientSideObject().GetRenderer()
t.check(chain[-1] == "vtkPointGIPass", "GI pass still under the camera pass with FXAA on")
t.check("vtkOpenGLFXAAPass" in chain or ren.GetUseFXAA() or view.GetClientSideObject().GetUseFXAA(),
        "FXAA is on (chain %s, renderer FXAA %s)" % (chain, ren.GetUseFXAA()))
t.check_lit(fxaa, "GI image with FXAA")

view.UseToneMapping = 1
both = t.grab(view, t.out_path(args, "passes_fxaa_tonemapping"))
chain = t.pass_chain(view)
print("FXAA + tone mapping chain:", chain)
t.check(chain == ["vtkOpenGLFXAAPass", "vtkToneMappingPass", "vtkCameraPass", "vtkPointGIPass"],
        "GI pass under the rebuilt FXAA -> tone mapping -> camera chain")
t.check_lit(both, "GI image with FXAA and tone mapping")

view.UseFXAA = 0
tm = t.grab(view, t.out_path(args, "passes_tonemapping"))
chain = t.pass_chain(view)
print("tone mapping chain:", chain)
t.check(chain[0] == "vtkToneMappingPass" and chain[-1] == "vtkPointGIPass", "GI pass under tone mapping alone")
t.check_lit(tm, "GI image with tone mapping")
# Tone-mapped once: not washed out (a second sRGB/tone curve on top would lift the mean a lot).
t.check(float(tm.mean()) < float(plain.mean()) * 1.6 + 10.0,
        "view tone mapping does not double-tone-map (mean %.1f vs %.1f)" % (tm.mean(), plain.mean()))

view.UseToneMapping = 0
back = t.grab(view, t.out_path(args, "passes_back"))
chain = t.pass_chain(view)
t.check(chain == ["vtkCameraPass", "vtkPointGIPass"], "plain chain with GI again: %s" % chain)
delta = float(np.abs(back.astype(float) - plain.astype(float)).mean())
t.check(delta < 1.0, "toggling both off gives the first image again (mean |diff| %.2f)" % delta)

t.finish(displays=[display], views=[view], sources=[src])
