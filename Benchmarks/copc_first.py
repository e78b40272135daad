#!/usr/bin/env python3
"""A COPC file's first picture from its coarse levels, against reading every level first.

    ./pointgi bench copc [--points 10000000] [--first-points 1000000]

autzen_trim.laz tiled to about --points (Benchmarks/las_read.py) is written as COPC
(Benchmarks/make_copc.py, copclib; both cached in the build directory). Then, each in a
fresh pvpython, the way a newcomer opens it (OpenDataFile, Show, "Point Cloud GI", Render,
640 x 480):
  whole       COPCFirstPoints 0: every level is read before the first picture;
  coarse      COPCFirstPoints --first-points: the first picture from the coarse levels, then
              (RefineCOPC, as the GUI's behaviour does once the rest is read) every level;
  plain       the Points representation of the whole file, for scale.
Each prints the seconds from OpenDataFile to the end of the first Render (and, coarse, to
the refined one) and the points drawn. Then (coarse, once refined, and plain) --frames
camera-only frames with the camera turning 2 degrees a frame, first as the view's interactive
renders (while the mouse drags: GI draws the view's level of detail), then as still renders
(median after the first); GI first renders until its refinement (the sky's batches, the clip
planes) is done, so that its frames are steady ones. Results: Benchmarks/results/copc_first.json.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import merge_rows  # noqa: E402
from las_read import BUILD, PLUGIN, ROOT, tiled_laz  # noqa: E402

RUN = r"""
import sys, time
from paraview.simple import *
LoadPlugin(sys.argv[1], remote=False, ns=globals())
mode, path, first = sys.argv[2], sys.argv[3], int(sys.argv[4])
view = CreateView('RenderView'); view.ViewSize = [640, 480]
t0 = time.time()
r = OpenDataFile(path)
r.COPCFirstPoints = first if mode == 'coarse' else 0
d = Show(r, view)
if mode != 'plain':
    d.SetRepresentationType('Point Cloud GI')
view.ResetCamera()
Render(view)
t1 = time.time()
n1 = r.GetDataInformation().GetNumberOfPoints()
print("FIRST %.3f %d" % (t1 - t0, n1))
if mode == 'coarse':
    while True:
        r.UpdatePropertyInformation()
        if int(r.GetPropertyValue('COPCRefinementState')) != 1:
            break
        time.sleep(0.05)
    t2 = time.time()
    r.SMProxy.InvokeCommand('RefineCOPC')
    r.SMProxy.MarkModified(r.SMProxy)
    Render(view)
    t3 = time.time()
    print("REFINED %.3f %.3f %d" % (t2 - t0, t3 - t0, r.GetDataInformation().GetNumberOfPoints()))
frames = int(sys.argv[5])
if frames > 0 and mode != 'whole':
    # Camera-only frames of the whole file, the camera turning 2 degrees a frame: as while
    # the mouse drags (the view's interactive render: GI takes the level of detail of the
    # view) and still renders.
    cam = GetActiveCamera()
    if mode != 'plain':
        # First the refinement a large cloud's still renders carry (the sky's batches, the
        # clip planes: GIAccumulation[1] pending), so that the frames below are steady ones.
        settle = 0
        for settle in range(200):
            d.UpdatePropertyInformation()
            if int(d.GetProperty('GIAccumulation').GetData()[1]) == 0:
                break
            Render(view)
        print("SETTLED %d" % settle)
    for kind in ('interactive', 'still'):
        ms = []
        for i in range(frames):
            cam.Azimuth(2.0)
            t = time.time()
            if kind == 'interactive':
                view.SMProxy.InteractiveRender()
            else:
                Render(view)
            ms.append(1000.0 * (time.time() - t))
        print("FRAMES %s %s" % (kind, " ".join("%.1f" % v for v in ms)))
