"""The ParaView GUI shows a COPC file's coarse levels first and refines the picture by itself.

The driver (pvpython, run by ctest) starts the ParaView GUI with this file as its --script
and a test script that only waits (QtTesting's pause, while Qt's event loop runs), then
--exit. In the GUI the script opens laspy's simple.copc.laz with OpenDataFile, as File >
Open does, and logs the COPCFirstPoints the plugin's client behaviour (pqPointGICOPCBehavior)
gave the new reader; it then lowers it to 100 (the file has 1065 points in 4 levels: 24,
66, 197, 778), shows the cloud as Point Cloud GI, observes every render of the view's
window (the points the view shows, logged) and renders once. Nothing else updates or
renders: the behaviour must notice that the rest of the file is read, refine the reader and
render the view again. The driver checks the log: the behaviour's default 1,000,000, a
first render of the coarse levels 0-1 (90 points: at most 100), then a render of all 1065.
"""
import argparse
import json
import os
import shutil
import sys
import time

HERE = os.environ.get("POINTGI_COPC_HERE") or os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "TestLiDARCOPCGUI.py")
PAUSE_MS = 12000
TIMEOUT = 240
COARSE, ALL = 90, 1065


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
    """Inside the ParaView GUI (paraview --script): open, show, observe, one render."""
    import paraview.simple as pvs
    args = json.loads(os.environ["POINTGI_COPC_ARGS"])
    pvs.LoadPlugin(args["plugin"], remote=False, ns=globals())
    reader = pvs.OpenDataFile(args["data"])
    with open(result, "a") as f:
        f.write("FIRSTPOINTS %d\n" % int(reader.COPCFirstPoints))
    reader.COPCFirstPoints = 100
    view = pvs.CreateView("RenderView")
    pvs.AssignViewToLayout(view)
    pvs.GetLayout(view).PreviewMode = [200, 150]
    d = pvs.Show(reader, view)
    d.SetRepresentationType("Point Cloud GI")
    view.ResetCamera()

    def on_render(obj, event):
        n = reader.GetDataInformation().GetNumberOfPoints()
        with open(result, "a") as f:
            f.write("RENDER %d %.2f\n" % (n, time.time()))

    view.GetRenderWindow().AddObserver("EndEvent", on_render)
    pvs.Render(view)
    with open(result, "a") as f:
        f.write("SCRIPT DONE\n")


def drive(args):
    paraview = args.get("paraview") or shutil.which("paraview")
    if not paraview or not shutil.which(paraview):
        log("SKIPPED: the ParaView GUI (paraview) is not installed")
        return
    if not os.path.isfile(args["data"]):
        log("SKIPPED: laspy's COPC test file %s is missing (./pointgi setup unpacks it)" % args["data"])
        return
    sys.path.insert(0, os.path.join(HERE, "..", "Python"))
    from pointgi_guitest import run_gui
    lines = run_gui(paraview, SCRIPT, args["temp_dir"], "POINTGI_COPC_RESULT",
                    {"POINTGI_COPC_ARGS": json.dumps(args), "POINTGI_COPC_HERE": HERE}, PAUSE_MS, TIMEOUT)
    first = [int(l.split()[1]) for l in lines if l.startswith("FIRSTPOINTS")]
    renders = [int(l.split()[1]) for l in lines if l.startswith("RENDER")]
    log("COPCFirstPoints given by the GUI: %s; points per render: %s" % (first, renders))
    check(first == [1000000], "the GUI gave the new reader COPCFirstPoints 1,000,000")
    check(renders and renders[0] == COARSE, "the first render shows the coarse levels (%d points)" % COARSE)
    check(ALL in renders, "the GUI refined the COPC picture by itself: a later render shows all %d points" % ALL)
    check(renders[-1] == ALL, "the last render shows every point")
    log("PASSED")


def main():
    if os.environ.get("POINTGI_COPC_RESULT"):
        gui(os.environ["POINTGI_COPC_RESULT"])
        return
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--temp-dir", required=True)
    ap.add_argument("--paraview", default=None)
    a = ap.parse_args()
    drive(dict(plugin=a.plugin, data=a.data, temp_dir=a.temp_dir, paraview=a.paraview))


main()
