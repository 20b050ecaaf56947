file(GLOB SPHASE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sphase ${SPHASE_APP_SOURCES})
target_link_libraries(sphase PRIVATE sphase_lib CLI11::CLI11 sphase_warnings)
