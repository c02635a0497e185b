# elbench::core — plants, controllers, simulator, metrics, scenarios, output.

# Provenance: the commit the binary was built from (re-read after each commit).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE ELBENCH_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE ELBENCH_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ELBENCH_GIT)
  set(ELBENCH_GIT "unknown")
elseif(ELBENCH_GIT_DIRTY)
  string(APPEND ELBENCH_GIT "-dirty")
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
endif()
configure_file(elbench/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/elbench/version.hpp @ONLY)

add_library(elbench_core
  elbench/base/sincos_pair.cpp
  elbench/base/read_file.cpp
  elbench/qp/dense_qp.cpp
  elbench/model/parameters.cpp
  elbench/model/plant.cpp
  elbench/model/plant_types.cpp
  elbench/model/two_link_arm.cpp
  elbench/model/three_link_arm.cpp
  elbench/model/chain_dynamics.cpp
  elbench/model/kdl_chain.cpp
  elbench/model/xml_shape.cpp
  elbench/model/xml_file.cpp
  elbench/model/urdf_branches.cpp
  elbench/model/link_inertia.cpp
  elbench/model/urdf_chain.cpp
  elbench/model/urdf_plant.cpp
  elbench/model/mjcf_assets.cpp
  elbench/model/description_bytes.cpp
  elbench/model/mjcf_chain.cpp
  elbench/model/mjcf_plant.cpp
  elbench/model/chain_plant.cpp
  elbench/control/controller_types.cpp
  elbench/sim/constraint_monitor.cpp
  elbench/sim/auto_scheme.cpp
  elbench/sim/cvode_bdf.cpp
  elbench/sim/dopri5.cpp
  elbench/sim/rk4.cpp
  elbench/sim/scheme_types.cpp
  elbench/sim/simulate.cpp
  elbench/metrics/metric_schema.cpp
  elbench/metrics/burst_counter.cpp
  elbench/metrics/tracking_metrics.cpp
  elbench/metrics/tip_metrics.cpp
  elbench/metrics/csv_trace.cpp
  elbench/metrics/npy_reader.cpp
  elbench/metrics/npy_trace.cpp
  elbench/scenario/yaml_node.cpp
  elbench/scenario/overrides.cpp
  elbench/scenario/joint_limits.cpp
  elbench/scenario/read_realism.cpp
  elbench/scenario/read_task_constraint.cpp
  elbench/scenario/loop_stiffness.cpp
  elbench/scenario/stiffness_check.cpp
  elbench/scenario/yaml_tree_check.cpp
  elbench/scenario/load_scenario.cpp
  elbench/sweep/sweep_plan.cpp
  elbench/scenario/marked_tree.cpp
  elbench/scenario/plant_cache.cpp
  elbench/scenario/scenario_template.cpp
  elbench/tune/tune_plan.cpp
  elbench/tune/search.cpp
  elbench/tune/tune_study.cpp
  elbench/tune/tune_output.cpp
  elbench/tune/budget_curve.cpp
  elbench/tune/transfer_output.cpp
  elbench/suite/suite_plan.cpp
  elbench/suite/ranking.cpp
  elbench/suite/run_suite.cpp
  elbench/report/html.cpp
  elbench/report/svg_chart.cpp
  elbench/report/report_inputs.cpp
  elbench/report/report_sections.cpp
  elbench/report/motion_view.cpp
  elbench/report/report.cpp
  elbench/stats/intervals.cpp
  elbench/stats/paired.cpp
  elbench/stats/sample_quantile.cpp
  elbench/stats/upper_quantile.cpp
  elbench/stats/cvar.cpp
  elbench/stats/tuned_ranking.cpp
  elbench/stats/wilcoxon.cpp
  elbench/study/run_study.cpp
  elbench/study/ensemble.cpp
  elbench/study/ensemble_summary.cpp
  elbench/study/breaking_point.cpp
  elbench/study/improvement.cpp
  elbench/study/cross_check.cpp
  elbench/sweep/run_sweep.cpp
  elbench/experiment/result_table.cpp
  elbench/sweep/sweep_memory.cpp
  elbench/sweep/sweep_summary.cpp
  elbench/io/ensemble_table.cpp
  elbench/io/text_rows.cpp
  elbench/experiment/inputs.cpp
  elbench/experiment/objective.cpp
  elbench/experiment/stop_rule.cpp
  elbench/experiment/run_cell.cpp
  elbench/experiment/build.cpp
  elbench/io/table.cpp
  elbench/io/atomic_output.cpp
  elbench/io/progress.cpp
  elbench/io/json_summary.cpp
)
add_library(elbench::core ALIAS elbench_core)
# Position-independent, so the Python module (a shared object) can link it;
# without semantic interposition, so that costs the executable nothing.
set_target_properties(elbench_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_compile_options(elbench_core PRIVATE -fno-semantic-interposition)
target_include_directories(elbench_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(elbench_core PUBLIC cxx_std_17)
target_link_libraries(elbench_core
  PUBLIC Eigen3::Eigen Boost::headers Threads::Threads ${KDL_LIBRARY}
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto $<BUILD_INTERFACE:elbench_warnings>
          SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared ${SLEEF_LIBRARY} ${KDL_PARSER_LIBRARY} ${URDFDOM_MODEL_LIBRARY}
          ${CONSOLE_BRIDGE_LIBRARY} NLopt::nlopt ${MUJOCO_LIBRARY} tinyxml2::tinyxml2)
target_include_directories(elbench_core PRIVATE ${SLEEF_INCLUDE_DIR} ${URDFDOM_INCLUDE_DIR} ${MUJOCO_INCLUDE_DIR})
target_include_directories(elbench_core PUBLIC ${KDL_INCLUDE_DIR})  # urdf_plant.hpp names KDL::Chain

# elbench::plugin_api — what a plugin compiles against: the headers and
# Eigen, no library (its calls resolve to the elbench that loads it).
add_library(elbench_plugin_api INTERFACE)
add_library(elbench::plugin_api ALIAS elbench_plugin_api)
set_target_properties(elbench_plugin_api PROPERTIES EXPORT_NAME plugin_api)
target_include_directories(elbench_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(elbench_plugin_api INTERFACE Eigen3::Eigen)
target_compile_features(elbench_plugin_api INTERFACE cxx_std_17)
