"""The Mitsuba plugin of PointGI's glossy material (phong.py): its eval equals the lobe of
Shaders/pointgi_formulas.glsl (numpy twin), its pdf integrates to 1, its sampling weights
average to the directional albedo (so paths through it are unbiased), and a tiny direct
reference of cornell-glossy, seen from where the spot's highlight on the glossy box is,
matches the exact ray-cast with the lobe (and not the diffuse part alone)."""
import copy
import math

import numpy as np
import pytest

from pointgi_accuracy import metrics
from pointgi_accuracy import phong
from pointgi_accuracy import reference as R
from pointgi_accuracy import scene as S

KD, KS, N = [0.3, 0.2, 0.1], 0.5, 30.0


def _bsdf():
    mi = R.mitsuba()
    return mi, mi.load_dict(phong.bsdf_dict(KD, KS, N))


def _si(mi, wi):
    import drjit as dr
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(wi[:, 0], wi[:, 1], wi[:, 2])
    return si


def _hemisphere(res=400):
    # midpoint grid in (cos theta, phi): uniform in solid angle, weight 2 pi / res^2
    c = (np.arange(res) + 0.5) / res
    p = (np.arange(2 * res) + 0.5) / (2 * res) * 2 * math.pi
    C, P = np.meshgrid(c, p, indexing="ij")
    s = np.sqrt(1 - C ** 2)
    d = np.stack([s * np.cos(P), s * np.sin(P), C], axis=-1).reshape(-1, 3)
    return d, 2 * math.pi / d.shape[0]


@pytest.mark.parametrize("theta_deg", [0.0, 30.0, 60.0])
def test_eval_pdf_and_sampling(theta_deg):
    mi, b = _bsdf()
    t = math.radians(theta_deg)
    wi1 = np.array([math.sin(t), 0.0, math.cos(t)])
    wo, dw = _hemisphere()
    wi = np.repeat(wi1[None, :], len(wo), axis=0)
    ctx = mi.BSDFContext()
    si = _si(mi, wi)
    wom = mi.Vector3f(wo[:, 0], wo[:, 1], wo[:, 2])
    val = np.array(b.eval(ctx, si, wom)).T           # f cos
    pdf = np.array(b.pdf(ctx, si, wom))
    ref = phong.eval_numpy(KD, KS, N, np.array([0.0, 0.0, 1.0]), wi, wo) * wo[:, 2:3]
    assert np.allclose(val, ref, rtol=1e-4, atol=1e-6)
    assert pdf.sum() * dw == pytest.approx(1.0, abs=5e-3)
    albedo = val.sum(axis=0) * dw                     # directional albedo per channel
    # sampling: mean weight = albedo (unbiased), directions above the horizon
    n = 400000
    rng = np.random.default_rng(3)
    u = rng.random((n, 3))
    si = _si(mi, np.repeat(wi1[None, :], n, axis=0))
    bs, w = b.sample(ctx, si, mi.Float(u[:, 0]), mi.Point2f(u[:, 1], u[:, 2]))
    w = np.array(w).T
    assert np.all(np.isfinite(w))
    assert w.mean(axis=0) == pytest.approx(albedo, rel=0.01)
    # the lobe: ks at normal incidence on top of the diffuse albedo
    if theta_deg == 0.0:
        assert albedo == pytest.approx(np.array(KD) + KS, rel=5e-3)


def test_glossy_direct_highlight_matches_exact(tmp_path):
    W, H = 48, 36
    # the camera at the mirror position of the spot over the glossy tall box's top face
    cam = ["--camera-position", "-0.72,1.8,-0.99", "--camera-focal-point", "-0.4,1.2,-0.55",
           "--camera-view-angle", "60"]
    desc = S.load("cornell-glossy", W, H, cam)
    glossy = [r for r in desc["rectangles"] if r.get("specular", 0) > 0]
    assert len(glossy) == 5 and "specular_lobe" in desc
    ref = R.render_reference(desc, W, H, 64, depths=(2,), cache_dir=str(tmp_path))
    r = R.check_direct_analytic(ref)
    assert r["ok"], r
    diffuse = copy.deepcopy(desc)
    for q in diffuse["rectangles"]:
        q.pop("specular", None)
    a_diff, _ = S.analytic_direct_rectangles(diffuse, W, H)
    # the highlight is there: without the lobe the image would be far off
    assert metrics.mre(ref.direct(), a_diff, ref.mask()) > 10 * r["mre"]
