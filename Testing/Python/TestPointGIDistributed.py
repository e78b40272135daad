"""GI on several MPI ranks equals GI in one process (pvbatch and pvserver, IceT compositing).

Driver (what ctest runs, under the suite's Xvfb):

    pvpython TestPointGIDistributed.py --plugin <PointGI.so> --temp-dir <dir>
        [--mode pvbatch|pvserver] [--ranks 2,3] [--bounces 0,1,3]

--mode pvbatch (default): `mpiexec -np N pvbatch` renders the scene on N ranks, for each N
and the single-process reference (N = 1). --mode pvserver: `mpiexec -np N pvserver` with a
pvpython client that connects to it, once with remote rendering (the servers render, IceT
composites, the client gets the image) and once with local rendering (the geometry is
delivered to the client, which renders it alone), then the ParaView GUI connected to such a
server (`paraview --server-url=cs://... --script=this file`, remote rendering; the arguments
come through POINTGI_DIST_ARGS, the output through POINTGI_DIST_RESULT); the reference is a
builtin session.

The scene: the Cornell room of 40,000 points (PointGIScene), spread over the ranks by
RedistributeDataSet and turned into a polygonal point cloud by ExtractSurface, as a user
does; seen from inside with its spot light, so that the box's shadow on the floor and the
walls' colour bleeding cross the ranks' pieces (each rank holds a spatial block of the
room). For 0, 1 and 3 bounces the test checks against the reference:
  - the LDR screenshot: mean absolute difference under 1% (of 255, over all pixels);
  - the HDR radiance (GIWriteHDR: each rank's linear radiance and view depth, composited
    here by depth): relative RMSE under 3% over the covered pixels.
Progressive still frames: 4 still renders with GIProgressiveFrames 4 (1 bounce) give a mean
whose HDR radiance is within 1% (relative RMSE) of one process's mean: each frame is
composited across the ranks before it is added (vtkPointGIAccumulatePass), so jittered edge
pixels average the right rank's radiance (mutation fault-distributed-accumulate: each rank
adds its own image). pvbatch also reports a complete mean of 4 frames (GIAccumulation).
With 1 bounce and no per-point indirect cache the HDR radiance must be exact (relative RMSE
under 0.1%): the merge-filter reads its inputs composited across the ranks (mutation
fault-distributed-filter: each rank filters its own image).
A close view of one corner leaves some ranks with no point in view: the frame must finish
(a hang fails the session timeout) and match. A rectangle selection while GI is shown must
pick about what the Points representation picks in the same session, and GI must render the
same picture afterwards (not in the GUI session). It also checks that the points really are spread (every rank holds a part of them and
none all of them: property GIDistributed) and that GI ran. A missing mpiexec skips the
test and says so. The mutation test PointGI.Mutation.local-light-side plants a fault
(each rank builds its light side from its own piece alone): the HDR check then fails.
"""
import argparse
import json
import os
import shutil
import socket
import subprocess
import sys
import time

import numpy as np

# (paraview --script may run this file without __file__: the driver then names its folder)
HERE = os.environ.get("POINTGI_DIST_HERE") or os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "TestPointGIDistributed.py")
LDR_LIMIT = 0.01
HDR_LIMIT = 0.03
SIZE = [200, 150]
# Close to the floor's corner under the red wall (x = -1, z = 1.45 is the room's open side).
SELECT_RECT = [60, 40, 140, 110]  # display pixels of the 200 x 150 view: the back wall, the box
PROGRESSIVE_FRAMES = 4
# The mean of the progressive frames: measured 0.0000 on 2 and 3 ranks, where each frame is
# composited across the ranks before it is added (and filtered on the composited image; frames
# after the first do not use the indirect cache); 0.005 / 0.028 when each rank adds
# its own image (mutation fault-distributed-accumulate), since a jittered edge pixel's
# nearest rank changes from frame to frame.
PROGRESSIVE_HDR_LIMIT = 0.01
# One bounce without the indirect cache: measured 0.0000 on 2 and 3 ranks, where the
# merge-filter reads its inputs composited across the ranks (vtkPointGIFilterPass); 0.0082 on
# 2 ranks when each rank filters its own image (mutation fault-distributed-filter).
FILTER_HDR_LIMIT = 0.001
CORNER_CAMERA = dict(position=[-0.55, 0.45, 0.2], focal=[-1.0, 0.0, -0.4], angle=35.0)


