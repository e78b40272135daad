"""CRS of LAS/LAZ files (Filters/pointgi_las2vtk.py, run with the project's venv Python,
which has laspy): the WKT VLR of autzen_trim.laz verbatim; without it, the GeoTIFF keys
(user-defined Lambert in autzen: the GeoTIFF citation, or WKT when pyproj is present);
a file without any CRS record gives none (and no CRS arrays in the .vtk)."""
import argparse
import importlib.util
import os
import sys

import laspy

ap = argparse.ArgumentParser()
ap.add_argument("--data", required=True)
ap.add_argument("--script", required=True)
ap.add_argument("--temp-dir", required=True)
args = ap.parse_args()


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from pointgi_tempdir import clean_temp_dir  # noqa: E402


clean_temp_dir(args.temp_dir)
spec = importlib.util.spec_from_file_location("las2vtk", args.script)
las2vtk = importlib.util.module_from_spec(spec)
spec.loader.exec_module(las2vtk)

from pointgi_checks import check, finish  # noqa: E402


d = las2vtk.read_las(args.data)
check(d["crs"].startswith('PROJCS["NAD_1983_HARN_Lambert_Conformal_Conic"') and "WKT VLR" in d["crs_source"],
      "WKT VLR read verbatim (%s...; %s)" % (d["crs"][:50], d["crs_source"]))

las = laspy.read(args.data)
las.header.vlrs = laspy.vlrs.vlrlist.VLRList([v for v in las.header.vlrs if v.record_id != 2112])
geo = os.path.join(args.temp_dir, "autzen_geotiff_keys_only.las")
las.write(geo)
g = las2vtk.read_las(geo)
try:
    import pyproj  # noqa: F401
    have_pyproj = True
except ImportError:
    have_pyproj = False
if have_pyproj:
    ok = "Lambert" in g["crs"] and "pyproj" in g["crs_source"]
else:
    ok = g["crs"].startswith("GeoTIFF user-defined CRS: NAD_1983_HARN_Lambert_Conformal_Conic")
check(ok and "GeoTIFF" in g["crs_source"], "GeoTIFF keys without the WKT VLR (%s; %s)" % (g["crs"][:70], g["crs_source"]))
out = os.path.join(args.temp_dir, "geo.vtk")
las2vtk.write_vtk(g, out)
with open(out, "rb") as f:
    head = f.read(400)
check(b"FIELD FieldData 6" in head and b"CRSBytes 1 " in head, "CRS written as field data")

las.header.vlrs = laspy.vlrs.vlrlist.VLRList()
none = os.path.join(args.temp_dir, "autzen_no_crs.las")
las.write(none)
n = las2vtk.read_las(none)
check(n["crs"] == "" and n["crs_source"] == "", "no CRS record: no CRS")
las2vtk.write_vtk(n, out)
with open(out, "rb") as f:
    head = f.read(200)
check(b"FIELD FieldData 4" in head and b"CRSBytes" not in head, "no CRS arrays then")
finish("all CRS checks passed")
