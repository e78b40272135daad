"""The first picture a newcomer gets, with default settings (issue: real data, right first picture).

Two doors, one check:

  pvpython TestPointGIFirstPicture.py --plugin PointGI.so --case CASE [--data FILE] --temp-dir DIR
      does only what a newcomer does in ParaView: OpenDataFile (or the PointGI Scene
      source), [a filter], Show, "Point Cloud GI", ResetCamera, Render, SaveScreenshot;
  pvpython TestPointGIFirstPicture.py --cli POINTGI --case CASE --data FILE --temp-dir DIR
      runs `./pointgi render FILE --out x.png` with its default camera and light.

The picture must be well exposed and lit (check_picture): of the pixels the data cover
(those that differ from the background), the mean luminance (Rec. 709, sRGB values) lies
in [0.2, 0.75], at most 3% are clipped white (> 0.98), at most 10% are black (< 0.02),
and the data cover at least 3% of the image. --colour also wants colour (the data's RGB,
or a colour map): the mean chroma (max - min of R, G, B) of the covered pixels at least 0.05.

Cases (the data the tests ship or download):
  autzen      autzen_trim.laz (laspy's test data: airborne LiDAR with RGB and a CRS)
  building    building.ply (CGAL's libcgal-demo data: an ASCII PLY scan with normals, no cells)
  cornell     the PointGI Scene source's Cornell room, seen from outside (ResetCamera)
  clip        autzen_trim.laz through Clip (an unstructured grid, half the tile)
  colormap    building.ply through Elevation, shown coloured by "Elevation" (a colour map)
  multiblock  building.ply and its Elevation output through Group Datasets (a multiblock dataset
              of two cell-less blocks)
"""
import argparse
import os
import subprocess
import sys

import numpy as np

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

import pointgi_tempdir

SIZE = [320, 240]


def fail(msg):
    print("FAILED: " + msg)
    sys.stdout.flush()
    os._exit(1)


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).astype(np.float64) / 255.0
    return a[:, :3].reshape(h, w, 3)


def check_picture(path, background, colour):
    """The checks above; returns the numbers, fails with a message."""
    a = read_png(path).reshape(-1, 3)
    bg = np.asarray(background, dtype=np.float64)
    covered = np.any(np.abs(a - bg) > 1.5 / 255.0, axis=1)
    frac = covered.mean()
    lum = a @ np.array([0.2126, 0.7152, 0.0722])
    c = covered
    stats = dict(covered=frac)
    if frac < 0.03:
        fail("%s: the data cover %.1f%% of the image (at least 3%% expected)" % (path, 100 * frac))
    stats["mean_luminance"] = lum[c].mean()
    stats["white"] = (lum[c] > 0.98).mean()
    stats["black"] = (lum[c] < 0.02).mean()
    stats["chroma"] = (a[c].max(axis=1) - a[c].min(axis=1)).mean()
    print("picture %s: %s" % (path, ", ".join("%s %.3f" % kv for kv in stats.items())))
    if not 0.2 <= stats["mean_luminance"] <= 0.75:
        fail("%s: mean luminance of the covered pixels %.3f outside [0.2, 0.75]" % (path, stats["mean_luminance"]))
    if stats["white"] > 0.03:
        fail("%s: %.1f%% of the covered pixels clipped white (at most 3%%)" % (path, 100 * stats["white"]))
    if stats["black"] > 0.10:
        fail("%s: %.1f%% of the covered pixels black (at most 10%%)" % (path, 100 * stats["black"]))
    if colour and stats["chroma"] < 0.05:
        fail("%s: grey picture (mean chroma %.3f, at least 0.05 for coloured data)" % (path, stats["chroma"]))
    return stats


