# The output-folder rule: a new run refuses a folder that holds a run's results unless
# --overwrite, which deletes that run's files (and only sphase's) first; a restart continues
# only the folder of its checkpoint, and every check comes before the first write.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(small --quiet --set particles.resolution=10 --set time.end=0.02 --set output.interval=0.005)

# A good run into r, then another run into r: refused, r untouched.
sphase_expect_success(run two_fluid_box ${small} --set output.checkpoint_interval=0.01 --output ${WORK}/r)
file(WRITE ${WORK}/r/notes.txt "the user's own file\n")
sphase_folder_digest(${WORK}/r before)
sphase_expect_failure(NEEDLES "${WORK}/r" "--overwrite" ARGS run rayleigh_taylor ${small} --output ${WORK}/r)
sphase_expect_unchanged(${WORK}/r "${before}" "a refused run")

# With --overwrite a case that goes unstable at once leaves no file of the earlier run beside
# its own, and the folder has no checkpoint a restart could mix in.
sphase_expect_failure(NEEDLES "unstable" ARGS run rayleigh_taylor --quiet --overwrite --output ${WORK}/r
                      --set eos.sound_speed=2 --set time.cfl=1.0 --set body_force.initial_pressure=uniform
                      --set particles.resolution=30 --set time.end=2 --set output.interval=1.0)
foreach(f fluid_000003.vtp fluid_000004.vtp checkpoint.h5 checkpoint_prev.h5)
  if(EXISTS ${WORK}/r/${f})
    message(FATAL_ERROR "--overwrite kept the earlier run's ${f} beside the new run's files")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/r/notes.txt OR NOT EXISTS ${WORK}/r/unstable_state.vtp)
  message(FATAL_ERROR "--overwrite deleted a file that is not sphase's, or the new run wrote nothing")
endif()
file(READ ${WORK}/r/parameters.toml params)
string(FIND "${params}" "rayleigh_taylor" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "parameters.toml is not the new run's")
endif()
sphase_expect_failure(NEEDLES "checkpoint.h5" ARGS run --restart ${WORK}/r/checkpoint.h5 --quiet)

# A restart into another case's folder is refused before anything is written there.
sphase_expect_success(run two_fluid_box ${small} --output ${WORK}/one)
sphase_expect_success(run rayleigh_taylor ${small} --output ${WORK}/two)
sphase_folder_digest(${WORK}/two before)
sphase_folder_digest(${WORK}/one before_one)
sphase_expect_failure(NEEDLES "${WORK}/two" "${WORK}/one" ARGS run --restart ${WORK}/one/checkpoint.h5 --output ${WORK}/two)
sphase_expect_unchanged(${WORK}/two "${before}" "a refused restart into another case's folder")
sphase_expect_unchanged(${WORK}/one "${before_one}" "a refused restart into another case's folder")
# ... but may write into a new folder, and continues its own.
sphase_expect_success(run --restart ${WORK}/one/checkpoint.h5 --quiet --set time.end=0.03 --output ${WORK}/three)
if(NOT EXISTS ${WORK}/three/checkpoint.h5)
  message(FATAL_ERROR "a restart into a new folder wrote no checkpoint there")
endif()
sphase_expect_success(run --restart ${WORK}/one/checkpoint.h5 --quiet --set time.end=0.03)
sphase_expect_failure(NEEDLES "--overwrite" ARGS run --restart ${WORK}/one/checkpoint.h5 --overwrite)

# A damaged diagnostics.csv in the checkpoint's folder stops the restart before the first write,
# and its bytes are not echoed.
file(WRITE ${WORK}/one/diagnostics.csv "time,dt\n\x01\x02\x1b[31mgarbage\n")
sphase_folder_digest(${WORK}/one before)
sphase_expect_failure(NEEDLES "${WORK}/one/diagnostics.csv" ARGS run --restart ${WORK}/one/checkpoint.h5 --quiet)
string(FIND "${last_err}" "\x1b" pos)
if(NOT pos EQUAL -1)
  message(FATAL_ERROR "the damaged file's bytes reached the terminal:\n${last_err}")
endif()
sphase_expect_unchanged(${WORK}/one "${before}" "a restart refused for a damaged diagnostics.csv")

# The case name is one plain folder name under output/.
foreach(name "/abs/path" "../../x" "" ".hidden" "a/b")
  sphase_expect_failure(NEEDLES "key 'name'" ARGS check two_fluid_box "--set=name=\"${name}\"")
endforeach()

# Output paths that cannot be folders are refused before the particles are built, with the
# system's reason and no library text.
file(WRITE ${WORK}/a_file "x\n")
foreach(case "${WORK}/a_file|Not a directory" "${WORK}/a_file/sub|Not a directory" "/dev/full|Not a directory")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 path)
  list(GET parts 1 reason)
  sphase_expect_failure(NEEDLES "${path}" "${reason}" ARGS run two_fluid_box ${small} --output ${path})
  string(FIND "${last_err}" "filesystem error" pos)
  string(FIND "${last_err}" "fluid particles" built)
  if(NOT pos EQUAL -1 OR NOT built EQUAL -1)
    message(FATAL_ERROR "library text, or the particles were built first:\n${last_err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink ${WORK}/loop ${WORK}/loop)
sphase_expect_failure(NEEDLES "${WORK}/loop" "Too many levels of symbolic links" ARGS run two_fluid_box ${small} --output ${WORK}/loop/x)
sphase_expect_failure(NEEDLES "${WORK}/loop" "Too many levels of symbolic links" ARGS run ${WORK}/loop)
string(REPEAT "l" 300 long)
sphase_expect_failure(NEEDLES "File name too long" ARGS run two_fluid_box ${small} --output ${WORK}/${long})
message(STATUS "the output-folder rule holds")
