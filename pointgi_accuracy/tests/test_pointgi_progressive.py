"""Progressive still frames (pointgi-render --accumulate N, issue 20 item 3) against the
path-traced reference of the cornell scene: the mean of 16 frames must have at most 0.6 x
the relMSE of one frame, and the error must fall along the way (1, 4, 16 frames).

Configuration: that of test_pointgi_indirect.py (128x96, 30000 points, 256 VPLs, 3
bounces against Mitsuba's max_depth 5, the same cached reference). Measured here
(`./pointgi bench progressive`, llvmpipe): relMSE 0.0154 (1 frame), 0.0070 (4), 0.0053
(16): 0.34 x. Bounds: 16 frames at most 0.6 x one frame (the issue's target) and at most
1.5 x the measured 0.0053; 4 frames below 1 frame. With the planted fault
progressive-sample (every frame repeats frame 0's sample) the ratio is about 1.
"""

import pytest

from pointgi_accuracy import metrics as M, reference as R, scene as S

W, H, POINTS, VPLS, SPP, BOUNCES = 128, 96, 30000, 256, 256, 3
MEASURED_16 = 0.0053
TARGET_RATIO = 0.6


@pytest.fixture(scope="module")
def reference():
    desc = S.load("cornell", W, H)
    return R.render_reference(desc, W, H, SPP, depths=(3, 5))


def render(tmp_path, frames):
    return S.render_hdr(str(tmp_path / ("pointgi_cornell_n%d.exr" % frames)),
                        ["--scene", "cornell", "--points", str(POINTS), "--bounces", str(BOUNCES),
                         "--vpls", str(VPLS), "--width", str(W), "--height", str(H),
                         "--accumulate", str(frames)])


def test_progressive_frames_converge(tmp_path, reference):
    ref = reference.image("depth_%d" % (BOUNCES + 2))
    mask = reference.mask()
    err = {n: M.relmse(render(tmp_path, n), ref, mask) for n in (1, 4, 16)}
    ratio = err[16] / err[1]
    print("relMSE: 1 frame %.5f, 4 frames %.5f, 16 frames %.5f; 16/1 = %.3f" % (err[1], err[4], err[16], ratio))
    failed = []
    if not ratio <= TARGET_RATIO:
        failed.append("relMSE ratio 16 frames / 1 frame %.3f above %.2f" % (ratio, TARGET_RATIO))
    if not err[16] <= 1.5 * MEASURED_16:
        failed.append("relMSE of 16 frames %.5f above 1.5 x the measured %.4f" % (err[16], MEASURED_16))
    if not err[4] < err[1]:
        failed.append("relMSE of 4 frames %.5f not below 1 frame's %.5f" % (err[4], err[1]))
    assert not failed, "failed: " + ", ".join(failed)
