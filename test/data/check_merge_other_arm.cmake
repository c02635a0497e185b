# Shards of one sweep run on two different arms (the same URDF path, the
# file edited between the shards) are two sweeps: merge refuses them, exit 2,
# without the usage text (the shards' fault, not the command line's).
set(out ${WORK}/merge_other_arm)
file(REMOVE_RECURSE ${out})
file(MAKE_DIRECTORY ${out})
configure_file(${ARM} ${out}/arm.urdf COPYONLY)
set(plant "--set=plant={model: urdf, file: ${out}/arm.urdf, tip: tool}")
foreach(k 0 1)
  if(k EQUAL 1)  # another arm at the same path: link 1 half as heavy again
    file(READ ${out}/arm.urdf text)
    string(REPLACE "<mass value=\"1.0\"/>" "<mass value=\"1.5\"/>" text "${text}")
    file(WRITE ${out}/arm.urdf "${text}")
  endif()
  execute_process(COMMAND ${ELBENCH} sweep ${SCENARIO} ${plant} --shard ${k}/2 --out ${out}/s --no-progress
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shard ${k} exited ${rc}")
  endif()
endforeach()
execute_process(COMMAND ${ELBENCH} merge ${out}/s RESULT_VARIABLE rc ERROR_VARIABLE e OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT e MATCHES "from another sweep \\(scenario, overrides, plant file" OR e MATCHES "usage:")
  message(FATAL_ERROR "the merge of two arms: exit ${rc}, ${e}")
endif()
