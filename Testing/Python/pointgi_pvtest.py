"""Shared helpers for PointGI's pvpython tests (Testing/Python/Test*.py).

Every test is run by ctest as

    pvpython TestXxx.py --plugin <PointGI.so> --baseline-dir <dir> --temp-dir <dir>
                        [--update-baselines]

(the whole ctest run is under Xvfb). Baselines are PNGs in Testing/Data/Baseline/;
with --update-baselines (or the environment variable POINTGI_UPDATE_BASELINES=1)
the rendered image is written as the new baseline and the comparison passes;
look at it before committing it. A missing baseline is a failure (the image is
left in the temp dir).

Image comparison: the project's own (Testing/Image/PointGIImageCompare.h, through
the pointgi-image-compare tool next to pointgi-render): per-channel means within
1.5%, the means of 4 x 4 tiles within 4%, relative RMSE under 0.02. VTK 9.2's
vtkImageDifference ignores per-channel differences under its threshold, so it
passed an image 15% too dark; this comparison fails for an image 10% darker or
brighter, mirrored, or with a bounce fewer (the mutation tests check it). On
llvmpipe a re-run gives the identical image.
"""
import argparse
import os
import sys

import numpy as np

from paraview import servermanager
import paraview.simple as pvs
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

SIZE = [200, 150]

# The Cornell scene of vtkPointGISceneSource (Rendering/vtkPointGISceneSource.h).
CORNELL_CAMERA = dict(position=[0.0, 1.0, 1.45], focal=[0.0, 1.0, -1.5], up=[0.0, 1.0, 0.0], angle=55.0)
CORNELL_LIGHT = dict(position=[0.0, 1.95, 0.0], focal=[0.0, 0.0, 0.0], cutoff=50.0, beam=40.0, intensity=10.0)


def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True, help="absolute path of PointGI.so")
    ap.add_argument("--baseline-dir", default="", help="absolute path of Testing/Data/Baseline")
    ap.add_argument("--temp-dir", default="", help="where rendered images are written")
    ap.add_argument("--update-baselines", action="store_true")
    args = ap.parse_args()
    if os.environ.get("POINTGI_UPDATE_BASELINES", "") not in ("", "0"):
        args.update_baselines = True
    if args.temp_dir:
        clean_temp_dir(args.temp_dir)
    return args


def clean_temp_dir(path):
    """Empty the test's temp dir (pointgi_tempdir.clean_temp_dir); fail when it cannot."""
    import pointgi_tempdir
    if not pointgi_tempdir.clean_temp_dir(path):
        fail("could not empty the temp dir %s" % path)


def load_plugin(args, ns):
    pvs.LoadPlugin(args.plugin, remote=False, ns=ns)
    # The plugin's source proxy ("PointGI Scene") for the helpers below too.
    if "PointGIScene" not in ns:
        fail("the plugin did not register the PointGIScene source")
    pvs.PointGIScene = ns["PointGIScene"]
    pvs._DisableFirstRenderCameraReset()


def fail(msg):
    print("FAILED: " + msg)
    sys.stdout.flush()
    sys.stderr.flush()
    # Leave without tearing down views and contexts in an arbitrary order
    # (that ends in GLXBadContext, pitfall 3, and hides the real message).
    os._exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    print("ok: " + msg)


def cornell_source(points=40000):
    return pvs.PointGIScene(Scene="Cornell", NumberOfPoints=points, Seed=1)


def make_view(size=SIZE):
    view = pvs.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def cornell_camera(view):
    view.CameraPosition = CORNELL_CAMERA["position"]
    view.CameraFocalPoint = CORNELL_CAMERA["focal"]
    view.CameraViewUp = CORNELL_CAMERA["up"]
    view.CameraViewAngle = CORNELL_CAMERA["angle"]
    view.CameraParallelProjection = 0


def explicit_spot_gi(display, position, focal, cutoff, beam, intensity):
    """Point Cloud GI with the scene's albedo array and an explicit spot light."""
    display.SetRepresentationType("Point Cloud GI")
    # A fixed exposure: these tests compare pictures across settings (the automatic
    # exposure is TestPointGIFirstPicture's and TestPointGIAutoExposure's).
    display.GIExposure = 1.0
    display.GIAlbedoArray = "albedo"
    display.GILightMode = "Explicit"
    display.GILightPosition = position
    display.GILightFocalPoint = focal
    display.GILightCutoffAngle = cutoff
    display.GILightBeamAngle = beam
    display.GILightIntensity = intensity


def cornell_gi(display):
    """Point Cloud GI with the scene's own spot light (explicit mode)."""
    explicit_spot_gi(display, CORNELL_LIGHT["position"], CORNELL_LIGHT["focal"],
                     CORNELL_LIGHT["cutoff"], CORNELL_LIGHT["beam"], CORNELL_LIGHT["intensity"])


def cornell_scene():
    """The Cornell source in a new view with the scene's camera, shown as Point Cloud GI."""
    src = cornell_source()
    view = make_view()
    cornell_camera(view)
    display = pvs.Show(src, view)
    cornell_gi(display)
    return src, view, display


def pass_chain(view):
    """Class names from the renderer's pass down to the camera pass's delegate."""
    ren = view.GetClientSideObject().GetRenderer()
    out = []
    p = ren.GetPass()
    while p is not None and len(out) < 16:
        out.append(p.GetClassName())
        getter = getattr(p, "GetDelegatePass", None)
        p = getter() if getter else None
    return out


def gi_pass_count(view):
    return pass_chain(view).count("vtkPointGIPass")


