# elbench::cli — the command line as a library, so a program of your own can
# register its controllers and run them through it (examples/custom_controller);
# the elbench executable is that library and a one-line main.
add_library(elbench_cli break_command.cpp cli_main.cpp cli_support.cpp plugins.cpp run_command.cpp sweep_command.cpp
                        tune_command.cpp report_command.cpp suite_command.cpp
                        inspect_command.cpp inspect_chain.cpp inspect_mjcf.cpp inertia_flags.cpp check_command.cpp
                        gains_command.cpp)
add_library(elbench::cli ALIAS elbench_cli)
set_target_properties(elbench_cli PROPERTIES EXPORT_NAME cli OUTPUT_NAME elbench_cli)
target_include_directories(elbench_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(elbench_cli PUBLIC elbench::core ${CMAKE_DL_LIBS}
                                  PRIVATE Boost::program_options $<BUILD_INTERFACE:elbench_warnings>)
# --plugin: a plugin's registration and its parts call into the program that
# loads it (the registries, ParameterReader, the plants), so every program
# on the command line exports its symbols: elbench and yours alike.
target_link_options(elbench_cli INTERFACE -rdynamic)

add_executable(elbench main.cpp)
target_link_libraries(elbench PRIVATE elbench::cli $<BUILD_INTERFACE:elbench_warnings>)
