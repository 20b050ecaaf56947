# Ctrl-C or SIGTERM during the particle build stops sphase within moments (not after the build
# and a step), writing nothing; a case larger than the memory is refused before anything is
# allocated, with the number.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# 1.4e8 lattice points, few of them fluid: the build takes several seconds, the run little memory.
set(big two_fluid_box --quiet --set particles.resolution=12000 "--set=region[0].max=[0.1, 0.1]"
        "--set=region[1].radius=0.01")
foreach(sig_rc "INT;130" "TERM;143")
  list(GET sig_rc 0 sig)
  list(GET sig_rc 1 expected)
  string(TIMESTAMP t0 "%s%f")
  execute_process(COMMAND timeout --preserve-status -s ${sig} 1 ${SPHASE} run ${big} --output ${WORK}/big
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s%f")
  math(EXPR ms "(${t1} - ${t0}) / 1000")
  string(FIND "${err}" "interrupted while building the particles" pos)
  if(NOT rc EQUAL expected OR pos EQUAL -1)
    message(FATAL_ERROR "SIG${sig} during the particle build: expected status ${expected} and a note, got ${rc}:\n${out}\n${err}")
  endif()
  if(ms GREATER 2500)
    message(FATAL_ERROR "SIG${sig} sent after 1 s took effect only after ${ms} ms")
  endif()
  if(EXISTS ${WORK}/big)
    message(FATAL_ERROR "SIG${sig} during the particle build left an output folder")
  endif()
  message(STATUS "SIG${sig} during the build: status ${rc} after ${ms} ms")
endforeach()

# Memory: refused from the particle count before the lattice is filled, naming the limit.
set(limit "ulimit -v 3000000")
string(TIMESTAMP t0 "%s%f")
execute_process(COMMAND sh -c "${limit} && exec \"$0\" check two_fluid_box --steps 0 --set particles.resolution=3000" ${SPHASE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP t1 "%s%f")
math(EXPR ms "(${t1} - ${t0}) / 1000")
foreach(needle "particles.resolution" " GB (" "ulimit -v")
  string(FIND "${err}" "${needle}" pos)
  if(rc EQUAL 0 OR pos EQUAL -1)
    message(FATAL_ERROR "a 9e6-particle case under ${limit}: expected an error with '${needle}', got (${rc}):\n${out}\n${err}")
  endif()
endforeach()
string(FIND "${out}" "is valid" built)
if(NOT built EQUAL -1 OR ms GREATER 1500)
  message(FATAL_ERROR "the memory check came after the particle build (${ms} ms):\n${out}")
endif()
# The same limit leaves room for the case at its own resolution.
execute_process(COMMAND sh -c "${limit} && exec \"$0\" check two_fluid_box --steps 1" ${SPHASE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "two_fluid_box refused under ${limit} (${rc}):\n${out}\n${err}")
endif()
message(STATUS "out-of-memory refused after ${ms} ms")
