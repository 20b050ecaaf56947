# I/O unit tests: gtest suites for atomic files, CSV logs, .vtp/.pvd writing, plus an exact
# read-back of fixture .vtp files through VTK's own reader (needs the python3-vtk9 module).
file(GLOB SPHASE_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(sphase_io_tests ${SPHASE_IO_TEST_SOURCES})
target_link_libraries(sphase_io_tests PRIVATE sphase_lib GTest::gtest_main sphase_warnings)
gtest_discover_tests(sphase_io_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(sphase_vtp_fixture vtp_fixture.cpp)
target_link_libraries(sphase_vtp_fixture PRIVATE sphase_lib sphase_warnings)

set(SPHASE_VTK_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with the vtk module")
add_test(NAME vtk_readback
         COMMAND ${SPHASE_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtp_readback.py
                 $<TARGET_FILE:sphase_vtp_fixture>)
set_tests_properties(vtk_readback PROPERTIES LABELS unit TIMEOUT 120)
