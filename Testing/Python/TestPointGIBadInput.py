"""(l) Bad input shown as Point Cloud GI through ParaView: no crash, no NaN, no silent black.

Data sets built here with vtk (vtkmodules) and fed through PVTrivialProducer: a 100 x 100 grid
of points on z = 0 (2 x 2 m, normals +z, one vertex cell per point, double coordinates), lit
by an explicit spot 2 m above its centre and seen from 5 m above. Each case renders in the
same view; every image must be finite (8-bit PNG: no NaN pattern, i.e. lit pixels stay
grey: R = G = B) and lit where the data is valid.

- empty polydata: renders the background, no GI points, no crash; then the grid again;
- NaN and Inf coordinates (200 of 10,200 points): the 10,000 valid points render lit as the
  clean grid does (mean within 5%), and the pass warns that it dropped them;
- no normals: lit (disks facing the viewer), with a warning that says so;
- triangles (a plane source's quads and triangles, no vertex cells): the points render lit;
- huge coordinates (the grid moved by 1e7 m in x and y, camera and light with it): the
  image matches the grid at the origin (mean |diff| < 2, a few splat edges differ);
- out-of-range properties: GIBounces 100 renders as 8; GIVPLs 0 as 1; GIShadowMapResolution
  1 as 64; GILightCutoffAngle 200 as 89; GILightColor (2, -1, NaN) as (1, 0, 1);
  GIExposure -1, GILightIntensity -1 and NaN, GISplatScale 0 are refused with an error
  naming the property, the image unchanged (never a silently black image).
"""
import math

import numpy as np
import pointgi_pvtest as t
from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlaneSource

args = t.parse_args()
t.load_plugin(args, globals())

N = 100
SPACING = 0.02


def grid(offset=(0.0, 0.0), bad=0, normals=True):
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    nrm = vtkFloatArray()
    nrm.SetName("Normals")
    nrm.SetNumberOfComponents(3)
    verts = vtkCellArray()
    coords = [(offset[0] + (i - N / 2) * SPACING, offset[1] + (j - N / 2) * SPACING, 0.0)
              for j in range(N) for i in range(N)]
    for k in range(bad):
        v = float("nan") if k % 2 == 0 else float("inf")
        coords.insert(37 * k % len(coords), (v, 0.1 * k, 0.0) if k % 3 else (0.0, v, -v))
    for c in coords:
        pid = pts.InsertNextPoint(*c)
        nrm.InsertNextTuple3(0.0, 0.0, 1.0)
        verts.InsertNextCell(1)
        verts.InsertCellPoint(pid)
    pd.SetPoints(pts)
    pd.SetVerts(verts)
    if normals:
        pd.GetPointData().SetNormals(nrm)
    return pd


def producer(pd):
    p = PVTrivialProducer()
    p.GetClientSideObject().SetOutput(pd)
    p.UpdatePipeline()
    return p


view = t.make_view()


