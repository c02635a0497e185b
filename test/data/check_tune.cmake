# elbench tune as a user runs it: one thread and two give the same
# summary.json and tuned gains; a rerun into the same folder replays its
# journals and writes the same again; a journal cut to its first rows (what a
# kill leaves, each write being whole) resumes to the same result. 72: 18
# candidates, the least whose search has a global stage for asmc's 3 gains.
set(out ${WORK}/tune_check)
file(REMOVE_RECURSE ${out})
foreach(t 1 2)
  execute_process(COMMAND ${ELBENCH} tune ${SCENARIO} --budget 72 --threads ${t} --out ${out}/t${t} --quiet
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "elbench tune --threads ${t} exited ${rc}")
  endif()
endforeach()
file(READ ${out}/t1/summary.json one)
file(READ ${out}/t2/summary.json two)
string(REGEX REPLACE "\"command\": \"[^\"]*\"" "" one "${one}")
string(REGEX REPLACE "\"command\": \"[^\"]*\"" "" two "${two}")
if(NOT one STREQUAL two)
  message(FATAL_ERROR "summary.json differs between 1 and 2 threads")
endif()
file(STRINGS ${out}/t1/evaluations-asmc.csv rows)
list(SUBLIST rows 0 6 kept)
list(JOIN kept "\n" text)
file(WRITE ${out}/t1/evaluations-asmc.csv "${text}\n")
execute_process(COMMAND ${ELBENCH} tune ${SCENARIO} --budget 72 --threads 2 --out ${out}/t1 --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed tune exited ${rc}")
endif()
file(READ ${out}/t1/summary.json again)
string(REGEX REPLACE "\"command\": \"[^\"]*\"" "" again "${again}")
if(NOT again STREQUAL two)
  message(FATAL_ERROR "the resumed tune's summary.json differs from the uninterrupted one")
endif()
# The table, from the finished journal (no simulation): each column ends two
# spaces before the next, however long its cell (a gain list once ran into
# the objective: "eta 0.1->0.001891.06e+06").
execute_process(COMMAND ${ELBENCH} tune ${SCENARIO} --budget 72 --threads 2 --out ${out}/t1 --no-progress
                RESULT_VARIABLE rc OUTPUT_VARIABLE table)
# A table wider than the terminal comes in two sections, the gains, then the scores.
if(NOT rc EQUAL 0 OR NOT table MATCHES "\nasmc +lambda [^ ]+, K [^ ]+, gamma [0-9.e+-]+->[0-9.e+-]+(  +([0-9.]+|infeasible) -> |\n)"
   OR NOT table MATCHES "\nasmc +[^\n]*([0-9.]+|infeasible) -> ([0-9.]+|infeasible)  +[0-9]+/[0-9]+  ")
  message(FATAL_ERROR "the tune table's gains and objective are not two spaces apart (exit ${rc}):\n${table}")
endif()
file(WRITE ${out}/table.txt "${table}")
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/widest_line.py 120 INPUT_FILE ${out}/table.txt
                RESULT_VARIABLE wide OUTPUT_VARIABLE why ERROR_VARIABLE why)
if(NOT wide EQUAL 0)
  message(FATAL_ERROR "the tune table is wider than the terminal: ${why}")
endif()
file(READ ${out}/t1/tuned_sets.txt sets)
if(NOT sets MATCHES "controllers.asmc.K=\\[[0-9.e+-]+,[0-9.e+-]+\\]")
  message(FATAL_ERROR "tuned_sets.txt has no per-joint gain as one shell word: ${sets}")
endif()

# A journal made with a plugin loaded is another tune's than one without it.
if(PLUGIN)
  execute_process(COMMAND ${ELBENCH} tune ${SCENARIO} --budget 8 --controllers asmc --plugin ${PLUGIN}
                          --out ${out}/plugin --quiet RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "elbench tune --plugin exited ${rc}")
  endif()
  execute_process(COMMAND ${ELBENCH} tune ${SCENARIO} --budget 8 --controllers asmc --out ${out}/plugin --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "a journal of another tune")
    message(FATAL_ERROR "a rerun without the plugin replayed its journal (exit ${rc}: ${err})")
  endif()
endif()
