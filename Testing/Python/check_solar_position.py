"""The sun's position for a date, time and place (--sun-date, --latitude,
--longitude; Rendering/vtkPointGISolarPosition.h, libnova) against pvlib's NREL
SPA (pvlib.spa, Reda and Andreas 2004): azimuth and geometric elevation (no
refraction) within 0.1 degree, over places in both hemispheres, polar day and
night, offsets with half hours, and the SPA paper's own example.

pvlib.spa needs only numpy; it is loaded from pvlib's package directory
without importing pvlib itself (whose __init__ needs pandas).

Also, with a LAS/LAZ file that carries its CRS (autzen_trim.laz, Eugene, Oregon): a
--sun-date without --latitude/--longitude takes the place from the CRS through PROJ (the
data's centre, within 0.03 degree of Autzen Stadium, 44.0582 N 123.0685 W, which the tile
surrounds), and the sun's position there agrees with the SPA's; --no-crs-location takes the
settings instead.

usage: check_solar_position.py POINTGI_RENDER TEMP_DIR [TILE.laz]
"""
import datetime
import importlib.util
import json
import os
import subprocess
import sys

import numpy as np

render, tmp = sys.argv[1:3]
tile = sys.argv[3] if len(sys.argv) > 3 else None
os.makedirs(tmp, exist_ok=True)
spec = importlib.util.find_spec("pvlib")
if spec is None:
    print("SKIPPED: pvlib is not installed (./pointgi setup installs it into the venv)")
    sys.exit(77)
spa_spec = importlib.util.spec_from_file_location(
    "pvlib_spa", os.path.join(os.path.dirname(spec.origin), "spa.py"))
spa = importlib.util.module_from_spec(spa_spec)
spa_spec.loader.exec_module(spa)

# (date and time with its UTC offset, latitude, longitude, what it covers)
CASES = [
    ("2003-10-17T12:30:30-07:00", 39.742476, -105.1786, "the SPA paper's example (Golden, Colorado)"),
    ("2024-06-21T12:00:00+02:00", 48.8566, 2.3522, "Paris, summer solstice noon"),
    ("2024-12-21T09:15:00+11:00", -33.8688, 151.2093, "Sydney, southern summer morning"),
    ("2025-03-20T18:45:00+05:30", 28.6139, 77.2090, "Delhi, half-hour offset, evening"),
    ("2025-06-21T23:30:00+02:00", 69.6496, 18.9560, "Tromso, midnight sun"),
    ("2025-12-21T12:00:00+01:00", 69.6496, 18.9560, "Tromso, polar night (below the horizon)"),
    ("2026-09-23T06:10:00-05:00", -0.1807, -78.4678, "Quito, equinox sunrise"),
    ("2026-01-15T16:00:00Z", 44.05, -123.09, "Eugene (autzen), UTC, morning"),
    ("2030-07-04T15:20:00-09:30", -9.0, -140.0, "Marquesas, -09:30 offset"),
    ("1995-02-28T07:00:00+09:00", 35.6762, 139.6503, "Tokyo, 1995"),
    ("2026-12-17T13:45:10+00:00", -77.85, 166.67, "McMurdo, polar day"),
]
failures = []


def angle_diff(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


for when, lat, lon, what in CASES:
    out = os.path.join(tmp, "sun.json")
    subprocess.run([render, "--scene", "plane", "--points", "500", "--width", "8", "--height", "8",
                    "--sun-date", when, "--latitude", repr(lat), "--longitude", repr(lon),
                    "--timings", out], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    js = json.load(open(out))
    az, el = js["sun_azimuth_used"], js["sun_elevation_used"]
    t = datetime.datetime.fromisoformat(when.replace("Z", "+00:00")).timestamp()
    theta, theta0, e, e0, phi, eot = spa.solar_position_numpy(
        np.array([t]), lat, lon, 0.0, 1013.25, 12.0, 69.0, 0.5667, 1)
    ref_el, ref_az = float(e0[0]), float(phi[0])
    d_el = abs(el - ref_el)
    # Near the zenith the azimuth is ill-defined: compare it where the sun is below 89 degrees.
    d_az = angle_diff(az, ref_az) if ref_el < 89.0 else 0.0
    ok = d_el <= 0.1 and d_az <= 0.1
    print("%s %s: %s at (%.4f, %.4f): azimuth %.4f (SPA %.4f, %.4f off), elevation %.4f (SPA %.4f, %.4f off)"
          % ("ok:" if ok else "FAILED:", what, when, lat, lon, az, ref_az, d_az, el, ref_el, d_el))
    if not ok:
        failures.append(what)

# Bad dates are refused with a message, never rendered.
for bad in ["2024-02-30T12:00+00:00", "2024-06-21 12:00", "2024-13-01T00:00+00:00", "noon",
            "2024-06-21T24:00+00:00", "2024-06-21T12:00+15:00"]:
    p = subprocess.run([render, "--scene", "plane", "--points", "500", "--width", "8", "--height", "8",
                        "--sun-date", bad], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    ok = p.returncode != 0 and "--sun-date" in p.stdout
    print("%s --sun-date %r is refused: %s" % ("ok:" if ok else "FAILED:", bad,
                                               p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "(no message)"))
    if not ok:
        failures.append("bad date " + bad)

def spa_angles(when, lat, lon):
    t = datetime.datetime.fromisoformat(when.replace("Z", "+00:00")).timestamp()
    r = spa.solar_position_numpy(np.array([t]), lat, lon, 0.0, 1013.25, 12.0, 69.0, 0.5667, 1)
    return float(r[4][0]), float(r[3][0])


if tile:
    when = "2024-06-21T14:00:00-07:00"
    out = os.path.join(tmp, "crs.json")
    for extra, source in (([], "crs"), (["--no-crs-location", "--latitude", "10", "--longitude", "20"], "settings")):
        subprocess.run([render, tile, "--width", "8", "--height", "8", "--bounces", "0", "--up", "0,0,1",
                        "--sun-date", when, "--timings", out] + extra,
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        js = json.load(open(out))
        lat, lon = js["latitude_used"], js["longitude_used"]
        ref_az, ref_el = spa_angles(when, lat, lon)
        if source == "crs":
            ok = js["location_source"] == "crs" and abs(lat - 44.0582) < 0.03 and abs(lon + 123.0685) < 0.03
            what = "the place from autzen's CRS: latitude %.5f, longitude %.5f (Autzen Stadium 44.0582, -123.0685)" % (lat, lon)
        else:
            ok = js["location_source"] == "settings" and lat == 10 and lon == 20
            what = "--no-crs-location uses --latitude/--longitude (%.1f, %.1f)" % (lat, lon)
        ok = ok and angle_diff(js["sun_azimuth_used"], ref_az) <= 0.1 and abs(js["sun_elevation_used"] - ref_el) <= 0.1
        print("%s %s; sun azimuth %.4f elevation %.4f (SPA there %.4f %.4f)" % (
            "ok:" if ok else "FAILED:", what, js["sun_azimuth_used"], js["sun_elevation_used"], ref_az, ref_el))
        if not ok:
            failures.append(what)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
