# Tests of the tests (label `mutation`; `./pointgi test-mutations` runs them and
# counts): each plants one fault, a wrong baseline or a bug in the renderer
# (POINTGI_FAULT, Rendering/vtkPointGIFaults.h), runs one test of the suite and
# passes only when that test fails on the expected assertion.
set(_mut_tmp "${POINTGI_TEST_TEMP_DIR}/mutation")
set(_cxx $<TARGET_FILE:PointGICxxTests>)
set(_tool $<TARGET_FILE:pointgi-image-compare>)
set(_base "${POINTGI_BASELINE_DIR}")
set(_image_fail "FAILED: the image differs from its baseline")

# pointgi_mutation(NAME <name> [FAULT f] [TRANSFORM how BASELINE file] REGEX r COMMAND ...)
function (pointgi_mutation)
  cmake_parse_arguments(M "" "NAME;FAULT;TRANSFORM;BASELINE;REGEX;SKIP" "COMMAND" ${ARGN})
  set(name PointGI.Mutation.${M_NAME})
  if (M_SKIP)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${M_SKIP}")
    set_tests_properties(${name} PROPERTIES LABELS "mutation" DISABLED TRUE)
    message(STATUS "PointGI: ${name} disabled: ${M_SKIP}")
    return ()
  endif ()
  set(extra)
  if (M_TRANSFORM)
    get_filename_component(bname "${M_BASELINE}" NAME)
    set(mutated "${_mut_tmp}/${M_NAME}/${bname}")
    list(TRANSFORM M_COMMAND REPLACE "MUTATED_DIR" "${_mut_tmp}/${M_NAME}")
    list(TRANSFORM M_COMMAND REPLACE "MUTATED" "${mutated}")
    set(extra "-DTRANSFORM=${M_TRANSFORM}" "-DBASELINE=${M_BASELINE}" "-DMUTATED=${mutated}"
      "-DTOOL=${_tool}")
  endif ()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${M_COMMAND}" "-DFAULT=${M_FAULT}" "-DEXPECT_REGEX=${M_REGEX}"
      ${extra} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_mutation.cmake")
  set_tests_properties(${name} PROPERTIES LABELS "mutation" TIMEOUT 300)
endfunction ()

# Baselines planted wrong: 10% darker, 10% brighter, mirrored; and an image with
# a bounce fewer than its baseline.
foreach (case IN ITEMS
    "CornellDirect|TestPointGICornellDirect|TestPointGICornellDirect"
    "CornellGI-bounces4|TestPointGICornellGI,--bounces,4|TestPointGICornellGI-bounces4"
    "CornellGI-interleave1|TestPointGICornellGI,--interleave,1|TestPointGICornellGI-interleave1"
    "Composite|TestPointGIComposite|TestPointGIComposite")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 short)
  list(GET parts 1 args)
  list(GET parts 2 bname)
  string(REPLACE "," ";" args "${args}")
  foreach (t IN ITEMS "darker10:scale:0.9" "brighter10:scale:1.1" "mirrored:mirror")
    string(FIND "${t}" ":" colon)
    string(SUBSTRING "${t}" 0 ${colon} tname)
    math(EXPR colon "${colon} + 1")
    string(SUBSTRING "${t}" ${colon} -1 how)
    pointgi_mutation(NAME baseline-${tname}.${short} TRANSFORM ${how}
      BASELINE "${_base}/${bname}.png" REGEX "${_image_fail}"
      COMMAND ${_cxx} ${args} -T "${_mut_tmp}/out" -V MUTATED)
  endforeach ()
endforeach ()
foreach (k IN ITEMS 3 4)
  math(EXPR fewer "${k} - 1")
  pointgi_mutation(NAME bounce-fewer-image.CornellGI-bounces${k} REGEX "${_image_fail}"
    COMMAND ${_cxx} TestPointGICornellGI --bounces ${fewer} -T "${_mut_tmp}/out"
      -V "${_base}/TestPointGICornellGI-bounces${k}.png")
