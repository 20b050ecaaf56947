find_package(benchmark REQUIRED)
add_executable(sphase_bench bench_solver.cpp)
target_link_libraries(sphase_bench PRIVATE sphase_lib benchmark::benchmark sphase_warnings)
