#!/usr/bin/env python3
"""PointGI benchmarks (run on demand: ./pointgi bench [direct]; never by ctest).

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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", nargs="?", default="direct", choices=["direct"])
    ap.add_argument("--points", type=int, nargs="+", default=[100000, 1000000])
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=720)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=3)
    opts = ap.parse_args()
    if not os.path.exists(RENDER):
        sys.exit("pointgi bench: %s is not built; run ./pointgi setup" % RENDER)
    direct(opts)


if __name__ == "__main__":
    main()
