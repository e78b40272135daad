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
    sys.path.insert(0, HERE)
    from pointgi_guitest import run_gui
    lines = run_gui(paraview, SCRIPT, args["temp_dir"], "POINTGI_PROG_RESULT",
                    {"POINTGI_PROG_ARGS": json.dumps(args), "POINTGI_PROG_HERE": HERE}, PAUSE_MS, TIMEOUT)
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
