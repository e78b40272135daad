# Accuracy tests (label accuracy, issue 5): metrics against hand-computed values, tiny
# Mitsuba references against analytic values (furnace sphere, direct light and image
# orientation of plane and cornell), pointgi-render's direct light against a Mitsuba
# reference of the plane, and the bookkeeping of Benchmarks/accuracy.py. They run the
# pytest files of pointgi_accuracy/tests with the project's venv (Tools/setup.d/
# 50-python-accuracy.sh makes it; ./pointgi setup runs that). A few seconds in all.
set(POINTGI_ACCURACY_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
  "Python of the venv with mitsuba, OpenEXR, flip-evaluator, scikit-image, pytest")
if (NOT EXISTS "${POINTGI_ACCURACY_PYTHON}")
  message(STATUS "PointGI: ${POINTGI_ACCURACY_PYTHON} not found yet; the accuracy tests need "
    "./pointgi setup (Tools/setup.d/50-python-accuracy.sh)")
endif ()
set(_pgi_acc_tests
  metrics:test_metrics.py
  reference:test_reference.py
  pointgi_direct:test_pointgi_direct.py
  sweep:test_sweep.py
  phong:test_phong.py)
foreach (entry IN LISTS _pgi_acc_tests)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  add_test(NAME PointGI.Accuracy.${name}
    COMMAND "${POINTGI_ACCURACY_PYTHON}" -m pytest -q -p no:cacheprovider -rs
      "${PROJECT_SOURCE_DIR}/pointgi_accuracy/tests/${file}"
      --basetemp "${POINTGI_TEST_TEMP_DIR}/accuracy_${name}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(PointGI.Accuracy.${name} PROPERTIES
    LABELS "accuracy"
    TIMEOUT 300
    ENVIRONMENT "POINTGI_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_SOURCE_DIR}")
endforeach ()
# pointgi-render and pointgi-scene must be built in this tree before these run.
