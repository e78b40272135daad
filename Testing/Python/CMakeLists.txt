# pvpython tests of the ParaView plugin (the "Point Cloud GI" representation).
# ctest runs them without xvfb-run: the whole ctest run is expected to be under
# Xvfb already, e.g.
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest -L paraview --output-on-failure
# Baselines live in Testing/Data/Baseline/ (absolute paths: pitfall 4). A
# missing baseline is written by the test on its first run; set
# POINTGI_UPDATE_BASELINES=1 in the environment to rewrite them.
# A test that cannot run says so: without pvpython every test below is still registered,
# as a command that prints "SKIPPED: <reason>" (ctest reports it as Skipped, with the
# reason in its output), and configure prints the reason once.
find_program(POINTGI_PVPYTHON NAMES pvpython HINTS /usr/bin
  DOC "pvpython used by PointGI's ParaView tests")
set(_pointgi_py_skip "")
if (NOT POINTGI_PVPYTHON OR NOT EXISTS "${POINTGI_PVPYTHON}")
  set(_pointgi_py_skip "pvpython not found (POINTGI_PVPYTHON=${POINTGI_PVPYTHON}); install ParaView's pvpython (Debian: python3-paraview) or set POINTGI_PVPYTHON")
  message(WARNING "PointGI: the ParaView plugin tests are registered as skipped: ${_pointgi_py_skip}")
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
  TestPointGISun                    # the sun: azimuth, elevation, irradiance, colour, date and place
  TestPointGISplats                 # (j) radius array, splat scale, geometry-aware filter
  TestPointGIViewModes              # (k) GI steps aside with a warning (value pass), AO and ray tracing
  TestPointGIBadInput               # (l) empty, NaN/Inf, no normals, polygons, 1e7 offset, bad property values
  TestPointGIProgressive)           # (m) progressive still frames, interactive renders

