# Coverage-guided fuzz targets, ASan + UBSan (ELBENCH_SANITIZE) and libFuzzer.
foreach(target scenario_fuzz merge_fuzz urdf_fuzz npy_fuzz)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE elbench::core nlohmann_json::nlohmann_json elbench_warnings)
endforeach()
