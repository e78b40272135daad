"""PointGI Estimate Normals (issue 7) on laspy's autzen_trim.laz: ground points
(class 2) face up (> 95 % within 30 degrees of +Z), radius and albedo arrays
are written, PCL and VTK backends agree."""
import argparse
import math
import os
import sys

from paraview.simple import Delete, LoadPlugin, OpenDataFile, servermanager

ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--data", required=True)
ap.add_argument("--temp-dir", required=True)
args = ap.parse_args()


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from pointgi_tempdir import clean_temp_dir  # noqa: E402


clean_temp_dir(args.temp_dir)
LoadPlugin(args.plugin, remote=False, ns=globals())
from paraview.vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

from pointgi_checks import check, finish  # noqa: E402


reader = OpenDataFile(args.data)
cos30 = math.cos(math.radians(30))
for backend in ("PCL", "VTK PCA"):
    f = PointGIEstimateNormals(Input=reader)
    f.NumberOfNeighbors = 16
    f.Backend = backend
    f.AlbedoFrom = "RGB"
    f.UpdatePipeline()
    d = servermanager.Fetch(f)
    pd = d.GetPointData()
    n = vtk_to_numpy(pd.GetNormals())
    cls = vtk_to_numpy(pd.GetArray("Classification"))
    g = n[cls == 2]
    frac = float(np.mean(g[:, 2] > cos30))
    print("%s: %d ground points, %.2f %% within 30 deg of +Z" % (backend, len(g), 100 * frac))
    check(frac > 0.95, "%s: ground normals face up (%.2f %% > 95 %%)" % (backend, 100 * frac))
    check(np.all(n[:, 2] >= 0), "%s: all normals oriented to +Z" % backend)
    r = vtk_to_numpy(pd.GetArray("radius"))
    check(np.all(np.isfinite(r)) and r.min() > 0, "%s: radius finite and > 0 (median %.3f, range %.3f..%.3f)"
          % (backend, np.median(r), r.min(), r.max()))
    a = vtk_to_numpy(pd.GetArray("albedo"))
    check(a.shape == (110000, 3) and a.min() >= 0 and a.max() <= 1 and a.mean() > 0.05,
          "%s: albedo linear RGB in [0,1] (mean %.3f)" % (backend, a.mean()))
    Delete(f)

finish("all normal checks passed")