def log(msg):
    print(msg)
    sys.stdout.flush()
    if os.environ.get("POINTGI_DIST_RESULT"):
        # Inside the ParaView GUI (paraview --script) the output goes to this file.
        with open(os.environ["POINTGI_DIST_RESULT"], "a") as f:
            f.write(msg + "\n")


def fail(msg):
    log("FAILED: " + msg)
    os._exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    log("ok: " + msg)


def read_pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    c = 3 if kind == b"PF" else 1
    return data.reshape(h, w, c)


def composite_hdr(prefix, ranks):
    """Z-composite the ranks' HDR images (GIWriteHDR files): nearest positive depth wins."""
    best_depth = None
    best_rgb = None
    for r in range(ranks):
        rgb = read_pfm("%s.rank%d.pfm" % (prefix, r))
        depth = read_pfm("%s.rank%d.depth.pfm" % (prefix, r))[:, :, 0]
        depth = np.where(depth > 0.0, depth, np.inf)
        if best_depth is None:
            best_depth, best_rgb = depth, rgb.copy()
        else:
            nearer = depth < best_depth
            best_depth = np.where(nearer, depth, best_depth)
            best_rgb[nearer] = rgb[nearer]
    return best_rgb, np.isfinite(best_depth)


def read_png(path):
    import pointgi_pvtest
    return pointgi_pvtest.read_png(path).astype(float)


# ---------------------------------------------------------------------------------------
# Render mode: one session (pvbatch on N ranks, or a client of a pvserver, or builtin).
def render(args):
    import paraview.simple as pvs
    if args.connect and not args.gui:
        pvs.Connect("localhost", args.connect)
    if args.connect:
        pvs.LoadPlugin(args.plugin, remote=True, ns=globals())
    pvs.LoadPlugin(args.plugin, remote=False, ns=globals())
    pvs._DisableFirstRenderCameraReset()
    sys.path.insert(0, HERE)
    import pointgi_pvtest as t
    if args.connect:
        settings = pvs.GetSettingsProxy("RenderViewSettings")
        # 0: the servers render (remote rendering); huge: the client renders (local).
        settings.RemoteRenderThreshold = 0.0 if args.remote else 1.0e9
    src = globals()["PointGIScene"](Scene="Cornell", NumberOfPoints=40000, Seed=1)
    red = pvs.RedistributeDataSet(Input=src)
    surf = pvs.ExtractSurface(Input=red)
    view = t.make_view(SIZE)
    if args.gui:
        pvs.AssignViewToLayout(view)  # a GUI view renders once it is in a layout
    t.cornell_camera(view)
    d = pvs.Show(surf, view)
    t.cornell_gi(d)
    for b in args.bounce_list:
        d.GIBounces = b
        pvs.Render(view)
        png = "%s.b%d.png" % (args.out, b)
        pvs.SaveScreenshot(png, view, ImageResolution=SIZE, TransparentBackground=0)
        d.GIWriteHDR = "%s.b%d" % (args.out, b)
        d.UpdateVTKObjects()
        d.GIWriteHDR = ""
        d.UpdateVTKObjects()
        d.UpdatePropertyInformation()
        state = list(d.GetProperty("GIPassState").GetData())
        dist = list(d.GetProperty("GIDistributed").GetData())
        refine = int(d.GetProperty("GIAccumulation").GetData()[2])
        # pvbatch has no client to render again: large clouds come refined in one frame.
        check(args.connect or refine == 0,
              "pvbatch renders a large cloud's sky and clip planes in its first frame (RefinePoints %d)"
              % refine)
        log("RESULT bounces=%d ran_gi=%d ranks=%d local=%d whole=%d gather_bytes=%d"
            % (b, state[1], dist[0], dist[1], dist[2], dist[3]))
    # The merge-filter on the image composited across the ranks: without the per-point
    # indirect cache (whose block mask each rank decides from its own points), 1 bounce is
    # exact (FILTER_HDR_LIMIT).
    d.GIBounces = 1
    d.GICacheIndirectLight = 0
    pvs.Render(view)
    pvs.SaveScreenshot("%s.filter.png" % args.out, view, ImageResolution=SIZE, TransparentBackground=0)
    d.GIWriteHDR = "%s.filter" % args.out
    d.UpdateVTKObjects()
    d.GIWriteHDR = ""
    d.GICacheIndirectLight = 1
    d.UpdateVTKObjects()
    # Progressive still frames (GIProgressiveFrames): PROGRESSIVE_FRAMES still renders with
    # nothing changed accumulate their mean on every rank in step (each frame's VPL set,
    # interleave pattern and jitter from its index), as in one process.
    d.GIBounces = 1
    d.GIProgressiveFrames = PROGRESSIVE_FRAMES
    for _ in range(PROGRESSIVE_FRAMES):
        pvs.Render(view)
    d.UpdatePropertyInformation()
    frames, pending = [int(v) for v in d.GetProperty("GIAccumulation").GetData()[:2]]
    # The HDR mean first: a screenshot at a size other than the view's (the GUI's layout)
    # renders anew and starts a new mean.
    d.GIWriteHDR = "%s.prog" % args.out
    d.UpdateVTKObjects()
    d.GIWriteHDR = ""
    d.UpdateVTKObjects()
    pvs.SaveScreenshot("%s.prog.png" % args.out, view, ImageResolution=SIZE, TransparentBackground=0)
    d.GIProgressiveFrames = 1
    log("PROGRESSIVE frames=%d pending=%d" % (frames, pending))
    # A close view of one corner: some ranks have no point in view. IceT must still call
    # the pass there (RENDER_EMPTY_IMAGES), or their missing collective steps hang the frame.
    d.GIBounces = 1
    view.CameraPosition = CORNER_CAMERA["position"]
    view.CameraFocalPoint = CORNER_CAMERA["focal"]
    view.CameraViewAngle = CORNER_CAMERA["angle"]
    pvs.Render(view)
    pvs.SaveScreenshot("%s.corner.png" % args.out, view, ImageResolution=SIZE, TransparentBackground=0)
    d.GIWriteHDR = "%s.corner" % args.out
    d.UpdateVTKObjects()
    d.GIWriteHDR = ""
    d.UpdateVTKObjects()
    log("RESULT bounces=-1 ran_gi=1 ranks=0 local=0 whole=0 gather_bytes=0")
    # Selection while GI is shown: a rectangle over the back wall and the box picks what it
    # picks with the plain Points representation in the same session; then GI again.
    # (Not inside the GUI: a scripted selection there waits on the GUI's own event loop;
    # the pvpython client covers the client-server path.)
    t.cornell_camera(view)
    counts = {}
    for rep in (() if args.gui else ("Points", "Point Cloud GI")):
        d.SetRepresentationType(rep)
        pvs.Render(view)
        pvs.SelectSurfacePoints(Rectangle=SELECT_RECT, View=view)
        picked = pvs.ExtractSelection(Input=surf, Selection=surf.GetSelectionInput(surf.Port))
        picked.UpdatePipeline()
        counts[rep] = picked.GetDataInformation().GetNumberOfPoints()
        pvs.ClearSelection(surf)
        pvs.Delete(picked)
    d.GIBounces = 1
    pvs.Render(view)
    pvs.SaveScreenshot("%s.after_selection.png" % args.out, view, ImageResolution=SIZE,
                       TransparentBackground=0)
    if counts:
        log("SELECTED %d %d" % (counts["Points"], counts["Point Cloud GI"]))
    pvs.Delete(d)
    pvs.Delete(view)
    if args.connect and not args.gui:
        pvs.Disconnect()
    log("RENDERED")


