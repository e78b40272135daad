#!/usr/bin/env python3
"""PointGI presets: pick them from a measured time-against-error front, then measure them.

    ./pointgi bench presets [--sweep Benchmarks/results/accuracy_presets.json] [--measure]
                            [--runs 3] [--frames 5] [--metric relmse]

1. Reads a sweep of Benchmarks/accuracy.py (one JSON, rows of every configuration on
   one or more scenes) and forms the joint front: for each configuration, the mean
   frame time and the mean error over the scenes; its Pareto front against time. It
   suggests Fast = the cheapest front point, Quality = the cheapest front point within 1%
   of the lowest error, Balanced = the knee (the front point farthest below the straight line from Fast to
   Quality in log time / log error). The presets themselves live in one table,
   Rendering/vtkPointGIPreset.cxx; this script only advises.
2. --measure renders each preset (pointgi-render --preset NAME) on every scene of the
   sweep, --runs rounds alternating the presets, median frame time over --frames
   frames, median over rounds; errors (relMSE, MRE, indirect MRE, LDR-FLIP, SSIM)
   against the same cached Mitsuba references as the sweep, with the reference's own
   noise (relMSE of the reference against its two-seed mean, from meta.json).
   Writes <out>/presets.json and a Markdown table (<out>/presets.md) for the README,
   and the plot <out>/presets.png: every sweep configuration, the joint front, and the
   measured presets.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "Benchmarks"))

import accuracy as acc  # noqa: E402
from pointgi_accuracy import exr, metrics, reference, scene as scn  # noqa: E402

PRESETS = ["fast", "balanced", "quality"]


def joint_rows(rows, metric):
    """Per configuration (label): mean frame time and mean metric over the scenes it ran on."""
    by = {}
    for r in rows:
        if r.get(metric) is None:
            continue
        by.setdefault(r["label"], []).append(r)
    scenes = set(r["scene"] for r in rows)
    out = []
    for label, rs in by.items():
        if set(r["scene"] for r in rs) != scenes:
            continue
        out.append({"label": label, "config": rs[0]["config"],
                    "median_frame_ms": sum(r["median_frame_ms"] for r in rs) / len(rs),
                    metric: sum(r[metric] for r in rs) / len(rs),
                    "per_scene": {r["scene"]: {"median_frame_ms": r["median_frame_ms"], metric: r[metric],
                                               "mre": r.get("mre"), "indirect_mre": r.get("indirect_mre")}
                                  for r in rs}})
    return out


def suggest(front):
    """Fast, Balanced (knee), Quality among the front rows (sorted by time)."""
    if not front:
        return {}
    lowest = min(r["_err"] for r in front)
    fast = front[0]
    quality = next(r for r in front if r["_err"] <= 1.01 * lowest)   # cheapest within 1% of the lowest
    x0, y0 = math.log(fast["median_frame_ms"]), math.log(fast["_err"])
    x1, y1 = math.log(quality["median_frame_ms"]), math.log(quality["_err"])
    best, knee = -1.0, fast
    for r in front:
        x, y = math.log(r["median_frame_ms"]), math.log(r["_err"])
        if x1 == x0:
            break
        line = y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        d = line - y   # below the line: better than the straight trade
        if x0 <= x <= x1 and d > best:
            best, knee = d, r
    return {"fast": fast, "balanced": knee, "quality": quality}


def measure(render, scenes, sweep, runs, frames, width, height, spp):
    """Median frame time and errors of each preset on each scene."""
    out = {p: {} for p in PRESETS}
    refs = {}
    tmp = tempfile.mkdtemp()
    for s in scenes:
        desc = scn.load(s, width, height)
        depths = sweep.get("_depths", [2, 3, 4, 5])
        refs[s] = reference.render_reference(desc, width, height, spp, depths)
    times = {(p, s): [] for p in PRESETS for s in scenes}
    images = {}
    for k in range(runs):
        for p in (PRESETS if k % 2 == 0 else PRESETS[::-1]):
            for s in scenes:
                hdr = os.path.join(tmp, "%s_%s.exr" % (p, s))
                tj = os.path.join(tmp, "%s_%s.json" % (p, s))
                # full frames (the light moves by 0.001 degrees a frame: the light-side cache
                # recomputes everything) and camera-only frames (orbit 2 degrees: cached light side)
                for mode, extra in (("full", ["--light-orbit", "0.001", "--no-camera-cache", "--hdr", hdr]), ("camera", ["--orbit", "2"])):
                    cmd = [render, "--scene", s, "--width", str(width), "--height", str(height), "--frames",
                           str(frames + 1), "--preset", p, "--timings", tj] + extra
                    r = subprocess.run(cmd, capture_output=True, text=True)
                    if r.returncode != 0:
                        raise RuntimeError("%s: %s" % (" ".join(cmd), r.stderr))
                    with open(tj) as f:
                        t = json.load(f)
                    ms = sorted(t["frame_ms"][1:])   # the first frame uploads and compiles
                    times.setdefault((p, s, mode), []).append(ms[len(ms) // 2])
                    if mode == "full":
                        times[(p, s)].append(ms[len(ms) // 2])
                        images[(p, s)] = (hdr, t)
                    print("run %d %-8s %-15s %-6s %8.1f ms" % (k, p, s, mode, ms[len(ms) // 2]), flush=True)
    for p in PRESETS:
        for s in scenes:
            hdr, t = images[(p, s)]
            ref = refs[s]
            d = sweep.get("reference_depth")
            d = int(t["bounces_requested"]) + 2 if d is None else int(d)
            img = exr.read(hdr)
            # direct part of the same preset for the indirect error
            d0 = os.path.join(tmp, "%s_%s_direct.exr" % (p, s))
            subprocess.run([render, "--scene", s, "--width", str(width), "--height", str(height), "--preset", p,
                            "--bounces", "0", "--hdr", d0], check=True, capture_output=True)
            m = metrics.all_metrics(img, ref.image("depth_" + reference._depth_name(d)), ref.mask(), exr.read(d0), ref.image("bounce_0"))
            v = sorted(times[(p, s)])
            c = sorted(times[(p, s, "camera")])
            m.update({"median_frame_ms": v[len(v) // 2], "frame_ms_runs": times[(p, s)],
                      "camera_only_frame_ms": c[len(c) // 2], "camera_only_frame_ms_runs": c, "reference_depth": d,
                      "reference_noise_relmse": ref.meta["noise"]["depth_" + reference._depth_name(d)]["relmse"],
                      "reference_noise_rel_rmse": ref.meta["noise"]["depth_" + reference._depth_name(d)]["rel_rmse"],
                      "reference_dir": ref.dir,
                      "settings": {k: t[k] for k in ("bounces_requested", "vpls", "interleave", "ism_resolution",
                                                     "pull_push", "shadow_map_resolution") if k in t}})
            out[p][s] = m
    return out


def plot(rows, joint, front, measured, metric, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    scenes = sorted(set(r["scene"] for r in rows))
    for s in scenes:
        sr = [r for r in rows if r["scene"] == s and r.get(metric) is not None]
        ax.scatter([r["median_frame_ms"] for r in sr], [r[metric] for r in sr], s=12, alpha=0.45, label=s)
    ax.plot([r["median_frame_ms"] for r in front], [r[metric] for r in front], "k--", lw=1,
            label="joint front (mean over scenes)")
    ax.scatter([r["median_frame_ms"] for r in front], [r[metric] for r in front], facecolors="none",
               edgecolors="k", s=60)
    if measured:
        for p, mk in zip(PRESETS, ["o", "s", "D"]):
            xs = [measured[p][s]["median_frame_ms"] for s in scenes if s in measured[p]]
            ys = [measured[p][s][metric] for s in scenes if s in measured[p]]
            ax.scatter(xs, ys, marker=mk, s=110, c="red", edgecolors="k", zorder=5, label="preset %s" % p)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("median frame time (ms)")
    ax.set_ylabel(metric)
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="pointgi bench presets", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", nargs="?", default="presets", choices=["presets"])
    ap.add_argument("--sweep", default=os.path.join(ROOT, "Benchmarks", "results", "accuracy_presets.json"))
    ap.add_argument("--metric", default="relmse", choices=[m for m in acc.METRICS if m != "ssim"])
    ap.add_argument("--measure", action="store_true", help="render and measure the presets")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "Benchmarks", "results"))
    o = ap.parse_args(argv)
    with open(o.sweep) as f:
        sweep = json.load(f)
    rows = sweep["rows"]
    sweep["_depths"] = sorted(set([2] + [acc.depth_for(r["config"], sweep.get("reference_depth")) for r in rows]))
    joint = joint_rows(rows, o.metric)
    for r in joint:
        r["_err"] = r[o.metric]
    front = [joint[i] for i in acc.pareto_front(joint, y=o.metric)]
    front.sort(key=lambda r: r["median_frame_ms"])
    print("Joint front (%s, mean over %s):" % (o.metric, ", ".join(sorted(set(r["scene"] for r in rows)))))
    for r in front:
        print("  %8.1f ms  %s %.4g  %s" % (r["median_frame_ms"], o.metric, r[o.metric], r["label"]))
    sug = suggest(front)
    print("Suggested: " + "; ".join("%s = %s" % (k, v["label"]) for k, v in sug.items()))
    measured = None
    if o.measure:
        render = scn.find_tool("pointgi-render")
        measured = measure(render, sweep["scenes"], sweep, o.runs, o.frames, sweep["width"], sweep["height"],
                           sweep["reference_spp"])
    os.makedirs(o.out_dir, exist_ok=True)
    res = {"sweep": os.path.relpath(o.sweep, ROOT), "metric": o.metric,
           "front": [{k: v for k, v in r.items() if k != "_err"} for r in front],
           "suggested": {k: v["label"] for k, v in sug.items()}, "measured": measured,
           "width": sweep["width"], "height": sweep["height"], "reference_spp": sweep["reference_spp"],
           "runs": o.runs, "frames": o.frames, "date": time.strftime("%Y-%m-%d %H:%M")}
    with open(os.path.join(o.out_dir, "presets.json"), "w") as f:
        json.dump(res, f, indent=1)
    plot(rows, joint, front, measured, o.metric, os.path.join(o.out_dir, "presets.png"),
         "PointGI %s vs frame time, %dx%d, 100k points, refs %d spp; sweep + joint front + presets" % (
             o.metric, sweep["width"], sweep["height"], sweep["reference_spp"]))
    if measured:
        lines = ["| preset | scene | bounces, VPLs, interleave, ISM, pull-push, shadow map | full frame (ms) | camera-only frame (ms) | "
                 "relMSE | MRE | indirect MRE | LDR-FLIP | SSIM | reference noise: relMSE, rel. RMSE |",
                 "|---|---|---|---|---|---|---|---|---|---|---|"]
        for p in PRESETS:
            for s in sweep["scenes"]:
                m = measured[p][s]
                st = m["settings"]
                lines.append("| %s | %s | %s, %s, %s, %s, %s, %s | %.0f | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f | %.1e, %.4f |" % (
                    p.capitalize(), s, st["bounces_requested"], st["vpls"], st["interleave"], st["ism_resolution"],
                    st["pull_push"], st.get("shadow_map_resolution", "-"), m["median_frame_ms"],
                    m["camera_only_frame_ms"], m["relmse"], m["mre"],
                    m["indirect_mre"] if m.get("indirect_mre") is not None else float("nan"), m["flip_ldr"],
                    m["ssim"], m["reference_noise_relmse"], m["reference_noise_rel_rmse"] or 0.0))
        md = "\n".join(lines) + "\n"
        with open(os.path.join(o.out_dir, "presets.md"), "w") as f:
            f.write(md)
        print(md)
    print("(wrote %s/presets.{json,png%s})" % (o.out_dir, ",md" if measured else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
