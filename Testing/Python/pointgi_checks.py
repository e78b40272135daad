"""Checks that collect their failures, for the tests that run every check and report them all
(the LiDAR tests): check() prints "ok: ..." or "FAILED: ..." (the tests' FAIL_REGULAR_EXPRESSION),
finish() exits with status 1 when any failed. Imports nothing of ParaView, so the tests that run
in the venv's Python use it too. (pointgi_pvtest.check, for the rendering tests, stops at the
first failure instead.)
"""
import sys

failures = []


def check(cond, msg):
    print(("ok: " if cond else "FAILED: ") + msg)
    if not cond:
        failures.append(msg)


def finish(passed="all checks passed"):
    """Exit with status 1 if any check failed, else print `passed`."""
    if failures:
        sys.exit(1)
    print(passed)
