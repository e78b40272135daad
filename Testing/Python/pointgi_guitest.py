"""Run the ParaView GUI on a test script, for the tests of the plugin's client behaviours.

run_gui starts `paraview --script=SCRIPT` with a QtTesting script that only waits
(pause events, while Qt's event loop runs) and then --exit, in a fresh configuration
(no welcome dialog), with `env` added to the environment; the script writes its log to
the file given as `result_var` and ends it with the line "SCRIPT DONE". Returns that
log's lines; on a timeout or an unfinished script it prints "FAILED: ..." and exits 1.
"""
import os
import shutil
import subprocess
import sys


def _log(msg):
    print(msg)
    sys.stdout.flush()


def _fail(msg):
    _log("FAILED: " + msg)
    sys.exit(1)


def run_gui(paraview, script, tmp, result_var, env, pause_ms, timeout):
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "config", "ParaView"))
    with open(os.path.join(tmp, "config", "ParaView", "ParaView5.11.0.ini"), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
    pause = os.path.join(tmp, "pause.xml")
    with open(pause, "w") as f:
        # QtTesting's pause blocks; between events the player lets Qt's event loop run.
        f.write('<?xml version="1.0" ?>\n<pqevents>\n' +
                '  <pqevent object="pqClientMainWindow" command="pause" arguments="100" />\n'
                * (pause_ms // 100) + '</pqevents>\n')
    result = os.path.join(tmp, "renders.log")
    full = dict(os.environ)
    full.update(env)
    full[result_var] = result
    full["XDG_CONFIG_HOME"] = os.path.join(tmp, "config")
    cmd = [paraview, "--script=" + script, "--test-script=" + pause, "--exit"]
    _log("running: " + " ".join(cmd))
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=full, timeout=timeout)
        out = p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        out = (e.output or b"").decode(errors="replace")
        _log(out[-3000:])
        _fail("the ParaView GUI did not exit within %d s" % timeout)
    lines = open(result).read().splitlines() if os.path.exists(result) else []
    if "SCRIPT DONE" not in lines:
        _log(out[-4000:])
        _fail("the GUI's script did not run to its end (log: %s)" % lines)
    return lines
