"""Cost of distributed GI: 1, 2 and 3 pvbatch ranks on the same cloud, side by side.

    pvpython Benchmarks/distributed.py --plugin build/lib/paraview-5.11/plugins/PointGI/PointGI.so
        [--points 1000000] [--ranks 1,2,3] [--size 960x540] [--frames 5]
        [--out Benchmarks/results/distributed.json]

(under Xvfb, e.g. `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython ...`). For each
rank count, `mpiexec -np N pvbatch` opens the Cornell room of --points points
(PointGIScene), spreads it over the ranks (RedistributeDataSet, ExtractSurface), shows it
as Point Cloud GI (1 bounce, the default automatic exposure) and renders:
  - the first frame (every rank gathers the whole cloud, builds the light side);
  - --frames camera-only frames (the camera turns 2 degrees each), timed on rank 0;
  - the same cloud as plain points ("Points" representation), for the ratio.
Every rank writes its own numbers (property GIWriteStats): own and whole points, the
gather's bytes and seconds, resident memory, the point buffer's GPU bytes and the GPU
time of each stage (GICollectTimings). The table printed at the end is what the README
quotes; the JSON holds every rank's numbers.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def render(args):
    import paraview.simple as pvs
    pvs.LoadPlugin(args.plugin, remote=False, ns=globals())
    pvs._DisableFirstRenderCameraReset()
    w, h = (int(v) for v in args.size.split("x"))
    src = globals()["PointGIScene"](Scene="Cornell", NumberOfPoints=args.points, Seed=1)
    surf = pvs.ExtractSurface(Input=pvs.RedistributeDataSet(Input=src))
    view = pvs.CreateView("RenderView")
    view.ViewSize = [w, h]
    view.OrientationAxesVisibility = 0
    view.CameraPosition = [0.0, 1.0, 1.45]
    view.CameraFocalPoint = [0.0, 1.0, -1.5]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 55.0
    d = pvs.Show(surf, view)
    d.SetRepresentationType("Point Cloud GI")
    d.GIAlbedoArray = "albedo"
    d.GILightMode = "Explicit"
    d.GILightPosition = [0.0, 1.95, 0.0]
    d.GILightFocalPoint = [0.0, 0.0, 0.0]
    d.GILightCutoffAngle = 50.0
    d.GILightBeamAngle = 40.0
    d.GILightIntensity = 10.0
    d.GIBounces = 1
    d.GICollectTimings = 1
    surf.UpdatePipeline()
    t0 = time.time()
    pvs.Render(view)
    first = time.time() - t0
    def write_stats(tag):
        # Every rank writes its own JSON (vtkPointGIRepresentation::WriteGIStats).
        d.GIWriteStats = args.out_prefix + "." + tag
        d.UpdateVTKObjects()
        d.GIWriteStats = ""
        d.UpdateVTKObjects()

    write_stats("first")
    cam = pvs.GetActiveCamera()
    times = []
    for _ in range(args.frames):
        cam.Azimuth(2.0)
        t0 = time.time()
        pvs.Render(view)
        times.append(time.time() - t0)
    write_stats("camera")
    d.SetRepresentationType("Points")
    pvs.Render(view)
    plain = []
    for _ in range(args.frames):
        cam.Azimuth(2.0)
        t0 = time.time()
        pvs.Render(view)
        plain.append(time.time() - t0)
    print("TIMES " + json.dumps({"first_s": first, "camera_s": times, "plain_s": plain}))
    sys.stdout.flush()


def median(v):
    v = sorted(v)
    return v[len(v) // 2]


def drive(args):
    out_dir = os.path.join(os.path.dirname(os.path.abspath(args.out)), "distributed_runs")
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    results = []
    for n in [int(v) for v in args.ranks.split(",")]:
        prefix = os.path.join(out_dir, "np%d" % n)
        cmd = (["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", str(n)] if n > 1 else [])
        cmd += [shutil.which("pvbatch") or "pvbatch", os.path.abspath(__file__), "--plugin", args.plugin,
                "--render", "--points", str(args.points), "--size", args.size,
                "--frames", str(args.frames), "--out-prefix", prefix]
        print("running: " + " ".join(cmd))
        sys.stdout.flush()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
        text = p.stdout.decode(errors="replace")
        line = [l for l in text.splitlines() if l.startswith("TIMES ")]
        if p.returncode != 0 or not line:
            print(text[-4000:])
            sys.exit("pvbatch on %d ranks failed" % n)
        times = json.loads(line[-1][6:])
        ranks = []
        for r in range(n):
            first = json.load(open("%s.first.rank%d.json" % (prefix, r)))
            camera = json.load(open("%s.camera.rank%d.json" % (prefix, r)))
            ranks.append({"first": first, "camera": camera})
        results.append({"ranks": n, "times": times, "per_rank": ranks})
    summary = []
    for res in results:
        n = res["ranks"]
        t = res["times"]
        cam_ms = 1000.0 * median(t["camera_s"])
        plain_ms = 1000.0 * median(t["plain_s"])
        first_ranks = [r["first"] for r in res["per_rank"]]
        cam_ranks = [r["camera"] for r in res["per_rank"]]
        row = {
            "ranks": n,
            "first_frame_ms": 1000.0 * t["first_s"],
            "camera_frame_ms": cam_ms,
            "plain_frame_ms": plain_ms,
            "gi_over_plain": cam_ms / plain_ms if plain_ms > 0 else None,
            "own_points": [r["own_points"] for r in first_ranks],
            "whole_points": first_ranks[0]["whole_points"],
            "gather_bytes_per_rank": [r["gather_bytes"] for r in first_ranks],
            "gather_ms_per_rank": [1000.0 * r["gather_seconds"] for r in first_ranks],
            # Camera-only frames (no gather: builds stay at 1), as each rank counted them
            # (vtkPointGIPass::GetLastFrameCommunicationBytes): the per-frame flags, the
            # automatic exposure's histogram and the merge-filter's depth composite.
            "camera_frame_bytes_per_rank": [r.get("frame_comm_bytes", 0) for r in cam_ranks],
            "camera_frame_composite_ms_per_rank": [r.get("frame_composite_ms", 0) for r in cam_ranks],
            "builds_after_camera_frames": [r["builds"] for r in cam_ranks],
            "rss_mb_per_rank": [r["rss_kb"] / 1024.0 for r in cam_ranks],
            "point_buffer_mb_per_rank": [r["point_buffer_bytes"] / 2 ** 20 for r in cam_ranks],
            "point_host_mb_per_rank": [r.get("point_host_bytes", 0) / 2 ** 20 for r in cam_ranks],
            "camera_gbuffer_ms_per_rank": [r["stages_ms"].get("camera-gbuffer", 0.0) for r in cam_ranks],
            "stages_first_ms_rank0": first_ranks[0]["stages_ms"],
            "stages_camera_ms_rank0": cam_ranks[0]["stages_ms"],
        }
        summary.append(row)
    with open(args.out, "w") as f:
        json.dump({"command": " ".join(sys.argv), "points": args.points, "size": args.size,
                   "summary": summary, "raw": results}, f, indent=1)
    print("| ranks | first frame (ms) | camera-only frame (ms) | plain points (ms) | GI / plain "
          "| own points per rank | gather per rank (MB, ms) | camera frame bytes | RSS per rank (MB) "
          "| camera G-buffer GPU ms per rank |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in summary:
        print("| %d | %.0f | %.0f | %.0f | %.1f | %s | %s | %s | %s | %s |" % (
            r["ranks"], r["first_frame_ms"], r["camera_frame_ms"], r["plain_frame_ms"],
            r["gi_over_plain"], ", ".join(str(v) for v in r["own_points"]),
            ", ".join("%.0f, %.0f" % (b / 2 ** 20, m) for b, m in
                      zip(r["gather_bytes_per_rank"], r["gather_ms_per_rank"])),
            ", ".join("%.0f" % v for v in r["camera_frame_bytes_per_rank"]),
            ", ".join("%.0f" % v for v in r["rss_mb_per_rank"]),
            ", ".join("%.1f" % v for v in r["camera_gbuffer_ms_per_rank"])))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--points", type=int, default=1000000)
    ap.add_argument("--ranks", default="1,2,3")
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(HERE, "results", "distributed.json"))
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--out-prefix", default="")
    args = ap.parse_args()
    if args.render:
        render(args)
    else:
        drive(args)


if __name__ == "__main__":
    main()
