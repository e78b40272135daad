# Runs a pointgi-render command line; checks its exit code, a regex on its
# output, how often a message occurs (no flood), and that it did not crash.
#   -DCOMMAND="exe;arg;..." -DEXPECT_RC=<int> -DEXPECT_REGEX=<regex>
#   [-DCOUNT_REGEX=<regex> -DCOUNT_MAX=<n>]  at most n matches of COUNT_REGEX
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
set(all "${out}${err}")
message("exit code: ${rc}\n--- output ---\n${all}")
if (NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}, got '${rc}'")
endif ()
if (DEFINED EXPECT_REGEX AND NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'")
endif ()
if (all MATCHES "Segmentation|Aborted|core dumped|terminate called|non-finite value")
  message(FATAL_ERROR "the command crashed or wrote a non-finite HDR value")
endif ()
if (DEFINED COUNT_REGEX)
  string(REGEX MATCHALL "${COUNT_REGEX}" hits "${all}")
  list(LENGTH hits n)
  message("'${COUNT_REGEX}' occurs ${n} time(s)")
  if (n GREATER COUNT_MAX)
    message(FATAL_ERROR "'${COUNT_REGEX}' occurs ${n} times (at most ${COUNT_MAX}): a flood")
  endif ()
endif ()
