#!/usr/bin/env python3
"""LAS/LAZ read time at LiDAR sizes: vtkPointGILASReader's stream against the temporary .vtk.

    ./pointgi bench las [--points 1000000 4000000 10000000 30000000]

For each size, autzen_trim.laz (110,000 points, laspy's test data) is tiled side by
side into one LAZ file (laspy + lazrs, cached in the build directory), then read
in pvpython the way a user opens it (OpenDataFile + UpdatePipeline, the PointGI
plugin's LAS/LAZ reader), in a fresh process each time, and, side by side, the
way the reader worked before: the decoder writing a temporary binary .vtk that
ParaView's legacy reader reads back (OpenDataFile on it, the same ParaView work after). Both get the same file and print wall-clock seconds
and the process's peak resident memory. Results: Benchmarks/results/las_read.json.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import merge_rows  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("POINTGI_BUILD_DIR", os.path.join(ROOT, "build"))
PLUGIN = os.path.join(BUILD, "lib", "paraview-5.11", "plugins", "PointGI", "PointGI.so")
SCRIPT = os.path.join(ROOT, "Filters", "pointgi_las2vtk.py")

READ_STREAM = r"""
import resource, sys, time
from paraview.simple import LoadPlugin, OpenDataFile
LoadPlugin(sys.argv[1], remote=False, ns=globals())
t = time.time()
r = OpenDataFile(sys.argv[2])
r.UpdatePipeline()
t1 = time.time()
n = r.GetDataInformation().GetNumberOfPoints()
t2 = time.time()
print("RESULT %d %.3f %d %.3f" % (n, t1 - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, t2 - t1))
"""

READ_TEMP_VTK = r"""
import os, resource, subprocess, sys, time
from paraview.simple import OpenDataFile
python, script, laz, tmp = sys.argv[1:5]
t = time.time()
subprocess.run([python, script, laz, tmp], check=True)
r = OpenDataFile(tmp)
r.UpdatePipeline()
t1 = time.time()
n = r.GetDataInformation().GetNumberOfPoints()
t2 = time.time()
os.remove(tmp)
child = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
print("RESULT %d %.3f %d %.3f" % (n, t1 - t, max(child, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss), t2 - t1))
"""


def tiled_laz(points):
    """autzen_trim.laz tiled k times along x and y to about `points` points (cached)."""
    import laspy
    import numpy as np
    src = laspy.read(os.path.join(ROOT, "Testing", "Data", "LiDAR", "autzen_trim.laz"))
    tiles = max(1, int(round(points / float(len(src.points)))))
    cache = os.path.join(BUILD, "bench-data")
    os.makedirs(cache, exist_ok=True)
    out = os.path.join(cache, "autzen_x%d.laz" % tiles)
    if os.path.exists(out):
        return out, tiles * len(src.points)
    side = int(np.ceil(np.sqrt(tiles)))
    w = float(src.header.maxs[0] - src.header.mins[0]) + 1.0
    h = float(src.header.maxs[1] - src.header.mins[1]) + 1.0
    header = laspy.LasHeader(point_format=src.header.point_format, version=src.header.version)
    header.scales = src.header.scales
    header.offsets = src.header.offsets
    for v in src.header.vlrs:
        header.vlrs.append(v)
    tmp = out + ".part"
    with laspy.open(tmp, mode="w", header=header, do_compress=True) as f:
        for t in range(tiles):
            p = laspy.ScaleAwarePointRecord.zeros(len(src.points), header=header)
            p.array[:] = src.points.array
            p.x = src.x + (t % side) * w
            p.y = src.y + (t // side) * h
            f.write_points(p)
    os.rename(tmp, out)
    return out, tiles * len(src.points)


def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    for line in r.stdout.splitlines():
        if line.startswith("RESULT "):
            n, s, kb, info = line.split()[1:]
            return {"points": int(n), "seconds": float(s), "peak_rss_mb": int(kb) / 1024.0,
                    "info_seconds": float(info)}
    sys.stderr.write(r.stdout + r.stderr)
    raise RuntimeError("read failed: %s" % " ".join(args))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, nargs="+", default=[1000000, 4000000, 10000000, 30000000])
    ap.add_argument("--pvpython", default="pvpython")
    opts = ap.parse_args()
    rows = []
    tmpdir = tempfile.mkdtemp(prefix="pointgi_las_")
    for want in opts.points:
        laz, n = tiled_laz(want)
        t0 = time.time()
        stream = run([opts.pvpython, "-c", READ_STREAM, PLUGIN, laz])
        old = run([opts.pvpython, "-c", READ_TEMP_VTK, sys.executable, SCRIPT, laz,
                   os.path.join(tmpdir, "read.vtk")])
        assert stream["points"] == n and old["points"] == n, (stream, old, n)
        rows.append({"points": n, "laz_mb": os.path.getsize(laz) / 1e6,
                     "stream_s": stream["seconds"], "stream_peak_rss_mb": stream["peak_rss_mb"],
                     "temp_vtk_s": old["seconds"], "temp_vtk_peak_rss_mb": old["peak_rss_mb"],
                     "paraview_info_s": stream["info_seconds"],
                     "stream_points_per_s": n / stream["seconds"]})
        print("%d points: stream %.1f s, temporary .vtk %.1f s (%.0f s for both)"
              % (n, stream["seconds"], old["seconds"], time.time() - t0), flush=True)
    out = os.path.join(ROOT, "Benchmarks", "results", "las_read.json")
    rows = merge_rows(out, rows)
    with open(out, "w") as f:
        json.dump({"rows": rows}, f, indent=2)
    print("| points | LAZ (MB) | read, stream (s) | read, temporary .vtk (s) | stream / temporary | Mpoints/s | then ParaView's data information (s) | peak RSS, stream / temporary (MB) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.0f | %.1f | %.1f | %.2f | %.2f | %.1f | %.0f / %.0f |" % (
            "{:,}".format(r["points"]), r["laz_mb"], r["stream_s"], r["temp_vtk_s"],
            r["stream_s"] / r["temp_vtk_s"], r["stream_points_per_s"] / 1e6,
            r.get("paraview_info_s", float("nan")),
            r["stream_peak_rss_mb"], r["temp_vtk_peak_rss_mb"]))
    print("\n(one run side by side, wall clock in a fresh pvpython each; JSON in %s)" % out)


if __name__ == "__main__":
    main()