# ---------------------------------------------------------------------------------------
# Driver mode.
def free_port():
    s = socket.socket()
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def mpiexec_prefix(n):
    return ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", str(n)]


SESSION_TIMEOUT = 180  # seconds; a session takes 5-15 s here (--session-timeout)


def run(cmd, what, env=None, result_file=None):
    log("running: " + " ".join(cmd))
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env,
                           timeout=SESSION_TIMEOUT, start_new_session=True)
    except subprocess.TimeoutExpired as e:
        out = (e.output or b"").decode(errors="replace")
        log(out[-3000:])
        if "--out" in cmd:
            subprocess.run(["pkill", "-f", "--", "--out " + cmd[cmd.index("--out") + 1]])
        fail("%s did not finish within %d s (a hang: a rank left out of a collective step?)"
             % (what, SESSION_TIMEOUT))
    out = p.stdout.decode(errors="replace")
    if result_file:
        # The GUI's exit code and output do not report the script's: its log file does.
        out = open(result_file).read() if os.path.exists(result_file) else out
    if p.returncode != 0 or "RENDERED" not in out:
        log(out[-6000:])
        fail("%s did not finish (exit code %d)" % (what, p.returncode))
    results = {}
    for line in out.splitlines():
        if line.startswith("RESULT "):
            fields = dict(kv.split("=") for kv in line.split()[1:])
            if int(fields["bounces"]) >= 0:
                results[int(fields["bounces"])] = {k: int(v) for k, v in fields.items()}
        if line.startswith("PROGRESSIVE "):
            results["progressive"] = {k: int(v) for k, v in
                                      (kv.split("=") for kv in line.split()[1:])}
        if line.startswith("SELECTED "):
            results["selected"] = [int(v) for v in line.split()[1:3]]
    for line in out.splitlines():
        if "Warning" in line or "ERROR" in line:
            log("  [%s] %s" % (what, line.strip()))
    return results


