# Ctrl-C (SIGINT) writes the current state into the series and exits with status 130.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND timeout --preserve-status -s INT 3 ${SPHASE} run rayleigh_taylor --quiet
                        --set time.end=1000 --set output.interval=500 --output ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 130)
  message(FATAL_ERROR "expected exit status 130 after SIGINT, got ${rc}\n${out}\n${err}")
endif()
file(READ ${WORK}/fluid.pvd pvd)
string(REGEX MATCHALL "<DataSet" entries "${pvd}")
list(LENGTH entries n)
if(n LESS 2)
  message(FATAL_ERROR "the interrupted state was not added to fluid.pvd (${n} entries)")
endif()
file(STRINGS ${WORK}/diagnostics.csv rows)
list(LENGTH rows nrows)
if(nrows LESS 3)
  message(FATAL_ERROR "diagnostics.csv lacks the interrupted state's row")
endif()
# ... and a checkpoint that a run can continue from.
execute_process(COMMAND ${SPHASE} run --restart ${WORK}/checkpoint.h5 --quiet --set time.max_steps=1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "restarted from" pos)
if(NOT rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "cannot restart from the checkpoint written on SIGINT (${rc}):\n${out}\n${err}")
endif()
# SIGTERM (what a batch scheduler sends before killing a job) does the same, with status 143.
file(REMOVE_RECURSE ${WORK}/term)
execute_process(COMMAND timeout --preserve-status -s TERM 3 ${SPHASE} run rayleigh_taylor --quiet
                        --set time.end=1000 --set output.interval=500 --output ${WORK}/term
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 143 OR NOT EXISTS ${WORK}/term/checkpoint.h5)
  message(FATAL_ERROR "expected exit status 143 and a checkpoint after SIGTERM, got ${rc}\n${out}\n${err}")
endif()
message(STATUS "interrupt wrote the state and a checkpoint and exited 130 (SIGINT) / 143 (SIGTERM)")