def place(offset=(0.0, 0.0)):
    view.CameraPosition = [offset[0], offset[1], 5.0]
    view.CameraFocalPoint = [offset[0], offset[1], 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0


def show(src, offset=(0.0, 0.0)):
    d = Show(src, view)
    d.SetRepresentationType("Point Cloud GI")
    d.GIExposure = 1.0  # the pictures are compared with one another
    d.DiffuseColor = [0.8, 0.8, 0.8]
    d.GILightMode = "Explicit"
    d.GILightPosition = [offset[0], offset[1], 2.0]
    d.GILightFocalPoint = [offset[0], offset[1], 0.0]
    d.GILightCutoffAngle = 45.0
    d.GILightBeamAngle = 40.0
    d.GILightIntensity = 10.0
    return d


def grey(img):
    """A finite, grey image: a NaN in the radiance would not tone-map to R = G = B."""
    lit = img.max(axis=2) > 0
    return bool(lit.any()) and int(np.abs(img[lit].astype(int) - img[lit][:, :1].astype(int)).max()) <= 1


place()
clean_src = producer(grid())
d = show(clean_src)
clean = t.grab(view, t.out_path(args, "bad_clean"))
t.check_lit(clean, "clean grid", min_fraction=0.3, min_mean=20.0)
t.check(grey(clean), "clean grid: grey image")
st = t.pass_state(d)
t.check(st["gi_points"] == N * N, "clean grid: %d GI points (got %d)" % (N * N, st["gi_points"]))
Hide(clean_src, view)

# Empty polydata.
empty_src = producer(vtkPolyData())
with t.CaptureOutput() as out:
    de = show(empty_src)
    empty = t.grab(view, t.out_path(args, "bad_empty"))
st = t.pass_state(de)
print("empty: max pixel %d, pass state %s, output: %s" % (empty.max(), st, out.text.strip().replace("\n", " | ")))
t.check(empty.max() == 0 and st["gi_points"] == 0, "empty polydata: background only, no GI points, no crash")
Hide(empty_src, view)
Show(clean_src, view)
again = t.grab(view, t.out_path(args, "bad_after_empty"))
t.check(np.abs(again.astype(float) - clean.astype(float)).max() == 0, "after the empty data set: the grid as before")
Hide(clean_src, view)

# NaN and Inf coordinates.
nan_src = producer(grid(bad=200))
with t.CaptureOutput() as out:
    dn = show(nan_src)
    nan_img = t.grab(view, t.out_path(args, "bad_nan"))
st = t.pass_state(dn)
text = out.text.strip().replace("\n", " | ")
print("NaN/Inf: mean %.2f (clean %.2f), pass state %s, output: %s" % (nan_img.mean(), clean.mean(), st, text))
t.check(grey(nan_img) and abs(nan_img.mean() / clean.mean() - 1.0) < 0.05,
        "NaN/Inf points: the valid points render as the clean grid (mean %.2f vs %.2f)" % (nan_img.mean(), clean.mean()))
t.check(st["gi_points"] == N * N, "NaN/Inf points: the %d valid points are drawn (got %d)" % (N * N, st["gi_points"]))
t.check("NaN" in text or "non-finite" in text or "nan" in text.lower(),
        "NaN/Inf points: a warning says non-finite points were dropped")
Hide(nan_src, view)

# No normals.
nonormal_src = producer(grid(normals=False))
with t.CaptureOutput() as out:
    dnn = show(nonormal_src)
    nonormal = t.grab(view, t.out_path(args, "bad_no_normals"))
print("no normals: output: %s" % out.text.strip().replace("\n", " | "))
t.check("no normals; estimated normals" in out.text,
        "no normals: a warning says the representation estimated them")
t.check_lit(nonormal, "grid without normals", min_fraction=0.3, min_mean=20.0)
t.check(grey(nonormal), "grid without normals: grey image")
Hide(nonormal_src, view)

# NaN/Inf points and no normals: the representation estimates the normals of the finite
# points only (a NaN in PCL's neighbour search aborted the process).
nan_nonormal_src = producer(grid(bad=40, normals=False))
with t.CaptureOutput() as out:
    dnn2 = show(nan_nonormal_src)
    nan_nonormal = t.grab(view, t.out_path(args, "bad_nan_no_normals"))
print("NaN/Inf, no normals: output: %s" % out.text.strip().replace("\n", " | "))
t.check_lit(nan_nonormal, "NaN/Inf grid without normals", min_fraction=0.3, min_mean=20.0)
t.check(grey(nan_nonormal), "NaN/Inf grid without normals: grey image")
Hide(nan_nonormal_src, view)

# Every point at one place, no normals: no estimate (no surface), and the light views draw a few
# of the points (each fills them): a frame in about a second, not a minute (the test's timeout).
coincident = vtkPolyData()
cpts = vtkPoints()
cverts = vtkCellArray()
for k in range(2000):
    cverts.InsertNextCell(1)
    cverts.InsertCellPoint(cpts.InsertNextPoint(0.0, 0.0, 0.0))
coincident.SetPoints(cpts)
coincident.SetVerts(cverts)
coincident_src = producer(coincident)
with t.CaptureOutput() as out:
    dc = show(coincident_src)
    coincident_img = t.grab(view, t.out_path(args, "bad_coincident"))
print("coincident, no normals: output: %s" % out.text.strip().replace("\n", " | "))
t.check(grey(coincident_img), "2000 coincident points without normals: a finite, grey image")
t.check(t.pass_state(dc)["gi_points"] == 2000, "2000 coincident points without normals: all drawn")
Hide(coincident_src, view)

# Triangles and quads, no vertex cells.
plane = vtkPlaneSource()
plane.SetOrigin(-1.0, -1.0, 0.0)
plane.SetPoint1(1.0, -1.0, 0.0)
plane.SetPoint2(-1.0, 1.0, 0.0)
plane.SetResolution(99, 99)
plane.Update()
tri_src = producer(plane.GetOutput())
with t.CaptureOutput() as out:
    dt = show(tri_src)
    tri = t.grab(view, t.out_path(args, "bad_polygons"))
st = t.pass_state(dt)
print("polygons: mean %.2f, pass state %s, output: %s" % (tri.mean(), st, out.text.strip().replace("\n", " | ")))
t.check_lit(tri, "plane of quads shown as GI", min_fraction=0.3, min_mean=20.0)
t.check(st["gi_points"] == 100 * 100, "polygons: every point is a GI point (%d)" % st["gi_points"])
Hide(tri_src, view)

# Huge coordinates.
OFF = (1.0e7, 1.0e7)
huge_src = producer(grid(offset=OFF))
place(OFF)
dh = show(huge_src, OFF)
huge = t.grab(view, t.out_path(args, "bad_huge"))
dd = float(np.abs(huge.astype(float) - clean.astype(float)).mean())
print("offset 1e7: mean %.2f (clean %.2f), mean |diff| %.3f" % (huge.mean(), clean.mean(), dd))
t.check(dd < 2.0, "coordinates offset by 1e7: the image of the grid at the origin (mean |diff| %.3f)" % dd)
Hide(huge_src, view)
place()

# Out-of-range property values, on the clean grid.
d = show(clean_src)
base = t.grab(view, t.out_path(args, "bad_props_base")).astype(float)


def same_as(prop, bad, good, name):
    setattr(d, prop, good)
    ref = t.grab(view, t.out_path(args, "bad_%s_ref" % name)).astype(float)
    setattr(d, prop, bad)
    img = t.grab(view, t.out_path(args, "bad_%s" % name)).astype(float)
    t.check(np.abs(img - ref).max() == 0 and img.max() > 0,
            "%s = %s renders as %s" % (prop, bad, good))


same_as("GIBounces", 100, 8, "bounces")
d.GIBounces = 3
same_as("GIVPLs", 0, 1, "vpls")
d.GIVPLs = 256
same_as("GIShadowMapResolution", 1, 64, "shadowmap")
d.GIShadowMapResolution = 1024
same_as("GILightCutoffAngle", 200.0, 89.0, "cutoff")
d.GILightCutoffAngle = 45.0
same_as("GILightColor", [2.0, -1.0, float("nan")], [1.0, 0.0, 1.0], "color")
d.GILightColor = [1.0, 1.0, 1.0]
now = t.grab(view, t.out_path(args, "bad_props_restored")).astype(float)
t.check(np.abs(now - base).max() == 0, "the settings restored: the first image")

for prop, bad in [("GIExposure", -1.0), ("GILightIntensity", -1.0), ("GILightIntensity", float("nan")),
                  ("GISplatScale", 0.0)]:
    with t.CaptureOutput() as out:
        setattr(d, prop, bad)
        img = t.grab(view, t.out_path(args, "bad_%s_%s" % (prop, bad))).astype(float)
    text = out.text.strip().replace("\n", " | ")
    print("%s = %s: mean %.2f (before %.2f); output: %s" % (prop, bad, img.mean(), base.mean(), text))
    t.check(np.abs(img - base).max() == 0, "%s = %s is refused: the image is unchanged, not black" % (prop, bad))
    t.check(prop in text, "%s = %s: an error names the property" % (prop, bad))
    setattr(d, prop, {"GIExposure": 1.0, "GILightIntensity": 10.0, "GISplatScale": 1.0}[prop])

t.finish(displays=[d], views=[view], sources=[clean_src, empty_src, nan_src, nonormal_src, tri_src, huge_src])
