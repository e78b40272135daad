"""LAS/LAZ reader of the PointGI plugin (issue 7) on real data: laspy's
autzen_trim.laz (110,000 airborne points, Testing/Data/LiDAR/README.md).
Opens it through ParaView's reader factory (File > Open), checks point count,
precision and attribute ranges, and that truncated/corrupt files give a clear error."""
import argparse
import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile, servermanager

ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--data", required=True)
ap.add_argument("--temp-dir", required=True)
args = ap.parse_args()


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from pointgi_tempdir import clean_temp_dir  # noqa: E402


clean_temp_dir(args.temp_dir)
LoadPlugin(args.plugin, remote=False, ns=globals())

from pointgi_checks import check, finish  # noqa: E402


reader = OpenDataFile(args.data)
check(reader is not None and reader.GetXMLName() == "PointGILASReader",
      "OpenDataFile picks the PointGI LAS/LAZ reader (got %s)" % (reader and reader.GetXMLName()))
reader.UpdatePipeline()
d = servermanager.Fetch(reader)
check(d.GetNumberOfPoints() == 110000, "110000 points (got %d)" % d.GetNumberOfPoints())
check(d.GetNumberOfVerts() == 110000, "one vertex cell per point")
check(d.GetPoints().GetDataType() == 11, "double-precision points")
b = d.GetBounds()
check(abs(b[0] - 636001.76) < 0.006 and abs(b[1] - 637179.22) < 0.006 and abs(b[4] - 406.26) < 0.006,
      "georeferenced bounds kept to the file's 0.01 scale: %s" % (b,))
p = d.GetPoint(5)
check(abs(p[0] * 100 - round(p[0] * 100)) < 1e-4, "coordinates on the 0.01 grid (x = %.6f)" % p[0])
pd = d.GetPointData()
expect = {  # name: (VTK type name, components, min, max)
    "RGB": ("unsigned char", 3, 40, 236),
    "Intensity": ("unsigned short", 1, 0, 254),
    "Classification": ("unsigned char", 1, 1, 2),
    "ReturnNumber": ("unsigned char", 1, 1, 4),
}
for name, (typ, comps, lo, hi) in expect.items():
    a = pd.GetArray(name)
    if a is None:
        check(False, "array %s present" % name)
        continue
    rng = [a.GetRange(c) for c in range(comps)]
    check(a.GetDataTypeAsString() == typ and a.GetNumberOfComponents() == comps,
          "%s is %s x%d" % (name, typ, comps))
    check(min(r[0] for r in rng) == lo and max(r[1] for r in rng) == hi,
          "%s range [%g, %g] (got %s)" % (name, lo, hi, rng))
ground = sum(1 for i in range(d.GetNumberOfPoints()) if pd.GetArray("Classification").GetValue(i) == 2)
check(ground == 26107, "26107 ground (class 2) points (got %d)" % ground)

# the coordinate reference system (the tile's OGC WKT VLR) as field data strings
fd = d.GetFieldData()
crs = fd.GetAbstractArray("CRS")
src = fd.GetAbstractArray("CRSSource")
check(crs is not None and crs.GetClassName() == "vtkStringArray" and crs.GetNumberOfValues() == 1,
      "field data has a string array CRS")
wkt = crs.GetValue(0) if crs is not None else ""
check(wkt.startswith('PROJCS["NAD_1983_HARN_Lambert_Conformal_Conic"') and 'UNIT["foot",0.3048' in wkt
      and wkt.endswith("]]"), "CRS is the file's WKT (Oregon Lambert, US feet): %s..." % wkt[:60])
check(src is not None and "WKT VLR" in src.GetValue(0), "CRSSource names the WKT VLR (%s)"
      % (src.GetValue(0) if src is not None else None))
check(fd.GetAbstractArray("CRSBytes") is None, "no leftover CRSBytes array")

# Read in chunks through a pipe: the progress bar moves chunk by chunk, and no temporary
# file is written (TMPDIR stays empty). Chunks of 20,000 points: 6 for this file.
tmp = os.path.join(args.temp_dir, "tmpdir")
os.makedirs(tmp, exist_ok=True)
os.environ["TMPDIR"] = tmp
os.environ["POINTGI_LAS_CHUNK"] = "20000"
chunked = OpenDataFile(args.data)
progress = []
chunked.GetClientSideObject().AddObserver(
    "ProgressEvent", lambda obj, ev: progress.append(obj.GetProgress()))
chunked.UpdatePipeline()
del os.environ["POINTGI_LAS_CHUNK"]
inner = [v for v in progress if 0.0 < v < 1.0]
check(len(inner) >= 5 and inner == sorted(inner),
      "progress rises chunk by chunk (%d values inside (0, 1): %s)" % (len(inner), inner))
check(os.listdir(tmp) == [], "no temporary file (TMPDIR holds %s)" % os.listdir(tmp))
d2 = servermanager.Fetch(chunked)
same = d2.GetNumberOfPoints() == 110000 and all(
    d2.GetPoint(i) == d.GetPoint(i) for i in (0, 19999, 20000, 54321, 109999)) and all(
    d2.GetPointData().GetArray("RGB").GetTuple3(i) == d.GetPointData().GetArray("RGB").GetTuple3(i)
    for i in (0, 20000, 109999))
check(same, "chunked read gives the same points and colours")

# corrupt and truncated files: a clear error, no crash, empty output
with open(args.data, "rb") as f:
    blob = f.read()
cases = {
    "truncated.laz": (blob[: len(blob) // 2], "corrupt/truncated"),
    "notlas.las": (b"this is not a LAS file at all" * 10, "Invalid file signature"),
}
for name, (content, needle) in cases.items():
    path = os.path.join(args.temp_dir, name)
    with open(path, "wb") as f:
        f.write(content)
    r = OpenDataFile(path)
    r.UpdatePipeline()
    r.UpdatePropertyInformation()
    msg = r.GetProperty("LastErrorMessage").GetElement(0)
    check(needle in msg and name in msg, "%s: clear error (%r)" % (name, msg))
    check(servermanager.Fetch(r).GetNumberOfPoints() == 0, "%s: empty output" % name)

finish("all reader checks passed")
