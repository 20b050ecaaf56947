cmake_minimum_required(VERSION 3.25)
project(sphase VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SPHASE_NATIVE "Optimise for the build machine's CPU" ON)
option(SPHASE_BUILD_TESTS "Build the tests" ON)
option(SPHASE_BUILD_BENCH "Build the benchmarks" ON)

find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
enable_language(C)  # FindHDF5 probes the library with the C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
# hypre (Debian libhypre-dev, built on MPI) gives the BoomerAMG preconditioner of the projection
# schemes' Poisson solves; without it that one method is reported as missing from the build.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE)
find_package(MPI COMPONENTS C)
if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_C_FOUND)
  set(SPHASE_HAVE_HYPRE ON)
  message(STATUS "hypre: ${HYPRE_LIBRARY} (BoomerAMG on)")
else()
  set(SPHASE_HAVE_HYPRE OFF)
  message(STATUS "hypre not found: the bicgstab_boomeramg pressure solver is left out (scripts/install-deps.sh installs libhypre-dev)")
endif()

add_library(sphase_warnings INTERFACE)
target_compile_options(sphase_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# std::sqrt without the errno branch (the code never reads errno): the pair loops take one per pair.
add_compile_options(-fno-math-errno)

add_subdirectory(src)
add_subdirectory(apps/sphase)

if(SPHASE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPHASE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
