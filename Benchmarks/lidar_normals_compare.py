"""PCL NormalEstimationOMP vs VTK vtkPCANormalEstimation (issue 7), through the
PointGI Estimate Normals filter, on CGAL's building scan (100k points with
reference normals, Debian libcgal-demo: /usr/share/doc/libcgal-dev/data.tar.gz,
data/points_3/building.ply). Angle errors ignore the sign (Orientation None).
  xvfb-run -a pvpython Benchmarks/lidar_normals_compare.py PLUGIN.so building.ply
"""
import sys
import time

from paraview.simple import Delete, LoadPlugin, PLYReader, servermanager

LoadPlugin(sys.argv[1], remote=False, ns=globals())
from paraview.vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

src = PLYReader(FileNames=[sys.argv[2]])
src.UpdatePipeline()
ref = vtk_to_numpy(servermanager.Fetch(src).GetPointData().GetNormals()).astype(np.float64)
ref /= np.linalg.norm(ref, axis=1, keepdims=True)
print("| backend | k | time (s, median of 3) | mean angle error (deg) | median | 95th pct | > 10 deg |")
print("|---|---|---|---|---|---|---|")
for k in (8, 16, 32):
    for backend in ("PCL", "VTK PCA"):
        times = []
        for rep in range(3):
            f = PointGIEstimateNormals(Input=src, NumberOfNeighbors=k, Backend=backend,
                                       Orientation="None", AlbedoFrom="None")
            t = time.perf_counter()
            f.UpdatePipeline()
            times.append(time.perf_counter() - t)
            n = vtk_to_numpy(servermanager.Fetch(f).GetPointData().GetNormals()).astype(np.float64)
            Delete(f)
        ok = np.linalg.norm(n, axis=1) > 0
        cosang = np.abs(np.sum(n * ref, axis=1)) / np.maximum(np.linalg.norm(n, axis=1), 1e-30)
        ang = np.degrees(np.arccos(np.clip(cosang[ok], 0, 1)))
        print("| %s | %d | %.3f | %.2f | %.2f | %.2f | %.1f %% |" % (
            backend, k, sorted(times)[1], ang.mean(), np.median(ang), np.percentile(ang, 95),
            100 * np.mean(ang > 10)))
