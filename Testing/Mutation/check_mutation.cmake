# One mutation test: plants a fault, runs a test of the suite, and passes only
# when that test FAILS on an assertion (not a crash).
#   -DCOMMAND="exe;arg;..."   the test's command line (MUTATED stands for the mutated baseline)
#   [-DFAULT=name]            POINTGI_FAULT for the command (Rendering/vtkPointGIFaults.h)
#   [-DTRANSFORM=how -DBASELINE=in.png -DMUTATED=out.png -DTOOL=pointgi-image-compare]
#                             a baseline planted wrong: `TOOL --transform how in out` first
#   -DEXPECT_REGEX=regex      the failing assertion's message
if (DEFINED TRANSFORM)
  get_filename_component(dir "${MUTATED}" DIRECTORY)
  file(MAKE_DIRECTORY "${dir}")
  file(REMOVE "${MUTATED}")
  execute_process(COMMAND "${TOOL}" --transform "${TRANSFORM}" "${BASELINE}" "${MUTATED}"
    RESULT_VARIABLE trc OUTPUT_VARIABLE tout ERROR_VARIABLE terr)
  if (NOT trc EQUAL 0 OR NOT EXISTS "${MUTATED}")
    message(FATAL_ERROR "could not plant the fault (${TRANSFORM} of ${BASELINE}): ${tout}${terr}")
  endif ()
  message("planted: the baseline ${BASELINE} with ${TRANSFORM} as ${MUTATED}")
endif ()
if (DEFINED FAULT AND NOT FAULT STREQUAL "")
  set(ENV{POINTGI_FAULT} "${FAULT}")
  message("planted: POINTGI_FAULT=${FAULT}")
endif ()
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(all "${out}${err}")
message("--- the test's output (exit code ${rc}) ---\n${all}\n---")
if ("${rc}" STREQUAL "0")
  message(FATAL_ERROR "NOT CAUGHT: the test passed with the planted fault")
endif ()
if (all MATCHES "Segmentation|Aborted|core dumped|terminate called" OR NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "the test crashed (${rc}) instead of failing an assertion")
endif ()
if (NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "the test failed, but not on the expected assertion '${EXPECT_REGEX}'")
endif ()
message("CAUGHT: the test failed as expected ('${EXPECT_REGEX}')")
