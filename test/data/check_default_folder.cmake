# A scenario's name cannot steer a command's default folder out of the
# working folder: "sweep-" + "/../../escaped" would be two levels up.
set(dir ${WORK}/default_folder/a/b)
file(REMOVE_RECURSE ${WORK}/default_folder)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${ELBENCH} sweep ${SCENARIO} --set "name=/../../escaped" --set sweep.runs=1 --quiet
                WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "elbench sweep exited ${rc}: ${err}")
endif()
if(EXISTS ${WORK}/default_folder/escaped OR NOT EXISTS ${dir}/sweep-_.._.._escaped/summary.json)
  message(FATAL_ERROR "the default folder left the working folder")
endif()