def grab(view, path):
    """Render and save a screenshot; return it as an (h, w, 3) uint8 array."""
    pvs.Render(view)
    pvs.SaveScreenshot(path, view, ImageResolution=list(view.ViewSize), TransparentBackground=0)
    return read_png(path)


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    return a[:, :, :3].copy()


def lit_fraction(img, level=24):
    """Fraction of pixels whose brightest channel exceeds level (of 255)."""
    return float((img.max(axis=2) > level).mean())


def check_lit(img, what, min_fraction=0.15, min_mean=8.0):
    frac = lit_fraction(img)
    mean = float(img.mean())
    print("%s: lit fraction %.3f, mean %.1f" % (what, frac, mean))
    check(frac >= min_fraction and mean >= min_mean,
          "%s is a lit, non-black image (lit fraction %.3f >= %.2f, mean %.1f >= %.1f)"
          % (what, frac, min_fraction, mean, min_mean))


def image_compare_tool(args):
    """The pointgi-image-compare executable: $POINTGI_IMAGE_COMPARE, else the build's bin/."""
    exe = os.environ.get("POINTGI_IMAGE_COMPARE", "")
    if exe:
        return exe
    d = os.path.dirname(os.path.abspath(args.plugin))
    while d and d != os.path.dirname(d):
        cand = os.path.join(d, "bin", "pointgi-image-compare")
        if os.path.exists(cand):
            return cand
        d = os.path.dirname(d)
    fail("pointgi-image-compare not found (set POINTGI_IMAGE_COMPARE)")


def compare_baseline(args, image_path, name):
    """Compare image_path with <baseline-dir>/<name>.png (see module doc); True when it matches."""
    import shutil
    import subprocess
    baseline = os.path.join(args.baseline_dir, name + ".png")
    if args.update_baselines:
        os.makedirs(args.baseline_dir, exist_ok=True)
        shutil.copyfile(image_path, baseline)
        print("WARNING: wrote baseline %s (look at it before committing)" % baseline)
        return True
    if not os.path.exists(baseline):
        check(False, "baseline %s exists (rendered image: %s; rerun with "
              "POINTGI_UPDATE_BASELINES=1 to create it)" % (baseline, image_path))
        return False
    r = subprocess.run([image_compare_tool(args), image_path, baseline],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(r.stdout.rstrip())
    check(r.returncode == 0, "%s matches its baseline %s" % (name, baseline))
    return r.returncode == 0


def out_path(args, name):
    d = args.temp_dir or os.getcwd()
    return os.path.join(d, name + ".png")


def world_to_pixel(view, xyz):
    """(column, row) of a world point in images from grab (rows bottom first, as VTK's display
    coordinates)."""
    ren = view.GetClientSideObject().GetRenderer()
    ren.SetWorldPoint(xyz[0], xyz[1], xyz[2], 1.0)
    ren.WorldToDisplay()
    p = ren.GetDisplayPoint()
    return int(round(p[0])), int(round(p[1]))


def window(img, view, xyz, r=3):
    """The (2r+1)^2 pixels around the image of world point xyz, as float (n, 3)."""
    c, rr = world_to_pixel(view, xyz)
    h, w = img.shape[:2]
    if not (r <= c < w - r and r <= rr < h - r):
        fail("world point %s maps to pixel (%d, %d), outside the %dx%d image" % (xyz, c, rr, w, h))
    return img[rr - r:rr + r + 1, c - r:c + r + 1].reshape(-1, img.shape[2]).astype(float)


def srgb_to_linear(a):
    """8-bit sRGB values to linear [0, 1] (the inverse of the GI pass's sRGB encoding)."""
    v = np.asarray(a, dtype=float) / 255.0
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def covered_fraction(img, background):
    """Fraction of pixels whose colour differs from the (uint8 RGB) background colour."""
    bg = np.array(background, dtype=float).reshape(1, 1, 3)
    return float((np.abs(img.astype(float) - bg).max(axis=2) > 2).mean())


def local_variation(img):
    """Mean absolute difference between horizontally and vertically adjacent pixels."""
    a = img.astype(float)
    return float(0.5 * (np.abs(np.diff(a, axis=0)).mean() + np.abs(np.diff(a, axis=1)).mean()))


def pass_state(display):
    """GIPassState of the view's GI pass after its last frame, as a dict (see PointGI.xml)."""
    display.UpdatePropertyInformation()
    v = [int(x) for x in display.GetPropertyValue("GIPassState")]
    keys = ["installed", "ran_gi", "cache_camera", "reused_camera", "camera_gbuffer_runs",
            "light_gbuffer_runs", "gi_points", "two_sided"]
    return dict(zip(keys, v))


def last_light(display):
    """GILastLight: position, focal point, cutoff, beam, intensity of the pass's last frame."""
    display.UpdatePropertyInformation()
    return [float(x) for x in display.GetPropertyValue("GILastLight")]


class CaptureOutput(object):
    """Collect what VTK warnings and errors print (vtkOutputWindow) inside a with-block.

    pvpython routes print() through vtkOutputWindow too: print nothing inside the block
    (it would land in .text); read .text after it."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
        self._cls = vtkOutputWindow
        self._orig = vtkOutputWindow.GetInstance()
        self._win = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self._win)
        self.text = ""
        return self

    def __exit__(self, *exc):
        self.text = self._win.GetOutput()
        self._cls.SetInstance(self._orig)
        return False


def finish(displays=(), views=(), sources=()):
    """Delete displays, then views, then sources (pitfall 3: GLXBadContext at exit)."""
    for d in displays:
        pvs.Delete(d)
    for v in views:
        pvs.Delete(v)
    for s in sources:
        pvs.Delete(s)
    print("PASSED")
    sys.stdout.flush()
