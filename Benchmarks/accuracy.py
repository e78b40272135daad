#!/usr/bin/env python3
"""PointGI accuracy benchmark: run time against error (./pointgi bench accuracy).

Sweeps configurations of pointgi-render (the Cartesian product of the axes given),
renders each with --frames F, and records its median frame time and its error against
a Mitsuba reference of the same scene (pointgi_accuracy.reference, cached): relMSE,
RMSE, MRE, HDR-/LDR-FLIP, SSIM (background masked out). Writes CSV + JSON + a PNG of
time against error with the Pareto front marked, and prints the front. With
--equal-time it also renders Mitsuba for the frame time of each front configuration
and estimates the speed-up of PointGI at equal error.

Axes (each a pointgi-render flag; an axis not given is left at the renderer's default):
  --points  --shadow-map-resolution  --splat-scale  --bounces  --vpls  --interleave
  --ism-resolution  --pull-push  --light-side-budget  --ism-atlas
Bounces K (default 0, always passed explicitly) are compared with the reference of
max_depth K + 2 (0: direct only).
New renderer flags become axes by adding one line to AXES below.

Example (small):  ./pointgi bench accuracy --scenes plane cornell --points 20000 100000 \\
                    --shadow-map-resolution 512 1024 --width 160 --height 120 --spp 256

Outdoor light: --outdoor AZIMUTH ELEVATION DNI DHI replaces the scenes' spots by the sun
(degrees, W/m^2; up +y, north -z) and a uniform sky (W/m^2), in the reference (a directional
emitter and an envmap zero below the horizon) and in every PointGI run (--lights sun,sky ...;
scene.outdoor_lights), e.g. ./pointgi bench accuracy --scenes street --outdoor 120 35 3 1
--bounces 0 1 2 --vpls 128 256. --point-light X Y Z INTENSITY (repeatable) replaces them by
white point lights (W/sr; Mitsuba point emitters; scene.point_lights); with --outdoor, the
point lights join the sun and the sky.
"""
import argparse
import csv
import itertools
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from pointgi_accuracy import exr, metrics, reference, scene as scn  # noqa: E402

# axis name -> (pointgi-render flag, value type)
AXES = {
    "points": ("--points", int),
    "shadow_map_resolution": ("--shadow-map-resolution", int),
    "splat_scale": ("--splat-scale", float),
    "bounces": ("--bounces", int),
    "vpls": ("--vpls", int),
    "interleave": ("--interleave", int),
    "ism_resolution": ("--ism-resolution", int),
    "pull_push": ("--pull-push", int),
    "light_side_budget": ("--light-side-budget", int),
    "ism_atlas": ("--ism-atlas", int),
}
METRICS = ["relmse", "rmse", "mre", "flip_hdr", "flip_ldr", "ssim", "indirect_mre"]


def configurations(axes):
    """Cartesian product of {axis: [values]} as a list of dicts (axes in AXES order)."""
    names = [a for a in AXES if axes.get(a)]
    return [dict(zip(names, vals)) for vals in itertools.product(*[axes[a] for a in names])]


def render_args(config):
    """Renderer flags of a configuration; --bounces is always explicit (the renderer's default
    may change) so that the reference depth matches."""
    args = [] if "bounces" in config else ["--bounces", "0"]
    for name, value in config.items():
        args += [AXES[name][0], str(value)]
    return args


def depth_for(config, fixed=None):
    """Reference max_depth for a configuration: bounces K -> K + 2, or `fixed` when given
    (--reference-depth: every configuration against one reference)."""
    if fixed is not None:
        return int(fixed)
    return int(config.get("bounces", 0)) + 2


def pareto_front(rows, x="median_frame_ms", y="relmse", lower_is_better=True):
    """Indices of rows not dominated in (x lower, y lower, or higher when not lower_is_better)."""
    sign = 1.0 if lower_is_better else -1.0
    pts = [(r[x], sign * r[y], i) for i, r in enumerate(rows) if r.get(y) is not None and r.get(x) is not None]
    pts.sort()
    front, best = [], math.inf
    for xv, yv, i in pts:
        if yv < best:
            front.append(i)
            best = yv
    return front


