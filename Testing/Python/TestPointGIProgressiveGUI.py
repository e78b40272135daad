"""(n) The ParaView GUI accumulates progressive frames by itself.

The driver (pvpython, run by ctest) starts the ParaView GUI with this file as its
--script and a test script that only waits (QtTesting's pause, while Qt's event loop
runs), then --exit. In the GUI the script shows the Cornell source as Point Cloud GI with
GIProgressiveFrames 6, observes every render of the view's window (the frames in the mean
and whether more are pending, from GIAccumulation, written to a log) and renders once.
Nothing else asks for a render: the plugin's client behaviour
(pqPointGIProgressiveBehavior) must render the view again after each still render while
the pass has frames to add, and stop when the mean is complete. The driver checks the
log: the frame counts 1, 2, ..., 6 in that order, the last one not pending, and no
render after it (a behaviour that kept rendering would loop for ever).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.environ.get("POINTGI_PROG_HERE") or os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "TestPointGIProgressiveGUI.py")
FRAMES = 6
PAUSE_MS = 15000
TIMEOUT = 240


def log(msg):
    print(msg)
    sys.stdout.flush()


def fail(msg):
    log("FAILED: " + msg)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    log("ok: " + msg)


def gui(result):
    """Inside the ParaView GUI (paraview --script): the scene, the observer, one render."""
    import paraview.simple as pvs
    args = json.loads(os.environ["POINTGI_PROG_ARGS"])
    sys.path.insert(0, HERE)
    import pointgi_pvtest as t
    t.load_plugin(argparse.Namespace(plugin=args["plugin"]), globals())
    src = t.cornell_source(20000)
    view = t.make_view([200, 150])
    pvs.AssignViewToLayout(view)  # a GUI view renders once it is in a layout
    pvs.GetLayout(view).PreviewMode = [200, 150]  # the view's size, whatever the window's
    t.cornell_camera(view)
    d = pvs.Show(src, view)
    t.cornell_gi(d)
    d.GIBounces = 1
    d.GIVPLs = 64
    d.GIProgressiveFrames = FRAMES

    def on_render(obj, event):
        d.UpdatePropertyInformation()
        frames, pending = [int(x) for x in d.GetPropertyValue("GIAccumulation")[:2]]
        with open(result, "a") as f:
            f.write("RENDER %d %d %.2f\n" % (frames, pending, time.time()))

    view.GetRenderWindow().AddObserver("EndEvent", on_render)
    pvs.Render(view)
    with open(result, "a") as f:
        f.write("SCRIPT DONE\n")


def drive(args):
    paraview = args.get("paraview") or shutil.which("paraview")
    if not paraview or not shutil.which(paraview):
        log("SKIPPED: the ParaView GUI (paraview) is not installed")
        return
    tmp = args["temp_dir"]
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "config", "ParaView"))
    with open(os.path.join(tmp, "config", "ParaView", "ParaView5.11.0.ini"), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
    pause = os.path.join(tmp, "pause.xml")
    with open(pause, "w") as f:
        # QtTesting's pause blocks; between events the player lets Qt's event loop run.
        f.write('<?xml version="1.0" ?>\n<pqevents>\n' +
                '  <pqevent object="pqClientMainWindow" command="pause" arguments="100" />\n'
                * (PAUSE_MS // 100) + '</pqevents>\n')
    result = os.path.join(tmp, "renders.log")
    env = dict(os.environ)
    env.update(POINTGI_PROG_ARGS=json.dumps(args), POINTGI_PROG_RESULT=result, POINTGI_PROG_HERE=HERE,
               XDG_CONFIG_HOME=os.path.join(tmp, "config"))
    cmd = [paraview, "--script=" + SCRIPT, "--test-script=" + pause, "--exit"]
    log("running: " + " ".join(cmd))
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, timeout=TIMEOUT)
        out = p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        out = (e.output or b"").decode(errors="replace")
        log(out[-3000:])
        fail("the ParaView GUI did not exit within %d s" % TIMEOUT)
    lines = open(result).read().splitlines() if os.path.exists(result) else []
    if "SCRIPT DONE" not in lines:
        log(out[-4000:])
        fail("the GUI's script did not run to its end (log: %s)" % lines)
    renders = [tuple(int(v) for v in l.split()[1:3]) for l in lines if l.startswith("RENDER")]
    log("renders seen (frames in the mean, pending): %s" % renders)
    frames = [r[0] for r in renders]
    # Screenshots or a first layout render may add renders of a complete mean (re-composed):
    # the counts must rise 1..N, then stay at N without more pending.
    rising = [f for i, f in enumerate(frames) if i == 0 or f != frames[i - 1]]
    check(rising == list(range(1, FRAMES + 1)),
          "the GUI rendered again by itself until the mean held %d frames (counts %s)" % (FRAMES, frames))
    check(renders and renders[-1] == (FRAMES, 0), "the last render's mean is complete, nothing pending")
    check(len(renders) <= FRAMES + 3, "the GUI stopped rendering once the mean was complete (%d renders)"
          % len(renders))
    log("PASSED")


def main():
    if os.environ.get("POINTGI_PROG_RESULT"):
        gui(os.environ["POINTGI_PROG_RESULT"])
        return
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--temp-dir", required=True)
    ap.add_argument("--paraview", default=None)
    a = ap.parse_args()
    drive(dict(plugin=a.plugin, temp_dir=a.temp_dir, paraview=a.paraview))


main()
