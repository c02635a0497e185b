# A run whose outputs cannot be written (a file-size limit of 1 KiB, as a
# full disk) exits 1 with a message and leaves the earlier --json file and
# --csv folder exactly as they were, with no temporary files beside them.
set(json ${WORK}/summary.json)
set(traces ${WORK}/traces)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${traces})
file(WRITE ${json} "{\"earlier\": true}\n")
file(WRITE ${traces}/summary.json "{\"earlier\": true}\n")
file(WRITE ${traces}/pd_gravity.csv "t,q1\n0,0\n")
file(WRITE ${traces}/.elbench-traces "")  # as an earlier run leaves it
execute_process(COMMAND bash -c "ulimit -f 1 && exec \"$0\" \"$@\"" ${ELBENCH} run ${SCENARIO} --controllers pd_gravity
                        --set simulation.duration=2 --set metrics.window=[0,2] --quiet --json ${json} --csv ${traces}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "cannot write|writing .* failed")
  message(FATAL_ERROR "expected exit 1 and a write error, got ${rc}: ${err}")
endif()
file(READ ${json} kept)
file(READ ${traces}/pd_gravity.csv kept_trace)
if(NOT kept STREQUAL "{\"earlier\": true}\n" OR NOT kept_trace STREQUAL "t,q1\n0,0\n")
  message(FATAL_ERROR "an earlier output changed: '${kept}' '${kept_trace}'")
endif()
file(GLOB left RELATIVE ${WORK} ${WORK}/.* ${WORK}/*)
list(SORT left)
if(NOT left STREQUAL "summary.json;traces")
  message(FATAL_ERROR "left beside the outputs: ${left}")
endif()
file(GLOB in_traces RELATIVE ${traces} ${traces}/*)
list(SORT in_traces)
if(NOT in_traces STREQUAL ".elbench-traces;pd_gravity.csv;summary.json")
  message(FATAL_ERROR "the earlier trace folder now holds: ${in_traces}")
endif()

# Written whole: a later run replaces the folder, so no stale trace stays;
# the staging folder and the temporary JSON a killed run left (no such
# process) are removed, those of a live process (pid 1) are not.
file(WRITE ${traces}/stale.csv "t\n")
cmake_host_system_information(RESULT host QUERY HOSTNAME)
file(MAKE_DIRECTORY ${WORK}/traces.staging-${host}-999999999 ${WORK}/traces.staging-${host}-1)
file(WRITE ${WORK}/.summary.json.tmp-${host}-999999999-aB3xYz "{\"half")
file(WRITE ${WORK}/.summary.json.tmp-${host}-1-aB3xYz "{\"half")
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --controllers asmc --set simulation.duration=2
                        --set metrics.window=[0,2] --quiet --json ${json} --csv ${traces} RESULT_VARIABLE rc)
file(GLOB in_traces RELATIVE ${traces} ${traces}/*)
list(SORT in_traces)
if(NOT rc EQUAL 0 OR NOT in_traces STREQUAL ".elbench-traces;asmc.csv;summary.json")
  message(FATAL_ERROR "exit ${rc}; the new trace folder holds: ${in_traces}")
endif()
if(EXISTS ${WORK}/traces.staging-${host}-999999999 OR NOT EXISTS ${WORK}/traces.staging-${host}-1)
  message(FATAL_ERROR "a dead run's staging folder should go, a live one's stay")
endif()
if(EXISTS ${WORK}/.summary.json.tmp-${host}-999999999-aB3xYz OR NOT EXISTS ${WORK}/.summary.json.tmp-${host}-1-aB3xYz)
  message(FATAL_ERROR "a dead run's temporary JSON should go, a live one's stay")
endif()
file(REMOVE_RECURSE ${WORK}/traces.staging-${host}-1 ${WORK}/.summary.json.tmp-${host}-1-aB3xYz)
file(READ ${json} fresh)
if(NOT fresh MATCHES "\"scenario\": \"pick_place\"")
  message(FATAL_ERROR "the JSON was not replaced")
endif()

# A folder with anything but traces in it (notes beside a summary.json) is
# never replaced: exit 1 before the run, the folder as it was; nor is one
# of the user's own CSV files, which an earlier run did not write (they
# were deleted with the folder before the marker).
file(MAKE_DIRECTORY ${WORK}/notes)
file(WRITE ${WORK}/notes/notes.txt "mine\n")
file(WRITE ${WORK}/notes/summary.json "{}\n")
file(WRITE ${WORK}/notes/.elbench-traces "")
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --controllers pd_gravity --quiet --csv ${WORK}/notes
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "the folder holds notes.txt, not only traces" OR NOT EXISTS ${WORK}/notes/notes.txt)
  message(FATAL_ERROR "a foreign folder as --csv: exit ${rc}, ${err}")
endif()
file(MAKE_DIRECTORY ${WORK}/mine)
file(WRITE ${WORK}/mine/measured.csv "t,q1\n0,0.1\n")
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --controllers pd_gravity --quiet --csv ${WORK}/mine
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "was not written by elbench run \\(no .elbench-traces\\)" OR NOT EXISTS ${WORK}/mine/measured.csv)
  message(FATAL_ERROR "a folder of the user's own CSV files as --csv: exit ${rc}, ${err}")
endif()

# The README's command: the JSON summary inside the trace folder it names.
file(REMOVE_RECURSE ${WORK}/readme)
execute_process(COMMAND ${ELBENCH} run ${SCENARIO} --controllers pd_gravity --set simulation.duration=1
                        --set metrics.window=[0,1] --quiet --json ${WORK}/readme/out/summary.json --csv ${WORK}/readme/out/
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/readme/out/summary.json OR NOT EXISTS ${WORK}/readme/out/pd_gravity.csv)
  message(FATAL_ERROR "--json out/summary.json --csv out/: exit ${rc}, ${err}")
endif()
