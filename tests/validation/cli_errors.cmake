# A case file with a misspelt key must fail with a message naming the file, the line and the key.
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/typo.toml "dimension = 2\n[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\n[domain.boundary]\nx_min = \"no_slip\"\nx_max = \"no_slip\"\ny_min = \"no_slip\"\ny_max = \"no_slip\"\n[particles]\nresolution = 10\n[[phase]]\nname = \"water\"\ndensity = 1000.0\n[eos]\nsound_speed = 10.0\n[[region]]\nphase = \"water\"\nshape = \"box\"\nmin = [0.0, 0.0]\nmax = [1.0, 0.5]\n[time]\nend = 0.1\nedn = 0.2\n")
execute_process(COMMAND ${SPHASE} run ${WORK}/typo.toml --output ${WORK}/out
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "sphase accepted a misspelt key")
endif()
foreach(needle "typo.toml:24" "time.edn" "did you mean 'end'")
  string(FIND "${err}" "${needle}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "error message lacks '${needle}':\n${err}")
  endif()
endforeach()
# A wrong value type names the key too.
execute_process(COMMAND ${SPHASE} run ${WORK}/typo.toml --set time.edn=0 --set particles.kernel=wendland
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
string(FIND "${err}" "wendland_c2" pos)
if(rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "bad kernel name not reported with the allowed values:\n${err}")
endif()
# A hydrostatic start with a gravity ramp is contradictory and is refused with the key named.
execute_process(COMMAND ${SPHASE} run hydrostatic_gas_liquid --set body_force.ramp_time=1 --output ${WORK}/out2
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
string(FIND "${err}" "body_force.initial_pressure" pos)
if(rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "hydrostatic start with a ramp not refused with the key named:\n${err}")
endif()
# `sphase check` reports the same error without running, and summarises a valid case.
execute_process(COMMAND ${SPHASE} check ${WORK}/typo.toml RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
string(FIND "${err}" "typo.toml:24" pos)
if(rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "sphase check did not report the misspelt key:\n${err}")
endif()
execute_process(COMMAND ${SPHASE} check two_fluid_box --steps 2 RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
foreach(needle "is valid" "phase water" "phase oil" "probe steps" "would take about")
  string(FIND "${out}" "${needle}" pos)
  if(NOT rc EQUAL 0 OR pos EQUAL -1)
    message(FATAL_ERROR "sphase check output lacks '${needle}' (${rc}):\n${out}\n${err}")
  endif()
endforeach()
# A lattice too large to index is refused before anything is allocated.
execute_process(COMMAND ${SPHASE} check rayleigh_taylor --set particles.resolution=100000
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
string(FIND "${err}" "particles.resolution" pos)
if(rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "a 2e10-particle lattice was not refused with the key named (${rc}):\n${err}")
endif()
message(STATUS "errors reported as expected")
