# Runs that could not end are refused, by `sphase check` and `sphase run` alike, with the number:
# an output or diagnostics interval far below the time step (every step cut to it), an end time
# that needs more than 1e9 steps, and a `check` estimate beyond a year.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(cmd check run)
  set(args ${cmd} two_fluid_box)
  if(cmd STREQUAL run)
    list(APPEND args --quiet --output ${WORK}/out)
  endif()
  sphase_expect_failure(NEEDLES "output.interval" "1e-300" "dt0 = " ARGS ${args} --set output.interval=1e-300)
  sphase_expect_failure(NEEDLES "output.diagnostics_interval" "1e-300" ARGS ${args} --set output.diagnostics_interval=1e-300)
  sphase_expect_failure(NEEDLES "time.end" "1e+300" "time steps" "eos.sound_speed" ARGS ${args} --set time.end=1e300
                        --set phase[1].density=1000)
  sphase_expect_failure(NEEDLES "time.end" "time.max_dt" ARGS ${args} --set time.end=100 --set time.max_dt=1e-9)
  if(EXISTS ${WORK}/out)
    message(FATAL_ERROR "a refused run created its output folder")
  endif()
endforeach()
# Bounded by time.max_steps, the same end time is a valid run.
sphase_expect_success(run two_fluid_box --quiet --set particles.resolution=10 --set time.end=1e300
                      --set time.max_steps=2 --output ${WORK}/bounded)
# A step count within the limit whose timed estimate exceeds a year is refused by check.
sphase_expect_failure(NEEDLES "years" "time.max_steps" ARGS check dam_break_3d --steps 1 --set time.end=1e6
                      --set time.max_steps=999999999)
# A short interval that gives few outputs is fine (a very short run).
sphase_expect_success(check two_fluid_box --steps 1 --set time.end=1e-6)
message(STATUS "runs that could not end are refused")
