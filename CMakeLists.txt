# alidade: sparse Gauss-Markov adjustment for photogrammetry and geodesy.
# One folder = one target = one namespace; dependencies point down:
#   base (process policies) <- lsq (engine) <- models (observation models, block) <- io (files, reports) <- cli
cmake_minimum_required(VERSION 3.25)
project(alidade VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ALIDADE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ALIDADE_BUILD_BENCH "Build the benchmarks (never run by the tests)" ON)
option(ALIDADE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(alidade_include_directory)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(LAPACK REQUIRED)  # dpotrf, with BLAS, for the supernodal factorisation
find_package(PkgConfig REQUIRED)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(base)
add_subdirectory(lsq)
add_subdirectory(models)
add_subdirectory(io)
add_subdirectory(cli)
# The NIST StRD check of the engine, for the tests and benchmarks only.
if(ALIDADE_BUILD_TESTS OR ALIDADE_BUILD_BENCH)
  add_subdirectory(nist)
endif()
include(alidade_install)

if(ALIDADE_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(ALIDADE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ALIDADE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
