"""Metrics against hand-computed values on tiny images (background masked out)."""
import math

import numpy as np
import pytest

from pointgi_accuracy import metrics as M


def img(values):
    """HxW list of scalars -> HxWx3 grey image."""
    a = np.asarray(values, dtype=np.float64)
    return np.repeat(a[..., None], 3, axis=-1)


REF = img([[1.0, 2.0], [4.0, 0.0]])
TEST = img([[1.1, 2.0], [3.0, 5.0]])
MASK = np.array([[True, True], [True, False]])   # the 0 pixel is background


def test_relmse_hand():
    # (0.1^2/(1+0.01) + 0 + 1^2/(16+0.01)) / 3
    want = (0.01 / 1.01 + 1.0 / 16.01) / 3
    assert M.relmse(TEST, REF, MASK) == pytest.approx(want, rel=1e-12)
    assert M.relmse(TEST, REF, MASK, eps=0) == pytest.approx((0.01 + 1 / 16) / 3, rel=1e-12)


def test_rmse_hand():
    assert M.rmse(TEST, REF, MASK) == pytest.approx(math.sqrt((0.01 + 0 + 1) / 3), rel=1e-12)
    # unmasked: the background pixel adds (5 - 0)^2
    assert M.rmse(TEST, REF) == pytest.approx(math.sqrt((0.01 + 1 + 25) / 4), rel=1e-12)


def test_mre_hand():
    assert M.mre(TEST, REF, MASK) == pytest.approx((0.1 + 0 + 1) / (1 + 2 + 4), rel=1e-12)


def test_indirect_mre_hand():
    ref_direct = img([[0.5, 1.0], [2.0, 0.0]])     # ref indirect 0.5, 1, 2
    test_direct = img([[0.5, 1.0], [2.0, 0.0]])    # test indirect 0.6, 1, 1
    assert M.indirect_mre(TEST, test_direct, REF, ref_direct, MASK) == pytest.approx(
        (0.1 + 0 + 1) / (0.5 + 1 + 2), rel=1e-12)


def test_mask_checks():
    with pytest.raises(ValueError):
        M.relmse(TEST, REF, np.zeros((2, 2), bool))
    with pytest.raises(ValueError):
        M.rmse(TEST[:1], REF)


def test_tonemap_and_exposure():
    assert M.srgb_encode(0.0) == 0.0
    assert M.srgb_encode(1.0) == pytest.approx(1.0)
    assert M.srgb_encode(0.0031308 / 2) == pytest.approx(12.92 * 0.0031308 / 2)
    assert M.srgb_encode(0.5) == pytest.approx(1.055 * 0.5 ** (1 / 2.4) - 0.055)
    flat = img(np.full((10, 10), 4.0))
    assert M.auto_exposure(flat) == pytest.approx(0.25)


def test_ssim_hand():
    # Constant images x = 0.5, y = 0.25 (already LDR): SSIM = (2 xy + C1) / (x^2 + y^2 + C1),
    # C1 = (0.01 * data_range)^2; the contrast-structure term is C2 / C2 = 1.
    x = img(np.full((9, 9), 0.5))
    y = img(np.full((9, 9), 0.25))
    c1 = 1e-4
    want = (2 * 0.5 * 0.25 + c1) / (0.25 + 0.0625 + c1)
    assert M.ssim(y, x, tonemapped=True) == pytest.approx(want, rel=1e-6)
    assert M.ssim(x, x, tonemapped=True) == pytest.approx(1.0)


def test_flip_identical_and_masked():
    rng = np.random.default_rng(1)
    a = rng.random((16, 16, 3))
    assert M.flip_hdr(a, a) == pytest.approx(0.0, abs=1e-7)
    assert M.flip_ldr(a, a) == pytest.approx(0.0, abs=1e-7)
    # A difference confined to the masked-out part does not count (FLIP's filters spread
    # errors a few pixels, so the changed block is kept away from the counted block).
    b = a.copy()
    b[12:, 12:] = 0.0
    mask = np.zeros((16, 16), bool)
    mask[:4, :4] = True
    masked = M.flip_ldr(b, a, mask, tonemapped=True)
    assert masked < 1e-4
    assert M.flip_ldr(b, a, tonemapped=True) > 1000 * max(masked, 1e-7)


def test_flip_black_white():
    # LDR-FLIP of black against white is the known near-maximal value (about 0.967 here)
    black = np.zeros((16, 16, 3))
    white = np.ones((16, 16, 3))
    v = M.flip_ldr(white, black, tonemapped=True)
    assert 0.9 < v <= 1.0
    # more difference, more error
    grey = np.full((16, 16, 3), 0.5)
    assert 0 < M.flip_ldr(grey, black, tonemapped=True) < v
    assert 0 < M.flip_hdr(grey, black + 0.1) and M.flip_hdr(grey * 2, black + 0.1) > M.flip_hdr(grey, black + 0.1)


def test_all_metrics_keys():
    rng = np.random.default_rng(2)
    a = rng.random((8, 8, 3)) + 0.1
    m = M.all_metrics(a * 1.1, a, None, a * 0.5, a * 0.5)
    assert set(m) == {"relmse", "rmse", "mre", "flip_hdr", "flip_ldr", "ssim", "indirect_mre"}
    assert m["mre"] == pytest.approx(0.1)
    # indirect: test 1.1a - 0.5a = 0.6a against ref 0.5a -> 0.1 / 0.5
    assert m["indirect_mre"] == pytest.approx(0.2)
