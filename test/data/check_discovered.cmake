# Every Catch2 test case of BIN is a CTest test that runs it. catch_discover_tests
# splits a name holding ';' in two, each matching nothing: Catch2 then ran no
# test, exited 0 and CTest said Passed (six cases, 200 assertions, until
# issue 33). Now -w NoTests fails such an entry; this test fails first,
# naming the case, and counts that every case has its entry.
execute_process(COMMAND ${BIN} --list-test-names-only OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
if(NOT rc GREATER 0)  # Catch2 v2 exits with the number of cases listed
  message(FATAL_ERROR "${BIN} --list-test-names-only exited ${rc}: no test cases")
endif()
string(REGEX MATCHALL "[^\n]*;[^\n]*" with_semicolon "${listed}")
if(with_semicolon)
  message(FATAL_ERROR "test case names with ';', which CTest splits into entries that run nothing:\n${with_semicolon}")
endif()
string(REGEX REPLACE "\n+$" "" listed "${listed}")
string(REPLACE "\n" ";" cases "${listed}")
list(LENGTH cases case_count)

execute_process(COMMAND ${CTEST} --show-only=json-v1 WORKING_DIRECTORY ${TESTS_DIR} OUTPUT_VARIABLE json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest --show-only exited ${rc}")
endif()
string(JSON test_count LENGTH "${json}" tests)
set(entries 0)
math(EXPR last "${test_count} - 1")
foreach(i RANGE ${last})
  string(JSON command ERROR_VARIABLE no_command GET "${json}" tests ${i} command 0)
  if(NOT no_command AND command STREQUAL BIN)
    math(EXPR entries "${entries} + 1")
  endif()
endforeach()
if(NOT entries EQUAL case_count)
  message(FATAL_ERROR "${BIN} has ${case_count} test cases but CTest runs it for ${entries}")
endif()
message(STATUS "${case_count} test cases, ${entries} CTest entries")
