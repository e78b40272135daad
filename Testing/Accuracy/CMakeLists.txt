# Accuracy tests (label accuracy, issue 5): metrics against hand-computed values, tiny
# Mitsuba references against analytic values (furnace sphere, direct light and image
# orientation of plane and cornell), pointgi-render's direct light against a Mitsuba
# reference of the plane, its indirect light (1 and 3 bounces) against one of cornell
# (issue 15; that reference is cached, about 30 s the first time), the sun and the sky
# against one of the street scene (a directional emitter and an envmap sky), two point
# lights against one of cornell (Mitsuba point emitters), and the bookkeeping
# of Benchmarks/accuracy.py. They run the
# pytest files of pointgi_accuracy/tests with the project's venv (Tools/setup.d/
# 50-python-accuracy.sh makes it; ./pointgi setup runs that). A few seconds each after
# the first run.
set(POINTGI_ACCURACY_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
  "Python of the venv with mitsuba, OpenEXR, flip-evaluator, scikit-image, pytest")
# The tests are registered whether or not the venv exists: run_accuracy_test.sh
# checks the python and its modules when the test runs and otherwise reports the
# test SKIPPED (exit 77) naming the missing dependency.
if (NOT EXISTS "${POINTGI_ACCURACY_PYTHON}")
  message(STATUS "PointGI: ${POINTGI_ACCURACY_PYTHON} not found yet; the accuracy tests will "
    "report SKIPPED until ./pointgi setup makes it (Tools/setup.d/50-python-accuracy.sh)")
endif ()
set(_pgi_acc_tests
  metrics:test_metrics.py
  reference:test_reference.py
  pointgi_direct:test_pointgi_direct.py
  sweep:test_sweep.py
  phong:test_phong.py
  pointgi_indirect:test_pointgi_indirect.py
  pointgi_outdoor:test_pointgi_outdoor.py
  pointgi_point_light:test_pointgi_point_light.py
  progressive:test_pointgi_progressive.py)
foreach (entry IN LISTS _pgi_acc_tests)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  add_test(NAME PointGI.Accuracy.${name}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_accuracy_test.sh" "${POINTGI_ACCURACY_PYTHON}"
      -q -p no:cacheprovider -rs
      "${PROJECT_SOURCE_DIR}/pointgi_accuracy/tests/${file}"
      --basetemp "${POINTGI_TEST_TEMP_DIR}/accuracy_${name}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(PointGI.Accuracy.${name} PROPERTIES
    LABELS "accuracy"
    SKIP_RETURN_CODE 77
    TIMEOUT 300
    ENVIRONMENT "POINTGI_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_SOURCE_DIR}")
endforeach ()
# pointgi-render and pointgi-scene must be built in this tree before these run.
