# pvpython tests of the ParaView plugin (the "Point Cloud GI" representation).
# ctest runs them without xvfb-run: the whole ctest run is expected to be under
# Xvfb already, e.g.
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest -L paraview --output-on-failure
# Baselines live in Testing/Data/Baseline/ (absolute paths: pitfall 4). A
# missing baseline is written by the test on its first run; set
# POINTGI_UPDATE_BASELINES=1 in the environment to rewrite them.
find_program(POINTGI_PVPYTHON NAMES pvpython HINTS /usr/bin
  DOC "pvpython used by PointGI's ParaView tests")
if (NOT POINTGI_PVPYTHON)
  message(STATUS "PointGI: pvpython not found; ParaView plugin tests disabled")
  return ()
endif ()

set(_pointgi_py_tests
  TestPointGIRepresentationImage    # (a) image against a baseline, property changes
  TestPointGIRepresentationSwitch   # (b) switching to Surface restores the view's passes
  TestPointGISelection              # (c) point selection ids while GI is shown
  TestPointGITwoViews               # (d) two views, two passes; two reps, one pass
  TestPointGIViewPasses             # (e) view FXAA and tone mapping toggles
  TestPointGIPreset                 # (f) GIPreset reaches the pass; Cornell Glossy arrays
  TestPointGIBounces                # (g) bounce properties reach the pass
  TestPointGICaching                # (h) what a frame skips: light-side and camera G-buffer caches
  TestPointGILight                  # (i) light colour, shadows, shadow bias, Follow light mode
  TestPointGISplats                 # (j) radius array, splat scale, geometry-aware filter
  TestPointGIViewModes              # (k) GI steps aside with a warning (value pass), AO and ray tracing
  TestPointGIBadInput)              # (l) empty, NaN/Inf, no normals, polygons, 1e7 offset, bad property values

if (NOT POINTGI_BASELINE_DIR)
  set(POINTGI_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
endif ()

foreach (_test IN LISTS _pointgi_py_tests)
  add_test(
    NAME    "PointGI.Python.${_test}"
    COMMAND "${POINTGI_PVPYTHON}"
            "${CMAKE_CURRENT_SOURCE_DIR}/${_test}.py"
            --plugin "$<TARGET_FILE:PointGI>"
            --baseline-dir "${POINTGI_BASELINE_DIR}"
            --temp-dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary/${_test}")
  set_tests_properties("PointGI.Python.${_test}"
    PROPERTIES
      LABELS "paraview"
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
      FAIL_REGULAR_EXPRESSION "FAILED:;GLXBadContext;Traceback")
endforeach ()
