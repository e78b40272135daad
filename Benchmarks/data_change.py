#!/usr/bin/env python3
"""What a new LiDAR cloud costs once, step by step, at LiDAR sizes.

    ./pointgi bench data-change [--points 1000000 4000000 10000000 30000000]

For each size, autzen_trim.laz (110,000 points, laspy's test data) tiled side by side into
one LAZ file (las_read.py's tiles, cached in the build directory) goes through what a new
cloud costs once:
  - pointgi-prepare --estimate-normals 16 --albedo-from rgb: the read (vtkPointGILASReader,
    laspy in chunks through a pipe) and the normals and splat radii (PCL, one k-nearest-
    neighbour search for both), as pointgi-prepare reports them, and the whole process;
  - pointgi-render of the prepared cloud, GI with 1 bounce at 640 x 480 and --refine-points 0
    (the clip planes in the first frame, on the calling thread): the point buffer's build
    (the arrays into its layout), the upload to the GPU, the clip planes and the first frame,
    as its timings JSON reports them (build_seconds, upload_seconds, clip_plane_seconds,
    first_frame_ms), and the first picture since the process started.
One run per size; the ratios between sizes show whether each step is linear. Mesa llvmpipe
holds at most 8.4 million points in a shader storage block: above that GI draws a stratified
subset (LimitInputsToGPU, before the build), so the 10M and 30M rows' build, upload, clip
planes and first frame are those of the subset (every second and every fourth point). Results: Benchmarks/results/data_change.json.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import merge_rows  # noqa: E402
from las_read import tiled_laz  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("POINTGI_BUILD_DIR", os.path.join(ROOT, "build"))


def prepare(laz, out):
    t0 = time.time()
    r = subprocess.run([os.path.join(BUILD, "bin", "pointgi-prepare"), laz, "--output", out,
                        "--estimate-normals", "16", "--albedo-from", "rgb"],
                       capture_output=True, text=True)
    wall = time.time() - t0
    m = re.search(r"pointgi-prepare: (\d+) points from .*\(read ([0-9.e+-]+) s.*, ([0-9.e+-]+) s\)",
                  r.stderr)
    if r.returncode != 0 or not m:
        sys.stderr.write(r.stdout + r.stderr)
        raise RuntimeError("pointgi-prepare failed on %s" % laz)
    return {"points": int(m.group(1)), "read_s": float(m.group(2)),
            "normals_radius_s": float(m.group(3)), "prepare_process_s": wall}


def render(vtk, timings):
    t0 = time.time()
    r = subprocess.run([os.path.join(BUILD, "bin", "pointgi-render"), vtk, "--width", "640",
                        "--height", "480", "--bounces", "1", "--frames", "1", "--refine-points", "0",
                        "--timings", timings], capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        raise RuntimeError("pointgi-render failed on %s" % vtk)
    with open(timings) as f:
        t = json.load(f)
    return {"build_s": t["build_seconds"], "upload_s": t["upload_seconds"],
            "clip_plane_s": t["clip_plane_seconds"], "first_frame_s": t["first_frame_ms"] / 1000.0,
            "first_picture_s": t["first_picture_s"], "render_process_s": wall,
            "gi_points": t.get("points")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, nargs="+", default=[1000000, 4000000, 10000000, 30000000])
    opts = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="pointgi_data_change_")
    rows = []
    for want in opts.points:
        laz, n = tiled_laz(want)
        vtk = os.path.join(tmp, "prepared.vtk")
        row = prepare(laz, vtk)
        assert row["points"] == n, (row, n)
        row.update(render(vtk, os.path.join(tmp, "timings.json")))
        os.remove(vtk)
        rows.append(row)
        print("%d points: %s" % (n, json.dumps(row)), flush=True)
    out = os.path.join(ROOT, "Benchmarks", "results", "data_change.json")
    rows = merge_rows(out, rows)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        json.dump({"rows": rows}, f, indent=2)
    keys = ["read_s", "normals_radius_s", "build_s", "upload_s", "clip_plane_s", "first_frame_s"]
    print("| points | read (s) | normals + radii (s) | build (s) | upload (s) | clip planes (s) | first frame (s) | prepare, whole process (s) | render: first picture (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %.1f | %.1f |" % ("{:,}".format(r["points"]),
              " | ".join("%.2f" % r[k] for k in keys), r["prepare_process_s"], r["first_picture_s"]))
    if len(rows) > 1:
        a, b = rows[0], rows[-1]
        f = b["points"] / float(a["points"])
        print("\n%.1fx the points (%s to %s): each step's time grows by %s" % (
            f, "{:,}".format(a["points"]), "{:,}".format(b["points"]),
            ", ".join("%s %.1fx" % (k, b[k] / a[k] if a[k] > 0 else float("nan")) for k in keys)))
    print("(one run per size; JSON in %s)" % out)


if __name__ == "__main__":
    main()
