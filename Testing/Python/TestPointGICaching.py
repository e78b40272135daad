"""(h) What a ParaView frame skips gives the same image as a fresh view.

ParaView renders a view whenever anything changes, and again for a screenshot;
the GI pass keeps its light side, its camera G-buffer and its radiance across
frames and redoes only what a change needs (vtkPointGIPass::CacheLightStages,
CacheCameraGBuffer; the stage counters are checked in C++ by
TestPointGILightCache). Through the Point Cloud GI representation, each change
in turn: nothing (the frame only re-composes), the light's intensity
(GILightIntensity: light side recomputed, camera G-buffer kept), a camera move
(light side kept), the exposure (GIExposure: only re-composed). After each, the
view's image must equal that of a new view showing the same state (a new GI
pass with nothing cached), and the change must show (brighter, moved, darker).
GICacheCameraGBuffer gives the same image on or off; that it reaches the pass is read from
the pass's stage counters (information property GIPassState): after a light-only change
the camera G-buffer stage ran again with it off, and did not with it on.
The per-point indirect cache (GICacheIndirectLight) is off in both: by design a
moved camera shows the light points got in the views they were first seen in,
within a few percent of a fresh frame (TestPointGIIndirectCache).
"""
import pointgi_pvtest as t
from paraview.simple import *

args = t.parse_args()
t.load_plugin(args, globals())

src, view, display = t.cornell_scene()
display.GICacheIndirectLight = 0


def fresh(name):
    """The same state in a new view: its GI pass has nothing cached."""
    v = t.make_view()
    cam, c = view.GetActiveCamera(), v.GetActiveCamera()
    c.SetPosition(cam.GetPosition())
    c.SetFocalPoint(cam.GetFocalPoint())
    c.SetViewUp(cam.GetViewUp())
    c.SetViewAngle(cam.GetViewAngle())
    d = Show(src, v)
    t.cornell_gi(d)
    d.GICacheIndirectLight = 0
    d.GILightIntensity = display.GILightIntensity
    d.GIExposure = display.GIExposure
    img = t.grab(v, t.out_path(args, "caching_fresh_" + name)).astype(float)
    Delete(d)
    Delete(v)
    return img


def step(name, change):
    change()
    img = t.grab(view, t.out_path(args, "caching_" + name)).astype(float)
    ref = fresh(name)
    diff = abs(img - ref).max()
    t.check(img.shape == ref.shape and diff == 0,
            "%s: the view's image equals a fresh view's (max difference %g)" % (name, diff))
    return img


first = step("first", lambda: None)
t.check_lit(first, "GI image")
same = step("unchanged", lambda: None)
t.check(abs(same - first).max() == 0, "a render with nothing changed gives the same image")
I0 = display.GILightIntensity


def brighter():
    display.GILightIntensity = 2.0 * I0


light = step("light_intensity", brighter)
t.check(light.mean() > first.mean() * 1.1, "twice the intensity gives a brighter image (%.1f vs %.1f)"
        % (light.mean(), first.mean()))


def orbit():
    view.GetActiveCamera().Azimuth(8.0)


moved = step("camera_moved", orbit)
t.check(abs(moved - light).max() > 0, "the moved camera shows another image")
E0 = display.GIExposure


def exposure():
    display.GIExposure = 0.5 * E0


darker = step("exposure", exposure)
t.check(darker.mean() < moved.mean(), "half the exposure gives a darker image (%.1f vs %.1f)"
        % (darker.mean(), moved.mean()))
t.check(display.GetProperty("GICacheCameraGBuffer") is not None and display.GICacheCameraGBuffer == 1,
        "GICacheCameraGBuffer exists and defaults to on")
display.GICacheCameraGBuffer = 0
uncached = t.grab(view, t.out_path(args, "caching_camera_cache_off")).astype(float)
t.check(abs(uncached - darker).max() == 0, "GICacheCameraGBuffer off gives the same image")

# The same image either way, so the setting is checked where it acts: the pass's stage
# counters (GIPassState). A light-only change re-renders the light G-buffer; the camera
# G-buffer stage runs again only with the cache off.
st0 = t.pass_state(display)
print("cache off, before the light change:", st0)
t.check(st0["installed"] == 1 and st0["cache_camera"] == 0, "GICacheCameraGBuffer 0 reaches the pass")
display.GILightIntensity = 1.5 * I0
t.grab(view, t.out_path(args, "caching_camera_cache_off_light"))
st1 = t.pass_state(display)
print("cache off, after the light change:", st1)
t.check(st1["light_gbuffer_runs"] > st0["light_gbuffer_runs"], "the light change re-ran the light G-buffer")
t.check(st1["camera_gbuffer_runs"] > st0["camera_gbuffer_runs"] and st1["reused_camera"] == 0,
        "cache off: a light-only change re-runs the camera G-buffer (%d -> %d runs)"
        % (st0["camera_gbuffer_runs"], st1["camera_gbuffer_runs"]))
display.GICacheCameraGBuffer = 1
t.grab(view, t.out_path(args, "caching_camera_cache_on"))
st2 = t.pass_state(display)
t.check(st2["cache_camera"] == 1, "GICacheCameraGBuffer 1 reaches the pass")
display.GILightIntensity = 0.75 * I0
t.grab(view, t.out_path(args, "caching_camera_cache_on_light"))
st3 = t.pass_state(display)
print("cache on, before / after a light change:", st2, st3)
t.check(st3["light_gbuffer_runs"] > st2["light_gbuffer_runs"], "the light change re-ran the light G-buffer")
t.check(st3["camera_gbuffer_runs"] == st2["camera_gbuffer_runs"] and st3["reused_camera"] == 1,
        "cache on: a light-only change keeps the camera G-buffer (%d -> %d runs)"
        % (st2["camera_gbuffer_runs"], st3["camera_gbuffer_runs"]))
t.finish(displays=[display], views=[view], sources=[src])
