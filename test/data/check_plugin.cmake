# --plugin: a good plugin's controller runs beside a built-in one in run and
# sweep, with a built-in law's gain checks at FILE:LINE:COL; a plugin built
# for another version, a library without the entry point and a missing file
# are refused with exit 2 and a message naming the plugin.
file(REMOVE_RECURSE ${WORK})
set(add "--set=controllers.+={type: plugin_pd, Kp: [100, 100], Kd: [20, 20]}")
set(short --set=simulation.duration=2 --set=metrics.window=[0,2])
function(expect code pattern)
  execute_process(COMMAND ${ELBENCH} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "expected exit ${code} and '${pattern}', got ${rc}:\n${out}\n${err}\n(${ARGN})")
  endif()
endfunction()
expect(0 "\nplugin_pd +kept +completed" run ${SCENARIO} --plugin ${GOOD} ${add} ${short} --controllers pd_gravity,plugin_pd)
expect(0 "plugin_pd" run ${SCENARIO} --plugin ${GOOD} --help)
expect(0 "" sweep ${SWEEP} --plugin ${GOOD} "--set=controllers.3={type: plugin_pd}" --set=sweep.runs=2
       --out ${WORK}/sweep --quiet)
file(READ ${WORK}/sweep/runs.csv rows)
if(NOT rows MATCHES ",plugin_pd,completed,")
  message(FATAL_ERROR "the sweep has no plugin_pd row:\n${rows}")
endif()
# A plugin law that throws is named in the message (issue 33: it named no controller).
expect(1 "elbench: controller 'plugin_throws': an index past its table"
       run ${SCENARIO} --plugin ${GOOD} "--set=controllers.+={type: plugin_throws}" ${short} --controllers plugin_throws)
expect(2 "controllers.plugin_pd.Kd.1: must be > 0"
       run ${SCENARIO} --plugin ${GOOD} "--set=controllers.+={type: plugin_pd, Kd: [20, -1]}")
expect(2 "--plugin ${WRONG}: built for elbench 0.0.9 \\(git .*\\), this is elbench .*rebuild it"
       run ${SCENARIO} --plugin ${WRONG})
expect(2 "--plugin ${NO_ENTRY}: not an elbench plugin: it has no entry point 'elbench_plugin'"
       run ${SCENARIO} --plugin ${NO_ENTRY})
expect(2 "--plugin ${WORK}/nosuch.so: cannot load it" run ${SCENARIO} --plugin ${WORK}/nosuch.so)
# Loaded twice, its type name is taken: refused, not a crash.
expect(2 "its registration failed: 'plugin_pd' is registered already" run ${SCENARIO} --plugin ${GOOD} --plugin ${GOOD})
# A truncated library is mapped by dlopen and SIGBUS when touched; a FIFO
# blocks it for ever: both are refused before dlopen sees them.
file(SIZE ${GOOD} good_size)
math(EXPR half "${good_size} / 2")
execute_process(COMMAND head -c ${half} ${GOOD} OUTPUT_FILE ${WORK}/truncated.so)
expect(2 "--plugin ${WORK}/truncated.so: cannot load it: truncated" run ${SCENARIO} --plugin ${WORK}/truncated.so)
execute_process(COMMAND mkfifo ${WORK}/fifo.so)
expect(2 "--plugin ${WORK}/fifo.so: cannot load it: not a regular file" run ${SCENARIO} --plugin ${WORK}/fifo.so)
