#!/usr/bin/env python3
"""Progressive still frames against a path-traced reference (issue 20, item 3; run on demand:
./pointgi bench progressive; never by ctest).

For the cornell scene (128x96, 30000 points, 256 VPLs, the renderer's defaults otherwise)
at each --bounces K against Mitsuba's max_depth K + 2 (256 spp, cached like every reference):
pointgi-render --accumulate N for N = 1, 2, 4, ..., 64, the relMSE and MRE of the mean of N
frames, its ratio to one frame's relMSE, and the wall time of the N frames against one
(accumulation_ms / first frame, from the timings JSON). Target: 16 frames at most 0.6 x the
relMSE of one. Writes a Markdown table and Benchmarks/results/progressive.json.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from pointgi_accuracy import exr, metrics as M, reference as R, scene as S  # noqa: E402

W, H, POINTS, VPLS, SPP = 128, 96, 30000, 256, 256


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bounces", type=int, nargs="+", default=[3, 8])
    ap.add_argument("--frames", type=int, nargs="+", default=[1, 2, 4, 8, 16, 32, 64])
    opts = ap.parse_args()
    desc = S.load("cornell", W, H)
    tmp = tempfile.mkdtemp(prefix="pointgi_progressive_")
    rows = []
    for k in opts.bounces:
        ref = R.render_reference(desc, W, H, SPP, depths=(k + 2,))
        img_ref, mask = ref.image("depth_%d" % (k + 2)), ref.mask()
        noise = ref.meta["noise"]["depth_%d" % (k + 2)]["relmse"]
        base = None
        for n in opts.frames:
            out, js = os.path.join(tmp, "b%d_n%d.exr" % (k, n)), os.path.join(tmp, "b%d_n%d.json" % (k, n))
            subprocess.run([S.find_tool("pointgi-render"), "--scene", "cornell", "--points", str(POINTS),
                            "--bounces", str(k), "--vpls", str(VPLS), "--width", str(W), "--height", str(H),
                            "--accumulate", str(n), "--hdr", out, "--timings", js],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            img = exr.read(out)
            t = json.load(open(js))
            e = M.relmse(img, img_ref, mask)
            base = base or e
            rows.append({"bounces": k, "frames": n, "relmse": e, "ratio": e / base,
                         "mre": M.mre(img, img_ref, mask), "reference_noise_relmse": noise,
                         "accumulation_ms": t["accumulation_ms"], "first_frame_ms": t["first_frame_ms"]})
            print("bounces %d, %2d frames: relMSE %.5f (%.3f x one frame)" % (k, n, e, e / base), flush=True)
    print("\n| bounces | frames | relMSE | / one frame | MRE | time / one frame |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        one = next(x for x in rows if x["bounces"] == r["bounces"] and x["frames"] == 1)
        print("| %d | %d | %.5f | %.3f | %.4f | %.1f |" % (r["bounces"], r["frames"], r["relmse"], r["ratio"],
              r["mre"], r["accumulation_ms"] / one["accumulation_ms"]))
    out = os.path.join(ROOT, "Benchmarks", "results", "progressive.json")
    with open(out, "w") as f:
        json.dump({"scene": "cornell", "width": W, "height": H, "points": POINTS, "vpls": VPLS,
                   "reference_spp": SPP, "rows": rows}, f, indent=2)
    print("\n(reference: Mitsuba max_depth bounces + 2, %d spp; its own noise relMSE in the JSON; %s)" % (SPP, out))


if __name__ == "__main__":
    main()
