#!/bin/sh
# Runs one accuracy pytest file with the project's venv python, or reports the
# test SKIPPED (exit 77, ctest's SKIP_RETURN_CODE of these tests) naming what is
# missing: the venv python itself, or one of the modules the tests import.
# usage: run_accuracy_test.sh PYTHON PYTEST_ARGS...
py="$1"
shift
if [ ! -x "$py" ]; then
  echo "SKIPPED: missing dependency: the accuracy venv's python $py does not exist" \
    "(./pointgi setup makes it: Tools/setup.d/50-python-accuracy.sh)"
  exit 77
fi
missing=$("$py" -c '
import importlib.util
mods = ["pytest", "numpy", "mitsuba", "OpenEXR", "flip_evaluator", "skimage"]
print(" ".join(m for m in mods if importlib.util.find_spec(m) is None))' 2>&1) || {
  echo "SKIPPED: missing dependency: $py does not run: $missing"
  exit 77
}
if [ -n "$missing" ]; then
  echo "SKIPPED: missing dependency: $py lacks the Python module(s) $missing" \
    "(./pointgi setup: Tools/setup.d/50-python-accuracy.sh)"
  exit 77
fi
exec "$py" -m pytest "$@"
