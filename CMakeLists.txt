cmake_minimum_required(VERSION 3.22)
# C is enabled on purpose: PCL's VTK dependency pulls in an MPI target whose
# configure step fails in a C++-only project.
project(bioloc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIOLOC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BIOLOC_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(BIOLOC_WARNINGS_AS_ERRORS "Treat warnings in bioloc's own targets as errors" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(BiolocTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(frontend)
add_subdirectory(apps)

if(BIOLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIOLOC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
