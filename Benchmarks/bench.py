#!/usr/bin/env python3
"""PointGI benchmarks (run on demand: ./pointgi bench [direct|indirect|bounces|speed|lights|scale]; never by ctest).

scale (issue 20): real LiDAR (autzen_trim.laz prepared, tiled k x k) at --points (default
1M 4M 10M), 640x480, 1 bounce, default settings otherwise, side by side in one run per size
against --plain: the first picture, whole process (read, upload, radii, first frame: the end
of pointgi-render's first frame since its start, first_picture_s) and the refined picture
(refined_picture_s: above RefinePoints the sky's batches and the clip planes after it), the
clip planes' seconds, camera-only still frames and interactive frames (--interactive: the
camera G-buffer from a subset of --interactive-budget points) over an orbit (median after
the first) and their ratios to plain, the interactive frame's error against the still one
(relative RMSE of the HDR images of one view, both with the whole sky: --refine-points 0),
and the GI data's bytes per point (GPU, host) and the peak RSS of both runs. Writes a
Markdown table and Benchmarks/results/scale.json.

speed (issue 8): on the Cornell scene at 1280x720, 256 VPLs, 1 bounce,
interleave 4, side by side in one run: (a) a GI frame after a light change
(--light-orbit: the spot moves every frame, the camera stands: its G-buffer is
kept) / a --plain frame, 1M points, target <= 3, and the same with the camera
G-buffer redrawn every frame (--no-camera-cache: a full frame); (b) a camera-only GI frame (--orbit: the camera turns every frame)
/ a --plain frame of the same orbit, target <= 1.3; (c) the ISM stage's GPU time
at 1024 VPLs / at 64 VPLs, target <= 1.3; (d) the full GI frame at 100k,
1M and 4M points, target: linear or better (log-log slope <= 1 between
neighbouring sizes). Frame times are medians of the frames after the first (the
first includes uploads and the light-side stages of a camera-only run). Writes
a Markdown table to stdout and Benchmarks/results/speed.json.

bounces: frame time against bounces (1-4) and VPL count (64, 128, 256) on the
Cornell scene at 1280x720, previous-VPL-only (default) and full transport, with
a --plain frame of the same cloud measured in the same run (as the paper's
figure 10). Writes Benchmarks/results/bounces.json.

lights (issue 17): stage times per light type (spot, sun, sky, sun and sky) on the
Cornell scene, the street scene (its outdoor case) and a real LiDAR tile (autzen_trim.laz
prepared and tiled k x k to about --points), 1 bounce, 256 VPLs, with a --plain
frame of the same cloud in the same run: the first frame (the sky's per-point visibility
is paid there, once per change of the points or the sky) and camera-only frames (--orbit,
median after the first), whose cost must not grow with the sky. Writes a Markdown table and
Benchmarks/results/lights.json.

lights-partial (issue 17): one of several lights changes. The Cornell scene at
--points (default 1M), its spot plus two point lights (13 light views: the
previous-VPL-only chain), 3 bounces, 256 VPLs: the median frame time while one point light
moves (--point-light-step) and while the spot moves (--light-orbit; it calibrates the point
areas, so every range is redistributed from the second set on), each with per-light updates
(PartialLightUpdates, the default) and without (--no-partial-light-updates), against a
camera-only GI frame and a plain frame of the same cloud, side by side in one run, alternating
the orders --repeats times. Writes Benchmarks/results/lights_partial.json.

direct: for 100k and 1M points of the Cornell scene at 1280x720, the median
frame time of VTK's plain point mapper (--plain) and of PointGI direct lighting,
measured side by side in one run, and their ratio. Writes a Markdown table to
stdout and JSON to Benchmarks/results/direct.json.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("POINTGI_BUILD_DIR", os.path.join(ROOT, "build"))
RENDER = os.path.join(BUILD, "bin", "pointgi-render")


def render(args, frames):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        path = f.name
    cmd = [RENDER] + args + ["--frames", str(frames), "--timings", path]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    with open(path) as f:
        data = json.load(f)
    os.unlink(path)
    return data


def median(v):
    v = sorted(v)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def after_first(run):
    """Median frame time of the frames after the first (ms)."""
    f = run["frame_ms"]
    return median(f[1:] if len(f) > 1 else f)


def speed(opts):
    import math
    frames = max(opts.frames, 3)
    base = ["--scene", "cornell", "--width", str(opts.width), "--height", str(opts.height),
            "--vpls", "256", "--bounces", "1", "--interleave", "4"]
    sizes = opts.points or [100000, 1000000, 4000000]
    main_n = 1000000 if 1000000 in sizes else sizes[len(sizes) // 2]

    def pts(n):
        return ["--points", str(n)]

    light = ["--light-orbit", str(opts.light_orbit)]
    # Full frames: the light moves and the camera G-buffer is redrawn too (without
    # --no-camera-cache a light change with a still camera keeps the camera G-buffer).
    full = light + ["--no-camera-cache"]
    orbit = ["--orbit", str(opts.orbit)]

    def runs(args, key=after_first):
        """opts.repeats runs; returns (median of key over runs, the median run)."""
        rs = [render(args, frames) for _ in range(opts.repeats)]
        rs.sort(key=key)
        return key(rs[len(rs) // 2]), rs[len(rs) // 2]

    res = {"width": opts.width, "height": opts.height, "frames": frames, "repeats": opts.repeats,
           "orbit_deg": opts.orbit, "light_orbit_deg": opts.light_orbit, "vpls": 256, "bounces": 1,
           "interleave": 4}
    # (a) and (b): alternate plain and GI runs so that machine noise hits both alike.
    plain_l, gi_l, gi_f, plain_o, gi_o = [], [], [], [], []
    for _ in range(opts.repeats):
        plain_l.append(render(base + pts(main_n) + ["--plain"] + light, frames))
        gi_l.append(render(base + pts(main_n) + light, frames))
        gi_f.append(render(base + pts(main_n) + full, frames))
        plain_o.append(render(base + pts(main_n) + ["--plain"] + orbit, frames))
        gi_o.append(render(base + pts(main_n) + orbit, frames))

    def mid(rs):
        rs = sorted(rs, key=after_first)
        return after_first(rs[len(rs) // 2]), rs[len(rs) // 2]

    pl, _ = mid(plain_l)
    gl, gl_run = mid(gi_l)
    gf, gf_run = mid(gi_f)
    po, _ = mid(plain_o)
    go, go_run = mid(gi_o)
    # (c) ISM stage time against VPLs (light-change frames: the ISMs run every frame).
    ism_key = lambda r: r["stages_gpu_ms"].get("ism", 0.0)
    ism, ism_tile = {}, {}
    for v in (64, 1024):
        args = [a for a in base + pts(main_n) + full]
        args[args.index("--vpls") + 1] = str(v)
        ism[v], r = runs(args, ism_key)
        ism_tile[v] = r.get("ism_tile_resolution")
    ism[256] = ism_key(gf_run)
    ism_tile[256] = gf_run.get("ism_tile_resolution")
    # (d) the full GI frame (light change, camera G-buffer redrawn) against the point count.
    scale = []
    for n in sizes:
        if n == main_n:
            t, r = gf, gf_run
        else:
            t, r = runs(base + pts(n) + full)
        scale.append({"points": r["points"], "frame_ms": t, "stages_gpu_ms": r["stages_gpu_ms"]})
    slopes = []
    for a, b in zip(scale, scale[1:]):
        slopes.append(math.log(b["frame_ms"] / a["frame_ms"]) / math.log(b["points"] / a["points"]))

    rows = [
        {"measure": "(a) light-change GI frame / plain frame, %s points" % "{:,}".format(gl_run["points"]),
         "gi_ms": gl, "plain_ms": pl, "value": gl / pl, "target": "<= 3", "met": gl / pl <= 3.0},
        {"measure": "(b) camera-only GI frame / plain frame, %s points" % "{:,}".format(go_run["points"]),
         "gi_ms": go, "plain_ms": po, "value": go / po, "target": "<= 1.3", "met": go / po <= 1.3},
        {"measure": "(c) ISM stage, 1024 VPLs / 64 VPLs",
         "ism_ms": {str(k): v for k, v in sorted(ism.items())},
         "ism_tile_resolution": {str(k): v for k, v in sorted(ism_tile.items())}, "value": ism[1024] / ism[64],
         "target": "<= 1.3", "met": ism[1024] / ism[64] <= 1.3},
        {"measure": "(d) full GI frame (light change, camera G-buffer redrawn) against points (log-log slope)",
         "frames_ms": {str(s["points"]): s["frame_ms"] for s in scale},
         "value": max(slopes) if slopes else 0.0, "slopes": slopes,
         "target": "<= 1 (linear or better)", "met": all(x <= 1.0 for x in slopes)},
    ]
    # What no GI frame can go below with this G-buffer: the camera G-buffer stage
    # alone (every frame draws every point into it) against the plain frame.
    cg = go_run["stages_gpu_ms"].get("camera-gbuffer", 0.0)
    rows.append({"measure": "camera G-buffer stage alone (every GI frame) / plain frame",
                 "gbuffer_ms": cg, "plain_ms": po, "value": cg / po, "target": "(floor of (a) and (b))",
                 "met": None})
    # (a) with the camera G-buffer redrawn as well (--no-camera-cache): every stage runs.
    rows.append({"measure": "(a) full GI frame (light change, camera G-buffer redrawn) / plain frame, %s points"
                 % "{:,}".format(gf_run["points"]), "gi_ms": gf, "plain_ms": pl, "value": gf / pl,
                 "target": "<= 3", "met": gf / pl <= 3.0})
    res["rows"] = rows
    res["light_change_run"] = {"stages_gpu_ms": gl_run["stages_gpu_ms"], "stage_runs": gl_run["stage_runs"],
                               "frame_ms": gl_run["frame_ms"]}
    res["full_run"] = {"stages_gpu_ms": gf_run["stages_gpu_ms"], "stage_runs": gf_run["stage_runs"],
                       "frame_ms": gf_run["frame_ms"]}
    res["camera_only_run"] = {"stages_gpu_ms": go_run["stages_gpu_ms"], "stage_runs": go_run["stage_runs"],
                              "frame_ms": go_run["frame_ms"]}
    res["scaling"] = scale

    print("Speed (issue 8): Cornell, %dx%d, 256 VPLs, 1 bounce, interleave 4; median of the %d frames "
          "after the first, median of %d runs\n" % (opts.width, opts.height, frames - 1, opts.repeats))
    print("| measure | measured | ratio | target | met |")
    print("|---|---|---|---|---|")
    r = rows
    print("| %s | %.0f ms / %.0f ms | %.2f | %s | %s |" % (r[0]["measure"], gl, pl, r[0]["value"], r[0]["target"],
                                                      "yes" if r[0]["met"] else "no"))
    print("| %s | %.0f ms / %.0f ms | %.2f | %s | %s |" % (r[5]["measure"], gf, pl, r[5]["value"], r[5]["target"],
                                                      "yes" if r[5]["met"] else "no"))
    print("| %s | %.0f ms / %.0f ms | %.2f | %s | %s |" % (r[1]["measure"], go, po, r[1]["value"], r[1]["target"],
                                                      "yes" if r[1]["met"] else "no"))
    print("| %s | %.0f ms / %.0f ms (256 VPLs: %.0f ms; ISM tiles %s) | %.2f | %s | %s |" % (
        r[2]["measure"], ism[1024], ism[64], ism[256],
        ", ".join("%s^2" % ism_tile[k] for k in (1024, 64, 256)), r[2]["value"], r[2]["target"],
        "yes" if r[2]["met"] else "no"))
    print("| %s | %.0f ms / %.0f ms | %.2f | %s | - |" % (rows[4]["measure"], cg, po, rows[4]["value"],
                                                      rows[4]["target"]))
    print("| %s | %s | slopes %s | %s | %s |" % (
        r[3]["measure"], ", ".join("%s: %.0f ms" % ("{:,}".format(s["points"]), s["frame_ms"]) for s in scale),
        ", ".join("%.2f" % x for x in slopes), r[3]["target"], "yes" if r[3]["met"] else "no"))
    print("\nStages (GPU ms, median per frame in which the stage ran) and how often each ran in %d frames:\n" % frames)
    print("| frame | %s |" % " | ".join(["stages (GPU ms)", "stage runs"]))
    print("|---|---|---|")
    for name, run in (("light change", gl_run), ("full (light change, camera G-buffer redrawn)", gf_run),
                      ("camera only", go_run)):
        st = ", ".join("%s %.0f" % (k, v) for k, v in sorted(run["stages_gpu_ms"].items()))
        sr = ", ".join("%s %d" % (k, v) for k, v in sorted(run["stage_runs"].items()))
        print("| %s | %s | %s |" % (name, st, sr))
    os.makedirs(os.path.join(ROOT, "Benchmarks", "results"), exist_ok=True)
    out = os.path.join(ROOT, "Benchmarks", "results", "speed.json")
    with open(out, "w") as f:
        json.dump(res, f, indent=2)
    print("\n(--orbit %g / --light-orbit %g degrees per frame; JSON in %s)" % (opts.orbit, opts.light_orbit, out))


def direct(opts):
    rows = []
    for n in opts.points:
        # Direct light only (--bounces 0); --light-orbit: every frame recomputes the light
        # G-buffer (the light-side cache would otherwise skip it after the first frame).
        common = ["--scene", "cornell", "--points", str(n), "--width", str(opts.width),
                  "--height", str(opts.height)]
        # --no-camera-cache: the camera G-buffer too (it would be kept while the camera stands).
        gi_flags = ["--bounces", "0", "--light-orbit", "0.001", "--no-camera-cache"]
        # Alternate plain and GI runs so that machine noise hits both alike.
        plain, gi = [], []
        for _ in range(opts.repeats):
            plain.append(render(common + ["--plain"], opts.frames)["median_frame_ms"])
            g = render(common + gi_flags, opts.frames)
            gi.append(g["median_frame_ms"])
            stages = g["stages_gpu_ms"]
        p = sorted(plain)[len(plain) // 2]
        q = sorted(gi)[len(gi) // 2]
        rows.append({"points": n, "plain_ms": p, "pointgi_direct_ms": q, "ratio": q / p,
                     "stages_gpu_ms": stages})
    print("| points | plain (ms) | PointGI direct (ms) | ratio | stages (GPU ms) |")
    print("|---|---|---|---|---|")
    for r in rows:
        st = ", ".join("%s %.0f" % (k, v) for k, v in sorted(r["stages_gpu_ms"].items()))
        print("| %s | %.0f | %.0f | %.2f | %s |" % (
            "{:,}".format(r["points"]), r["plain_ms"], r["pointgi_direct_ms"], r["ratio"], st))
    os.makedirs(os.path.join(ROOT, "Benchmarks", "results"), exist_ok=True)
    out = os.path.join(ROOT, "Benchmarks", "results", "direct.json")
    with open(out, "w") as f:
        json.dump({"width": opts.width, "height": opts.height, "frames": opts.frames,
                   "repeats": opts.repeats, "rows": rows}, f, indent=2)
    print("\n(median of %d frames, median of %d alternating runs; %dx%d; JSON in %s)" % (
        opts.frames, opts.repeats, opts.width, opts.height, out))


def furnace(args):
    """Runs the sphere-furnace check (the test driver prints its measurement)."""
    exe = os.path.join(BUILD, "bin", "PointGICxxTests")
    out = subprocess.run([exe, "TestPointGISphereFurnace"] + args, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True).stdout
    for line in out.splitlines():
        if line.startswith("furnace:"):
            off = float(line.split("(")[1].split("%")[0])
            spread = float(line.split("spread sd/mean ")[1].split("%")[0])
            return off, spread
    raise RuntimeError("furnace run failed:\n" + out)


def indirect(opts):
    """One bounce: ISM stage time against VPL count (fixed point count), frame
    time and furnace error against interleave and VPL count, clamp bias."""
    # --light-orbit: every frame recomputes the light side (ISMs included).
    common = ["--scene", "cornell", "--points", str(opts.points[0]), "--width", str(opts.width),
              "--height", str(opts.height), "--bounces", "1", "--light-orbit", "0.001", "--no-camera-cache"]
    res = {"ism": [], "sweep": [], "clamp": []}
    print("ISM stage (GPU ms) against VPL count, %d points:\n" % opts.points[0])
    print("| VPLs | ISM (ms) | pull-push (ms) | ratio to 64 VPLs |")
    print("|---|---|---|---|")
    base = None
    for n in (64, 256, 1024):
        runs = [render(common + ["--vpls", str(n)], opts.frames) for _ in range(opts.repeats)]
        ism = sorted(r["stages_gpu_ms"]["ism"] for r in runs)[len(runs) // 2]
        pp = sorted(r["stages_gpu_ms"].get("pull-push", 0) for r in runs)[len(runs) // 2]
        base = base or ism
        res["ism"].append({"vpls": n, "ism_ms": ism, "pull_push_ms": pp})
        print("| %d | %.1f | %.1f | %.2f |" % (n, ism, pp, ism / base))
    print("\nFrame time (Cornell, %dx%d) and sphere-furnace error against interleave S and VPLs:\n"
          % (opts.width, opts.height))
    print("| VPLs | S | frame (ms) | indirect shading (ms) | furnace error | furnace spread |")
    print("|---|---|---|---|---|---|")
    for n in (64, 256, 1024):
        for s in (1, 2, 4, 8):
            r = render(common + ["--vpls", str(n), "--interleave", str(s)], opts.frames)
            off, spread = furnace(["--vpls", str(n), "--interleave", str(s)])
            res["sweep"].append({"vpls": n, "interleave": s, "frame_ms": r["median_frame_ms"],
                                 "indirect_ms": r["stages_gpu_ms"]["indirect-shading"],
                                 "furnace_error_pct": off, "furnace_spread_pct": spread})
            print("| %d | %d | %.0f | %.0f | %+.2f%% | %.2f%% |" % (
                n, s, r["median_frame_ms"], r["stages_gpu_ms"]["indirect-shading"], off, spread))
    print("\nBias of the geometry-term clamp on the furnace (pixels beyond the lit cap):\n")
    print("| clamp (mean spacings) | furnace error |")
    print("|---|---|")
    for c in (0, 1, 3, 10, 30):
        off, spread = furnace(["--clamp", str(c)])
        res["clamp"].append({"clamp": c, "furnace_error_pct": off})
        print("| %g | %+.2f%% |" % (c, off))
    out = os.path.join(ROOT, "Benchmarks", "results", "indirect.json")
    with open(out, "w") as f:
        json.dump(res, f, indent=2)
    print("\n(median of %d frames; JSON in %s)" % (opts.frames, out))


def bounces(opts):
    n = opts.points[0]
    # --light-orbit: a tiny light move every frame, so that every frame recomputes the
    # light side (the light-side cache would otherwise make frames 2.. camera-only).
    common = ["--scene", "cornell", "--points", str(n), "--width", str(opts.width),
              "--height", str(opts.height), "--bounce-threshold", "0", "--light-orbit", "0.001",
              "--no-camera-cache"]
    plain = sorted(render(common + ["--plain"], opts.frames)["median_frame_ms"]
                   for _ in range(opts.repeats))[opts.repeats // 2]
    rows = []
    for transport in ("previous", "full"):
        flag = ["--previous-vpl-only"] if transport == "previous" else ["--direct-and-previous"]
        for v in (64, 128, 256):
            for b in (1, 2, 3, 4):
                runs = [render(common + flag + ["--bounces", str(b), "--vpls", str(v)], opts.frames)
                        for _ in range(opts.repeats)]
                runs.sort(key=lambda r: r["median_frame_ms"])
                r = runs[len(runs) // 2]
                rows.append({"transport": transport, "vpls": v, "bounces": b,
                             "frame_ms": r["median_frame_ms"], "ratio_to_plain": r["median_frame_ms"] / plain,
                             "bounces_run": r["bounces_run"], "stages_gpu_ms": r["stages_gpu_ms"]})
    print("Frame time (ms) against bounces and VPLs; Cornell, %s points, %dx%d; plain %.0f ms\n"
          % ("{:,}".format(n), opts.width, opts.height, plain))
    for transport in ("previous", "full"):
        print("%s transport:\n" % ("previous-VPL-only (default)" if transport == "previous"
                                   else "direct + previous (full)"))
        print("| VPLs | 1 bounce | 2 bounces | 3 bounces | 4 bounces |")
        print("|---|---|---|---|---|")
        for v in (64, 128, 256):
            cells = ["%.0f (%.1fx)" % (r["frame_ms"], r["ratio_to_plain"]) for r in rows
                     if r["transport"] == transport and r["vpls"] == v]
            print("| %d | %s |" % (v, " | ".join(cells)))
        print()
    out = os.path.join(ROOT, "Benchmarks", "results", "bounces.json")
    with open(out, "w") as f:
        json.dump({"points": n, "width": opts.width, "height": opts.height, "plain_ms": plain,
                   "frames": opts.frames, "repeats": opts.repeats, "rows": rows}, f, indent=2)
    print("(every frame recomputes the light side; median of %d frames, median of %d runs; "
          "ratio = frame / plain frame; JSON in %s)" % (opts.frames, opts.repeats, out))


TILE_SCRIPT = r"""
import sys
from vtkmodules.vtkIOLegacy import vtkPolyDataReader, vtkPolyDataWriter
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkCommonTransforms import vtkTransform
src, k, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
r = vtkPolyDataReader(); r.SetFileName(src); r.ReadAllScalarsOn(); r.ReadAllVectorsOn(); r.ReadAllNormalsOn()
r.ReadAllFieldsOn(); r.Update()
b = r.GetOutput().GetBounds()
app = vtkAppendPolyData()
for i in range(k):
    for j in range(k):
        t = vtkTransform(); t.Translate(i * (b[1] - b[0]), j * (b[3] - b[2]), 0.0)
        f = vtkTransformFilter(); f.SetTransform(t); f.SetInputConnection(r.GetOutputPort())
        f.SetOutputPointsPrecision(1); f.Update()
        app.AddInputData(f.GetOutput())
