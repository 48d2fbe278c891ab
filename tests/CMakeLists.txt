# One GoogleTest binary per library folder; each tests/<folder>/*.cpp is one unit.
find_package(GTest REQUIRED)
include(GoogleTest)

set(BIOLOC_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

function(bioloc_add_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE BIOLOC_DATA_DIR="${BIOLOC_DATA_DIR}"
                                             BIOLOC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
                                             BIOLOC_CLI="$<TARGET_FILE:bioloc>")
  bioloc_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

bioloc_add_test_suite(test_core core bioloc_core)
bioloc_add_test_suite(test_posecell core/posecell bioloc_core)
bioloc_add_test_suite(test_mcl core/mcl bioloc_core)
bioloc_add_test_suite(test_viewcells core/viewcells bioloc_core)
bioloc_add_test_suite(test_maps maps bioloc_maps octomap)
bioloc_add_test_suite(test_io io bioloc_maps ZLIB::ZLIB)
bioloc_add_test_suite(test_frontend frontend bioloc_frontend)
bioloc_add_test_suite(test_landmarks frontend/landmarks bioloc_frontend)
bioloc_add_test_suite(test_sim sim bioloc_frontend)
bioloc_add_test_suite(test_apps apps bioloc_frontend nlohmann_json::nlohmann_json ZLIB::ZLIB)
bioloc_add_test_suite(test_robustness robustness bioloc_frontend)
# ROS bags: the tests write their own with the rosbag API, so they see its headers and the
# frontend's internal message types (frontend/src/ros_message_types.hpp).
bioloc_add_test_suite(test_rosbag rosbag bioloc_frontend RosbagStorage::RosbagStorage ZLIB::ZLIB)
if(TARGET test_rosbag)
  target_include_directories(test_rosbag PRIVATE ${PROJECT_SOURCE_DIR}/frontend/src)
  add_dependencies(test_rosbag bioloc)
endif()
if(TARGET test_apps)
  add_dependencies(test_apps bioloc)
  # compare's figures are drawn through the Python module (cli_compare_figures_test.cpp).
  if(TARGET bioloc_python)
    add_dependencies(test_apps bioloc_python)
  endif()
endif()

# A deliberate race for the TSan job to catch (scripts/sanitize.sh); never in other builds.
option(BIOLOC_BUILD_TSAN_CANARY "Build tests/tsan_canary (a deliberate data race)" OFF)
if(BIOLOC_BUILD_TSAN_CANARY)
  add_executable(tsan_canary tsan_canary/tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE bioloc_core)
  bioloc_set_warnings(tsan_canary)
endif()

# libFuzzer targets (clang only): see tests/fuzz/CMakeLists.txt and docs/ROBUSTNESS.md.
option(BIOLOC_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(BIOLOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The installed CMake package works for an outside project (examples/embed).
if(BIOLOC_INSTALL AND BIOLOC_BUILD_APPS)
  add_test(NAME InstallAndConsume
           COMMAND ${CMAKE_COMMAND} -DBIOLOC_BUILD=${PROJECT_BINARY_DIR}
                   -DBIOLOC_SOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-and-consume
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.cmake)
  set_tests_properties(InstallAndConsume PROPERTIES TIMEOUT 900)
endif()
