# Reruns a shipped scenario (with the options in EXTRA, if any) and compares
# its JSON summary with the golden one.
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} ${EXTRA} --json ${FRESH} --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench run ${SCENARIO} exited ${rc}")
endif()
execute_process(COMMAND ${COMPARE} ${COMPARE_FLAGS} ${GOLDEN} ${FRESH} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden comparison failed (regenerate on purpose with scripts/update-golden)")
endif()