def outdoor(values):
    """desc["lights"] and the pointgi-render flags of --outdoor AZIMUTH ELEVATION DNI DHI (up +y)."""
    az, el, dni, dhi = (float(v) for v in values)
    a, e = math.radians(az), math.radians(el)
    towards = [math.cos(e) * math.sin(a), math.sin(e), -math.cos(e) * math.cos(a)]  # east +x, north -z
    return scn.outdoor_lights(towards, dni, dhi, (0.0, 1.0, 0.0))


def run_pointgi(render, scene_name, width, height, frames, config, extra, out_exr):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        tpath = f.name
    cmd = [render, "--scene", scene_name, "--width", str(width), "--height", str(height),
           "--frames", str(frames), "--timings", tpath, "--hdr", out_exr] + render_args(config) + list(extra)
    # The camera stands still in these runs: without --no-camera-cache frames after the first
    # would keep the camera G-buffer (or only re-compose) and their time would not be a GI frame's.
    cmd.append("--no-camera-cache")
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    with open(tpath) as f:
        t = json.load(f)
    os.unlink(tpath)
    return t, cmd


def plot(rows, front_idx, path, metric, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    scenes = sorted(set(r["scene"] for r in rows))
    for s in scenes:
        xs = [r["median_frame_ms"] for r in rows if r["scene"] == s]
        ys = [r[metric] for r in rows if r["scene"] == s]
        ax.scatter(xs, ys, label=s, alpha=0.7)
    for s in scenes:
        f = [rows[i] for i in front_idx.get(s, [])]
        if f:
            ax.plot([r["median_frame_ms"] for r in f], [r[metric] for r in f], "k--", lw=1)
            ax.scatter([r["median_frame_ms"] for r in f], [r[metric] for r in f], facecolors="none",
                       edgecolors="k", s=90, label="Pareto front (%s)" % s)
            for r in f:
                ax.annotate(r["label"], (r["median_frame_ms"], r[metric]), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("median frame time (ms)")
    ax.set_ylabel(metric + (" (higher is better)" if metric == "ssim" else ""))
    if metric not in ("ssim",) and all((r[metric] or 0) > 0 for r in rows):
        ax.set_yscale("log")
    ax.set_xscale("log")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def equal_time(desc, ref, row, mask, metric):
    """Mitsuba at PointGI's frame time; speed-up of PointGI at equal error (MC error ~ 1/spp)."""
    seconds = row["median_frame_ms"] / 1000.0
    img, spp, secs = reference.render_equal_time(desc, desc["camera"]["width"], desc["camera"]["height"],
                                                 seconds, max_depth=depth_for(row["config"]))
    m = metrics.relmse(img, ref, mask)
    out = {"mitsuba_spp": spp, "mitsuba_seconds": secs, "mitsuba_relmse": m}
    if row["relmse"] > 0 and m > 0:
        # relMSE of Mitsuba falls as 1/spp: spp needed to match PointGI's relMSE, and its time
        spp_eq = spp * m / row["relmse"]
        t_eq = secs * spp_eq / spp
        out.update({"mitsuba_spp_at_equal_error": spp_eq, "mitsuba_seconds_at_equal_error": t_eq,
                    "pointgi_speedup_at_equal_error": t_eq / seconds})
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="pointgi bench accuracy", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", nargs="?", default="accuracy", choices=["accuracy"])
    ap.add_argument("--scenes", nargs="+", default=["cornell"], choices=scn.SCENES)
    for name, (flag, typ) in AXES.items():
        ap.add_argument(flag, dest=name, type=typ, nargs="+", default=None)
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=192)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--spp", type=int, default=1024, help="reference spp (per seed)")
    ap.add_argument("--metric", default="relmse", choices=[m for m in METRICS if m != "indirect_mre"],
                    help="error of the Pareto front and the plot")
    ap.add_argument("--equal-time", action="store_true", help="Mitsuba at equal time for the front")
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "Benchmarks", "results"))
    ap.add_argument("--name", default="accuracy", help="output file stem")
    ap.add_argument("--cache", default=None, help="reference cache folder")
    ap.add_argument("--reference-depth", type=int, default=None,
                    help="compare every configuration with the reference of this Mitsuba max_depth "
                         "(e.g. 5: direct + 3 bounces, -1: unbounded), so missing bounces count as "
                         "error; default: each configuration's own depth, bounces + 2")
    ap.add_argument("--keep-images", action="store_true", help="keep PointGI's EXRs in out-dir/<name>_images")
    ap.add_argument("--outdoor", nargs=4, type=float, default=None, metavar=("AZIMUTH", "ELEVATION", "DNI", "DHI"),
                    help="the sun and a uniform sky instead of the scenes' spots (see above)")
    ap.add_argument("--point-light", nargs=4, type=float, action="append", default=None,
                    metavar=("X", "Y", "Z", "INTENSITY"), help="a white point light (repeatable, see above)")
    ap.add_argument("--render-args", default="",
                    help="extra pointgi-render flags for every run, e.g. '--light-orbit 0.001': the light "
                         "moves by a negligible angle each frame, so the light-side cache recomputes every "
                         "frame and the median is the full GI frame time (default: later frames may be "
                         "camera-only frames from the cache)")
    o = ap.parse_args(argv)

    axes = {a: getattr(o, a) for a in AXES if getattr(o, a)}
    if not axes:
        axes = {"points": [20000, 100000], "shadow_map_resolution": [512, 1024, 2048], "splat_scale": [1.0, 1.5]}
    configs = configurations(axes)
    render = scn.find_tool("pointgi-render")
    os.makedirs(o.out_dir, exist_ok=True)
    img_dir = os.path.join(o.out_dir, o.name + "_images") if o.keep_images else tempfile.mkdtemp()
    os.makedirs(img_dir, exist_ok=True)
    rows = []
    refs = {}
    t_start = time.time()
    lights, light_flags = outdoor(o.outdoor) if o.outdoor else (None, [])
    if o.point_light:
        pl, pflags = scn.point_lights([(p[:3], p[3], (1.0, 1.0, 1.0)) for p in o.point_light])
        if lights is None:
            lights, light_flags = pl, pflags
        else:
            # --lights sun,sky,point: the point lights join the sun and the sky.
            lights = lights + pl
            light_flags = light_flags[:1] + [light_flags[1] + ",point"] + light_flags[2:] + pflags[2:]
    for s in o.scenes:
        desc = scn.load(s, o.width, o.height)
        if lights is not None:
            desc["lights"] = lights
        depths = sorted(set([2] + [depth_for(c, o.reference_depth) for c in configs]))
        ref = reference.render_reference(desc, o.width, o.height, o.spp, depths, cache_dir=o.cache)
        refs[s] = (desc, ref)
        mask = ref.mask()
        ref_direct = ref.image("bounce_0")
        for i, c in enumerate(configs):
            label = " ".join("%s=%s" % (k, v) for k, v in c.items())
            out_exr = os.path.join(img_dir, "%s_%03d.exr" % (s, i))
            t, cmd = run_pointgi(render, s, o.width, o.height, o.frames, c,
                                 shlex.split(o.render_args) + light_flags, out_exr)
            img = exr.read(out_exr)
            d = depth_for(c, o.reference_depth)
            target = ref.image("depth_" + reference._depth_name(d))
            direct_img = None
            if d > 2 or d < 0:  # indirect part of PointGI: the same configuration with bounces 0
                c0 = dict(c, bounces=0)
                out0 = out_exr[:-4] + "_direct.exr"
                run_pointgi(render, s, o.width, o.height, 1, c0, light_flags, out0)
                direct_img = exr.read(out0)
            m = metrics.all_metrics(img, target, mask, direct_img, ref_direct if d > 2 else None)
            row = {"scene": s, "label": label, "config": c, "median_frame_ms": t["median_frame_ms"],
                   "reference_depth": d, "reference_noise_relmse": ref.meta["noise"]["depth_" + reference._depth_name(d)]["relmse"],
                   "command": " ".join(cmd[1:])}
            row.update(m)
            row.update({"stages_gpu_ms": t.get("stages_gpu_ms", {})})
            rows.append(row)
            print("%-8s %-55s %8.1f ms  relMSE %.4g  FLIP-LDR %.4f  SSIM %.4f" % (
                s, label, row["median_frame_ms"], row["relmse"], row["flip_ldr"], row["ssim"]), flush=True)

    lower = o.metric != "ssim"
    fronts = {}
    for s in o.scenes:
        idx = [i for i, r in enumerate(rows) if r["scene"] == s]
        sub = [rows[i] for i in idx]
        fronts[s] = [idx[j] for j in pareto_front(sub, y=o.metric, lower_is_better=lower)]
    for s, f in fronts.items():
        for i in f:
            rows[i]["pareto"] = True
    for r in rows:
        r.setdefault("pareto", False)

    if o.equal_time:
        for s, f in fronts.items():
            desc, ref = refs[s]
            for i in f:
                r = rows[i]
                r["equal_time"] = equal_time(desc, ref.image("depth_" + reference._depth_name(r["reference_depth"])), r,
                                             ref.mask(), o.metric)

    base = os.path.join(o.out_dir, o.name)
    fields = ["scene", "label"] + list(AXES) + ["median_frame_ms", "reference_depth"] + METRICS + [
        "reference_noise_relmse", "pareto", "mitsuba_spp", "mitsuba_relmse", "pointgi_speedup_at_equal_error"]
    with open(base + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            flat = dict(r)
            flat.update(r["config"])
            flat.update(r.get("equal_time", {}))
            w.writerow(flat)
    meta = {"scenes": o.scenes, "axes": axes, "render_args": o.render_args, "outdoor": o.outdoor, "point_lights": o.point_light, "width": o.width, "height": o.height, "frames": o.frames,
            "reference_spp": o.spp, "reference_depth": o.reference_depth, "metric": o.metric, "seconds": time.time() - t_start,
            "references": {s: {"dir": ref.dir, "noise": ref.meta["noise"], "variant": ref.meta["variant"],
                               "seconds_per_seed": ref.meta["seconds_per_seed"]} for s, (_, ref) in refs.items()},
            "front": {s: [rows[i]["label"] for i in f] for s, f in fronts.items()}, "rows": rows}
    with open(base + ".json", "w") as f:
        json.dump(meta, f, indent=1)
    plot(rows, fronts, base + ".png", o.metric,
         "PointGI time vs %s, %dx%d, ref %d spp (%s)" % (o.metric, o.width, o.height, o.spp, ", ".join(o.scenes)))

    print("\nPareto front (%s against median frame time):" % o.metric)
    print("| scene | configuration | median frame (ms) | relMSE | RMSE | MRE | HDR-FLIP | LDR-FLIP | SSIM | ref noise relMSE |%s"
          % (" Mitsuba equal-time spp | relMSE | PointGI speed-up at equal error |" if o.equal_time else ""))
    print("|---|---|---|---|---|---|---|---|---|---|%s" % ("---|---|---|" if o.equal_time else ""))
    for s, f in fronts.items():
        for i in f:
            r = rows[i]
            line = "| %s | %s | %.1f | %.4g | %.4g | %.4f | %.4f | %.4f | %.4f | %.2g |" % (
                s, r["label"], r["median_frame_ms"], r["relmse"], r["rmse"], r["mre"], r["flip_hdr"],
                r["flip_ldr"], r["ssim"], r["reference_noise_relmse"])
            if o.equal_time:
                e = r["equal_time"]
                line += " %d | %.4g | %s |" % (e["mitsuba_spp"], e["mitsuba_relmse"],
                                               "%.3gx" % e["pointgi_speedup_at_equal_error"]
                                               if "pointgi_speedup_at_equal_error" in e else "-")
            print(line)
    print("\n(wrote %s.csv, %s.json, %s.png; %.0f s)" % (base, base, base, time.time() - t_start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
