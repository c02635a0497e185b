# A scenario's name cannot steer a command's default folder out of the
# working folder: "sweep-" + "/../../escaped" is a/escaped seen from a/b.
set(dir ${WORK}/default_folder/a/b)
file(REMOVE_RECURSE ${WORK}/default_folder)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${ELBENCH} sweep ${SCENARIO} --set "name=/../../escaped" --set sweep.runs=1 --quiet
                WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench sweep exited ${rc}: ${err}")
endif()
# Every summary.json under default_folder/: only the one in the working folder.
file(GLOB_RECURSE written ${WORK}/default_folder/*summary.json)
if(NOT written STREQUAL "${dir}/sweep-_.._.._escaped/summary.json")
  message(FATAL_ERROR "the default folder left the working folder: ${written}")
endif()