"""


def run(pvpython, mode, path, first, frames=0):
    p = subprocess.run([pvpython, "-c", RUN, PLUGIN, mode, path, str(first), str(frames)],
                       capture_output=True, text=True)
    out = {}
    for line in p.stdout.splitlines():
        f = line.split()
        if f and f[0] == "FIRST":
            out.update(first_s=float(f[1]), first_points=int(f[2]))
        elif f and f[0] == "REFINED":
            out.update(rest_read_s=float(f[1]), refined_s=float(f[2]), refined_points=int(f[3]))
        elif f and f[0] == "FRAMES":
            ms = sorted(float(v) for v in f[2:][1:])  # the median after the first
            out[f[1] + "_frame_ms"] = ms[len(ms) // 2] if ms else None
    if "first_s" not in out:
        sys.stderr.write(p.stdout[-3000:] + p.stderr[-3000:])
        raise RuntimeError("%s run failed" % mode)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, nargs="+", default=[10000000])
    ap.add_argument("--first-points", type=int, default=1000000)
    ap.add_argument("--pvpython", default="pvpython")
    ap.add_argument("--frames", type=int, default=6,
                    help="camera-only frames after the whole file is shown (interactive, then still; 0: none)")
    opts = ap.parse_args()
    rows = []
    for want in opts.points:
        laz, n = tiled_laz(want)
        copc = laz.replace(".laz", ".copc.laz")
        if not os.path.exists(copc):
            subprocess.run([sys.executable, os.path.join(ROOT, "Benchmarks", "make_copc.py"), laz, copc],
                           check=True)
        whole = run(opts.pvpython, "whole", copc, 0)
        coarse = run(opts.pvpython, "coarse", copc, opts.first_points, opts.frames)
        plain = run(opts.pvpython, "plain", copc, 0, opts.frames)
        row = {"points": n, "first_points_setting": opts.first_points,
               "whole_first_picture_s": whole["first_s"], "whole_points": whole["first_points"],
               "coarse_first_picture_s": coarse["first_s"], "coarse_points": coarse["first_points"],
               "coarse_rest_read_s": coarse["rest_read_s"], "coarse_refined_picture_s": coarse["refined_s"],
               "refined_points": coarse["refined_points"], "plain_first_picture_s": plain["first_s"]}
        row["first_picture_ratio"] = row["coarse_first_picture_s"] / row["whole_first_picture_s"]
        if opts.frames > 0:
            # GI's interactive (level of detail) and still frames against plain still frames.
            row.update(gi_interactive_frame_ms=coarse.get("interactive_frame_ms"),
                       gi_still_frame_ms=coarse.get("still_frame_ms"),
                       plain_frame_ms=plain.get("still_frame_ms"),
                       plain_interactive_frame_ms=plain.get("interactive_frame_ms"))
            if row["plain_frame_ms"]:
                row["interactive_ratio"] = row["gi_interactive_frame_ms"] / row["plain_frame_ms"]
                row["still_ratio"] = row["gi_still_frame_ms"] / row["plain_frame_ms"]
        rows.append(row)
    out = os.path.join(ROOT, "Benchmarks", "results", "copc_first.json")
    rows = merge_rows(out, rows)
    with open(out, "w") as f:
        json.dump({"width": 640, "height": 480, "rows": rows}, f, indent=2)
    print("| points | GI first picture, every level first (s) | GI first picture from the coarse levels (s, points) | rest read (s) | refined picture (s) | plain first picture (s) |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.1f | %.1f (%s) | %.1f | %.1f | %.1f |" % (
            "{:,}".format(r["points"]), r["whole_first_picture_s"], r["coarse_first_picture_s"],
            "{:,}".format(r["coarse_points"]), r["coarse_rest_read_s"], r["coarse_refined_picture_s"],
            r["plain_first_picture_s"]))
    for r in rows:
        if r.get("interactive_ratio"):
            print("%s points, camera-only frames (ms): GI interactive %.0f, GI still %.0f, plain %.0f "
                  "(plain interactive %.0f): interactive / plain %.2f, still / plain %.2f" % (
                      "{:,}".format(r["points"]), r["gi_interactive_frame_ms"], r["gi_still_frame_ms"],
                      r["plain_frame_ms"], r["plain_interactive_frame_ms"], r["interactive_ratio"],
                      r["still_ratio"]))
    print("\n(JSON in %s)" % out)


if __name__ == "__main__":
    main()
