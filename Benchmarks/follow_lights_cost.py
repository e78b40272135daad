#!/usr/bin/env pvpython
# Usage: pvpython Benchmarks/follow_lights_cost.py build/lib/paraview-5.11/plugins/PointGI/PointGI.so (under a display)
"""Camera-only frame time in ParaView: Follow view's lights (the light kit moves with the camera)
against Automatic spot (scene-fixed), Cornell 100k points, 400x300, 1 bounce; 6 frames each after a warm-up,
alternating the two modes twice."""
import sys, time
import paraview.simple as pvs
pvs.LoadPlugin(sys.argv[1], remote=False, ns=globals())
src = PointGIScene(Scene="Cornell", NumberOfPoints=100000, Seed=1)
v = pvs.CreateView("RenderView"); v.ViewSize = [400, 300]; v.OrientationAxesVisibility = 0
v.UseLight = 1  # the light kit
d = pvs.Show(src, v); d.SetRepresentationType("Point Cloud GI"); d.GIBounces = 1
v.CameraPosition = [0.0, 1.0, 1.45]; v.CameraFocalPoint = [0.0, 1.0, -1.5]; v.CameraViewUp = [0, 1, 0]
results = {}
for rep in range(2):
    for mode in ["Automatic spot", "Follow view's lights"]:
        d.GILightMode = mode
        pvs.Render(v); pvs.Render(v)
        cam = v.GetActiveCamera()
        times = []
        for i in range(6):
            cam.Azimuth(2.0)
            t0 = time.perf_counter(); pvs.Render(v); times.append(time.perf_counter() - t0)
        times.sort()
        results.setdefault(mode, []).append(1000 * times[len(times) // 2])
for k, vals in results.items():
    print("%s: camera-only frame median %s ms" % (k, ", ".join("%.0f" % x for x in vals)))
