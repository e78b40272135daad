#!/usr/bin/env python3
"""PointGI benchmarks (run on demand: ./pointgi bench [direct|indirect|bounces]; never by ctest).

bounces: frame time against bounces (1-4) and VPL count (64, 128, 256) on the
Cornell scene at 1280x720, previous-VPL-only (default) and full transport, with
a --plain frame of the same cloud measured in the same run (as the paper's
figure 10). Writes Benchmarks/results/bounces.json.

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


def direct(opts):
    rows = []
    for n in opts.points:
        common = ["--scene", "cornell", "--points", str(n), "--width", str(opts.width),
                  "--height", str(opts.height)]
        # Alternate plain and GI runs so that machine noise hits both alike.
        plain, gi = [], []
        for _ in range(opts.repeats):
            plain.append(render(common + ["--plain"], opts.frames)["median_frame_ms"])
            g = render(common, opts.frames)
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
    common = ["--scene", "cornell", "--points", str(opts.points[0]), "--width", str(opts.width),
              "--height", str(opts.height), "--bounces", "1"]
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
    common = ["--scene", "cornell", "--points", str(n), "--width", str(opts.width),
              "--height", str(opts.height), "--bounce-threshold", "0"]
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
    print("(median of %d frames, median of %d runs; ratio = frame / plain frame; JSON in %s)"
          % (opts.frames, opts.repeats, out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", nargs="?", default="direct", choices=["direct", "indirect", "bounces"])
    ap.add_argument("--points", type=int, nargs="+", default=[100000, 1000000])
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=720)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=3)
    opts = ap.parse_args()
    if not os.path.exists(RENDER):
        sys.exit("pointgi bench: %s is not built; run ./pointgi setup" % RENDER)
    if opts.suite == "indirect":
        indirect(opts)
    elif opts.suite == "bounces":
        bounces(opts)
    else:
        direct(opts)


if __name__ == "__main__":
    main()
