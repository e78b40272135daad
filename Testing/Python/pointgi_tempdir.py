"""One helper shared by every Python test (pvpython and the venv's): empty a test's temp dir.

Imports nothing of ParaView, so the LiDAR tests that run in the venv's Python use it too.
"""
import os
import shutil


def clean_temp_dir(path):
    """Create path and remove what an earlier run left in it, so that no check can pass on a
    stale output. Only a directory with a "Temporary" component (ctest's
    <build>/Testing/.../Temporary/<test>) is emptied; any other is only created. Returns False
    when something could not be removed."""
    path = os.path.abspath(path)
    os.makedirs(path, exist_ok=True)
    if "Temporary" not in path.split(os.sep):
        print("note: %s is not under a Temporary directory; old outputs are kept" % path)
        return True
    for name in os.listdir(path):
        full = os.path.join(path, name)
        if os.path.isdir(full) and not os.path.islink(full):
            shutil.rmtree(full)
        else:
            os.remove(full)
    return not os.listdir(path)
