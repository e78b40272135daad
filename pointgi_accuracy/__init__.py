"""PointGI accuracy tools (issue 5): path-traced references (Mitsuba 3) built from
the scene description that `pointgi-scene` prints, error metrics, and the analytic
checks (furnace sphere, lit plane).

Modules: scene (JSON, camera rays, analytic values), exr (read/write), metrics,
reference (Mitsuba renders, per-bounce images, noise, cache), phong (PointGI's diffuse +
normalized Phong material as the Mitsuba plugin "pointgi_phong", for glossy scenes).
"""
