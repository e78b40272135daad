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
import subprocess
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
    tmp = args["temp_dir"]
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "config", "ParaView"))
    with open(os.path.join(tmp, "config", "ParaView", "ParaView5.11.0.ini"), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
    pause = os.path.join(tmp, "pause.xml")
    with open(pause, "w") as f:
        f.write('<?xml version="1.0" ?>\n<pqevents>\n' +
                '  <pqevent object="pqClientMainWindow" command="pause" arguments="100" />\n'
                * (PAUSE_MS // 100) + '</pqevents>\n')
    result = os.path.join(tmp, "renders.log")
    env = dict(os.environ)
    env.update(POINTGI_COPC_ARGS=json.dumps(args), POINTGI_COPC_RESULT=result, POINTGI_COPC_HERE=HERE,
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
