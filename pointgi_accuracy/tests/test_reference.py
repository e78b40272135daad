"""Tiny Mitsuba references (32x32 .. 64x48, few spp) checked against analytic values:
the furnace sphere (direct, 1 bounce, 2nd bounce, unbounded) and the direct light of
the plane and Cornell scenes (scene conversion and image orientation)."""
import math
import os

import numpy as np
import pytest

from pointgi_accuracy import reference as R
from pointgi_accuracy import scene as S


def test_effective_solid_angle():
    # no falloff (beam = cutoff): 2 pi (1 - cos c); linear falloff lies between the beam's and the cutoff's cones
    assert S.spot_effective_solid_angle(30, 30) == pytest.approx(2 * math.pi * (1 - math.cos(math.radians(30))),
                                                                 rel=1e-4)
    w = S.spot_effective_solid_angle(20, 30)
    assert 2 * math.pi * (1 - math.cos(math.radians(20))) < w < 2 * math.pi * (1 - math.cos(math.radians(30)))
    # closed form of 2 pi int_b^c (c - t)/(c - b) sin t dt + 2 pi (1 - cos b)
    b, c = math.radians(20), math.radians(30)
    closed = 2 * math.pi * (1 - math.cos(b)) + 2 * math.pi / (c - b) * (
        (c - b) * math.cos(b) + math.sin(b) - math.sin(c))
    assert w == pytest.approx(closed, rel=1e-6)


def test_scene_json_matches_sampler_constants():
    d = S.load("sphere", 32, 32)
    assert d["spheres"][0]["radius"] == 1 and d["spheres"][0]["inward"] is True
    assert d["light"]["position"] == [0, 0, 0] and d["light"]["intensity"] == 1
    assert d["camera"]["width"] == 32
    c = S.load("cornell")
    assert len(c["rectangles"]) == 16
    # the red wall is the one at x = -1, facing +x
    red = [r for r in c["rectangles"] if r["albedo"] == [0.7, 0.1, 0.1]]
    assert len(red) == 1 and red[0]["origin"][0] == -1 and red[0]["normal"] == [1, 0, 0]


def test_furnace_sphere(tmp_path):
    desc = S.load("sphere", 32, 32)
    ref = R.render_reference(desc, 32, 32, 256, depths=(2, 3, 4, -1), cache_dir=str(tmp_path))
    results = R.check_furnace(ref)
    names = {r["check"] for r in results}
    assert {"direct (full beam)", "indirect, 1 bounce", "indirect, 2nd bounce", "indirect, unbounded"} <= names
    for r in results:
        assert r["ok"], r
    # the cache: same scene and settings -> same folder, nothing rendered
    again = R.render_reference(desc, 32, 32, 256, depths=(2, 3, 4, -1), cache_dir=str(tmp_path))
    assert again.dir == ref.dir and again.meta["key"] == ref.meta["key"]
    # noise stored beside the images
    for name in ("bounce_0", "bounce_1", "indirect", "depth_inf"):
        assert os.path.exists(os.path.join(ref.dir, "sigma_%s.exr" % name))
        assert ref.meta["noise"][name]["relmse"] >= 0


@pytest.mark.parametrize("scene", ["plane", "cornell"])
def test_direct_matches_analytic_and_orientation(tmp_path, scene):
    desc = S.load(scene, 64, 48)
    ref = R.render_reference(desc, 64, 48, 64, depths=(2,), cache_dir=str(tmp_path))
    r = R.check_direct_analytic(ref)
    assert r["ok"], r
    # a mirrored image would be far off: the check sees orientation
    assert r["mre_mirrored_lr"] > 5 * r["mre"]
    if scene == "cornell":
        assert r["mre_upside_down"] > 5 * r["mre"]
        img = ref.direct()
        left, right = img[:, :8].mean(axis=(0, 1)), img[:, -8:].mean(axis=(0, 1))
        assert left[0] > left[1] and right[1] > right[0]   # red wall left, green right
