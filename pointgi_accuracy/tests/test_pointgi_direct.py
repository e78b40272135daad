"""pointgi-render's direct light against a small Mitsuba reference of the plane scene.

Tolerances (measured on llvmpipe, 96x72, 50k points: relMSE 0.0033, MRE 0.015,
LDR-FLIP 0.014, SSIM 0.976; almost all of it at the occluder's and the floor's edges, where
splats overhang or leave gaps; the lit interior agrees to < 0.1%):
relMSE < 0.01, MRE < 0.03, LDR-FLIP < 0.05, SSIM > 0.95, median pixel error < 0.5%.
A left-right mirrored PointGI image must be several times worse (orientation)."""
import os
import subprocess

import numpy as np

from pointgi_accuracy import exr, metrics as M, reference as R, scene as S

W, H = 96, 72


def test_plane_direct_vs_mitsuba(tmp_path):
    desc = S.load("plane", W, H)
    ref = R.render_reference(desc, W, H, 64, depths=(2,), cache_dir=str(tmp_path))
    out = str(tmp_path / "pointgi_plane.exr")
    subprocess.run([S.find_tool("pointgi-render"), "--scene", "plane", "--points", "50000", "--bounces", "0",
                    "--width", str(W), "--height", str(H), "--hdr", out], check=True)
    img = exr.read(out)
    r = ref.direct()
    mask = ref.mask()
    m = M.all_metrics(img, r, mask)
    print("pointgi vs mitsuba, plane direct:", m, "reference noise:", ref.meta["noise"]["bounce_0"])
    assert m["relmse"] < 0.01
    assert m["mre"] < 0.03
    assert m["flip_ldr"] < 0.05
    assert m["ssim"] > 0.95
    rel = np.abs(img - r).mean(-1) / (r.mean(-1) + 1e-3)
    assert np.median(rel[mask]) < 0.005
    assert M.mre(img[:, ::-1], r, mask) > 4 * m["mre"]
