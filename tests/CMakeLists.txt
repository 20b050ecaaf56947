find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: every tests/unit/test_*.cpp goes into one executable.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(sphase_unit_tests ${UNIT_SOURCES})
target_link_libraries(sphase_unit_tests PRIVATE sphase_lib GTest::gtest_main sphase_warnings)
# Threads sleep rather than spin at OpenMP barriers: ctest -j runs tests side by side, and a
# spinning thread that loses its core stalls its team (a 0.03 s test took 22 s that way).
gtest_discover_tests(sphase_unit_tests PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=passive" DISCOVERY_TIMEOUT 60)

add_subdirectory(unit/io)
add_subdirectory(validation)
