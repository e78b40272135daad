# `./pointgi render` takes its flags in any order: the same flags (boolean and
# valued, mixed) in several orders give the same image, bit for bit, and the
# timings JSON is valid for an output path with a space, a quote and a
# non-ASCII letter in it (the "input" member is read back).
#   -DPOINTGI=<./pointgi> -DBUILD=<build dir> -DOUT=<dir> -DTOOL=<pointgi-image-compare>
set(ENV{POINTGI_BUILD_DIR} "${BUILD}")
file(REMOVE_RECURSE "${OUT}")
set(odd "${OUT}/odd dir \"q\" é")
file(MAKE_DIRECTORY "${odd}")
# Each flag with its value, as one ";"-free item ("|" separates the two).
set(flags "--scene|cornell" "--points|8000" "--no-indirect-cache" "--width|64" "--two-sided"
  "--height|48" "--no-filter" "--bounces|1" "--vpls|32" "--quad-splats")
set(orders
  "0,1,2,3,4,5,6,7,8,9"
  "9,8,7,6,5,4,3,2,1,0"
  "2,4,6,9,0,1,3,5,7,8"
  "0,1,3,5,7,8,2,4,6,9"
  "6,0,9,3,2,7,1,4,8,5")
set(k 0)
foreach (order IN LISTS orders)
  set(args)
  string(REPLACE "," ";" order "${order}")
  foreach (i IN LISTS order)
    list(GET flags ${i} f)
    string(REPLACE "|" ";" f "${f}")
    list(APPEND args ${f})
  endforeach ()
  # The outputs last in some orders, first in others: the issue's failing case
  # was a boolean flag right before --hdr.
  if (k EQUAL 1)
    set(args --hdr "${OUT}/order${k}.exr" --timings "${odd}/t${k}.json" ${args})
  else ()
    list(APPEND args --hdr "${OUT}/order${k}.exr" --timings "${odd}/t${k}.json")
  endif ()
  message("order ${k}: ./pointgi render ${args}")
  execute_process(COMMAND "${POINTGI}" render ${args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "FAILED: order ${k} exited with ${rc}:\n${out}${err}")
  endif ()
  if (NOT EXISTS "${OUT}/order${k}.exr" OR NOT EXISTS "${odd}/t${k}.json")
    message(FATAL_ERROR "FAILED: order ${k} wrote no image or no timings")
  endif ()
  file(READ "${odd}/t${k}.json" json)
  string(JSON input ERROR_VARIABLE jerr GET "${json}" input)
  if (jerr OR NOT input STREQUAL "scene:cornell")
    message(FATAL_ERROR "FAILED: order ${k}: the timings JSON is not valid JSON (${jerr}) or its input is '${input}'")
  endif ()
  if (k GREATER 0)
    execute_process(COMMAND "${TOOL}" "${OUT}/order${k}.exr" "${OUT}/order0.exr" --mean 0 --region 0 --rmse 0
      RESULT_VARIABLE crc OUTPUT_VARIABLE cout)
    message("${cout}")
    if (NOT crc EQUAL 0)
      message(FATAL_ERROR "FAILED: order ${k} gives another image than order 0")
    endif ()
  endif ()
  math(EXPR k "${k} + 1")
endforeach ()
message("all ${k} orders give the same image and valid timings JSON")