def self_cmd(args, extra):
    cmd = ["--plugin", args.plugin, "--render", "--bounces", args.bounces] + extra
    return [SCRIPT] + cmd


def env_with_path():
    # pvpython (the driver) is an MPI singleton: its Open MPI / PMIx variables would make
    # the children's mpiexec think it runs inside a job.
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    env["PYTHONPATH"] = HERE + os.pathsep + env.get("PYTHONPATH", "")
    return env


def render_pvbatch(args, n, out):
    cmd = ([] if n == 1 else mpiexec_prefix(n)) + [args.pvbatch] + self_cmd(args, ["--out", out])
    return run(cmd, "pvbatch on %d rank(s)" % n, env_with_path())


def render_pvserver(args, n, out, remote, gui=False):
    import select
    port = free_port()
    server = subprocess.Popen(mpiexec_prefix(n) + [args.pvserver, "--server-port=%d" % port],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env_with_path())
    try:
        # pvserver prints "Accepting connection(s): host:port" once it listens.
        deadline = time.time() + 120
        seen = b""
        while b"Accepting connection" not in seen:
            if time.time() > deadline or server.poll() is not None:
                print(seen.decode(errors="replace")[-3000:])
                fail("pvserver on %d ranks did not start listening on port %d" % (n, port))
            ready, _, _ = select.select([server.stdout], [], [], 1.0)
            if ready:
                seen += os.read(server.stdout.fileno(), 4096)
        extra = ["--out", out, "--connect", str(port)] + (["--remote"] if remote else [])
        if gui:
            # The ParaView GUI connected to the server (as File > Connect does), running
            # this script in its Python shell; the arguments come through the environment.
            env = env_with_path()
            env["POINTGI_DIST_ARGS"] = json.dumps(self_cmd(args, extra + ["--gui"])[1:])
            env["POINTGI_DIST_RESULT"] = out + ".log"
            env["POINTGI_DIST_HERE"] = HERE
            # A settings folder of its own, without the welcome dialog (a modal dialog blocks
            # the GUI while it connects).
            config = out + ".config"
            os.makedirs(os.path.join(config, "ParaView"), exist_ok=True)
            with open(os.path.join(config, "ParaView", "ParaView5.11.0.ini"), "w") as f:
                f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
            env["XDG_CONFIG_HOME"] = config
            return run([args.paraview, "--server-url=cs://localhost:%d" % port,
                        "--script=" + SCRIPT, "--exit"],
                       "the ParaView GUI connected to pvserver on %d ranks" % n, env,
                       result_file=out + ".log")
        return run([args.pvpython] + self_cmd(args, extra),
                   "pvpython client of pvserver on %d ranks (%s rendering)"
                   % (n, "remote" if remote else "local"), env_with_path())
    finally:
        server.kill()
        server.wait()


def compare(ref, test, bounces, what, hdr_ranks, tag=None, hdr_limit=HDR_LIMIT):
    tag = tag or "b%d" % bounces
    a = read_png("%s.%s.png" % (ref, tag))
    b = read_png("%s.%s.png" % (test, tag))
    mad = float(np.abs(a - b).mean() / 255.0)
    check(a.mean() > 8.0, "%s, %d bounce(s): the reference is lit (mean %.1f)" % (what, bounces, a.mean()))
    check(mad < LDR_LIMIT, "%s, %d bounce(s): LDR mean absolute difference %.4f < %.2f"
          % (what, bounces, mad, LDR_LIMIT))
    if hdr_ranks:
        h0, m0 = composite_hdr("%s.%s" % (ref, tag), 1)
        h1, m1 = composite_hdr("%s.%s" % (test, tag), hdr_ranks)
        covered = m0 | m1
        diff = np.sqrt(np.mean((h1[covered] - h0[covered]) ** 2))
        norm = np.sqrt(np.mean(h0[covered] ** 2))
        rel = float(diff / max(norm, 1e-30))
        check(rel < hdr_limit, "%s, %d bounce(s): HDR relative RMSE %.4f < %g (ranks' images "
              "composited by depth)" % (what, bounces, rel, hdr_limit))


