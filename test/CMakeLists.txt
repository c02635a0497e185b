find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(elbench_tests
  test_main.cpp
  model_test.cpp
  plant_properties_test.cpp
  second_formulation_test.cpp
  controller_test.cpp
  controller_contract_test.cpp
  baselines_test.cpp
  urdf_plant_test.cpp
  urdf_branches_test.cpp
  urdf_bounds_test.cpp
  table_test.cpp
  tuned_ranking_test.cpp
  mujoco_cross_check_test.cpp
  model/mjcf_plant_test.cpp
  base/wrapped_text_test.cpp
  sim_test.cpp
  scheme_test.cpp
  math_test.cpp
  cross_check_test.cpp
  scenario_test.cpp
  sweep_test.cpp
  sweep_memory_test.cpp
  npy_reader_test.cpp
  scenario_template_test.cpp
  tune_test.cpp
  budget_curve_test.cpp
  suite_test.cpp
  registry_test.cpp
  realism_test.cpp
  verdict_test.cpp
  stats_test.cpp
  ensemble_test.cpp
  breaking_point_test.cpp
  burst_test.cpp
  chain_dynamics_test.cpp
  model/link_inertia_test.cpp
  model/tip_kinematics_test.cpp
  stiffness_check_test.cpp
  sim/task_constraint_test.cpp
  qp/dense_qp_test.cpp
  control/cbf_qp_test.cpp
  control/slotine_li_test.cpp
  control/task_cbf_test.cpp
  control/mpc_test.cpp
  experiment/objective_test.cpp
  experiment/result_table_test.cpp
  experiment/run_cells_test.cpp
  sim/stop_rule_test.cpp
  experiment/stop_rule_test.cpp
  sim/auto_scheme_test.cpp
)
target_link_libraries(elbench_tests PRIVATE elbench::core Catch2::Catch2 ${MUJOCO_LIBRARY} elbench_warnings)
target_include_directories(elbench_tests PRIVATE ${MUJOCO_INCLUDE_DIR})
target_compile_definitions(elbench_tests PRIVATE ELBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# -w NoTests: an entry that matches no test case fails, where Catch2 would run nothing and pass.
# Every Catch2 case is quick (the slowest takes 0.1 s in Release); one that is not belongs in a CLI test.
catch_discover_tests(elbench_tests EXTRA_ARGS -w NoTests PROPERTIES LABELS quick)

# Its own binary: it replaces the global operator new and wraps malloc to count allocations.
add_executable(elbench_allocation_tests test_main.cpp allocation_test.cpp)
target_link_options(elbench_allocation_tests PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
target_link_libraries(elbench_allocation_tests PRIVATE elbench::core Catch2::Catch2 elbench_warnings)
target_compile_definitions(elbench_allocation_tests PRIVATE ELBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Slow: 7 s in Release (its runs are 31 s and 50 s long, twice per law and scheme), 150 s under ASan,
# where its allocation counts say nothing the quick set's runs do not.
catch_discover_tests(elbench_allocation_tests EXTRA_ARGS -w NoTests PROPERTIES LABELS slow)
# Its own binary: measurements by repetition (the race's quality over 100 repeats of thousands of
# short runs, 9 s; the ranking's coverage over 2000 simulated studies, 30 s) in Release; under ASan
# they would say nothing the quick set's tests of the same code do not.
add_executable(elbench_slow_tests test_main.cpp race_quality_test.cpp ranking_coverage_test.cpp)
target_link_libraries(elbench_slow_tests PRIVATE elbench::core Catch2::Catch2 elbench_warnings)
target_compile_definitions(elbench_slow_tests PRIVATE ELBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(elbench_slow_tests EXTRA_ARGS -w NoTests PROPERTIES LABELS slow)
foreach(binary elbench_tests elbench_allocation_tests elbench_slow_tests)
  add_test(NAME tests.every_case_of_${binary}_runs
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:${binary}> -DCTEST=${CMAKE_CTEST_COMMAND}
                   -DTESTS_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/data/check_discovered.cmake)
endforeach()

# The QP solver judged against cvxopt (qpbenchmark's measures) on 1000+ problems.
add_executable(qp_solve_tool qp/qp_solve_tool.cpp)
target_link_libraries(qp_solve_tool PRIVATE elbench::core elbench_warnings)
add_test(NAME qp.against_cvxopt COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/qp/qp_cvxopt_test.py
                                        $<TARGET_FILE:qp_solve_tool>)

# The CLI as a user runs it.
add_test(NAME cli.help COMMAND elbench --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: elbench run SCENARIO.yaml")
add_test(NAME cli.version COMMAND elbench --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^elbench [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ")

# Bad input, as a new user makes it: exit 2 and FILE:LINE:COL: key.path: rule.
# Each file's first line reads "# expect: REGEX" for the message.
function(expect_exit name code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXIT_CODE=${code} "-DEXPECT=${regex}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/data/expect_exit.cmake)
endfunction()
file(GLOB bad_scenarios CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/data/bad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/*.yaml)
foreach(bad IN LISTS bad_scenarios)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/${bad} first LIMIT_COUNT 1)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/${bad})
  string(REGEX REPLACE "^# expect: " "" regex "${first}")
  get_filename_component(stem ${bad} NAME_WE)
  expect_exit(bad.${stem} 2 "^${regex}" $<TARGET_FILE:elbench> run ${bad})
  set_tests_properties(bad.${stem} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
endforeach()
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(configs ${PROJECT_SOURCE_DIR}/configs)
expect_exit(bad.binary_file 2 "binary.bin:1:1: not a text file" $<TARGET_FILE:elbench> run ${data}/binary.bin)
expect_exit(bad.missing_file 2 "no_such.yaml: cannot open the scenario file" $<TARGET_FILE:elbench> run ${data}/no_such.yaml)
expect_exit(bad.directory 2 "bad: is a directory" $<TARGET_FILE:elbench> run ${data}/bad)
# A device or FIFO would be read for ever; a huge file would take ~90x its size in memory.
expect_exit(bad.scenario_device 2 "/dev/zero: is not a regular file" $<TARGET_FILE:elbench> run /dev/zero)
add_test(NAME bad.scenario_too_large COMMAND sh -c "head -c 1100000 /dev/zero | tr '\\0' '#' > big.yaml && $<TARGET_FILE:elbench> run big.yaml; test $? -eq 2"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bad.scenario_too_large PROPERTIES PASS_REGULAR_EXPRESSION "big.yaml: is larger than 1 MiB")
expect_exit(bad.set_negative_eta 2 "^--set controllers.proposed.eta=-1: controllers.proposed.eta: must be > 0, got -1"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set controllers.proposed.eta=-1)
expect_exit(bad.set_unknown_path 2 "^--set payloads.7.mass=3: payloads.7.mass: no element '7'"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set payloads.7.mass=3)
expect_exit(bad.set_without_value 2 "^--set plant.mass: expected key.path=value"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set plant.mass)
expect_exit(bad.unknown_selected_controller 2 "--controllers: unknown controller 'pid'; this scenario has: proposed, ablf"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --controllers proposed,pid)
expect_exit(cli.no_arguments_exit_2 2 "no command given" $<TARGET_FILE:elbench>)
expect_exit(cli.unknown_option_exit_2 2 "unrecognised option '--frobnicate'" $<TARGET_FILE:elbench> --frobnicate)
expect_exit(cli.unknown_command_exit_2 2 "unknown command 'walk'" $<TARGET_FILE:elbench> walk)
expect_exit(bad.run_without_scenario 2 "run needs a SCENARIO.yaml" $<TARGET_FILE:elbench> run)
expect_exit(bad.unwritable_json 1 "cannot write /nonexistent-dir/x.json"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --controllers pd_gravity
            --set simulation.duration=1 --set metrics.window=[0,1] --json /nonexistent-dir/x.json --quiet)

# The table's numbers, guarded: each shipped scenario against its golden summary.
add_executable(golden_compare golden_compare.cpp)
target_link_libraries(golden_compare PRIVATE nlohmann_json::nlohmann_json elbench_warnings)
target_compile_features(golden_compare PRIVATE cxx_std_17)
foreach(scenario pick_place pick_place_as_printed pick_place_sampled_1khz pick_place_realistic three_link_pick_place
                 puma560_pick_place fr3_pick_place fr3_task_space ur5e_pick_place)
  add_test(NAME golden.${scenario}
           COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DCOMPARE=$<TARGET_FILE:golden_compare>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/${scenario}.yaml
                   -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/${scenario}.json
                   -DFRESH=${CMAKE_CURRENT_BINARY_DIR}/${scenario}.fresh.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
endforeach()
# The law in no shipped list of the paper's study: its golden is that study's,
# the law added by --set (scripts/update-golden).
add_test(NAME golden.pick_place_cbf_issf
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DCOMPARE=$<TARGET_FILE:golden_compare>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/pick_place.yaml
                 "-DEXTRA=--set;controllers.+={type: cbf_issf};--controllers;cbf_issf"
                 -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/pick_place_cbf_issf.json
                 -DFRESH=${CMAKE_CURRENT_BINARY_DIR}/pick_place_cbf_issf.fresh.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
# The table does not hang on the integrator: every controller by cvode_bdf,
# and every one by dopri5, against the golden of the shipped choice (all but
# the figures that do depend on it, see golden_compare.cpp).
foreach(integrator cvode_bdf dopri5)
  add_test(NAME golden.pick_place_all_${integrator}
           COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DCOMPARE=$<TARGET_FILE:golden_compare>
                   -DCOMPARE_FLAGS=--across-solvers
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/pick_place.yaml
                   "-DEXTRA=--set;simulation.integrator=${integrator};--set;controllers.proposed.integrator=${integrator}"
                   -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/pick_place.json
                   -DFRESH=${CMAKE_CURRENT_BINARY_DIR}/pick_place_all_${integrator}.fresh.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
endforeach()
# The table does not hang on the plant's formulation either: the paper's arm
# from models/two_link.urdf (elbench's recursive kernel) against the golden
# of the closed form, to the golden's own tolerances. A second formulation
# differs from the first at round-off, and the proposed law's torque peak
# and total variation are chaotic under round-off (golden_compare.cpp; with
# the URDF plant: peak τ1 1022 N·m against 2602), so they are not compared,
# as across solvers. slotine_li is excepted: it adapts the plant's own
# parameters (7 of the closed form, 12 per joint from a URDF), so the two
# formulations give two laws (measured: worst RMS e 1.68° against 0.29°).
add_test(NAME golden.pick_place_on_urdf_plant
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DCOMPARE=$<TARGET_FILE:golden_compare>
                 "-DCOMPARE_FLAGS=--across-solvers;--except;slotine_li"
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/pick_place.yaml
                 "-DEXTRA=--set;plant={model: urdf, file: ../models/two_link.urdf, tip: tool}"
                 -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/pick_place.json
                 -DFRESH=${CMAKE_CURRENT_BINARY_DIR}/pick_place_on_urdf_plant.fresh.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)

# The CLI's outputs as a user reads them.
add_test(NAME cli.csv_traces
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/csv_out -P ${data}/check_csv.cmake)
# Traces past 100 MB are said before the run (a dry run: nothing is written), with the options that shrink them.
add_test(NAME cli.trace_size_said_before_the_run
         COMMAND ${CMAKE_COMMAND} -E env ELBENCH_DRY_RUN=1 $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/trace_size_out)
set_tests_properties(cli.trace_size_said_before_the_run PROPERTIES PASS_REGULAR_EXPRESSION
  "the traces will take about 2[0-9][0-9] MB \\(150001 rows for each of 12 laws at 1000 Hz\\);.*--trace-rate 100 writes about 2[0-9] MB")
expect_exit(bad.trace_rate 2 "--trace-rate: 'fast' is neither a number of Hz > 0 nor 'log'"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --csv ${CMAKE_CURRENT_BINARY_DIR}/trace_rate_out --trace-rate fast)
expect_exit(bad.trace_rate_without_traces 2 "--trace-rate: sets the rate of --csv or --npy traces; give one of them"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --trace-rate 100)
add_test(NAME cli.run_prints_table COMMAND elbench run ${configs}/pick_place.yaml --controllers pd_gravity,computed_torque
                                           --set simulation.duration=25 --set metrics.window=[20,25])
set_tests_properties(cli.run_prints_table PROPERTIES PASS_REGULAR_EXPRESSION
  "true constraint +run's end.*pd_gravity +kept +completed.*computed_torque +kept +completed.*RMS error \\(deg\\).*pd_gravity +[0-9.]+ +[0-9.]+.*% improvement +[0-9.—]+")
# Every line of the paper's study fits 120 columns (issue 36): the verdicts
# first, then the metrics in sections as wide as the terminal.
add_test(NAME cli.run_table_fits_120_columns
         COMMAND sh -c "$<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set simulation.duration=25 --set metrics.window=[20,25] --quiet --cross-check | /usr/bin/python3 ${data}/widest_line.py 120")
add_test(NAME cli.cross_check COMMAND elbench run ${configs}/pick_place.yaml --controllers pd_gravity,computed_torque
                                          --set simulation.duration=25 --set metrics.window=[20,25] --cross-check)
set_tests_properties(cli.cross_check PROPERTIES PASS_REGULAR_EXPRESSION
  "cross-check: .*pd_gravity +dopri5 → cvode_bdf +kept/completed → kept/completed .*no figure depends on the solver")
# A law kept inside its bound by saturating actuators says so in its row:
# proposed in the realistic scenario is at its torque limit 92 % of 20-30 s.
add_test(NAME cli.saturation_in_the_row COMMAND elbench run ${configs}/pick_place_realistic.yaml --controllers proposed,ablf
                                                --set simulation.duration=30 --set metrics.window=[20,30])
set_tests_properties(cli.saturation_in_the_row PROPERTIES PASS_REGULAR_EXPRESSION
  "proposed +kept \\(τ at limit [0-9]+ %\\) +completed.*ablf +kept +completed")
# A figure that moves between integrators is marked in the table itself:
# proposed's torque peak is the size of one burst (measured: 570 N·m by
# cvode_bdf, 38 % off by dopri5, over 20-60 s), its p99 moves < 0.01 %.
add_test(NAME cli.cross_check_marks_the_table COMMAND elbench run ${configs}/pick_place.yaml --controllers proposed,pd_gravity
                                                      --set simulation.duration=60 --set metrics.window=[20,60] --cross-check)
set_tests_properties(cli.cross_check_marks_the_table PROPERTIES PASS_REGULAR_EXPRESSION
  "τ RMS.*proposed +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+\\* +[0-9.]+\\* +[0-9.]+\\* +[0-9.]+\\*.*τ p99.*proposed +[0-9.]+ +[0-9.]+ +[0-9]+ +[0-9]+ +[0-9.]+\\* +[0-9.]+\\*.*\\* moves by more than its tolerance between integrators")
expect_exit(bad.cross_check_rk4_lag 2 "^elbench: --cross-check=rk4: actuation.time_constant is shorter than rk4's step"
            $<TARGET_FILE:elbench> run ${configs}/pick_place_realistic.yaml --set simulation.integrator=dopri5
            --set actuation.time_constant=5e-5 --cross-check=rk4)
expect_exit(bad.cross_check_unknown_integrator 2 "--cross-check: unknown integrator 'euler'; valid: dopri5, rk4, cvode_bdf"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --cross-check=euler)
add_test(NAME cli.run_prints_three_joint_table COMMAND elbench run ${configs}/three_link_pick_place.yaml
                                                        --controllers pd_gravity,computed_torque
                                                        --set simulation.duration=22 --set metrics.window=[20,22])
set_tests_properties(cli.run_prints_three_joint_table PROPERTIES PASS_REGULAR_EXPRESSION
  "three_link.*pd_gravity +kept +completed.*RMS error \\(deg\\).*θ1 +θ2 +θ3 +θ̇1 +θ̇2 +θ̇3 .*pd_gravity +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+.*τ1 +τ2 +τ3")
set_tests_properties(cli.run_prints_three_joint_table PROPERTIES FAIL_REGULAR_EXPRESSION "% improvement")  # no paper figures
# Progress on stderr: forced live, the count reaches the total; silenced, none.
add_test(NAME cli.run_shows_progress COMMAND elbench run ${configs}/pick_place.yaml --controllers pd_gravity,computed_torque
                                              --set simulation.duration=25 --set metrics.window=[20,25] --quiet)
set_tests_properties(cli.run_shows_progress PROPERTIES ENVIRONMENT ELBENCH_PROGRESS=live
  PASS_REGULAR_EXPRESSION "2/2 runs, [0-9.e+]+ runs/s, [0-9]+ s elapsed, ETA 0 s")
add_test(NAME cli.suite_shows_progress COMMAND sh -c "rm -rf suite_progress && $<TARGET_FILE:elbench> suite ${data}/suite_small.yaml --out suite_progress --quiet"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.suite_shows_progress PROPERTIES ENVIRONMENT ELBENCH_PROGRESS=live
  PASS_REGULAR_EXPRESSION "[0-9]+/[0-9]+ cells, [0-9.e+]+ cells/s")
# The study commands' tables within 120 columns, one number format per column (issue 36).
add_test(NAME cli.study_tables_fit_120_columns
         COMMAND sh -c "rm -rf width_sweep width_suite && $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --out width_sweep --no-progress > width.txt 2>&1 && $<TARGET_FILE:elbench> suite ${data}/suite_small.yaml --out width_suite --no-progress >> width.txt 2>&1 && /usr/bin/python3 ${data}/widest_line.py 120 < width.txt")
add_test(NAME cli.no_progress COMMAND elbench sweep ${data}/sweep_small.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/no_progress
                                       --quiet --no-progress)
set_tests_properties(cli.no_progress PROPERTIES ENVIRONMENT ELBENCH_PROGRESS=live FAIL_REGULAR_EXPRESSION "runs/s")
add_test(NAME cli.sweep_shows_progress COMMAND elbench sweep ${data}/sweep_small.yaml
                                                --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_progress --quiet)
set_tests_properties(cli.sweep_shows_progress PROPERTIES ENVIRONMENT ELBENCH_PROGRESS=live
  PASS_REGULAR_EXPRESSION "runs, [0-9.e+]+ runs/s")
# A read-only --out folder is refused before the work, not after it (issue 25).
add_test(NAME cli.read_only_out COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/read_only_out_test.sh $<TARGET_FILE:elbench> ${data})
# A sweep over the memory bound is refused before it runs (issue 25): 12 000 rows of ~2.4 kB over 10 MB.
# The same under a dry run, which must check what the run would refuse. Neither makes the folder.
# Each its own folder and log: under ctest -j the two ran at once on one name.
foreach(dry 0 1)
  add_test(NAME sweep.memory_bound_dry${dry}
           COMMAND sh -c "rm -rf memory_bound${dry}; ELBENCH_SWEEP_MEMORY_GB=0.01 ELBENCH_DRY_RUN=${dry} $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --set sweep.runs=2000 --quiet --out memory_bound${dry} 2>err${dry}; rc=$?; cat err${dry}; test $rc = 1 && grep -q 'would hold 12000 rows in memory.*the bound is 0.01 GB' err${dry} && test ! -e memory_bound${dry}"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# elbench inspect: the tree, the possible tips, the chain with its folded
# gripper, M and G at a pose; a file it refuses exits 2 naming the rule.
add_test(NAME cli.inspect COMMAND elbench inspect ${data}/urdf/gripper_arm.urdf --tip tool --q-deg 10 20 30
                                  --lock left_finger_joint=0.03)
set_tests_properties(cli.inspect PROPERTIES PASS_REGULAR_EXPRESSION
  "9 links, 8 joints \\(1 continuous, 2 fixed, 2 prismatic, 3 revolute\\), 5.2 kg\n  base\n    yaw \\(revolute\\) → link1, 2 kg\n.*possible tips from 'base' \\(moving joints\\): camera \\(3\\), hand \\(3\\).*link1 \\(1\\).*tool \\(3\\)\nchain: 3 moving joints.*pitch +-114.6 +114.6 +60 +0.1\n.*held camera_pan at 0.2 rad.*left_finger_joint at 0.03 m \\(given\\).*at q = \\[10, 20, 30\\] \\(deg, or m\\):\nM\\(q\\) \\(kg·m²\\):\n.*G\\(q\\) \\(N·m\\):")
# A negative value after a multi-value option is its value, not an unknown option "-20" (issue 36).
add_test(NAME cli.inspect_negative_pose COMMAND elbench inspect ${data}/urdf/gripper_arm.urdf --tip tool --q-deg 10 -20 -.5
                                                --lock left_finger_joint=0.03)
set_tests_properties(cli.inspect_negative_pose PROPERTIES PASS_REGULAR_EXPRESSION "at q = \\[ *10, +-20, +-0.5\\] \\(deg, or m\\)")
# A pose outside the file's limits is shown, with a note naming the joints; the default is inside (issue 33).
add_test(NAME cli.inspect_pose_outside_limits
         COMMAND elbench inspect ${PROJECT_SOURCE_DIR}/models/fr3.urdf --tip tool --q-deg 0 0 0 0 0 0 0)
set_tests_properties(cli.inspect_pose_outside_limits PROPERTIES PASS_REGULAR_EXPRESSION
  "note: this pose is outside the file's joint limits: joint4 \\(0 outside \\[-174.299, -8.6975\\]\\), joint6")
add_test(NAME cli.inspect_default_pose_inside_limits COMMAND elbench inspect ${PROJECT_SOURCE_DIR}/models/fr3.urdf --tip tool)
set_tests_properties(cli.inspect_default_pose_inside_limits PROPERTIES
  PASS_REGULAR_EXPRESSION "at q = \\[ *0, +0, +0, +-91.5, +0, +145, +0\\]" FAIL_REGULAR_EXPRESSION "outside the file's joint limits")
# Files built to have a near-zero mass and a placeholder inertia: shown, each with its remedy (issue 36).
add_test(NAME cli.inspect_near_zero_mass COMMAND elbench inspect ${data}/urdf/near_zero_mass.urdf --tip tool)
set_tests_properties(cli.inspect_near_zero_mass PROPERTIES PASS_REGULAR_EXPRESSION
  "warning: link 'tool': mass 1e-09 kg is below 1e-06 kg; taken as a massless frame \\(its inertia dropped\\) \\(bound_mass")
add_test(NAME cli.inspect_placeholder_inertia COMMAND elbench inspect ${data}/urdf/placeholder_inertia.urdf --tip tool)
set_tests_properties(cli.inspect_placeholder_inertia PROPERTIES PASS_REGULAR_EXPRESSION
  "warning: link 'link2': a placeholder inertia\\? .*\\(link_inertia: .*correct the file's <inertia>\\)")
# The way past it that a scenario has (plant.allow_inconsistent_inertia), on the command line too (issue 36).
add_test(NAME cli.inspect_allows_inconsistent_inertia
         COMMAND elbench inspect ${data}/urdf/bad_inertia.urdf --tip tool --allow-inconsistent-inertia)
set_tests_properties(cli.inspect_allows_inconsistent_inertia PROPERTIES PASS_REGULAR_EXPRESSION
  "chain: 3 moving joints.*M\\(q\\) \\(kg·m²\\)")
expect_exit(bad.inspect_refused_file 2 "bad_inertia.urdf: file: link 'link2': its principal moments"
            $<TARGET_FILE:elbench> inspect ${data}/urdf/bad_inertia.urdf)
expect_exit(bad.inspect_missing_file 2 "^elbench: no.urdf: file: no URDF or MJCF file 'no.urdf'" $<TARGET_FILE:elbench> inspect no.urdf)
expect_exit(bad.inspect_pose_size 2 "^elbench: --q-deg: needs 3 values, one per joint, got 2"
            $<TARGET_FILE:elbench> inspect ${data}/urdf/gripper_arm.urdf --tip tool --q-deg 1 2)
# elbench check lists every implausible link with what a run does with it and its remedy, and exits 0;
# on a scenario, the stiffness along the reference (issue 36).
add_test(NAME cli.check_triangle COMMAND elbench check ${data}/urdf/bad_inertia.urdf)
set_tests_properties(cli.check_triangle PROPERTIES PASS_REGULAR_EXPRESSION
  "refused  link 'link2': its principal moments 0.01, 0.01, 0.04 kg·m² break the triangle.*remedy: balance_inertia: true.*1 finding\\(s\\), 1 refused")
add_test(NAME cli.check_balanced COMMAND elbench check ${data}/urdf/bad_inertia.urdf --tip tool --balance-inertia)
set_tests_properties(cli.check_balanced PROPERTIES PASS_REGULAR_EXPRESSION
  "mended   link 'link2': .*balanced: its principal moments set to their mean, 0.02 kg·m².*1 finding\\(s\\), 0 refused")
add_test(NAME cli.check_near_zero_mass COMMAND elbench check ${data}/urdf/near_zero_mass.urdf)
set_tests_properties(cli.check_near_zero_mass PROPERTIES PASS_REGULAR_EXPRESSION
  "note     link 'tool': mass 1e-09 kg is below 1e-06 kg; taken as a massless frame.*remedy: bound_mass: X keeps it")
add_test(NAME cli.check_bound_mass COMMAND elbench check ${data}/urdf/near_zero_mass.urdf --bound-mass 0.001)
set_tests_properties(cli.check_bound_mass PROPERTIES PASS_REGULAR_EXPRESSION
  "mended   link 'tool': mass 1e-09 kg is below bound_mass 0.001 kg; raised to it")
add_test(NAME cli.check_placeholder COMMAND elbench check ${data}/urdf/placeholder_inertia.urdf --tip tool)
set_tests_properties(cli.check_placeholder PROPERTIES PASS_REGULAR_EXPRESSION
  "note     link 'link2': a placeholder inertia\\? 1 kg·m² on 0.1 kg.*remedy: link_inertia: {link2: ")
add_test(NAME cli.check_link_inertia
         COMMAND elbench check ${data}/urdf/placeholder_inertia.urdf --link-inertia link2=1e-5,0.0083,0.0083,0,0,0)
set_tests_properties(cli.check_link_inertia PROPERTIES PASS_REGULAR_EXPRESSION
  "mended   link 'link2': the file's inertia .*replaced by link_inertia's\n1 finding\\(s\\), 0 refused")
add_test(NAME cli.check_stiff_arm
         COMMAND elbench check ${configs}/fr3_pick_place.yaml --set "plant.armature=[0, 0, 0, 0, 0, 0, 0]")
set_tests_properties(cli.check_stiff_arm PROPERTIES PASS_REGULAR_EXPRESSION
  "joint7 +0.000111 .* 0.000889  stiff.*law +rate \\(1/s\\).*a stiff arm: its warning is said on stderr")
foreach(shipped fr3_pick_place puma560_pick_place)  # the shipped arms give no stiffness or placeholder warning
  add_test(NAME cli.check_shipped_${shipped} COMMAND elbench check ${configs}/${shipped}.yaml)
  set_tests_properties(cli.check_shipped_${shipped} PROPERTIES PASS_REGULAR_EXPRESSION "no joint is stiff"
                       FAIL_REGULAR_EXPRESSION "a stiff arm|placeholder|  stiff")
endforeach()
# run says before it starts which laws' loops make it slow (a dry run: the note comes first), and says
# nothing of the shipped FR3 scenario (issue 36).
add_test(NAME cli.run_says_slow_loops
         COMMAND elbench run ${configs}/fr3_pick_place.yaml --set "plant.armature=[0, 0, 0, 0, 0, 0, 0]")
set_tests_properties(cli.run_says_slow_loops PROPERTIES ENVIRONMENT ELBENCH_DRY_RUN=1 PASS_REGULAR_EXPRESSION
  "note: fr3_pick_place: slow runs ahead.*ppc \\(loop rate [0-9.e+]+ 1/s: [0-9.e+]+ steps, at least [0-9]+ s here\\).*elbench check says why")
add_test(NAME cli.run_shipped_fr3_not_slow COMMAND elbench run ${configs}/fr3_pick_place.yaml)
set_tests_properties(cli.run_shipped_fr3_not_slow PROPERTIES ENVIRONMENT ELBENCH_DRY_RUN=1
                     PASS_REGULAR_EXPRESSION "checked" FAIL_REGULAR_EXPRESSION "slow runs ahead|stiff")
add_test(NAME cli.check_mjcf COMMAND elbench check ${PROJECT_SOURCE_DIR}/models/ur5e/ur5e.xml)
set_tests_properties(cli.check_mjcf PROPERTIES PASS_REGULAR_EXPRESSION "7 bodies, compiled by MuJoCo 2.2")
add_test(NAME cli.check_fits_120_columns
         COMMAND sh -c "($<TARGET_FILE:elbench> check ${data}/urdf/bad_inertia.urdf && $<TARGET_FILE:elbench> check ${data}/urdf/placeholder_inertia.urdf && $<TARGET_FILE:elbench> check ${configs}/fr3_pick_place.yaml --set plant.armature=0) 2>&1 | /usr/bin/python3 ${data}/widest_line.py 120")
expect_exit(bad.check_link_inertia_entry 2 "--link-inertia: 'link2=1,2' is not LINK=ixx,iyy,izz,ixy,ixz,iyz"
            $<TARGET_FILE:elbench> check ${data}/urdf/placeholder_inertia.urdf --link-inertia link2=1,2)
expect_exit(bad.check_set_on_a_file 2 "--set changes a scenario: a URDF or MJCF file takes none"
            $<TARGET_FILE:elbench> check ${data}/urdf/placeholder_inertia.urdf --set plant.armature=0)
expect_exit(bad.check_link_inertia_name 2 "link_inertia.nope: no link 'nope' moves on this chain"
            $<TARGET_FILE:elbench> check ${data}/urdf/placeholder_inertia.urdf --link-inertia nope=1,1,1,0,0,0)
add_test(NAME cli.gains COMMAND elbench gains pd_gravity ppc)
set_tests_properties(cli.gains PROPERTIES PASS_REGULAR_EXPRESSION
  "pd_gravity: .*\n  Kp +100 per joint +tune searches \\[10, 10000\\], log\n.*model_payload +none.*ppc: .*rho_v0 +20 per joint\n")
expect_exit(bad.gains_unknown_type 2 "^elbench: unknown controller type 'pid'" $<TARGET_FILE:elbench> gains pid)
add_test(NAME cli.run_help COMMAND elbench run --help)
set_tests_properties(cli.run_help PROPERTIES PASS_REGULAR_EXPRESSION "--controllers.*controller types: proposed, ablf, asmc")

# A shipped robot is its table's: models/puma560.urdf is what scripts/urdf-from-dh
# makes of models/puma560.yaml, and the scenario's armature is the table's Jm·G²
# (an armature line the pattern no longer finds fails: grep -F "" would match anything).
add_test(NAME models.puma560_urdf_is_generated_from_its_table
         COMMAND sh -c "/usr/bin/python3 scripts/urdf-from-dh models/puma560.yaml | cmp - models/puma560.urdf && a=\"$(sed -n 's/^ *armature: \\(.*\\)  # kg.*/\\1/p' models/puma560.urdf)\" && test -n \"$a\" && grep -F \"$a\" configs/puma560_pick_place.yaml"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# golden_compare itself: what it must refuse, and what it must let through.
# The library's floors import downward only (docs/architecture.md).
add_test(NAME layers.include_downward_only COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME golden.compare_refuses_what_it_guards
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden_compare_test.py $<TARGET_FILE:golden_compare>
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden/pick_place.json)

# scripts/count-bursts counts exactly the bursts of a synthetic trace, and
# per joint what elbench's bursts metric counts on pick_place (docs/verdicts.md).
add_test(NAME count_bursts COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/count_bursts_test.py
                                   ${PROJECT_SOURCE_DIR}/scripts/count-bursts $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR})
# elbench tune --budget 16,32: a tune per budget, and a curve recomputed from their summaries.
add_test(NAME tune.budget_curve COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/budget_curve_cli_test.py
                                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# elbench tune on the PUMA: tuned_sets.txt given to a sweep of the test seed scores the test draws as the tune did.
add_test(NAME tune.puma_tuned_sets_rescored COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tune_puma_test.py
                                   $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR})
add_test(NAME suite.cells_cached_and_rerun_by_edit
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DDATA=${data} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${data}/check_suite.cmake)
expect_exit(bad_suite.same_scenario_twice 2 "suite_same_scenario.yaml:3:33: scenarios.1: './../tune_small.yaml' is the scenario of entry 0 \\('../tune_small.yaml'\\) again"
            $<TARGET_FILE:elbench> suite ${data}/bad_suite/suite_same_scenario.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad_suite_out)
expect_exit(bad_suite.unknown_law 2 "suite_bad_law.yaml:2:13: scenarios.0: has no controller 'nope'"
            $<TARGET_FILE:elbench> suite ${data}/bad_suite/suite_bad_law.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad_suite_out)
# elbench report from a run, two sweeps and a tune: every table and figure, no outside address, the
# provenance's checksums; with --browser, rendered by headless chromium (skipped without it: scripts/test-browser).
add_test(NAME report.static COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
                                    $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_static)
# Folders someone sent (issue 33): escaped fields, the script policy, names and links, bounds, -o over inputs.
add_test(NAME report.untrusted_inputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_untrusted_test.py
                                              $<TARGET_FILE:elbench> ${CMAKE_CURRENT_BINARY_DIR}/report_untrusted)
# Outputs over inputs, journals and cells checked before they are trusted, --set and ELBENCH_DRY_RUN (issue 33).
add_test(NAME cli.untrusted_inputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/untrusted_inputs_test.py
                                           $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/untrusted_inputs)
add_test(NAME report.browser COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
                                     $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_browser --browser)
set_tests_properties(report.browser PROPERTIES SKIP_RETURN_CODE 77 LABELS browser)
expect_exit(bad_report.missing_input 2 "elbench report: /nonexistent/run: no such file or folder"
            $<TARGET_FILE:elbench> report /nonexistent/run -o ${CMAKE_CURRENT_BINARY_DIR}/bad_report.html)
expect_exit(bad_report.folder_without_summary 2 "no summary.json: expected a run's trace folder"
            $<TARGET_FILE:elbench> report ${data}/bad_tune -o ${CMAKE_CURRENT_BINARY_DIR}/bad_report.html)
expect_exit(bad_report.not_json 2 "bad_cvar.yaml: not JSON .* parse error at line 1, column 1"
            $<TARGET_FILE:elbench> report ${data}/bad_tune/bad_cvar.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/bad_report.html)
# A summary with keys missing reads them as absent; one with a value of the wrong kind is refused, never a crash.
expect_exit(bad_report.partial_run 0 "" $<TARGET_FILE:elbench> report ${data}/bad_report/partial_run.json
            -o ${CMAKE_CURRENT_BINARY_DIR}/bad_report.html)
expect_exit(bad_report.wrong_kind 2 "wrong_kind_run.json: not a run summary as elbench writes it .*type_error"
            $<TARGET_FILE:elbench> report ${data}/bad_report/wrong_kind_run.json -o ${CMAKE_CURRENT_BINARY_DIR}/bad_report.html)
expect_exit(bad_report.no_output 2 "report needs -o FILE.html" $<TARGET_FILE:elbench> report ${data})
# scripts/plot on a short run: every figure, its size and pixels; bad CSVs exit 2.
add_test(NAME plot.figures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.py
                                   $<TARGET_FILE:elbench> ${PROJECT_SOURCE_DIR})

# Every command the README and docs/ show (issue 25): elbench commands and the
# regenerating scripts under ELBENCH_DRY_RUN=1, the other scripts named by CI.
add_test(NAME docs.commands COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands_test.py
                                    ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Its scripts and pip's setup.py each run `cmake --build` on this tree: one at a time.
set_tests_properties(docs.commands PROPERTIES RESOURCE_LOCK build_tree)
# docs/own-arm.md as a user follows it: its commands run for real on the Panda (issue 36).
add_test(NAME docs.own_arm COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/own_arm_test.py
                                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Every shipped sweep runs (shortened: 0.5 s, one run per grid point).
foreach(sweep sweep_payload sweep_control_rate sweep_noise sweep_delay sweep_torque_limit)
  add_test(NAME sweep.shipped_${sweep}
           COMMAND $<TARGET_FILE:elbench> sweep ${configs}/${sweep}.yaml --set simulation.duration=0.5
                   --set metrics.window=[0,0.5] --set sweep.runs=1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/shipped_${sweep})
endforeach()
# The library as others build on it: a clean install into a temporary prefix,
# examples/custom_controller against it, its controller run (issue 14). Not
# under the sanitizers: the example is built without them.
if(NOT ELBENCH_SANITIZE)
  add_test(NAME install.custom_controller_out_of_tree
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_check -P ${data}/check_install.cmake)
endif()
# The Python module: scenarios from files and dicts, traces as numpy arrays,
# a Python controller against the C++ law it equals, sweeps (issue 14).
if(ELBENCH_BUILD_PYTHON)
  add_test(NAME python.module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH= ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # The plant's model from Python (issue 25): M, C, G, dynamics against independent facts.
  add_test(NAME python.plant
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH= ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_plant_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # One fingerprint for the CLI and Python; a URDF edit changes it (issue 33).
  add_test(NAME python.identity
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH= ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/identity_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Ctrl-C stops run and sweep from Python within about a second.
  add_test(NAME python.interrupt
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH= ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_interrupt_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Every Python block of the README and docs/api.md, run as written from the repository root.
  add_test(NAME python.readme_blocks
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python ${PYTHON_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/readme_blocks_test.py README.md docs/api.md
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # pip install from the checkout into a new virtual environment, no network (issue 25).
  add_test(NAME python.pip_install
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH= ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pip_install PROPERTIES RESOURCE_LOCK build_tree)
endif()
# Plugins (issue 14): a PD law as a plugin, the same built for another
# elbench version, and a shared library without the entry point.
add_library(test_plugin MODULE plugin/pd_plugin.cpp)
add_library(test_plugin_wrong_version MODULE plugin/pd_plugin.cpp)
target_compile_definitions(test_plugin_wrong_version PRIVATE "ELBENCH_PLUGIN_BUILT_FOR=\"0.0.9\"")
add_library(test_plugin_no_entry MODULE plugin/no_entry.cpp)
foreach(plugin test_plugin test_plugin_wrong_version test_plugin_no_entry)
  target_link_libraries(${plugin} PRIVATE elbench::plugin_api elbench_warnings)
endforeach()
add_test(NAME cli.plugins
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DSWEEP=${data}/sweep_small.yaml -DGOOD=$<TARGET_FILE:test_plugin>
                 -DWRONG=$<TARGET_FILE:test_plugin_wrong_version> -DNO_ENTRY=$<TARGET_FILE:test_plugin_no_entry>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plugin_check -P ${data}/check_plugin.cmake)
# A thread the system cannot start (here each would need a 2 GB stack inside
# a 3 GB address space) leaves its work to the others: the sweep completes,
# where std::thread's exception once ended in std::terminate. Not under
# AddressSanitizer, which needs terabytes of address space.
if(NOT ELBENCH_SANITIZE)
  add_test(NAME sweep.threads_that_cannot_start
           COMMAND sh -c "ulimit -s 2000000 && ulimit -v 3000000 && $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --threads 4 --out threads_that_cannot_start --quiet --no-progress"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
add_test(NAME sweep.merge_refuses_another_arm
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${data}/sweep_small.yaml
                 -DARM=${PROJECT_SOURCE_DIR}/models/two_link.urdf -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${data}/check_merge_other_arm.cmake)
# Sweeps: thread, shard and GNU-parallel independence; bad sweep blocks exit 2.
add_test(NAME sweep.identical_across_threads_and_shards
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${data}/sweep_small.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DPARALLEL=${PROJECT_SOURCE_DIR}/scripts/sweep-parallel
                 -P ${data}/check_sweep.cmake)
file(GLOB bad_sweeps CONFIGURE_DEPENDS RELATIVE ${data}/bad_sweep ${data}/bad_sweep/*.yaml)
foreach(bad IN LISTS bad_sweeps)
  file(STRINGS ${data}/bad_sweep/${bad} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" regex "${first}")
  get_filename_component(stem ${bad} NAME_WE)
  expect_exit(bad_sweep.${stem} 2 "^${regex}" $<TARGET_FILE:elbench> sweep ${bad} --out ${CMAKE_CURRENT_BINARY_DIR}/bad_sweep_out)
  set_tests_properties(bad_sweep.${stem} PROPERTIES WORKING_DIRECTORY ${data}/bad_sweep)
endforeach()
add_test(NAME tune.identical_across_threads_and_resumed
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${data}/tune_small.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DPLUGIN=$<TARGET_FILE:test_plugin> -P ${data}/check_tune.cmake)
file(GLOB bad_tunes CONFIGURE_DEPENDS RELATIVE ${data}/bad_tune ${data}/bad_tune/*.yaml)
foreach(bad IN LISTS bad_tunes)
  file(STRINGS ${data}/bad_tune/${bad} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" regex "${first}")
  get_filename_component(stem ${bad} NAME_WE)
  expect_exit(bad_tune.${stem} 2 "^${regex}" $<TARGET_FILE:elbench> tune ${bad} --budget 4 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_tune_out)
  set_tests_properties(bad_tune.${stem} PROPERTIES WORKING_DIRECTORY ${data}/bad_tune)
endforeach()
expect_exit(bad_tune.no_budget 2 "tune needs --budget N" $<TARGET_FILE:elbench> tune ${data}/tune_small.yaml)
# A global stage named, and a budget too small for its population and as many trials: refused before any work.
expect_exit(bad_tune.budget_under_population 2
            "--budget 8: asmc gets 2 candidate.* for its 3 gains needs a population of 5 and as many trials, 10 of 18 candidates: at least 72"
            $<TARGET_FILE:elbench> tune ${data}/tune_small.yaml --budget 8 --set tune.global=crs2 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_tune_out)
expect_exit(bad_tune.unknown_law 2 "--controllers: unknown controller 'nope'"
            $<TARGET_FILE:elbench> tune ${data}/tune_small.yaml --budget 8 --controllers nope)
add_test(NAME cli.tune_lists_the_gains COMMAND elbench tune --list)
set_tests_properties(cli.tune_lists_the_gains PROPERTIES PASS_REGULAR_EXPRESSION
  "asmc\n    lambda +default 1.2 +range \\[0.1, 200\\], log, per joint")
expect_exit(bad_sweep.shard_count_overflow 2 "--shard: expected K/N with 0 <= K < N <= 1000000"
            $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --shard 5/9223372036854775807)
expect_exit(bad_sweep.shard_out_of_range 2 "--shard: expected K/N with 0 <= K < N <= 1000000, got .3/3."
            $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --shard 3/3)
expect_exit(bad_sweep.shard_with_space 2 "--shard: expected K/N with 0 <= K < N <= 1000000, got . 0/2."
            $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --shard " 0/2")
add_test(NAME sweep.default_folder_stays_in_the_working_folder
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${data}/sweep_small.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${data}/check_default_folder.cmake)
expect_exit(bad_sweep.against_not_run 2 "--against: 'asmc' is not one of the controllers run"
            $<TARGET_FILE:elbench> sweep ${data}/sweep_small.yaml --controllers ablf,pd_gravity --against asmc)
# yaml-cpp 0.7's LoadAll loops forever on this (found by fuzz/scenario_fuzz).
expect_exit(bad.comma_only 2 "comma_only.yaml:1:1: empty scenario" $<TARGET_FILE:elbench> run ${data}/comma_only.yaml)
set_tests_properties(bad.comma_only PROPERTIES TIMEOUT 20)
expect_exit(bad.cr_line_ends 2 "cr_line_ends.yaml:1:8: a line ends in a lone CR"
            $<TARGET_FILE:elbench> run ${data}/cr_line_ends.yaml)
expect_exit(bad.set_trailing_text 2 "^--set plant.mass=\\[2,2\\] junk: plant.mass: text after the value: 'junk'"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml "--set=plant.mass=[2,2] junk")
# A --set value's tree meets the file's rules: no key twice, bounded aliases and depth.
expect_exit(bad.set_duplicate_key 2 "^--set plant={radius: 0.05, radius: -1}: plant.radius: duplicate key"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml "--set=plant={radius: 0.05, radius: -1}")
expect_exit(bad.set_alias_bomb 2 "^--set plant.mass=.*: plant.mass.*more than 100000 values"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml
            "--set=plant.mass=[&a [1,1,1,1,1,1,1,1,1,1], &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a], &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b], &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c], &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d], [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]]")
expect_exit(bad.set_second_equals 2 "plant.mass: text after the value: '=2'"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set plant.mass=[1,1]=2)
expect_exit(bad.set_huge_index 2 "payloads.99999999999999999999.mass: no element '99999999999999999999'"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set payloads.99999999999999999999.mass=1)
expect_exit(bad.set_entry_located 2 "^--set controllers.proposed=\\{Phi: \\[1.2,1.2\\], type: nosuch\\}: controllers.nosuch.type: unknown controller type"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml "--set=controllers.proposed={Phi: [1.2,1.2], type: nosuch}")
expect_exit(bad.set_type_located 2 "^--set controllers.proposed.type=nosuch: controllers.nosuch.type: unknown controller type"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set controllers.proposed.type=nosuch)
expect_exit(bad.set_twice_blames_the_last 2 "^--set controllers.proposed.eta=-1: controllers.proposed.eta: must be > 0"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set controllers.proposed.eta=1
            --set controllers.proposed.eta=-1)
# A line break in a --set is refused (it would add a line to tuned_sets.txt), in a one-line message.
expect_exit(bad.set_newline_one_line 2 "^--set controllers.proposed.eta=-1\\\\n : controllers.proposed.eta: a line break: a --set is one line .*\\)\n$"
            bash -c "exec \"$0\" run \"$1\" --set \"$(printf 'controllers.proposed.eta=-1\\n ')\"" $<TARGET_FILE:elbench> ${configs}/pick_place.yaml)
add_test(NAME cli.byte_order_mark_and_explicit_start COMMAND elbench run ${data}/bom_document.yaml --quiet)
expect_exit(bad.rk4_step_over_budget 2 "simulation.dt: rk4 at this step needs 4e\\+06 evaluations per simulated second"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --set simulation.integrator=rk4 --set simulation.dt=1e-6)
expect_exit(bad.negative_threads 2 "--threads: must be 0 \\(one per core\\) to 1024, got -1"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --threads -1)
expect_exit(bad.sweep_negative_threads 2 "--threads: must be 0 \\(one per core\\) to 1024, got -1"
            $<TARGET_FILE:elbench> sweep ${configs}/sweep_payload.yaml --threads -1)
expect_exit(bad.empty_controller_option 2 "--controllers: name at least one controller"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --controllers ,)
expect_exit(bad.empty_json_path 2 "--json: needs a path, got an empty one"
            bash -c "exec \"$0\" run \"$1\" --json ''" $<TARGET_FILE:elbench> ${configs}/pick_place.yaml)
add_test(NAME cli.merge_refuses_damaged_shards
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${data}/sweep_small.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${data}/check_merge_corruptions.cmake)
add_test(NAME cli.outputs_kept_when_writing_fails
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/outputs_kept -P ${data}/check_outputs_kept.cmake)
expect_exit(bad.json_into_missing_folder 1 "cannot write /nonexistent-dir/x.json: no folder /nonexistent-dir"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --controllers pd_gravity --json /nonexistent-dir/x.json)
add_test(NAME cli.infeasible_in_table_json_and_sweep
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DSWEEP=${data}/sweep_infeasible.yaml -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${data}/check_infeasible.cmake)
add_test(NAME cli.json_summary_shape
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/shape.json -P ${data}/check_json.cmake)

# elbench break: a breaking point bracketed, and what it refuses before any run.
add_test(NAME cli.break_brackets COMMAND elbench break ${configs}/pick_place.yaml --axis bounds.rho_ss_deg --from 30 --to 0.5
                                         --controllers pd_gravity --replicas 1 --steps 3 --perturbation-deg 0)
set_tests_properties(cli.break_brackets PROPERTIES PASS_REGULAR_EXPRESSION
  "along bounds.rho_ss_deg.*over runs of 150 s \\(a longer run may break sooner.*pd_gravity +breaks between [0-9.]+ \\(holds\\) and [0-9.]+.*kept / replicas at 30: 1/1, 0.5: 0/1")
# A midpoint the scenario refuses (half a control period of delay) ends the
# bisection with the bracket so far, saying why.
add_test(NAME cli.break_stops_on_a_refused_midpoint COMMAND elbench break ${configs}/pick_place_realistic.yaml
         --axis actuation.delay --from 0.001 --to 0.2 --controllers proposed --replicas 1 --steps 3 --share 1
         --set simulation.duration=3 --set metrics.window=[0,3])
set_tests_properties(cli.break_stops_on_a_refused_midpoint PROPERTIES PASS_REGULAR_EXPRESSION
  "proposed +breaks between 0.001 \\(holds\\) and 0.2.*bisection stopped: --set actuation.delay=0.1005: actuation.delay: must be a whole number of control periods")
expect_exit(bad.against_without_repeat 2 "--against: compares replicas; it needs --repeat 2 or more"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --against ablf)
expect_exit(bad.break_without_axis 2 "break needs --axis"
            $<TARGET_FILE:elbench> break ${configs}/pick_place.yaml --from 1 --to 2)
expect_exit(bad.break_unknown_axis 2 "--set bounds.nope=1: bounds.nope: unknown key; valid keys: rho0_deg, rho_ss_deg, omega"
            $<TARGET_FILE:elbench> break ${configs}/pick_place.yaml --axis bounds.nope --from 1 --to 2)
expect_exit(bad.break_log_through_zero 2 "--log: --from and --to must be non-zero, of one sign"
            $<TARGET_FILE:elbench> break ${configs}/pick_place.yaml --axis bounds.rho_ss_deg --from 0 --to 2 --log)

# --repeat: replicas, shares and paired differences with their intervals, in the table and the JSON.
add_test(NAME cli.repeat_ensemble
         COMMAND ${CMAKE_COMMAND} -DELBENCH=$<TARGET_FILE:elbench> -DSCENARIO=${configs}/pick_place.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ensemble.json -P ${data}/check_ensemble.cmake)
expect_exit(bad.repeat_zero 2 "--repeat: must be a whole number from 1 to 100000"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --repeat 0)
expect_exit(bad.against_unknown 2 "--against: 'nosuch' is not one of the controllers run"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --repeat 2 --controllers ablf --against nosuch)
expect_exit(bad.perturbation_too_large 2 "--perturbation-deg: must be from 0 to 1 deg"
            $<TARGET_FILE:elbench> run ${configs}/pick_place.yaml --repeat 2 --perturbation-deg 5)

# Labels by cost (docs/testing.md): `ctest -L quick` is the everyday loop (a
# minute on two cores); golden, slow, python and browser are the expensive
# sets, each run once by CI (in Release; the sanitizer pass runs quick).
# slow: over 5 s in Release on the project's two-core machine.
set(slow_tests plot.figures docs.commands docs.own_arm install.custom_controller_out_of_tree)
get_property(defined_tests DIRECTORY PROPERTY TESTS)
foreach(name IN LISTS defined_tests)
  if(name MATCHES "^golden\\.")
    set(label golden)
  elseif(name MATCHES "^python\\.")
    set(label python)
    # They import build/python, which pip's setup.py may relink: one at a time with it.
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK build_tree)
  elseif(name STREQUAL "report.browser")
    set(label browser)
  elseif(name IN_LIST slow_tests)
    set(label slow)
  else()
    set(label quick)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endforeach()
