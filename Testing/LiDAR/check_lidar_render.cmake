# ./pointgi render TILE --estimate-normals 16 --albedo-from rgb, then the image checks.
set(ENV{POINTGI_BUILD_DIR} "${BUILD}")
file(REMOVE "${OUT}.png" "${OUT}.exr")
execute_process(
  COMMAND "${POINTGI}" render "${TILE}" --estimate-normals 16 --albedo-from rgb
    --width 320 --height 240
    --light-position 636590,849216,1900 --light-focal-point 636590,849216,420
    --light-cutoff-angle 30 --light-beam-angle 25
    --exposure 1 --out "${OUT}.png" --hdr "${OUT}.exr"
  RESULT_VARIABLE rc)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "FAILED: ./pointgi render exited with ${rc}")
endif ()
execute_process(COMMAND "${CHECK}" "${OUT}.exr" "${OUT}.png" "${BASELINE}" RESULT_VARIABLE rc)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "FAILED: image check (${rc})")
endif ()