def paraview_picture(args, out):
    import paraview.simple as pvs
    ns = globals()
    pvs.LoadPlugin(args.plugin, remote=False, ns=ns)
    if args.case == "cornell":
        src = ns["PointGIScene"](Scene="Cornell", NumberOfPoints=40000, Seed=1)
    else:
        src = pvs.OpenDataFile(args.data)
        if src is None:
            fail("ParaView could not open %s" % args.data)
        src.UpdatePipeline()  # its bounds, for the filters below
    if args.case == "clip":
        b = src.GetDataInformation().GetBounds()
        src = pvs.Clip(Input=src)
        src.ClipType = "Plane"
        src.ClipType.Origin = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        src.ClipType.Normal = [0.0, 1.0, 0.0]
    if args.case in ("colormap", "multiblock"):
        b = src.GetDataInformation().GetBounds()
        elevation = pvs.Elevation(Input=src, LowPoint=[0.0, 0.0, b[4]], HighPoint=[0.0, 0.0, b[5]])
        src = elevation if args.case == "colormap" else pvs.GroupDatasets(Input=[src, elevation])
    view = pvs.CreateView("RenderView")
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    display = pvs.Show(src, view)
    available = list(display.GetProperty("Representation").Available)
    if "Point Cloud GI" not in available:
        fail("'Point Cloud GI' is not offered for %s (%s); offered: %s" % (
            args.case, src.GetDataInformation().GetDataSetTypeAsString(), available))
    display.SetRepresentationType("Point Cloud GI")
    if args.case == "colormap":
        pvs.ColorBy(display, ("POINTS", "Elevation"))  # what Show does for Elevation's output anyway
        display.RescaleTransferFunctionToDataRange(True, False)
    view.ResetCamera()
    pvs.Render(view)
    pvs.SaveScreenshot(out, view, ImageResolution=SIZE)
    if args.tiled:
        # A screenshot twice the view's size is rendered in 2 x 2 tiles: they must share one
        # exposure (each tile exposing itself showed seams): each quadrant of the tiled
        # picture, averaged down 2 x 2, matches the same quadrant of the view's picture.
        big = os.path.join(args.temp_dir, "tiled.png")
        pvs.SaveScreenshot(big, view, ImageResolution=[2 * SIZE[0], 2 * SIZE[1]])
        a = read_png(out)
        b = read_png(big)
        b = b.reshape(SIZE[1], 2, SIZE[0], 2, 3).mean(axis=(1, 3))
        h2, w2 = SIZE[1] // 2, SIZE[0] // 2
        for qy in range(2):
            for qx in range(2):
                qa = a[qy * h2:(qy + 1) * h2, qx * w2:(qx + 1) * w2].mean()
                qb = b[qy * h2:(qy + 1) * h2, qx * w2:(qx + 1) * w2].mean()
                print("quadrant %d,%d: view %.4f, tiled %.4f" % (qx, qy, qa, qb))
                if abs(qb / max(qa, 1e-6) - 1.0) > 0.05:
                    fail("tiled screenshot: quadrant %d,%d mean %.4f against the view's %.4f "
                         "(the tiles are exposed apart)" % (qx, qy, qb, qa))
    display.UpdatePropertyInformation()
    frame = [float(x) for x in display.GetPropertyValue("GILastFrame")]
    info = dict(exposure=frame[0], automatic_exposure=frame[1], up=frame[2:5], roofed=frame[5],
                up_source=display.GetPropertyValue("GILastUpSource"),
                light=display.GetPropertyValue("GILastAutomaticLight"))
    if not frame[0] > 0.0:
        fail("the GI pass did not render the frame (no exposure reported)")
    print("pass: up %s from %s, light %r, exposure %.4g (%s), roofed %.2f" % (
        info["up"], info["up_source"], info["light"], info["exposure"],
        "automatic" if info["automatic_exposure"] else "set", info["roofed"]))
    return info


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", default="")
    ap.add_argument("--cli", default="", help="the ./pointgi script: test the CLI instead")
    ap.add_argument("--case", required=True)
    ap.add_argument("--data", default="")
    ap.add_argument("--temp-dir", required=True)
    ap.add_argument("--colour", action="store_true")
    ap.add_argument("--tiled", action="store_true", help="also check a 2x screenshot (tiles) against the view")
    ap.add_argument("--expect-light", default="", help="the automatic light expected")
    ap.add_argument("--expect-up", default="", help="x,y,z expected up direction")
    args = ap.parse_args()
    if args.data and not os.path.exists(args.data):
        fail("data file %s missing" % args.data)
    if not pointgi_tempdir.clean_temp_dir(args.temp_dir):
        fail("could not empty the temp dir %s" % args.temp_dir)
    out = os.path.join(args.temp_dir, "%s_%s.png" % (args.case, "cli" if args.cli else "paraview"))
    if args.cli:
        timings = os.path.join(args.temp_dir, "timings.json")
        cmd = [args.cli, "render", args.data, "--out", out, "--width", str(SIZE[0]),
               "--height", str(SIZE[1]), "--timings", timings]
        print("running: " + " ".join(cmd))
        res = subprocess.run(cmd, capture_output=True, text=True)
        sys.stdout.write(res.stdout + res.stderr)
        if res.returncode != 0:
            fail("pointgi render exited with %d" % res.returncode)
        import json
        t = json.load(open(timings))
        light, up = t.get("automatic_light", ""), t.get("up_direction_used", [])
        print("cli: up %s from %s, light %r, exposure %.4g" % (up, t.get("up_source"), light, t.get("exposure_applied", 0)))
        check_picture(out, [0.0, 0.0, 0.0], args.colour)
    else:
        info = paraview_picture(args, out)
        # ParaView's background: read it from the picture's corner (the palette's colour).
        corner = read_png(out)[0, 0]
        check_picture(out, corner, args.colour)
        light, up = info["light"], info["up"]
    if args.expect_light and light != args.expect_light:
        fail("automatic light %r, expected %r" % (light, args.expect_light))
    if args.expect_up:
        want = [float(x) for x in args.expect_up.split(",")]
        if np.abs(np.asarray(up) - want).max() > 1e-3:
            fail("up direction %s, expected %s" % (up, want))
    print("ok: the first picture of %s (%s) is lit, exposed%s" % (
        args.case, "CLI" if args.cli else "ParaView", " and in colour" if args.colour else ""))
    sys.stdout.flush()
    os._exit(0)


if __name__ == "__main__":
    main()