app.Update()
w = vtkPolyDataWriter(); w.SetFileName(out); w.SetInputData(app.GetOutput()); w.SetFileTypeToBinary(); w.Write()
"""


def lidar_tile(points):
    """autzen_trim.laz (110,000 points) prepared (PCL normals, RGB albedo, radius) and tiled
    k x k side by side (no overlap) to about `points` points; cached in the build directory."""
    import math
    k = max(1, int(round(math.sqrt(points / 110000.0))))
    cache = os.path.join(BUILD, "bench-data")
    os.makedirs(cache, exist_ok=True)
    prepared = os.path.join(cache, "autzen_prepared.vtk")
    tiled = os.path.join(cache, "autzen_tiled_%dx%d.vtk" % (k, k))
    if not os.path.exists(prepared):
        subprocess.run([os.path.join(BUILD, "bin", "pointgi-prepare"),
                        os.path.join(ROOT, "Testing", "Data", "LiDAR", "autzen_trim.laz"),
                        "--output", prepared, "--estimate-normals", "16", "--albedo-from", "rgb"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if not os.path.exists(tiled):
        subprocess.run(["pvpython", "-c", TILE_SCRIPT, prepared, str(k), tiled], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return tiled, k * k * 110000


LIGHTS = {
    "spot": [],
    "sun": ["--lights", "sun", "--up", "0,1,0"],
    "sky": ["--lights", "sky", "--up", "0,1,0"],
    "sun+sky": ["--lights", "sun,sky", "--up", "0,1,0"],
}


def lights(opts):
    rows = []
    for scene in ("cornell", "street", "lidar"):
        for n in opts.points:
            if scene == "lidar":
                # A real LiDAR tile (autzen, tiled to about n points), z up; the spot is the
                # automatic spot over it (--lights spot), the others as for the street.
                tile, n = lidar_tile(n)
                common = [tile, "--width", str(opts.width), "--height", str(opts.height),
                          "--bounces", "1", "--vpls", "256"]
                table = {k: ([a if a != "0,1,0" else "0,0,1" for a in v] or ["--lights", "spot"])
                         for k, v in LIGHTS.items()}
            else:
                common = ["--scene", scene, "--points", str(n), "--width", str(opts.width),
                          "--height", str(opts.height), "--bounces", "1", "--vpls", "256"]
                table = LIGHTS
            plain = render(common + ["--plain", "--orbit", str(opts.orbit)], opts.frames)
            plain_ms = after_first(plain)
            for name, flags in table.items():
                first = render(common + flags, 1)
                orbit = render(common + flags + ["--orbit", str(opts.orbit)], opts.frames)
                rows.append({"scene": scene, "points": n, "light": name, "plain_ms": plain_ms,
                             "first_frame_ms": first["first_frame_ms"],
                             "first_stages_gpu_ms": first["stages_gpu_ms"],
                             "camera_only_ms": after_first(orbit),
                             "camera_only_stages_gpu_ms": orbit["stages_gpu_ms"]})
    print("| scene | points | light | first frame (ms) | of it: sky, light G-buffer (GPU ms) | "
          "camera-only frame (ms) | / plain |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        st = r["first_stages_gpu_ms"]
        print("| %s | %s | %s | %.0f | %.0f, %.0f | %.0f | %.2f |" % (
            r["scene"], "{:,}".format(r["points"]), r["light"], r["first_frame_ms"],
            st.get("sky", 0.0), st.get("light-gbuffer", 0.0), r["camera_only_ms"],
            r["camera_only_ms"] / r["plain_ms"]))
    os.makedirs(os.path.join(ROOT, "Benchmarks", "results"), exist_ok=True)
    out = os.path.join(ROOT, "Benchmarks", "results", "lights.json")
    with open(out, "w") as f:
        json.dump({"width": opts.width, "height": opts.height, "frames": opts.frames,
                   "orbit_deg": opts.orbit, "rows": rows}, f, indent=2)
    print("\n(camera-only: median of the %d frames after the first, the camera turning %g degrees "
          "per frame; %dx%d; JSON in %s)" % (opts.frames - 1, opts.orbit, opts.width, opts.height, out))


def timed_render(args, frames):
    """render() with the wall time of the whole process (read to exit)."""
    import time
    t0 = time.time()
    data = render(args, frames)
    data["process_s"] = time.time() - t0
    return data


HDR_DIFF = r"""
import sys
import numpy as np
import OpenEXR, Imath
def read(p):
    f = OpenEXR.InputFile(p)
    dw = f.header()["dataWindow"]
    w, h = dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1
    pt = Imath.PixelType(Imath.PixelType.FLOAT)
    return np.stack([np.frombuffer(f.channel(c, pt), np.float32).reshape(h, w) for c in "RGB"], -1)
