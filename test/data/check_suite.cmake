# elbench suite as a user runs it: every cell runs once; a rerun reuses every
# cell and ranks alike; one thread and two, and two shards, rank alike;
# editing one law's gain in one scenario reruns that law's cells there and
# nothing else; editing a block runs ignore reruns nothing.
set(src ${WORK}/suite_src)
set(out ${WORK}/suite_out)
file(REMOVE_RECURSE ${src} ${out} ${out}1 ${out}2)
file(MAKE_DIRECTORY ${src})
foreach(f suite_small.yaml tune_small.yaml sweep_small.yaml)
  file(COPY ${DATA}/${f} DESTINATION ${src})
endforeach()

function(suite expected threads dir)
  execute_process(COMMAND ${ELBENCH} suite ${src}/suite_small.yaml --out ${dir} --threads ${threads} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "elbench suite exited ${rc}: ${stderr}")
  endif()
  if(NOT stdout MATCHES "cells: ${expected}\n")
    message(FATAL_ERROR "expected 'cells: ${expected}', got:\n${stdout}")
  endif()
  file(READ ${dir}/summary.json json)
  string(JSON ranking GET "${json}" ranking)
  set(ranking "${ranking}" PARENT_SCOPE)
endfunction()

suite("8 run, 0 reused" 2 ${out})
set(first "${ranking}")
suite("0 run, 8 reused" 2 ${out})
if(NOT ranking STREQUAL first)
  message(FATAL_ERROR "a rerun from the cache ranks otherwise")
endif()
suite("8 run, 0 reused" 1 ${out}1)
if(NOT ranking STREQUAL first)
  message(FATAL_ERROR "one thread ranks otherwise than two")
endif()

# Two shards into one folder run four cells each; then a plain run ranks from the cache alike.
execute_process(COMMAND ${ELBENCH} suite ${src}/suite_small.yaml --out ${out}2 --shard 0/2
                RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0 OR NOT stderr MATCHES "shard 0/2: 4 cells run, 4 left to other shards")
  message(FATAL_ERROR "shard 0/2 (exit ${rc}): ${stderr}")
endif()
suite("4 run, 4 reused" 2 ${out}2 --shard 1/2)
suite("0 run, 8 reused" 2 ${out}2)
if(NOT ranking STREQUAL first)
  message(FATAL_ERROR "the shards rank otherwise than one run")
endif()

# One law's gain in one scenario: its two replicas there rerun.
file(READ ${src}/tune_small.yaml text)
string(REPLACE "  - {type: asmc}" "  - {type: asmc, K: [5, 5]}" edited "${text}")
if(edited STREQUAL text)
  message(FATAL_ERROR "the edit did not apply")
endif()
file(WRITE ${src}/tune_small.yaml "${edited}")
suite("2 run, 6 reused" 2 ${out})

# A block runs ignore (the tune block's draws): nothing reruns.
string(REPLACE "train: {runs: 4, seed: 1}" "train: {runs: 5, seed: 1}" again "${edited}")
file(WRITE ${src}/tune_small.yaml "${again}")
suite("0 run, 8 reused" 2 ${out})

# A damaged cell names its file: one the suite reads now (the folder also
# keeps the cells of the gains before the edit).
file(READ ${out}/summary.json json)
string(JSON key GET "${json}" cells 0 key)
file(WRITE ${out}/cells/${key}.json "{not json")
execute_process(COMMAND ${ELBENCH} suite ${src}/suite_small.yaml --out ${out} RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 1 OR NOT stderr MATCHES "a damaged cell \\(remove it and rerun")
  message(FATAL_ERROR "a damaged cell (exit ${rc}): ${stderr}")
endif()
