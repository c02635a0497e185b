add_executable(elbench main.cpp)
target_link_libraries(elbench PRIVATE elbench::core Boost::program_options elbench_warnings)