endforeach ()

# Faults planted in the renderer (Rendering/vtkPointGIFaults.h), each against a
# test that must catch it.
set(_cornell4 TestPointGICornellGI --bounces 4 -T "${_mut_tmp}/out"
  -V "${_base}/TestPointGICornellGI-bounces4.png")
set(_direct TestPointGICornellDirect -T "${_mut_tmp}/out" -V "${_base}/TestPointGICornellDirect.png")
set(_no_faults "POINTGI_FAULT_INJECTION is OFF: the renderer has no planted faults")
if (POINTGI_FAULT_INJECTION)
  set(_no_faults "")
endif ()
pointgi_mutation(NAME fault-bounce.CornellGI-bounces4 FAULT bounce SKIP "${_no_faults}"
  REGEX "${_image_fail}" COMMAND ${_cxx} ${_cornell4})
pointgi_mutation(NAME fault-shadow-lit.CornellDirect FAULT shadow-lit SKIP "${_no_faults}"
  REGEX "${_image_fail}" COMMAND ${_cxx} ${_direct})
pointgi_mutation(NAME fault-shadow-lit.AnalyticPlane FAULT shadow-lit SKIP "${_no_faults}"
  REGEX "umbra" COMMAND ${_cxx} TestPointGIAnalyticPlane)
pointgi_mutation(NAME fault-cosine.AnalyticPlane FAULT cosine SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGIAnalyticPlane)
pointgi_mutation(NAME fault-albedo.CornellDirect FAULT albedo SKIP "${_no_faults}"
  REGEX "${_image_fail}" COMMAND ${_cxx} ${_direct})
pointgi_mutation(NAME fault-ism-lit.IndirectShadow FAULT ism-lit SKIP "${_no_faults}"
  REGEX "ISM visibility: shadowed" COMMAND ${_cxx} TestPointGIIndirectShadow)
pointgi_mutation(NAME fault-filter.CornellGI-interleave4 FAULT filter SKIP "${_no_faults}"
  REGEX "${_image_fail}" COMMAND ${_cxx} TestPointGICornellGI --interleave 4 -T "${_mut_tmp}/out"
    -V "${_base}/TestPointGICornellGI-interleave4.png")
pointgi_mutation(NAME fault-cache-key.LightCache FAULT cache-key SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGILightCache)
# The frame graph keying nodes without their reads: its own test, and the light cache's.
pointgi_mutation(NAME fault-graph-reads.FrameGraph FAULT graph-reads SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGIFrameGraph)
pointgi_mutation(NAME fault-graph-reads.LightCache FAULT graph-reads SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGILightCache)
# A partial light-side update that keeps a changed light's old range.
pointgi_mutation(NAME fault-partial-stale.PartialLight FAULT partial-stale SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGIPartialLight)
pointgi_mutation(NAME fault-lobe.AnalyticPlane FAULT lobe SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGIAnalyticPlane)
pointgi_mutation(NAME fault-cosine.SunPlane FAULT cosine SKIP "${_no_faults}"
  REGEX "FAIL" COMMAND ${_cxx} TestPointGISunPlane)
pointgi_mutation(NAME fault-shadow-lit.SunPlane FAULT shadow-lit SKIP "${_no_faults}"
  REGEX "umbra" COMMAND ${_cxx} TestPointGISunPlane)
pointgi_mutation(NAME fault-azimuth.SunPlane FAULT azimuth SKIP "${_no_faults}"
  REGEX "sun direction" COMMAND ${_cxx} TestPointGISunPlane)
pointgi_mutation(NAME fault-sun-units.SunPlane FAULT sun-units SKIP "${_no_faults}"
  REGEX "first VPL set's flux.*FAIL" COMMAND ${_cxx} TestPointGISunPlane)
pointgi_mutation(NAME fault-sky-lit.Sky FAULT sky-lit SKIP "${_no_faults}"
  REGEX "trench floor.*FAIL" COMMAND ${_cxx} TestPointGISky)