def select_checks(ref_res, res, out, ref, what):
    """Point selection while GI is shown picks about what the plain Points representation picks
    in the same session, and GI renders the same picture after it. (ParaView's parallel
    selection itself picks fewer points on N ranks than in one process: 1341 of 2452 with the
    Points representation on 2 ranks; and with GI shown it picks 10-25% fewer than the Points
    representation, in one process too: 1925 of 2452.)"""
    plain, gi = res.get("selected", [0, 0])
    check(plain > 100 and 0.7 * plain <= gi <= 1.05 * plain, "%s: a rectangle selection while GI "
          "is shown picks %d points (the Points representation: %d; at least 70%% of it)"
          % (what, gi, plain))
    after = read_png("%s.after_selection.png" % out)
    mad = float(np.abs(after - read_png("%s.b1.png" % ref)).mean() / 255.0)
    check(mad < LDR_LIMIT, "%s: after the selection GI renders the same picture (mean absolute "
          "difference %.4f to one process's)" % (what, mad))


def progressive_checks(ref, out, res, what, hdr_ranks):
    """The mean of PROGRESSIVE_FRAMES still frames equals one process's mean. pvbatch reports
    the frames in it (GIAccumulation); a client's representation does not render, so there the
    images tell."""
    if res is not None:
        got = res.get("progressive", {})
        check(got.get("frames") == PROGRESSIVE_FRAMES and got.get("pending") == 0,
              "%s: %d still renders give a complete mean of %d frames (%s)"
              % (what, PROGRESSIVE_FRAMES, PROGRESSIVE_FRAMES, got))
    compare(ref, out, 1, "%s, mean of %d progressive frames" % (what, PROGRESSIVE_FRAMES),
            hdr_ranks, tag="prog", hdr_limit=PROGRESSIVE_HDR_LIMIT)


