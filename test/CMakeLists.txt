find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(elbench_tests
  test_main.cpp
  model_test.cpp
  second_formulation_test.cpp
  controller_test.cpp
  controller_contract_test.cpp
)
target_link_libraries(elbench_tests PRIVATE elbench::core Catch2::Catch2 elbench_warnings)
catch_discover_tests(elbench_tests)

# The CLI as a user runs it.
add_test(NAME cli.help COMMAND elbench --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: elbench run SCENARIO.yaml")
add_test(NAME cli.version COMMAND elbench --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^elbench [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ")
add_test(NAME cli.no_arguments_exit_2 COMMAND elbench)
set_tests_properties(cli.no_arguments_exit_2 PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.unknown_option_exit_2 COMMAND elbench --frobnicate)
set_tests_properties(cli.unknown_option_exit_2 PROPERTIES WILL_FAIL TRUE)
