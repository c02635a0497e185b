# elbench run --repeat 3: the ensemble block in the table (shares with
# their intervals, the paired block against the reference) and the JSON's
# ensemble section, whose replicas anyone can recompute the figures from.
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --controllers pd_gravity,computed_torque --repeat 3
                        --against computed_torque --set simulation.duration=22 --set metrics.window=[20,22]
                        --json ${OUT} OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench run --repeat 3 exited ${rc}")
endif()
if(NOT table MATCHES "ensemble of 3 replicas.*pd_gravity +3/3 \\[0.29, 1\\] +3/3 \\[0.29, 1\\].*against computed_torque.*pd_gravity +[-+]")
  message(FATAL_ERROR "no ensemble block in:\n${table}")
endif()
file(READ ${OUT} json)
string(JSON replicas GET "${json}" ensemble replicas)
string(JSON reference GET "${json}" ensemble reference)
string(JSON each LENGTH "${json}" ensemble controllers 0 replicas)
string(JSON kept_n GET "${json}" ensemble controllers 0 kept n)
string(JSON lo GET "${json}" ensemble controllers 0 kept lo)
string(JSON pairs GET "${json}" ensemble controllers 0 against_reference rms_e_deg 0 pairs)
string(JSON median GET "${json}" ensemble controllers 0 metrics rms_e_deg 0 median)
string(JSON first GET "${json}" ensemble controllers 0 replicas 0 metrics rms_e_deg 0)
string(JSON single GET "${json}" controllers 0 metrics rms_e_deg 0)
string(JSON ref_has_pairs ERROR_VARIABLE none GET "${json}" ensemble controllers 1 against_reference)
if(NOT replicas EQUAL 3 OR NOT reference STREQUAL "computed_torque" OR NOT each EQUAL 3 OR NOT kept_n EQUAL 3
   OR NOT pairs EQUAL 3 OR NOT first EQUAL single OR NOT none)
  message(FATAL_ERROR "ensemble JSON: ${replicas} replicas against ${reference}, ${each} stored, kept of ${kept_n}, "
                      "${pairs} pairs, replica 0 ${first} vs the run's ${single}, reference's own pairs: '${none}'")
endif()
# 3 of 3 kept: Clopper-Pearson's lower bound is 0.025^(1/3) = 0.2924.
if(lo LESS 0.2923 OR lo GREATER 0.2925)
  message(FATAL_ERROR "Clopper-Pearson lower bound of 3/3: ${lo}, expected 0.2924")
endif()