if (NOT POINTGI_BASELINE_DIR)
  set(POINTGI_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
endif ()

foreach (_test IN LISTS _pointgi_py_tests)
  if (_pointgi_py_skip)
    add_test(NAME "PointGI.Python.${_test}"
      COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${_pointgi_py_skip}")
    set_tests_properties("PointGI.Python.${_test}" PROPERTIES
      LABELS "paraview" SKIP_REGULAR_EXPRESSION "SKIPPED:")
    continue ()
  endif ()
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

# The ParaView GUI accumulating progressive frames by itself (the plugin's client
# behaviour, pqPointGIProgressiveBehavior): paraview --script, a waiting test script, --exit.
find_program(POINTGI_PARAVIEW NAMES paraview HINTS /usr/bin DOC "the ParaView GUI for PointGI's GUI test")
set(_gui_skip "${_pointgi_py_skip}")
if (NOT _gui_skip AND NOT PARAVIEW_USE_QT)
  set(_gui_skip "ParaView was built without its Qt GUI: the plugin has no client behaviour")
elseif (NOT _gui_skip AND NOT POINTGI_PARAVIEW)
  set(_gui_skip "the ParaView GUI (paraview) is not installed")
endif ()
if (_gui_skip)
  add_test(NAME "PointGI.Python.TestPointGIProgressiveGUI" COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${_gui_skip}")
  set_tests_properties("PointGI.Python.TestPointGIProgressiveGUI" PROPERTIES
    LABELS "paraview" SKIP_REGULAR_EXPRESSION "SKIPPED:")
else ()
  add_test(NAME "PointGI.Python.TestPointGIProgressiveGUI"
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPointGIProgressiveGUI.py"
      --plugin "$<TARGET_FILE:PointGI>" --paraview "${POINTGI_PARAVIEW}"
      --temp-dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary/ProgressiveGUI")
  set_tests_properties("PointGI.Python.TestPointGIProgressiveGUI" PROPERTIES
    LABELS "paraview"
    TIMEOUT 300
    RUN_SERIAL TRUE
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    SKIP_REGULAR_EXPRESSION "SKIPPED:"
    FAIL_REGULAR_EXPRESSION "FAILED:;GLXBadContext;Traceback")
endif ()

# The first picture a newcomer gets, on real data with default settings
# (TestPointGIFirstPicture.py): ParaView (open, Show, "Point Cloud GI",
# ResetCamera) and the CLI (./pointgi render FILE). autzen_trim.laz ships in
# Testing/Data; CGAL's building scan is unpacked by ./pointgi setup
# (Tools/setup.d/65-cgal-data.sh) into .deps/cgal-data.
set(_autzen "${PROJECT_SOURCE_DIR}/Testing/Data/LiDAR/autzen_trim.laz")
set(_building "${PROJECT_SOURCE_DIR}/.deps/cgal-data/building.ply")
function (pointgi_first_picture name case data)
  set(_test "PointGI.FirstPicture.${name}")
  set(_why "")
  if (_pointgi_py_skip)
    set(_why "${_pointgi_py_skip}")
  elseif (data AND NOT EXISTS "${data}")
    set(_why "the real scan ${data} is missing (CGAL's libcgal-demo data: run ./pointgi setup)")
  endif ()
  if (_why)
    add_test(NAME "${_test}" COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${_why}")
    set_tests_properties("${_test}" PROPERTIES LABELS "paraview;firstpicture" SKIP_REGULAR_EXPRESSION "SKIPPED:")
    return ()
  endif ()
  set(_data_args)
  if (data)
    set(_data_args --data "${data}")
  endif ()
  add_test(NAME "${_test}"
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPointGIFirstPicture.py"
      --plugin "$<TARGET_FILE:PointGI>" --case "${case}" ${_data_args}
      --temp-dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary/FirstPicture_${name}" ${ARGN})
  set_tests_properties("${_test}" PROPERTIES
    LABELS "paraview;firstpicture"
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};POINTGI_BUILD_DIR=${CMAKE_BINARY_DIR}"
    FAIL_REGULAR_EXPRESSION "FAILED:;GLXBadContext;Traceback")
endfunction ()

set(_cli --cli "${PROJECT_SOURCE_DIR}/pointgi")
pointgi_first_picture(autzen autzen "${_autzen}" --colour --tiled --expect-up 0,0,1 --expect-light "sun and sky")
pointgi_first_picture(building building "${_building}" --expect-up 0,0,1 --expect-light "sun and sky")
pointgi_first_picture(cornell cornell "" --expect-light "spot under the ceiling")
pointgi_first_picture(clip clip "${_autzen}" --colour --expect-light "sun and sky")
pointgi_first_picture(colormap colormap "${_building}" --colour)
pointgi_first_picture(multiblock multiblock "${_building}" --expect-up 0,0,1 --expect-light "sun and sky")
pointgi_first_picture(cli_autzen autzen "${_autzen}" ${_cli} --colour --expect-up 0,0,1 --expect-light "sun and sky")
pointgi_first_picture(cli_building building "${_building}" ${_cli} --expect-up 0,0,1 --expect-light "sun and sky")

# Distributed rendering (TestPointGIDistributed.py): mpiexec with 2 and 3 pvbatch ranks, and
# a pvserver on 2 ranks with a pvpython client (remote and local rendering), each against
# one process. Skipped, with the reason, where MPI (mpiexec) is absent.
find_program(POINTGI_MPIEXEC NAMES mpiexec mpirun DOC "mpiexec for PointGI's distributed tests")
foreach (_mode IN ITEMS pvbatch pvserver)
  set(_test "PointGI.MPI.${_mode}")
  if (_pointgi_py_skip OR NOT POINTGI_MPIEXEC)
    set(_why "${_pointgi_py_skip}")
    if (NOT _why)
      set(_why "MPI is absent (no mpiexec: install openmpi-bin); distributed rendering is not tested")
    endif ()
    add_test(NAME "${_test}" COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${_why}")
    set_tests_properties("${_test}" PROPERTIES LABELS "paraview;mpi" SKIP_REGULAR_EXPRESSION "SKIPPED:")
    continue ()
  endif ()
  set(_ranks 2,3)
  if (_mode STREQUAL "pvserver")
    set(_ranks 2)
  endif ()
  add_test(NAME "${_test}"
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPointGIDistributed.py"
      --plugin "$<TARGET_FILE:PointGI>" --mode ${_mode} --ranks ${_ranks}
      --temp-dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary/MPI_${_mode}")
  set_tests_properties("${_test}" PROPERTIES
    LABELS "paraview;mpi"
    TIMEOUT 600
    RUN_SERIAL TRUE
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    SKIP_REGULAR_EXPRESSION "SKIPPED:"
    FAIL_REGULAR_EXPRESSION "FAILED:;GLXBadContext;Traceback")
endforeach ()
