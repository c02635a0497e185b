# A clean install into a temporary prefix; examples/custom_controller built
# against it out of tree; its controller run beside a built-in one. On the
# paper's arm with the payload known to its model, no disturbance and the
# start on the reference, PD plus exact feed-forward tracks the reference
# exactly: its RMS error must be ~0 (within the integrator's tolerance),
# where computed_torque is ~0 too — so a wrong sign or a missing term in the
# example, or a package that links the wrong library, fails here.
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
run(${WORK}/prefix/bin/elbench --version)
foreach(f include/elbench/cli.hpp include/elbench/version.hpp include/elbench/control/controller_types.hpp
          lib/cmake/elbench/elbenchConfig.cmake lib/cmake/elbench/elbenchConfigVersion.cmake)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/custom_controller -B ${WORK}/example -DCMAKE_PREFIX_PATH=${WORK}/prefix
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/example -j2)
run(${WORK}/example/my-elbench run ${SOURCE}/configs/pick_place.yaml
    "--set=controllers.+={type: pd_feedforward, Kp: [100, 100], Kd: [20, 20], model_payload: true}"
    --set=controllers.computed_torque.model_payload=true --set=disturbance.amplitude=[0,0]
    --set=initial.q_deg=[90,-180] --set=simulation.duration=40 --set=metrics.window=[0,40]
    --controllers computed_torque,pd_feedforward --json ${WORK}/summary.json)
if(NOT out MATCHES "\npd_feedforward +kept +completed")
  message(FATAL_ERROR "no pd_feedforward row in:\n${out}")
endif()
file(READ ${WORK}/summary.json json)
string(JSON name GET "${json}" controllers 1 name)
string(JSON e1 GET "${json}" controllers 1 metrics rms_e_deg 0)
string(JSON e2 GET "${json}" controllers 1 metrics rms_e_deg 1)
# dopri5 at rtol 1e-7: exact feed-forward leaves errors of 1e-8 deg (measured);
# the PD alone, with the feed-forward dropped, leaves degrees.
if(NOT name STREQUAL "pd_feedforward" OR e1 GREATER 1e-3 OR e2 GREATER 1e-3)
  message(FATAL_ERROR "pd_feedforward should track exactly here: ${name} RMS e = ${e1}, ${e2} deg")
endif()
# The same law as a plugin of the installed elbench: the same figures.
run(${WORK}/prefix/bin/elbench run ${SOURCE}/configs/pick_place.yaml --plugin ${WORK}/example/libpd_feedforward_plugin.so
    "--set=controllers.+={type: pd_feedforward, Kp: [100, 100], Kd: [20, 20], model_payload: true}"
    --set=controllers.computed_torque.model_payload=true --set=disturbance.amplitude=[0,0]
    --set=initial.q_deg=[90,-180] --set=simulation.duration=40 --set=metrics.window=[0,40]
    --controllers computed_torque,pd_feedforward --json ${WORK}/plugin_summary.json)
file(READ ${WORK}/plugin_summary.json plugin_json)
string(JSON plugin_e1 GET "${plugin_json}" controllers 1 metrics rms_e_deg 0)
if(NOT plugin_e1 STREQUAL e1)
  message(FATAL_ERROR "the plugin's RMS e1 ${plugin_e1} differs from the program's ${e1}")
endif()
# A bad gain of the outside law gets a built-in law's FILE:LINE:COL message and exit 2.
execute_process(COMMAND ${WORK}/example/my-elbench run ${SOURCE}/configs/pick_place.yaml
                        "--set=controllers.+={type: pd_feedforward, Kp: [-1, 100]}" --controllers pd_feedforward
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "controllers.pd_feedforward.Kp.0: must be > 0")
  message(FATAL_ERROR "expected exit 2 naming Kp.0, got ${rc}: ${err}")
endif()