pointgi_mutation(NAME fault-sky-scale.Sky FAULT sky-scale SKIP "${_no_faults}"
  REGEX "open plane.*FAIL" COMMAND ${_cxx} TestPointGISky)
pointgi_mutation(NAME fault-albedo.PointLight FAULT albedo SKIP "${_no_faults}"
  REGEX "direct:.*FAIL" COMMAND ${_cxx} TestPointGIPointLight)
pointgi_mutation(NAME fault-bounce.PointLight FAULT bounce SKIP "${_no_faults}"
  REGEX "bounce 2:.*FAIL" COMMAND ${_cxx} TestPointGIPointLight)
pointgi_mutation(NAME fault-sky-vpls.Sky FAULT sky-vpls SKIP "${_no_faults}"
  REGEX "the sky's light bounced.*FAIL" COMMAND ${_cxx} TestPointGISky)
pointgi_mutation(NAME fault-sun-hard.SunSoftShadow FAULT sun-hard SKIP "${_no_faults}"
  REGEX "FAILED: the soft shadow's penumbra" COMMAND ${_cxx} TestPointGISunSoftShadow)
pointgi_mutation(NAME fault-up-default.SceneAnalysis FAULT up-default SKIP "${_no_faults}"
  REGEX "FAILED: .a. terrain with normals" COMMAND ${_cxx} TestPointGISceneAnalysis)
pointgi_mutation(NAME fault-progressive-sample.Progressive FAULT progressive-sample SKIP "${_no_faults}"
  REGEX "FAIL: anti-aliasing" COMMAND ${_cxx} TestPointGIProgressive)
pointgi_mutation(NAME fault-sky-resample.Progressive FAULT sky-resample SKIP "${_no_faults}"
  REGEX "FAIL: progressive frames resample the sky" COMMAND ${_cxx} TestPointGIProgressive)
# The sky's occlusion dropped, against the path tracer (the outdoor accuracy test).
set(_acc_skip "${_no_faults}")
if (NOT _acc_skip AND NOT EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  set(_acc_skip "the project's venv (mitsuba) is missing: run ./pointgi setup")
endif ()
pointgi_mutation(NAME fault-sky-lit.AccuracyOutdoor FAULT sky-lit SKIP "${_acc_skip}"
  REGEX "failed: relMSE" COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${PROJECT_SOURCE_DIR}"
    "POINTGI_BUILD_DIR=${CMAKE_BINARY_DIR}" PYTHONDONTWRITEBYTECODE=1
    "${PROJECT_SOURCE_DIR}/.venv/bin/python" -m pytest -q -p no:cacheprovider
    "${PROJECT_SOURCE_DIR}/pointgi_accuracy/tests/test_pointgi_outdoor.py"
    --basetemp "${_mut_tmp}/accuracy_outdoor")

# The ParaView test's and the LiDAR render's baselines planted wrong, and the exposure
# applied twice (the ParaView test sets GIExposure 1.5).
set(_pv_skip "")
if (NOT POINTGI_PVPYTHON)
  set(_pv_skip "pvpython not found")
endif ()
set(_pv_test "${PROJECT_SOURCE_DIR}/Testing/Python/TestPointGIRepresentationImage.py")
set(_pv_env ${CMAKE_COMMAND} -E env "PYTHONPATH=${PROJECT_SOURCE_DIR}/Testing/Python"
  "POINTGI_IMAGE_COMPARE=${_tool}")
foreach (t IN ITEMS "darker10:scale:0.9" "brighter10:scale:1.1" "mirrored:mirror")
  string(FIND "${t}" ":" colon)
  string(SUBSTRING "${t}" 0 ${colon} tname)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${t}" ${colon} -1 how)
  pointgi_mutation(NAME baseline-${tname}.RepresentationImage TRANSFORM ${how}
    BASELINE "${_base}/TestPointGIRepresentationImage.png" SKIP "${_pv_skip}"
    REGEX "FAILED: TestPointGIRepresentationImage matches its baseline"
    COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_pv_test}" --plugin "$<TARGET_FILE:PointGI>"
      --baseline-dir MUTATED_DIR --temp-dir "${_mut_tmp}/pv-${tname}/Temporary")
  pointgi_mutation(NAME baseline-${tname}.LiDARRender TRANSFORM ${how}
    BASELINE "${_base}/lidar_autzen_rgb.png" REGEX "differs from the baseline"
    COMMAND ${CMAKE_COMMAND} "-DPOINTGI=${PROJECT_SOURCE_DIR}/pointgi" "-DBUILD=${CMAKE_BINARY_DIR}"
      "-DTILE=${POINTGI_TEST_DATA_DIR}/LiDAR/autzen_trim.laz" "-DOUT=${_mut_tmp}/lidar_${tname}"
      "-DCHECK=$<TARGET_FILE:pointgi-lidar-check-image>" -DBASELINE=MUTATED
      -P "${PROJECT_SOURCE_DIR}/Testing/LiDAR/check_lidar_render.cmake")
