"""pointgi-render under point lights against Mitsuba (issue 17, item 6): the cornell scene lit
by two point lights (Mitsuba's `point` emitter; PointGI's six cube-face shadow maps each and
the VPL budget split between the twelve light views by their flux), instead of its spot.

- Direct light (0 bounces) against Mitsuba's max_depth 2.
- Two bounces against max_depth 4.

Configuration: 128 x 96, 30000 points, 256 VPLs, the renderer's other defaults; the
reference 256 spp x 2 seeds (cached like every reference).

Measured (llvmpipe; the reference's own noise relMSE 2e-5 and 7e-4):
  direct:    relMSE 0.0034, MRE 0.018, mean ratio PointGI / Mitsuba 0.997;
  2 bounces: relMSE 0.0083, MRE 0.058, mean ratio 0.974.
Bounds: relMSE and MRE under 1.5 x the measured
value, the mean ratio within +-0.03 of the measured one.
"""
import os
import subprocess

import numpy as np
import pytest

from pointgi_accuracy import exr, metrics as M, reference as R, scene as S

W, H, POINTS, VPLS, SPP = 128, 96, 30000, 256, 256
LIGHTS, FLAGS = S.point_lights([((-0.5, 1.6, -0.6), 1.5, (1.0, 0.85, 0.7)),
                                ((0.5, 0.9, 0.6), 0.6, (0.7, 0.8, 1.0))])

# bounces -> (measured relMSE, measured MRE, measured mean ratio)
MEASURED = {0: (0.0034, 0.0182, 0.9974), 2: (0.0083, 0.0576, 0.9738)}
MARGIN = 1.5
RATIO_BAND = 0.03


@pytest.fixture(scope="module")
def reference():
    desc = S.load("cornell", W, H)
    desc["lights"] = LIGHTS
    return R.render_reference(desc, W, H, SPP, depths=(2, 4))


def render(tmp_path, bounces):
    out = str(tmp_path / ("pointgi_cornell_points_b%d.exr" % bounces))
    if os.path.exists(out):
        os.unlink(out)
    subprocess.run([S.find_tool("pointgi-render"), "--scene", "cornell", "--points", str(POINTS),
                    "--bounces", str(bounces), "--vpls", str(VPLS), "--width", str(W), "--height", str(H),
                    "--hdr", out] + FLAGS, check=True)
    return exr.read(out)


@pytest.mark.parametrize("bounces", [0, 2])
def test_cornell_point_lights_vs_mitsuba(tmp_path, reference, bounces):
    img = render(tmp_path, bounces)
    ref = reference.image("depth_%d" % (bounces + 2))
    failed = M.check_against_measured(
        "cornell, two point lights, %d bounce(s) (max_depth %d)" % (bounces, bounces + 2), img, ref, reference.mask(), MEASURED[bounces], MARGIN, RATIO_BAND,
        reference.meta["noise"]["depth_%d" % (bounces + 2)]["relmse"])
    assert not failed, "failed: " + ", ".join(failed)
