"""COPC input (Cloud Optimized Point Cloud) through the PointGI LAS/LAZ reader, on laspy's own
test files simple.copc.laz and simple_with_page.copc.laz (laspy 2.7.0's source distribution,
unpacked into .deps/laspy-testdata by ./pointgi setup). Opened the way a user does
(OpenDataFile). Checks, against laspy's CopcReader read directly in the project's Python:
every point, in level order (coarsest first), with its level in COPCLevel; COPCMaxLevel
reads only the coarse levels, and they are an even subset of the cloud (their bounds span
most of the whole cloud's); COPCFirstPoints gives the coarsest levels that hold at most that
many points at once and the rest after RefineCOPC (COPCRefinementState 1, then 2, then 0), equal
to a whole read; changing the file stops a background read."""
import argparse
import json
import os
import subprocess
import sys
import time

from paraview.simple import LoadPlugin, OpenDataFile, servermanager

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))

ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--data-dir", required=True)
ap.add_argument("--python", required=True)
args = ap.parse_args()

files = [os.path.join(args.data_dir, f) for f in ("simple.copc.laz", "simple_with_page.copc.laz")]
if not all(os.path.isfile(f) for f in files):
    print("SKIPPED: laspy's COPC test files are not in %s (./pointgi setup unpacks them from laspy's "
          "source distribution)" % args.data_dir)
    sys.exit(0)

LoadPlugin(args.plugin, remote=False, ns=globals())
from pointgi_checks import check, finish  # noqa: E402


# What laspy's CopcReader gives, level by level (the reference).
REF = r"""
import json, sys, laspy
with laspy.CopcReader.open(sys.argv[1]) as r:
    levels, first = [], None
    lv = 0
    while True:
        p = r.query(level=lv)
        if len(p) == 0:
            break
        levels.append(len(p))
        if first is None:
            first = [float(p.x[0]), float(p.y[0]), float(p.z[0])]
        lv += 1
    print(json.dumps({"levels": levels, "first": first, "count": int(r.header.point_count),
                      "bounds": [list(map(float, r.header.mins)), list(map(float, r.header.maxs))]}))
"""

