cmake_minimum_required(VERSION 3.22)
# C is enabled on purpose: PCL's VTK dependency pulls in an MPI target whose
# configure step fails in a C++-only project.
project(bioloc VERSION 0.1.0 LANGUAGES C CXX)

# As a top-level project bioloc builds everything and defaults to Release; inside another
# project (add_subdirectory, FetchContent) it leaves that project's settings alone and
# builds only its libraries unless asked.
if(PROJECT_IS_TOP_LEVEL)
  # For bioloc's own programs and tests; the libraries require C++20 of every consumer
  # through target_compile_features.
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(BIOLOC_BUILD_MAPS "Build bioloc::maps (occupancy grids, ROS maps, OctoMap slices)" ON)
option(BIOLOC_BUILD_FRONTEND "Build bioloc::frontend (logs, clouds, simulator; needs PCL)" ON)
option(BIOLOC_BUILD_APPS "Build the bioloc command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(BIOLOC_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(BIOLOC_BUILD_BENCH "Build the Google Benchmark suites" ${PROJECT_IS_TOP_LEVEL})
option(BIOLOC_WARNINGS_AS_ERRORS "Treat warnings in bioloc's own targets as errors (CI)" OFF)
option(BIOLOC_BUILD_PYTHON "Build the Python module bioloc (pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(BIOLOC_INSTALL "Generate the install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
# Shared libraries keep PCL, OctoMap, yaml-cpp and zlib private to bioloc: a consumer of the
# installed package needs only what the public headers include.
if(PROJECT_IS_TOP_LEVEL AND NOT DEFINED BUILD_SHARED_LIBS)
  set(BUILD_SHARED_LIBS ON)
endif()

if(BIOLOC_BUILD_FRONTEND AND NOT BIOLOC_BUILD_MAPS)
  message(FATAL_ERROR "BIOLOC_BUILD_FRONTEND needs BIOLOC_BUILD_MAPS")
endif()
if((BIOLOC_BUILD_APPS OR BIOLOC_BUILD_TESTS OR BIOLOC_BUILD_BENCH) AND NOT BIOLOC_BUILD_FRONTEND)
  message(FATAL_ERROR "the apps, tests and benchmarks need BIOLOC_BUILD_FRONTEND")
endif()

include(${PROJECT_SOURCE_DIR}/cmake/BiolocTargets.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(tsl-robin-map REQUIRED)

add_subdirectory(core)
if(BIOLOC_BUILD_MAPS)
  find_package(ZLIB REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(octomap REQUIRED)  # here, not in maps/: the OctoMap tests build trees too
  add_subdirectory(maps)
endif()
if(BIOLOC_BUILD_FRONTEND)
  find_package(nlohmann_json 3 REQUIRED)
  # ROS 1 bags (frontend/src/rosbag_*.cpp): cmake/FindRosbagStorage.cmake says why not Debian's
  # own package files.
  list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
  find_package(RosbagStorage REQUIRED)
  add_subdirectory(frontend)
endif()
if(BIOLOC_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(BIOLOC_BUILD_PYTHON AND BIOLOC_BUILD_FRONTEND)
  add_subdirectory(python)
endif()

if(BIOLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIOLOC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BIOLOC_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/BiolocInstall.cmake)
endif()