endforeach ()
if (NOT _pv_skip)
  set(_pv_skip "${_no_faults}")
endif ()
# The first picture of a real scan: its up direction, its exposure, its colours.
set(_fp_skip "${_pv_skip}")
set(_building "${PROJECT_SOURCE_DIR}/.deps/cgal-data/building.ply")
if (NOT _fp_skip AND NOT EXISTS "${_building}")
  set(_fp_skip "CGAL's building scan is missing: run ./pointgi setup")
endif ()
set(_fp_test "${PROJECT_SOURCE_DIR}/Testing/Python/TestPointGIFirstPicture.py")
pointgi_mutation(NAME fault-up-default.FirstPicture FAULT up-default SKIP "${_fp_skip}"
  REGEX "FAILED: up direction"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_fp_test}" --plugin "$<TARGET_FILE:PointGI>"
    --case building --data "${_building}" --expect-up 0,0,1 --temp-dir "${_mut_tmp}/fp-up")
pointgi_mutation(NAME fault-auto-exposure.FirstPicture FAULT auto-exposure SKIP "${_fp_skip}"
  REGEX "FAILED: .*(clipped white|mean luminance)"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_fp_test}" --plugin "$<TARGET_FILE:PointGI>"
    --case building --data "${_building}" --temp-dir "${_mut_tmp}/fp-exposure")
pointgi_mutation(NAME fault-color-map.FirstPicture FAULT color-map SKIP "${_fp_skip}"
  REGEX "FAILED: .*grey picture"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_fp_test}" --plugin "$<TARGET_FILE:PointGI>"
    --case colormap --data "${_building}" --colour --temp-dir "${_mut_tmp}/fp-colormap")
pointgi_mutation(NAME fault-exposure.RepresentationImage FAULT exposure SKIP "${_pv_skip}"
  REGEX "FAILED: TestPointGIRepresentationImage matches its baseline"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_pv_test}" --plugin "$<TARGET_FILE:PointGI>"
    --baseline-dir "${_base}" --temp-dir "${_mut_tmp}/pv-exposure")

# Distributed rendering: each rank's light side from its own piece alone, and the pieces'
# point order kept (the VPL assignments then depend on the distribution).
set(_mpi_skip "${_pv_skip}")
find_program(POINTGI_MPIEXEC NAMES mpiexec mpirun)
if (NOT _mpi_skip AND NOT POINTGI_MPIEXEC)
  set(_mpi_skip "MPI is absent (no mpiexec)")
