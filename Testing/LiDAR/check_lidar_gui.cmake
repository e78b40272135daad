# Runs TestLiDARGUIOpen.py inside the ParaView GUI (paraview --script ... --exit)
# and checks the result file it writes.
#   -DPARAVIEW=<paraview executable> -DSCRIPT=<py> -DPLUGIN=<PointGI.so> -DTILE=<laz> -DRESULT=<file>
file(REMOVE "${RESULT}")
set(ENV{POINTGI_GUI_RESULT} "${RESULT}")
set(ENV{POINTGI_PLUGIN} "${PLUGIN}")
set(ENV{POINTGI_TILE} "${TILE}")
execute_process(COMMAND "${PARAVIEW}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 150)
if (NOT EXISTS "${RESULT}")
  message(FATAL_ERROR "FAILED: the GUI wrote no result (exit ${rc})\n${out}\n${err}")
endif ()
file(READ "${RESULT}" r)
message("${r}")
if (NOT r MATCHES "^ok ")
  message(FATAL_ERROR "FAILED: ${r}")
endif ()