a, b = read(sys.argv[1]).astype(np.float64), read(sys.argv[2]).astype(np.float64)
out = []
for B in (1, 8):  # per pixel, and of 8 x 8 pixel block means
    h, w = a.shape[0] // B * B, a.shape[1] // B * B
    A = a[:h, :w].reshape(h // B, B, w // B, B, 3).mean(axis=(1, 3))
    R = b[:h, :w].reshape(h // B, B, w // B, B, 3).mean(axis=(1, 3))
    out.append(float(np.sqrt(((A - R) ** 2).sum() / max((R ** 2).sum(), 1e-30))))
print(out[0], out[1])
"""


def hdr_relrmse(test, ref):
    py = os.path.join(ROOT, ".venv", "bin", "python")
    if not os.path.exists(py):
        return None
    out = subprocess.run([py, "-c", HDR_DIFF, test, ref], check=True, stdout=subprocess.PIPE)
    return [float(v) for v in out.stdout.decode().split()]


def merge_rows(path, rows):
    """rows with those of other sizes ("points") from an earlier run in the JSON at path (a run
    per size is one side-by-side run), sorted by size."""
    if os.path.exists(path):
        with open(path) as f:
            old = json.load(f).get("rows", [])
        sizes = {r["points"] for r in rows}
        rows = [r for r in old if r["points"] not in sizes] + rows
    return sorted(rows, key=lambda r: r["points"])


def scale(opts):
    rows = []
    tmp = tempfile.mkdtemp(prefix="pointgi_scale_")
    for n in opts.points:
        tile, n = lidar_tile(n)
        common = [tile, "--width", str(opts.width), "--height", str(opts.height), "--bounces", "1"]
        plain_first = timed_render(common + ["--plain"], 1)
        plain = render(common + ["--plain", "--orbit", str(opts.orbit)], opts.frames)
        gi_first = timed_render(common, 1)
        still = render(common + ["--orbit", str(opts.orbit)], opts.frames)
        inter = render(common + ["--interactive", "--orbit", str(opts.orbit)], opts.frames)
        err = None
        if not opts.skip_interactive_error:
            # The interactive frame's error against the still one, both with the whole sky.
            whole_sky = common + ["--refine-points", "0"]
            render(whole_sky + ["--hdr", os.path.join(tmp, "still.exr")], 1)
            render(whole_sky + ["--interactive", "--hdr", os.path.join(tmp, "interactive.exr")], 1)
            err = hdr_relrmse(os.path.join(tmp, "interactive.exr"), os.path.join(tmp, "still.exr"))
        p_ms, s_ms, i_ms = after_first(plain), after_first(still), after_first(inter)
        rows.append({
            "points": n, "plain_first_picture_s": plain_first["first_picture_s"],
            "gi_first_picture_s": gi_first["first_picture_s"],
            "gi_refined_picture_s": gi_first["refined_picture_s"],
            "gi_process_s": gi_first["process_s"],
            "first_picture_ratio": gi_first["first_picture_s"] / plain_first["first_picture_s"],
            "plain_first_frame_ms": plain_first["first_frame_ms"],
            "gi_first_frame_ms": gi_first["first_frame_ms"],
            "clip_plane_s": gi_first.get("clip_plane_seconds", 0.0),
            "plain_frame_ms": p_ms, "still_frame_ms": s_ms, "interactive_frame_ms": i_ms,
            "still_ratio": s_ms / p_ms, "interactive_ratio": i_ms / p_ms,
            "interactive_relrmse": err[0] if err else None,
            "interactive_relrmse_8x8": err[1] if err else None,
            "gi_gpu_bytes_per_point": gi_first.get("gi_gpu_bytes_per_point"),
            "gi_host_bytes_per_point": gi_first.get("gi_host_bytes_per_point"),
            "plain_peak_rss_mb": plain_first.get("peak_rss_kb", 0) / 1024.0,
            "gi_peak_rss_mb": gi_first.get("peak_rss_kb", 0) / 1024.0})
    out = os.path.join(ROOT, "Benchmarks", "results", "scale.json")
    rows = merge_rows(out, rows)
    print("| points | first picture, plain / GI (s) | ratio | GI refined (s) | clip planes (s) | frame: plain / still / interactive (ms) | still / plain | interactive / plain | interactive error, per pixel / 8x8 blocks (rel. RMSE) | GI bytes/point GPU, host | peak RSS plain / GI (MB) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.1f / %.1f | %.2f | %.1f | %.1f | %.0f / %.0f / %.0f | %.2f | %.2f | %s | %.0f, %.0f | %.0f / %.0f |" % (
            "{:,}".format(r["points"]), r["plain_first_picture_s"], r["gi_first_picture_s"],
            r["first_picture_ratio"], r["gi_refined_picture_s"], r["clip_plane_s"], r["plain_frame_ms"], r["still_frame_ms"],
            r["interactive_frame_ms"], r["still_ratio"], r["interactive_ratio"],
            ("%.3f / %.3f" % (r["interactive_relrmse"], r["interactive_relrmse_8x8"]))
            if r.get("interactive_relrmse_8x8") is not None else "n/a",
            r["gi_gpu_bytes_per_point"] or 0, r["gi_host_bytes_per_point"] or 0,
            r["plain_peak_rss_mb"], r["gi_peak_rss_mb"]))
    os.makedirs(os.path.join(ROOT, "Benchmarks", "results"), exist_ok=True)
    with open(out, "w") as f:
        json.dump({"width": opts.width, "height": opts.height, "frames": opts.frames,
                   "orbit_deg": opts.orbit, "rows": rows}, f, indent=2)
    print("\n(frames: median of the %d after the first, the camera turning %g degrees per frame; "
          "%dx%d, 1 bounce; JSON in %s)" % (opts.frames - 1, opts.orbit, opts.width, opts.height, out))


def lights_partial(opts):
    rows = {}
    for n in opts.points:
        common = ["--scene", "cornell", "--points", str(n), "--width", str(opts.width),
                  "--height", str(opts.height), "--bounces", "3", "--vpls", "256",
                  "--point-light-position", "0.25,0.35,-0.1", "--point-light-intensity", "1",
                  "--point-light-position", "-0.3,0.5,0.2", "--point-light-intensity", "1",
                  "--lights", "spot,point"]
        cases = {
            "plain (camera moves)": ["--plain", "--orbit", str(opts.orbit)],
            "GI, camera moves": ["--orbit", str(opts.orbit)],
            "point light moves, per-light updates": ["--point-light-step", "0.01,0,0"],
            "point light moves, whole light side": ["--point-light-step", "0.01,0,0",
                                                    "--no-partial-light-updates"],
            "spot moves, per-light updates": ["--light-orbit", str(opts.light_orbit)],
            "spot moves, whole light side": ["--light-orbit", str(opts.light_orbit),
                                             "--no-partial-light-updates"],
        }
        times = {k: [] for k in cases}
        stages = {}
        for rep in range(opts.repeats):
            order = list(cases.items())
            if rep % 2:
                order.reverse()
            for name, flags in order:
                run = render(common + flags, opts.frames)
                times[name].append(after_first(run))
                stages[name] = run.get("later_stages_gpu_ms", {})
        plain = median(times["plain (camera moves)"])
        rows[n] = [{"case": k, "frame_ms": median(v), "runs_ms": v, "per_plain": median(v) / plain,
                    "stages_gpu_ms": stages[k]} for k, v in times.items()]
    print("| points | case | frame (ms) | / plain | stages (GPU ms: light G-buffer; seeding, ISM, pull-push, redistribution; camera G-buffer; shading) |")
    print("|---|---|---|---|---|")
    for n, rs in rows.items():
        for r in rs:
            st = r["stages_gpu_ms"]
            shading = sum(st.get(k, 0.0) for k in ("indirect-shading", "direct-lighting", "merge-filter"))
            print("| %s | %s | %.0f | %.2f | %.0f; %.0f, %.0f, %.0f, %.0f; %.0f; %.0f |" % (
                "{:,}".format(n), r["case"], r["frame_ms"], r["per_plain"], st.get("light-gbuffer", 0.0),
                st.get("vpl-seeding", 0.0), st.get("ism", 0.0), st.get("pull-push", 0.0),
                st.get("redistribution", 0.0), st.get("camera-gbuffer", 0.0), shading))
    out = os.path.join(ROOT, "Benchmarks", "results", "lights_partial.json")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        json.dump({"width": opts.width, "height": opts.height, "frames": opts.frames,
                   "repeats": opts.repeats, "rows": {str(k): v for k, v in rows.items()}}, f, indent=2)
    print("\n(median of the %d frames after the first, median over %d runs; %dx%d; JSON in %s)" % (
        opts.frames - 1, opts.repeats, opts.width, opts.height, out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", nargs="?", default="direct", choices=["direct", "indirect", "bounces", "speed", "lights", "lights-partial", "scale"])
    ap.add_argument("--points", type=int, nargs="+", default=None,
                    help="point counts (default 100000 1000000; speed: 100000 1000000 4000000)")
    ap.add_argument("--orbit", type=float, default=2.0, help="speed: camera degrees per frame (b)")
    ap.add_argument("--light-orbit", type=float, default=1.0, help="speed: spot degrees per frame (a, c, d)")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=720)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--skip-interactive-error", action="store_true",
                    help="scale: skip the interactive frame's error against the still frame (two "
                         "renders with the whole sky in one frame, the longest part at 30M points)")
    opts = ap.parse_args()
    if not os.path.exists(RENDER):
        sys.exit("pointgi bench: %s is not built; run ./pointgi setup" % RENDER)
    if opts.suite == "speed":
        speed(opts)
        return
    if opts.suite == "lights":
        opts.points = opts.points or [1000000]
        lights(opts)
        return
    if opts.suite == "lights-partial":
        opts.points = opts.points or [1000000]
        if "--width" not in sys.argv:
            opts.width, opts.height = 640, 480
        lights_partial(opts)
        return
    if opts.suite == "scale":
        opts.points = opts.points or [1000000, 4000000, 10000000]
        if "--width" not in sys.argv:
            opts.width, opts.height = 640, 480
        scale(opts)
        return
    opts.points = opts.points or [100000, 1000000]
    if opts.suite == "indirect":
        indirect(opts)
    elif opts.suite == "bounces":
        bounces(opts)
    else:
        direct(opts)


if __name__ == "__main__":
    main()
