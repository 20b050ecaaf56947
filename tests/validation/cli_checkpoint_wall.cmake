# output.checkpoint_wall_interval writes checkpoints by wall-clock time during a run (so the one
# before the last, checkpoint_prev.h5, is from mid-run), and a run continued from such a
# checkpoint, taken at a time that is no output time, ends in the same state, byte for byte.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SPHASE} run rayleigh_taylor --quiet --set particles.resolution=30 --set time.end=0.6
                        --set output.interval=0.3 --set output.checkpoint_wall_interval=0.02 --output ${WORK}/full
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/full/checkpoint_prev.h5)
  message(FATAL_ERROR "no mid-run checkpoint from output.checkpoint_wall_interval (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${SPHASE} run --restart ${WORK}/full/checkpoint_prev.h5 --quiet --output ${WORK}/cont
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "at t = ([^ ]+) " m "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "restart from the mid-run checkpoint failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB last_full ${WORK}/full/fluid_*.vtp)
list(SORT last_full)
list(GET last_full -1 last)
get_filename_component(name ${last} NAME)
if(NOT EXISTS ${WORK}/cont/${name})
  message(FATAL_ERROR "the continued run did not write ${name}:\n${out}")
endif()
file(SHA256 ${last} a)
file(SHA256 ${WORK}/cont/${name} b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the run continued from the wall-clock checkpoint (${CMAKE_MATCH_1}) ends in another state than the uninterrupted run (${name})")
endif()
message(STATUS "continued from a wall-clock checkpoint at t = ${CMAKE_MATCH_1}: ${name} identical")