endif ()
set(_mpi_test "${PROJECT_SOURCE_DIR}/Testing/Python/TestPointGIDistributed.py")
pointgi_mutation(NAME fault-local-light-side.Distributed FAULT local-light-side SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 2 ranks, .*(HDR relative RMSE|LDR mean absolute)"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 2 --temp-dir "${_mut_tmp}/mpi-local")
pointgi_mutation(NAME fault-point-order.Distributed FAULT point-order SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 2 ranks, .*(HDR relative RMSE|LDR mean absolute)"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 2 --temp-dir "${_mut_tmp}/mpi-order")
pointgi_mutation(NAME fault-empty-images.Distributed FAULT empty-images SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 2 rank.*did not finish within"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 2 --bounces 1 --session-timeout 60 --temp-dir "${_mut_tmp}/mpi-empty")
pointgi_mutation(NAME fault-clip-share.Distributed FAULT clip-share SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 2 ranks, .*(HDR relative RMSE|LDR mean absolute)"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 2 --bounces 1 --temp-dir "${_mut_tmp}/mpi-clip")
pointgi_mutation(NAME fault-distributed-filter.Distributed FAULT distributed-filter SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 2 ranks, filter on the composited image, 1 bounce\\(s\\): HDR relative RMSE"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 2 --bounces 1 --temp-dir "${_mut_tmp}/mpi-filter")
pointgi_mutation(NAME fault-distributed-accumulate.Distributed FAULT distributed-accumulate SKIP "${_mpi_skip}"
  REGEX "FAILED: pvbatch on 3 ranks, mean of 4 progressive frames, 1 bounce\\(s\\): HDR relative RMSE"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${_mpi_test}" --plugin "$<TARGET_FILE:PointGI>"
    --ranks 3 --bounces 1 --temp-dir "${_mut_tmp}/mpi-accumulate")
pointgi_mutation(NAME fault-progressive-sample.AccuracyProgressive FAULT progressive-sample SKIP "${_acc_skip}"
  REGEX "failed: relMSE ratio" COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${PROJECT_SOURCE_DIR}"
    "POINTGI_BUILD_DIR=${CMAKE_BINARY_DIR}" PYTHONDONTWRITEBYTECODE=1
    "${PROJECT_SOURCE_DIR}/.venv/bin/python" -m pytest -q -p no:cacheprovider
    "${PROJECT_SOURCE_DIR}/pointgi_accuracy/tests/test_pointgi_progressive.py"
    --basetemp "${_mut_tmp}/accuracy_progressive")
# The ParaView client not rendering again while progressive frames are pending.
set(_gui_mut_skip "${_pv_skip}")
if (NOT _gui_mut_skip AND _no_faults)
  set(_gui_mut_skip "${_no_faults}")
elseif (NOT _gui_mut_skip AND (NOT PARAVIEW_USE_QT OR NOT POINTGI_PARAVIEW))
  set(_gui_mut_skip "the ParaView GUI (paraview, Qt) is absent")
endif ()
pointgi_mutation(NAME fault-progressive-client.ProgressiveGUI FAULT progressive-client SKIP "${_gui_mut_skip}"
  REGEX "FAILED: the GUI rendered again by itself"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Testing/Python/TestPointGIProgressiveGUI.py"
    --plugin "$<TARGET_FILE:PointGI>" --paraview "${POINTGI_PARAVIEW}" --temp-dir "${_mut_tmp}/progressive-gui")
pointgi_mutation(NAME fault-copc-client.LiDARCOPCGUI FAULT copc-client SKIP "${_gui_mut_skip}"
  REGEX "FAILED: the GUI refined the COPC picture by itself"
  COMMAND ${_pv_env} "${POINTGI_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Testing/LiDAR/TestLiDARCOPCGUI.py"
    --plugin "$<TARGET_FILE:PointGI>" --paraview "${POINTGI_PARAVIEW}"
    --data "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata/simple.copc.laz" --temp-dir "${_mut_tmp}/copc-gui")
# A COPC cloud's interactive frames ignoring the view (its coarsest points whatever the camera).
pointgi_mutation(NAME fault-copc-lod-static.LiDARLevelOfDetail FAULT copc-lod-static SKIP "${_no_faults}"
  REGEX "FAILED: the near half keeps a larger share"
  COMMAND "$<TARGET_FILE:pointgi-lidar-check-lod>" "${PROJECT_SOURCE_DIR}/.deps/laspy-testdata/simple.copc.laz")
