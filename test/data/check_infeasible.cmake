# A broken precondition is an outcome everywhere a result goes: the table
# (with its reason), the JSON summary, and a sweep's runs.csv and summary.
# At the paper's start w2(0) = 58.92 rad/s, so funnel with psi0 = 50 cannot start.
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --json ${WORK}/infeasible.json --controllers funnel,ppc
                        --set controllers.funnel.psi0=[100,50] --set simulation.duration=1 --set metrics.window=[0,1]
                OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench run exited ${rc}")
endif()
set(reason "joint 2: |w(0)| = 58.92 rad/s ≥ psi0 = 50 rad/s (derivative funnel)")
string(FIND "${table}" "funnel: infeasible at 0 s, ${reason}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the table does not say why funnel is infeasible:\n${table}")
endif()
file(READ ${WORK}/infeasible.json json)
string(JSON end GET "${json}" controllers 0 end reason)
string(JSON why GET "${json}" controllers 0 end detail)
string(JSON t GET "${json}" controllers 0 end t)
string(JSON status GET "${json}" controllers 0 status)  # the derived field of earlier outputs
string(JSON other GET "${json}" controllers 1 end reason)
string(JSON other_why TYPE "${json}" controllers 1 end detail)
if(NOT end STREQUAL "infeasible" OR NOT status STREQUAL "infeasible" OR NOT why STREQUAL "${reason}" OR NOT t EQUAL 0
   OR NOT other STREQUAL "completed" OR NOT other_why STREQUAL "NULL")
  message(FATAL_ERROR "JSON: funnel ${end} at ${t} (${why}); ppc ${other} (detail ${other_why})")
endif()

file(REMOVE_RECURSE ${WORK}/sweep_infeasible)
execute_process(COMMAND ${ELBENCH} sweep ${SWEEP} --out ${WORK}/sweep_infeasible OUTPUT_VARIABLE printed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench sweep exited ${rc}")
endif()
file(STRINGS ${WORK}/sweep_infeasible/runs.csv rows ENCODING UTF-8)
list(GET rows 3 row)  # run 0, grid point 1, funnel
if(NOT row MATCHES "^0,1,0,\"\\[0, 150\\]\",funnel,infeasible,0,kept,,,.*joint 2: \\|w\\(0\\)\\| = 2.618 rad/s ≥ psi0 = 2 rad/s \\(derivative funnel\\)$")
  message(FATAL_ERROR "runs.csv: ${row}")
endif()
list(GET rows 1 row)  # grid point 0: the same law runs
if(NOT row MATCHES "^0,0,0,\"\\[0, 0\\]\",funnel,completed,")
  message(FATAL_ERROR "runs.csv: ${row}")
endif()
file(READ ${WORK}/sweep_infeasible/summary.json summary)
string(JSON n GET "${summary}" groups 1 end infeasible)  # groups are controller-major: funnel, grid point 1
string(JSON c GET "${summary}" groups 1 controller)
string(JSON g GET "${summary}" groups 1 grid_point)
if(NOT c STREQUAL "funnel" OR NOT g EQUAL 1 OR NOT n EQUAL 1)
  message(FATAL_ERROR "summary.json groups[1]: ${c} at grid point ${g}, ${n} infeasible")
endif()
string(FIND "${printed}" "1 row(s) infeasible" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the sweep table does not count the infeasible row:\n${printed}")
endif()