def drive(args):
    missing = [t for t in ("mpiexec",) if shutil.which(t) is None]
    if missing:
        log("SKIPPED: MPI is absent (no mpiexec in PATH: install openmpi-bin); distributed "
            "rendering cannot be tested")
        sys.exit(0)
    tmp = args.temp_dir or os.getcwd()
    os.makedirs(tmp, exist_ok=True)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp, exist_ok=True)
    ranks = [int(v) for v in args.ranks.split(",")]
    bounces = [int(v) for v in args.bounces.split(",")]
    if args.mode == "pvbatch":
        ref = os.path.join(tmp, "np1")
        ref_res = res = render_pvbatch(args, 1, ref)
        check(all(res[b]["ran_gi"] == 1 for b in bounces), "one process: GI ran")
        progressive_checks(ref, ref, res, "one process", 0)
        # The mean is new samples, not the single frame again.
        h1, m1 = composite_hdr("%s.prog" % ref, 1)
        h0, m0 = composite_hdr("%s.b1" % ref, 1)
        moved = float(np.sqrt(np.mean((h1[m0] - h0[m0]) ** 2)) / max(np.sqrt(np.mean(h0[m0] ** 2)), 1e-30))
        check(moved > 1e-3, "one process: the progressive mean differs from the single frame "
              "(HDR relative RMSE %.4f)" % moved)
        for n in ranks:
            out = os.path.join(tmp, "np%d" % n)
            res = render_pvbatch(args, n, out)
            r = res[bounces[0]]
            check(r["ranks"] == n, "pvbatch on %d ranks: the GI pass shares the light side over %d "
                  "ranks (GIDistributed %d)" % (n, n, r["ranks"]))
            check(all(res[b]["ran_gi"] == 1 for b in bounces), "pvbatch on %d ranks: GI ran" % n)
            for b in bounces:
                compare(ref, out, b, "pvbatch on %d ranks" % n, n)
            # The corner view: ranks without a point in view took part (the frame finished).
            empty = [q for q in range(n)
                     if not (read_pfm("%s.corner.rank%d.depth.pfm" % (out, q)) > 0).any()]
            check(len(empty) > 0, "pvbatch on %d ranks, corner view: rank(s) %s have no point in view "
                  "and the frame finished" % (n, empty))
            compare(ref, out, 1, "pvbatch on %d ranks, corner view" % n, n, tag="corner")
            compare(ref, out, 1, "pvbatch on %d ranks, filter on the composited image" % n, n,
                    tag="filter", hdr_limit=FILTER_HDR_LIMIT)
            progressive_checks(ref, out, res, "pvbatch on %d ranks" % n, n)
            select_checks(ref_res, res, out, ref, "pvbatch on %d ranks" % n)
            check(0 < r["local"] < r["whole"], "pvbatch on %d ranks: the points are spread and every "
                  "rank holds the whole cloud (rank 0 draws %d of %d)" % (n, r["local"], r["whole"]))
    else:
        ref = os.path.join(tmp, "builtin")
        ref_res = render_pvbatch(args, 1, ref)
        for n in ranks:
            for remote in (True, False):
                out = os.path.join(tmp, "pvserver%d_%s" % (n, "remote" if remote else "local"))
                res = render_pvserver(args, n, out, remote)
                what = "pvserver on %d ranks, %s rendering" % (n, "remote" if remote else "local")
                if remote:
                    # The servers render: every rank wrote its GI frame (GIWriteHDR writes only
                    # after a GI frame; the client's diagnostics are the client's own).
                    for b in bounces:
                        got = [r for r in range(n)
                               if os.path.exists("%s.b%d.rank%d.pfm" % (out, b, r))]
                        check(got == list(range(n)), "%s, %d bounce(s): every server rank ran GI "
                              "(ranks %s wrote their HDR frame)" % (what, b, got))
                else:
                    check(all(res[b]["ran_gi"] == 1 for b in bounces),
                          "%s: the client ran GI on the delivered points" % what)
                for b in bounces:
                    compare(ref, out, b, what, n if remote else 1)
                compare(ref, out, 1, what + ", filter on the composited image", n if remote else 1,
                        tag="filter", hdr_limit=FILTER_HDR_LIMIT)
                progressive_checks(ref, out, None if remote else res, what, n if remote else 1)
                select_checks(ref_res, res, out, ref, what)
            # The ParaView GUI connected to the same kind of server, remote rendering.
            if not shutil.which(args.paraview):
                log("not tested: the ParaView GUI connected to pvserver (no paraview executable)")
                continue
            out = os.path.join(tmp, "pvserver%d_gui" % n)
            res = render_pvserver(args, n, out, True, gui=True)
            what = "the ParaView GUI connected to pvserver on %d ranks" % n
            for b in bounces:
                got = [r for r in range(n) if os.path.exists("%s.b%d.rank%d.pfm" % (out, b, r))]
                check(got == list(range(n)), "%s, %d bounce(s): every server rank ran GI (ranks %s "
                      "wrote their HDR frame)" % (what, b, got))
                compare(ref, out, b, what, n)
            # (No progressive check here: the GUI's view has its layout's size, and a
            # screenshot at SIZE renders anew, starting a new mean. The servers' accumulation
            # is the pvpython client's check above; the GUI's own progressive renders are
            # TestPointGIProgressiveGUI's.)
    log("PASSED")


def main(argv=None):
    global SESSION_TIMEOUT
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--temp-dir", default="")
    ap.add_argument("--baseline-dir", default="")
    ap.add_argument("--mode", default="pvbatch", choices=["pvbatch", "pvserver"])
    ap.add_argument("--ranks", default="2,3")
    ap.add_argument("--bounces", default="0,1,3")
    ap.add_argument("--pvbatch", default=shutil.which("pvbatch") or "pvbatch")
    ap.add_argument("--pvserver", default=shutil.which("pvserver") or "pvserver")
    ap.add_argument("--pvpython", default=shutil.which("pvpython") or "pvpython")
    ap.add_argument("--paraview", default=shutil.which("paraview") or "paraview")
    ap.add_argument("--session-timeout", type=int, default=SESSION_TIMEOUT)
    ap.add_argument("--render", action="store_true", help="(internal) render one session")
    ap.add_argument("--out", default="")
    ap.add_argument("--connect", type=int, default=0)
    ap.add_argument("--remote", action="store_true")
    ap.add_argument("--gui", action="store_true", help="(internal) inside the ParaView GUI")
    args, _ = ap.parse_known_args(argv)
    args.bounce_list = [int(v) for v in args.bounces.split(",")]
    SESSION_TIMEOUT = args.session_timeout
    if args.render:
        render(args)
    else:
        drive(args)


if os.environ.get("POINTGI_DIST_ARGS"):
    main(json.loads(os.environ["POINTGI_DIST_ARGS"]))  # inside the ParaView GUI
elif __name__ == "__main__":
    main()
