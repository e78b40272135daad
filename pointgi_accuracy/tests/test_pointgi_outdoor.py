"""pointgi-render under the sun and the sky against Mitsuba (issue 17, item 6): the street
scene (open ground, two buildings), a sun from azimuth 120, elevation 35 (a directional
emitter in Mitsuba), and a uniform sky (an envmap of radiance DHI / pi above the horizon,
0 below it), both in physical units (DNI 3 W/m^2, DHI 1 W/m^2).

- Direct light (0 bounces) against Mitsuba's max_depth 2: the sun's shadows and the sky's
  occlusion per point.
- Two bounces against max_depth 4: the sun's and the sky's light reflected (the first VPL set
  shares its budget between them by their flux).

Configuration: 128 x 96, 30000 points, 256 VPLs, 64 sky samples, the renderer's other
defaults; the reference 256 spp x 2 seeds, cached like every reference (about 40 s on 2
cores the first time).

Measured (llvmpipe; the reference's own noise relMSE 1e-5 and 7e-5):
  direct:    relMSE 0.0032, MRE 0.013, mean ratio PointGI / Mitsuba 0.998;
  2 bounces: relMSE 0.0103, MRE 0.041, mean ratio 0.988.
Bounds:
relMSE and MRE under 1.5 x the measured value, the mean ratio within +-0.03 of the measured
one (the renderer is deterministic: a margin for driver changes, not noise).
"""
import math
import os
import subprocess

import numpy as np
import pytest

from pointgi_accuracy import exr, metrics as M, reference as R, scene as S

W, H, POINTS, VPLS, SPP = 128, 96, 30000, 256, 256
AZIMUTH, ELEVATION, DNI, DHI = 120.0, 35.0, 3.0, 1.0
UP = (0.0, 1.0, 0.0)

# bounces -> (measured relMSE, measured MRE, measured mean ratio)
MEASURED = {0: (0.0032, 0.0130, 0.9984), 2: (0.0103, 0.0406, 0.9883)}
MARGIN = 1.5
RATIO_BAND = 0.03


def towards_sun():
    # The convention of vtkPointGIPass::SetSunAzimuth for up = +y: north -z, east +x.
    az, el = math.radians(AZIMUTH), math.radians(ELEVATION)
    north, east = np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0])
    return (math.cos(el) * (math.sin(az) * east + math.cos(az) * north) + math.sin(el) * np.array(UP)).tolist()


LIGHTS, FLAGS = S.outdoor_lights(towards_sun(), DNI, DHI, UP)


@pytest.fixture(scope="module")
def reference():
    desc = S.load("street", W, H)
    desc["lights"] = LIGHTS
    return R.render_reference(desc, W, H, SPP, depths=(2, 4))


def render(tmp_path, bounces):
    out = str(tmp_path / ("pointgi_street_b%d.exr" % bounces))
    if os.path.exists(out):
        os.unlink(out)
    subprocess.run([S.find_tool("pointgi-render"), "--scene", "street", "--points", str(POINTS),
                    "--bounces", str(bounces), "--vpls", str(VPLS), "--width", str(W), "--height", str(H),
                    "--hdr", out] + FLAGS, check=True)
    return exr.read(out)


@pytest.mark.parametrize("bounces", [0, 2])
def test_street_sun_and_sky_vs_mitsuba(tmp_path, reference, bounces):
    img = render(tmp_path, bounces)
    ref = reference.image("depth_%d" % (bounces + 2))
    failed = M.check_against_measured(
        "street, sun and sky, %d bounce(s) (max_depth %d)" % (bounces, bounces + 2), img, ref, reference.mask(), MEASURED[bounces], MARGIN, RATIO_BAND,
        reference.meta["noise"]["depth_%d" % (bounces + 2)]["relmse"])
    assert not failed, "failed: " + ", ".join(failed)
