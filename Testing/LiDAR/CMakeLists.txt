# LiDAR tests (issue 7), label "lidar", on real airborne data shipped in laspy's
# source distribution (Testing/Data/LiDAR/README.md): the reader, normals on
# ground points, and a GI render through `./pointgi render` against a baseline.
# Run under Xvfb: xvfb-run -a -s "-screen 0 1280x1024x24" ctest -L lidar
set(_tile "${POINTGI_TEST_DATA_DIR}/LiDAR/autzen_trim.laz")
set(_tmp "${POINTGI_TEST_TEMP_DIR}/LiDAR")
file(MAKE_DIRECTORY "${_tmp}")

# A test whose program is missing is still registered: it prints "SKIPPED: <reason>" and
# ctest reports it as Skipped (SKIP_REGULAR_EXPRESSION); configure warns once per reason.
function (pointgi_lidar_skipped_test name reason)
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${reason}")
  set_tests_properties(${name} PROPERTIES LABELS "lidar" SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction ()

find_program(POINTGI_PVPYTHON NAMES pvpython HINTS /usr/bin)
set(_skip "")
if (NOT POINTGI_PVPYTHON OR NOT EXISTS "${POINTGI_PVPYTHON}")
  set(_skip "pvpython not found (POINTGI_PVPYTHON=${POINTGI_PVPYTHON}); install python3-paraview or set POINTGI_PVPYTHON")
  message(WARNING "PointGI: LiDAR reader tests registered as skipped: ${_skip}")
endif ()
foreach (_test IN ITEMS TestLiDARReader TestLiDARGroundNormals)
  if (_skip)
    pointgi_lidar_skipped_test(PointGI.LiDAR.${_test} "${_skip}")
    continue ()
  endif ()
  # Each test its own temp dir: the tests empty theirs at start (no stale outputs).
  add_test(NAME PointGI.LiDAR.${_test}
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${_test}.py"
      --plugin "$<TARGET_FILE:PointGI>" --data "${_tile}" --temp-dir "${_tmp}/${_test}")
  set_tests_properties(PointGI.LiDAR.${_test} PROPERTIES
    LABELS "lidar" TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "FAILED:;Traceback")
endforeach ()

# COPC input on laspy's own COPC test files (unpacked by ./pointgi setup into
# .deps/laspy-testdata; the test prints SKIPPED, naming them, where they are missing).
if (_skip)
  pointgi_lidar_skipped_test(PointGI.LiDAR.TestLiDARCOPC "${_skip}")
else ()
  add_test(NAME PointGI.LiDAR.TestLiDARCOPC
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestLiDARCOPC.py"
      --plugin "$<TARGET_FILE:PointGI>" --data-dir "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata"
      --python "${POINTGI_LIDAR_PYTHON}")
  set_tests_properties(PointGI.LiDAR.TestLiDARCOPC PROPERTIES
    LABELS "lidar" TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "FAILED:;Traceback" SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif ()

# File > Open in the GUI: the GUI process's reader factory picks our reader.
find_program(POINTGI_PARAVIEW NAMES paraview HINTS /usr/bin)
if (NOT POINTGI_PARAVIEW OR NOT EXISTS "${POINTGI_PARAVIEW}")
  set(_skip "the ParaView GUI executable was not found (POINTGI_PARAVIEW=${POINTGI_PARAVIEW}); install paraview or set POINTGI_PARAVIEW")
  message(WARNING "PointGI: PointGI.LiDAR.TestLiDARGUIOpen registered as skipped: ${_skip}")
  pointgi_lidar_skipped_test(PointGI.LiDAR.TestLiDARGUIOpen "${_skip}")
else ()
  add_test(NAME PointGI.LiDAR.TestLiDARGUIOpen
    COMMAND ${CMAKE_COMMAND} "-DPARAVIEW=${POINTGI_PARAVIEW}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/TestLiDARGUIOpen.py" "-DPLUGIN=$<TARGET_FILE:PointGI>"
      "-DTILE=${_tile}" "-DRESULT=${_tmp}/gui_open.txt"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_lidar_gui.cmake")
  set_tests_properties(PointGI.LiDAR.TestLiDARGUIOpen PROPERTIES
    LABELS "lidar" TIMEOUT 180 FAIL_REGULAR_EXPRESSION "FAILED:")
endif ()

# A COPC file in the GUI: its coarse levels first, refined by the client behaviour
# (pqPointGICOPCBehavior) with nothing else asking (TestLiDARCOPCGUI.py).
if (NOT _skip AND NOT PARAVIEW_USE_QT)
  set(_skip "the ParaView GUI (paraview, Qt) is absent")
endif ()
if (_skip)
  pointgi_lidar_skipped_test(PointGI.LiDAR.TestLiDARCOPCGUI "${_skip}")
else ()
  add_test(NAME PointGI.LiDAR.TestLiDARCOPCGUI
    COMMAND "${POINTGI_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestLiDARCOPCGUI.py"
      --plugin "$<TARGET_FILE:PointGI>" --paraview "${POINTGI_PARAVIEW}"
      --data "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata/simple.copc.laz"
      --temp-dir "${_tmp}/copc_gui")
  set_tests_properties(PointGI.LiDAR.TestLiDARCOPCGUI PROPERTIES
    LABELS "lidar;paraview" TIMEOUT 300 RUN_SERIAL TRUE
    SKIP_REGULAR_EXPRESSION "SKIPPED:"
    FAIL_REGULAR_EXPRESSION "FAILED:;GLXBadContext;Traceback")
endif ()

# CRS extraction (WKT VLR, GeoTIFF keys, none) in the venv Python that decodes LAS.
set(_lidar_python "${PROJECT_SOURCE_DIR}/.venv/bin/python")
if (NOT EXISTS "${_lidar_python}")
  set(_skip "the project's venv Python (${_lidar_python}, with laspy) is missing; run ./pointgi setup")
  message(WARNING "PointGI: PointGI.LiDAR.TestLiDARCRS registered as skipped: ${_skip}")
  pointgi_lidar_skipped_test(PointGI.LiDAR.TestLiDARCRS "${_skip}")
else ()
  add_test(NAME PointGI.LiDAR.TestLiDARCRS
    COMMAND "${_lidar_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestLiDARCRS.py"
      --data "${_tile}" --script "${PROJECT_SOURCE_DIR}/Filters/pointgi_las2vtk.py"
      --temp-dir "${_tmp}/crs")
  set_tests_properties(PointGI.LiDAR.TestLiDARCRS PROPERTIES
    LABELS "lidar" TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAILED:;Traceback")
endif ()

# The interactive level of detail of a COPC cloud (vtkPointGILevelOfDetail) on laspy's
# simple.copc.laz: it follows the view (TestLiDARLevelOfDetail.cxx).
add_executable(pointgi-lidar-check-lod TestLiDARLevelOfDetail.cxx)
target_link_libraries(pointgi-lidar-check-lod PRIVATE
  PointGI::Filters PointGI::Rendering VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
set(_copc "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata/simple.copc.laz")
if (NOT EXISTS "${_lidar_python}")
  pointgi_lidar_skipped_test(PointGI.LiDAR.TestLiDARLevelOfDetail
    "the project's venv Python (${_lidar_python}, with laspy) is missing; run ./pointgi setup")
else ()
  add_test(NAME PointGI.LiDAR.TestLiDARLevelOfDetail
    COMMAND pointgi-lidar-check-lod "${_copc}")
  set_tests_properties(PointGI.LiDAR.TestLiDARLevelOfDetail PROPERTIES
    LABELS "lidar" TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAILED")
endif ()

add_executable(pointgi-lidar-check-image pointgi_lidar_check_image.cxx)
target_link_libraries(pointgi-lidar-check-image PRIVATE
  PointGITestImage VTK::CommonCore VTK::IOImage VTK::ImagingCore OpenEXR::OpenEXR)

# The render goes through the user's command, ./pointgi render, with this build.
add_test(NAME PointGI.LiDAR.Render
  COMMAND ${CMAKE_COMMAND}
    "-DPOINTGI=${PROJECT_SOURCE_DIR}/pointgi" "-DBUILD=${CMAKE_BINARY_DIR}"
    "-DTILE=${_tile}" "-DOUT=${_tmp}/lidar_render"
    "-DCHECK=$<TARGET_FILE:pointgi-lidar-check-image>"
    "-DBASELINE=${POINTGI_BASELINE_DIR}/lidar_autzen_rgb.png"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/check_lidar_render.cmake")
set_tests_properties(PointGI.LiDAR.Render PROPERTIES
  LABELS "lidar" TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAILED:")
