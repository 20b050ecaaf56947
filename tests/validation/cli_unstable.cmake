# A run that goes unstable stops with step, time, particle and quantity, and writes its last state.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SPHASE} run rayleigh_taylor --quiet --set eos.sound_speed=2 --set time.cfl=1.0
                        --set time.end=2 --output ${WORK}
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
message(STATUS "instability reported: ${err}")