for path in files:
    name = os.path.basename(path)
    ref = json.loads(subprocess.run([args.python, "-c", REF, path], capture_output=True, text=True,
                                    check=True).stdout)
    check(sum(ref["levels"]) == ref["count"] and len(ref["levels"]) >= 3,
          "%s: laspy reads %d levels, %s points" % (name, len(ref["levels"]), ref["levels"]))
    reader = OpenDataFile(path)
    check(reader is not None and reader.GetXMLName() == "PointGILASReader",
          "%s: OpenDataFile picks the PointGI LAS/LAZ reader" % name)
    reader.UpdatePipeline()
    d = servermanager.Fetch(reader)
    fb = tuple(d.GetBounds())
    head = [tuple(d.GetPoint(i)) for i in range(min(200, d.GetNumberOfPoints()))]
    check(d.GetNumberOfPoints() == ref["count"], "%s: every point (%d of %d)"
          % (name, d.GetNumberOfPoints(), ref["count"]))
    level = d.GetPointData().GetArray("COPCLevel")
    check(level is not None, "%s: a COPCLevel array" % name)
    if level is None:
        continue
    values = [int(level.GetValue(i)) for i in range(d.GetNumberOfPoints())]
    counts = [values.count(k) for k in range(len(ref["levels"]))]
    check(counts == ref["levels"] and values == sorted(values),
          "%s: points per level %s, in level order (laspy: %s)" % (name, counts, ref["levels"]))
    p0 = d.GetPoint(0)
    check(all(abs(a - b) < 1e-6 for a, b in zip(p0, ref["first"])),
          "%s: the first point is level 0's first (%s, laspy %s)" % (name, p0, ref["first"]))
    fd = d.GetFieldData().GetArray("COPCPoints")
    check(fd is not None and int(fd.GetValue(0)) == ref["count"], "%s: field data COPCPoints" % name)
    check(d.GetPointData().GetArray("RGB") is not None and d.GetFieldData().GetArray("LASScale") is not None,
          "%s: the LAS arrays and field data as for any LAS file" % name)

    # The coarse levels only: an even subset of the whole cloud.
    reader.COPCMaxLevel = 1
    reader.UpdatePipeline()
    c = servermanager.Fetch(reader)
    want = ref["levels"][0] + ref["levels"][1]
    check(c.GetNumberOfPoints() == want, "%s: COPCMaxLevel 1 reads levels 0 and 1 (%d points, want %d)"
          % (name, c.GetNumberOfPoints(), want))
    cb = c.GetBounds()
    spans = [(cb[2 * k + 1] - cb[2 * k]) / max(fb[2 * k + 1] - fb[2 * k], 1e-30) for k in range(2)]
    check(0.7 <= min(spans) and max(spans) <= 1.0 + 1e-9,
          "%s: the coarse levels span the cloud, inside it (x, y extent ratios %.3f, %.3f)"
          % (name, spans[0], spans[1]))
    check(all(tuple(c.GetPoint(i)) == head[i] for i in range(want)),
          "%s: the coarse read is the whole read's first %d points" % (name, want))
    reader.COPCMaxLevel = -1
    reader.UpdatePipeline()
    check(servermanager.Fetch(reader).GetNumberOfPoints() == ref["count"],
          "%s: COPCMaxLevel -1 reads every level again" % name)

    # Coarse levels first: the first update stops after the coarsest levels that hold at
    # most COPCFirstPoints points; the rest is read in the background and comes with RefineCOPC.
    def state():
        reader.UpdatePropertyInformation()
        return int(reader.GetPropertyValue("COPCRefinementState"))

    want = ref["levels"][0] + ref["levels"][1] + ref["levels"][2]
    first_points = want + ref["levels"][3] - 1  # levels 0-2 fit, level 3 would not
    reader.COPCFirstPoints = first_points
    reader.UpdatePipeline()
    f = servermanager.Fetch(reader)
    check(f.GetNumberOfPoints() == want and state() in (1, 2),
          "%s: COPCFirstPoints %d: the first update has levels 0-2 (%d points, want %d; state %d)"
          % (name, first_points, f.GetNumberOfPoints(), want, state()))
    check(all(tuple(f.GetPoint(i)) == head[i] for i in range(min(want, len(head)))),
          "%s: those are the whole read's first points" % name)
    t0 = time.time()
    while state() == 1 and time.time() - t0 < 60:
        time.sleep(0.05)
    check(state() == 2, "%s: the rest is read in the background (state 2 after %.2f s)"
          % (name, time.time() - t0))
    reader.UpdatePipeline()
    check(servermanager.Fetch(reader).GetNumberOfPoints() == want,
          "%s: before RefineCOPC an update keeps the coarse levels" % name)
    reader.SMProxy.InvokeCommand("RefineCOPC")
    reader.UpdatePipeline()
    full = servermanager.Fetch(reader)
    lv = full.GetPointData().GetArray("COPCLevel")
    check(full.GetNumberOfPoints() == ref["count"] and state() == 0 and
          [int(lv.GetValue(i)) for i in range(full.GetNumberOfPoints())] == values and
          tuple(full.GetBounds()) == fb,
          "%s: after RefineCOPC every level (%d points, state %d), as a whole read"
          % (name, full.GetNumberOfPoints(), state()))
    # A new file while the rest of one is read: that read stops, the new one starts over.
    other = files[1] if path == files[0] else files[0]
    reader.FileName = other
    reader.UpdatePipeline()
    reader.FileName = path
    reader.UpdatePipeline()
    check(servermanager.Fetch(reader).GetNumberOfPoints() == want and state() in (1, 2),
          "%s: another file and back: its coarse levels again" % name)
    reader.COPCFirstPoints = 0
    reader.UpdatePipeline()
    check(servermanager.Fetch(reader).GetNumberOfPoints() == ref["count"] and state() == 0,
          "%s: COPCFirstPoints 0 reads every level at once" % name)

finish("all COPC checks passed")
