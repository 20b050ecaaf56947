# A run that goes unstable stops with step, time, particle and quantity, and writes its last state;
# its last checkpoint is one from before the instability.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SPHASE} run rayleigh_taylor --quiet --set eos.sound_speed=2 --set time.cfl=1.0
                        --set body_force.initial_pressure=uniform --set particles.resolution=30
                        --set time.end=2 --set output.checkpoint_interval=0.02 --output ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "an unstable run reported success")
endif()
foreach(needle "unstable at step" "t = " "particle" "relative density deviation")
  string(FIND "${err}" "${needle}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "instability message lacks '${needle}':\n${err}")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/unstable_state.vtp OR NOT EXISTS ${WORK}/fluid_000000.vtp)
  message(FATAL_ERROR "the last state or the earlier output is missing")
endif()
string(REGEX MATCH "unstable at step ([0-9]+)" m "${err}")
set(bad_step ${CMAKE_MATCH_1})
execute_process(COMMAND ${SPHASE} run --restart ${WORK}/checkpoint.h5 --quiet --set time.max_steps=1
                        --output ${WORK}/restarted
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE rerr)
string(REGEX MATCH "at t = [^ ]+ \\(step ([0-9]+)\\)" m "${out}")
if(NOT rc EQUAL 0 OR "${CMAKE_MATCH_1}" STREQUAL "" OR NOT CMAKE_MATCH_1 LESS bad_step)
  message(FATAL_ERROR "the checkpoint after the instability at step ${bad_step} is not an earlier good state (${rc}):\n${out}\n${rerr}")
endif()
message(STATUS "instability reported: ${err}")
