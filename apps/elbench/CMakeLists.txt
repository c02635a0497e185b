add_executable(elbench main.cpp cli_support.cpp run_command.cpp sweep_command.cpp)
target_link_libraries(elbench PRIVATE elbench::core Boost::program_options elbench_warnings)
