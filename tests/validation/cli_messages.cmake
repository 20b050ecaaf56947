# Every bad input gets one short line that names the option, key or file, never library text
# and never the whole input.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(expect_short_error)
  sphase_expect_failure(${ARGN})
  string(LENGTH "${last_err}" n)
  string(REGEX MATCHALL "\n" lines "${last_err}")
  list(LENGTH lines nl)
  foreach(bad "1797693" "not in range" "filesystem error" "std::" "Run with --help")
    string(FIND "${last_err}" "${bad}" pos)
    if(NOT pos EQUAL -1)
      message(FATAL_ERROR "library text '${bad}' in:\n${last_err}")
    endif()
  endforeach()
  if(n GREATER 500 OR nl GREATER 3)
    message(FATAL_ERROR "an error of ${n} bytes, ${nl} lines:\n${last_err}")
  endif()
endfunction()

# Command line.
expect_short_error(NEEDLES "unknown subcommand 'simulate'" "run, check" ARGS simulate x)
foreach(t 0 -1 many)
  expect_short_error(NEEDLES "--threads" "'${t}'" ARGS run two_fluid_box --threads ${t} --output ${WORK}/t)
endforeach()
expect_short_error(NEEDLES "--steps" ARGS bench two_fluid_box --steps 0)
expect_short_error(NEEDLES "--steps" "'-5'" ARGS check two_fluid_box --steps -5)
# More threads than cores: capped, with a warning, and the run goes on.
sphase_expect_success(check two_fluid_box --steps 1 --threads 10000)
string(FIND "${last_err}" "warning: --threads 10000 is more than the" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "--threads 10000 was not capped with a warning:\n${last_err}")
endif()

# Non-finite surfaces name the key and the lattice point; a phase with no particle is a warning.
foreach(expr "0.5 + 1/(x-x)" "1/0" "exp(1000)")
  expect_short_error(NEEDLES "region[1].height" "not finite" "lattice point x = " ARGS check rayleigh_taylor
                     "--set=region[1].height=\"${expr}\"")
endforeach()
sphase_expect_success(check two_fluid_box --steps 0 "--set=region[1].centre=[0.5, 5.0]")
string(FIND "${last_err}" "warning: phase 'oil' has no particle" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "a phase without particles gave no warning:\n${last_err}")
endif()
# The pressure projection with surface tension runs, with a warning that it misses the Laplace jump.
sphase_expect_success(check square_droplet --steps 0 --set scheme.name=isph_pps)
string(FIND "${last_err}" "warning: scheme.name = \"isph_pps\" with surface tension" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "isph_pps with surface tension gave no warning:\n${last_err}")
endif()
sphase_expect_success(check square_droplet --steps 0 --set scheme.name=isph_gps)
string(FIND "${last_err}" "warning:" pos)
if(NOT pos EQUAL -1)
  message(FATAL_ERROR "isph_gps with surface tension gave a warning:\n${last_err}")
endif()

# Long inputs are quoted by an excerpt; a multi-line expression stays on one line.
string(REPEAT "k" 100000 long_key)
expect_short_error(NEEDLES "kkkkkkkkkk" "characters" ARGS check two_fluid_box --set ${long_key}=1)
string(REPEAT "(" 100000 open)
expect_short_error(NEEDLES "region[1].height" "nested too deeply" ARGS check rayleigh_taylor "--set=region[1].height=\"${open}\"")
expect_short_error(NEEDLES "region[1].height" "\\n" ARGS check rayleigh_taylor "--set=region[1].height=\"\"\"1 +\n2 *\n(\n\"\"\"")

# A misspelt required key is named with the key it probably means.
file(READ ${SOURCE}/cases/two_fluid_box.toml text)
string(REPLACE "sound_speed" "sound_sped" text "${text}")
file(WRITE ${WORK}/typo.toml "${text}")
expect_short_error(NEEDLES "sound_sped" "did you mean 'sound_speed'" ARGS check ${WORK}/typo.toml)

# Inputs that would overflow in the physics name the input key.
expect_short_error(NEEDLES "phase[0].density" ARGS check two_fluid_box "--set=phase[0].density=1e308")
file(READ ${SOURCE}/cases/two_fluid_box.toml text)
string(REGEX REPLACE "kinematic_viscosity = [^\n]*" "viscosity = 1.0e300" text "${text}")
file(WRITE ${WORK}/viscous.toml "${text}")
expect_short_error(NEEDLES "phase[0].viscosity" ARGS check ${WORK}/viscous.toml)
expect_short_error(NEEDLES "phase[1].kinematic_viscosity" ARGS check two_fluid_box "--set=phase[1].kinematic_viscosity=1e300")
expect_short_error(NEEDLES "eos.sound_speed" ARGS check two_fluid_box --set eos.sound_speed=1e300)
expect_short_error(NEEDLES "eos.sound_speed" "p0" ARGS check two_fluid_box --set eos.sound_speed=1e60)

# A write that fails says why ("File too large" under a file-size limit), and the last
# checkpoint is kept and can be continued from.
set(fill two_fluid_box --quiet --set particles.resolution=10 --set time.end=10 --set output.interval=0.0005
         --set output.vtk=false --set output.checkpoint_interval=0.01 --output ${WORK}/full)
execute_process(COMMAND sh -c "trap '' XFSZ; ulimit -f 200 && exec \"$0\" \"$@\"" ${SPHASE} run ${fill}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(needle "cannot write '${WORK}/full/diagnostics.csv': File too large" "the last one is kept")
  string(FIND "${err}" "${needle}" pos)
  if(rc EQUAL 0 OR pos EQUAL -1)
    message(FATAL_ERROR "a failed write: expected '${needle}', got (${rc}):\n${err}")
  endif()
endforeach()
sphase_expect_success(run --restart ${WORK}/full/checkpoint.h5 --quiet --set time.max_steps=1 --output ${WORK}/continued)
message(STATUS "messages are short and name their key, option or file")
