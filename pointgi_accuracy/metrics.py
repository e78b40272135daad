"""Error metrics of a PointGI image (test) against a reference, background masked out.

Images are HxWx3 linear radiance (float), top row first; mask is an HxW bool array,
True where the pixel counts (geometry covers it); None counts every pixel.

- relmse:  mean over masked pixels and channels of (t - r)^2 / (r^2 + eps), eps = 1e-2
           (the usual relative MSE of rendering papers).
- rmse:    sqrt(mean (t - r)^2), in radiance units.
- mre:     mean relative error, sum |t - r| / sum |r| over masked pixels and channels
           (a relative L1 that does not blow up on dark pixels); indirect_mre applies it
           to the indirect part alone: (test - test_direct) against (ref - ref_direct).
- flip_hdr / flip_ldr: NVIDIA FLIP (flip-evaluator), the mean of the error map over the
           mask; LDR-FLIP and SSIM see both images through the same tone map (exposure
           times radiance, clamped to [0, 1], sRGB-encoded); exposure 'auto' maps the
           reference's 99th-percentile luminance (masked) to 1.
- ssim:    scikit-image SSIM (data_range 1, on the tone-mapped images, channels
           averaged), the mean of the SSIM map over the mask.
"""
import numpy as np

EPS_RELMSE = 1e-2
LUMA = np.array([0.2126, 0.7152, 0.0722])


def _prep(test, ref, mask):
    t = np.asarray(test, dtype=np.float64)
    r = np.asarray(ref, dtype=np.float64)
    if t.shape != r.shape:
        raise ValueError("image shapes differ: %s vs %s" % (t.shape, r.shape))
    if mask is None:
        mask = np.ones(r.shape[:2], bool)
    mask = np.asarray(mask, bool)
    if mask.shape != r.shape[:2]:
        raise ValueError("mask shape %s does not match image %s" % (mask.shape, r.shape[:2]))
    if not mask.any():
        raise ValueError("mask selects no pixel")
    return t, r, mask


def relmse(test, ref, mask=None, eps=EPS_RELMSE):
    t, r, m = _prep(test, ref, mask)
    return float(np.mean(((t - r) ** 2 / (r ** 2 + eps))[m]))


def rmse(test, ref, mask=None):
    t, r, m = _prep(test, ref, mask)
    return float(np.sqrt(np.mean(((t - r) ** 2)[m])))


def mre(test, ref, mask=None):
    t, r, m = _prep(test, ref, mask)
    den = np.sum(np.abs(r[m]))
    if den == 0:
        raise ValueError("reference is zero on the mask")
    return float(np.sum(np.abs(t - r)[m]) / den)


def indirect_mre(test, test_direct, ref, ref_direct, mask=None):
    """Mean relative error of the indirect part alone."""
    return mre(np.asarray(test, float) - np.asarray(test_direct, float),
               np.asarray(ref, float) - np.asarray(ref_direct, float), mask)


def luminance(img):
    return np.asarray(img, dtype=np.float64)[..., :3] @ LUMA


def auto_exposure(ref, mask=None):
    r = np.asarray(ref, float)
    m = np.ones(r.shape[:2], bool) if mask is None else np.asarray(mask, bool)
    p = np.percentile(luminance(r)[m], 99)
    return 1.0 / p if p > 0 else 1.0


def srgb_encode(x):
    x = np.clip(np.asarray(x, dtype=np.float64), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def tonemap(img, exposure):
    return srgb_encode(np.asarray(img, float) * exposure)


def _flip_map(test, ref, mode):
    import flip_evaluator
    emap, _, _ = flip_evaluator.evaluate(
        np.ascontiguousarray(ref, dtype=np.float32), np.ascontiguousarray(test, dtype=np.float32),
        mode, applyMagma=False, computeMeanError=False)
    emap = np.asarray(emap, dtype=np.float64)
    if emap.ndim == 3:
        emap = emap[..., 0]
    return emap


def flip_hdr(test, ref, mask=None):
    t, r, m = _prep(test, ref, mask)
    return float(np.mean(_flip_map(np.maximum(t, 0), np.maximum(r, 0), "HDR")[m]))


def flip_ldr(test, ref, mask=None, exposure="auto", tonemapped=False):
    t, r, m = _prep(test, ref, mask)
    if not tonemapped:
        e = auto_exposure(r, m) if exposure == "auto" else float(exposure)
        t, r = tonemap(t, e), tonemap(r, e)
    return float(np.mean(_flip_map(t, r, "LDR")[m]))


def ssim(test, ref, mask=None, exposure="auto", tonemapped=False):
    from skimage.metrics import structural_similarity
    t, r, m = _prep(test, ref, mask)
    if not tonemapped:
        e = auto_exposure(r, m) if exposure == "auto" else float(exposure)
        t, r = tonemap(t, e), tonemap(r, e)
    win = min(7, *[s if s % 2 else s - 1 for s in r.shape[:2]])
    _, smap = structural_similarity(r, t, data_range=1.0, channel_axis=-1, full=True, win_size=win)
    return float(np.mean(smap.mean(axis=-1)[m]))


def all_metrics(test, ref, mask=None, test_direct=None, ref_direct=None):
    """Every metric in one dict (indirect_mre only when both direct images are given)."""
    out = {"relmse": relmse(test, ref, mask), "rmse": rmse(test, ref, mask), "mre": mre(test, ref, mask),
           "flip_hdr": flip_hdr(test, ref, mask), "flip_ldr": flip_ldr(test, ref, mask),
           "ssim": ssim(test, ref, mask)}
    if test_direct is not None and ref_direct is not None:
        try:
            out["indirect_mre"] = indirect_mre(test, test_direct, ref, ref_direct, mask)
        except ValueError:
            out["indirect_mre"] = None
    return out


def check_against_measured(label, img, ref, mask, measured, margin, band, noise_relmse=None):
    """The accuracy tests' comparison of a PointGI image with its reference: relMSE and MRE
    under margin x the measured values, the mean ratio PointGI / reference within +-band of the
    measured one, every pixel finite. measured = (relMSE, MRE, mean ratio), or None to only
    print the values (measuring a new configuration). Prints one line; returns the names of
    the failed checks."""
    r, m = relmse(img, ref, mask), mre(img, ref, mask)
    ratio = float(img[mask].sum() / ref[mask].sum())
    line = "pointgi vs mitsuba, %s: relMSE %.4f, MRE %.4f, mean ratio %.4f" % (label, r, m, ratio)
    checks = {"finite": bool(np.isfinite(img).all())}
    if measured is not None and measured[0] is not None:
        m_relmse, m_mre, m_ratio = measured
        line += " (bounds < %.4f, < %.4f, %.3f .. %.3f)" % (margin * m_relmse, margin * m_mre,
                                                           m_ratio - band, m_ratio + band)
        checks.update({"relMSE": r < margin * m_relmse, "MRE": m < margin * m_mre,
                       "mean ratio lower bound": ratio >= m_ratio - band,
                       "mean ratio upper bound": ratio <= m_ratio + band})
    if noise_relmse is not None:
        line += "; reference noise relMSE %.2g" % noise_relmse
    print(line)
    return [name for name, ok in checks.items() if not ok]
