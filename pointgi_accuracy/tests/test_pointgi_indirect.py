"""pointgi-render's indirect light against a small Mitsuba reference of the cornell scene
(issue 15, item 6): one bounce against Mitsuba's max_depth 3, and full GI (3 bounces)
against max_depth 5 (direct + 3 bounces), the pairing of Benchmarks/accuracy.py
(bounces K -> max_depth K + 2).

Configuration: 128x96, 30000 points, 256 VPLs, the renderer's other defaults; the
reference 256 spp x 2 seeds (llvm_ad_rgb), its own noise relMSE 0.0002 (depth 3) and
0.0006 (depth 5). It is cached like every reference (pointgi_accuracy.reference: key =
hash of the scene JSON and the settings, under $POINTGI_REFERENCE_CACHE or
Benchmarks/references/cache): about 30 s on 2 cores the first time, nothing after.

Tolerances, from the accuracy harness on this configuration (`./pointgi bench accuracy
--scenes cornell --points 30000 --bounces 1 3 --vpls 256 --width 128 --height 96
--spp 256`, llvmpipe):
  one bounce: relMSE 0.0103, MRE 0.049, mean ratio PointGI / Mitsuba 1.002;
  3 bounces:  relMSE 0.0154, MRE 0.060, mean ratio 0.992.
Bounds: relMSE and MRE under 1.5 x the measured value; the mean ratio within +-0.02 of
the measured one (a lower and an upper bound; the renderer is deterministic, so this is
a margin for driver changes, not noise). For scale (measured): 0 bounces against max_depth 3
give a mean ratio of 0.818 (relMSE 0.090, MRE 0.196); 2 bounces against max_depth 5 0.943,
4 bounces 1.024; the 1- and 3-bounce images 10% darker MRE 0.116 and 0.127.
"""

import numpy as np
import pytest

from pointgi_accuracy import metrics as M, reference as R, scene as S

W, H, POINTS, VPLS, SPP = 128, 96, 30000, 256, 256

# bounces -> (measured relMSE, measured MRE, measured mean ratio)
MEASURED = {1: (0.0103, 0.049, 1.002), 3: (0.0154, 0.060, 0.992)}
MARGIN = 1.5          # relMSE and MRE bound: MARGIN x measured
RATIO_BAND = 0.02     # mean ratio: measured +- RATIO_BAND


@pytest.fixture(scope="module")
def reference():
    desc = S.load("cornell", W, H)
    return R.render_reference(desc, W, H, SPP, depths=(3, 5))


def render(tmp_path, bounces):
    return S.render_hdr(str(tmp_path / ("pointgi_cornell_b%d.exr" % bounces)),
                        ["--scene", "cornell", "--points", str(POINTS), "--bounces", str(bounces),
                         "--vpls", str(VPLS), "--width", str(W), "--height", str(H)])


@pytest.mark.parametrize("bounces", [1, 3])
def test_cornell_indirect_vs_mitsuba(tmp_path, reference, bounces):
    img = render(tmp_path, bounces)
    ref = reference.image("depth_%d" % (bounces + 2))
    failed = M.check_against_measured(
        "cornell, %d bounce(s) (max_depth %d)" % (bounces, bounces + 2), img, ref, reference.mask(), MEASURED[bounces], MARGIN, RATIO_BAND,
        reference.meta["noise"]["depth_%d" % (bounces + 2)]["relmse"])
    assert not failed, "failed: " + ", ".join(failed)
