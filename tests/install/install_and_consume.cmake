# ctest InstallAndConsume: installs bioloc into a fresh prefix, builds examples/embed (an
# outside project: find_package(bioloc CONFIG REQUIRED)) against it, runs it on a bundled
# case and checks that it localizes; also that the installed CLI starts and reads a ROS bag
# through the bag backend it finds in the prefix (<prefix>/lib/bioloc/libbioloc_rosbag.so).
# Variables: BIOLOC_BUILD (build tree), BIOLOC_SOURCE (source tree), WORK (scratch dir).
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BIOLOC_BUILD} --prefix ${prefix})
foreach(required include/bioloc/bioloc.hpp include/bioloc/core/localizer.hpp lib/cmake/bioloc/bioloc-config.cmake
                 lib/cmake/bioloc/bioloc-config-version.cmake bin/bioloc
                 share/bioloc/scripts/plot_compare.py)
  if(NOT EXISTS ${prefix}/${required})
    message(FATAL_ERROR "the install lacks ${required}")
  endif()
endforeach()
run_step("the installed bioloc" ${prefix}/bin/bioloc --version)
# A bag, read through the bag backend beside the installed libbioloc_frontend (the dynamic
# loader's trace names the file it opened), not through the build tree's.
file(GLOB installed_backend ${prefix}/lib*/bioloc/libbioloc_rosbag.so)
if(NOT installed_backend)
  message(FATAL_ERROR "the install lacks <libdir>/bioloc/libbioloc_rosbag.so")
endif()
set(bag ${BIOLOC_SOURCE}/tests/fuzz/corpus/fuzz_rosbag/scan-odom.bag)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${prefix}/bin/bioloc info ${bag}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE trace)
if(NOT rc EQUAL 0 OR NOT out MATCHES "sensor_msgs/LaserScan +3 msgs")
  message(FATAL_ERROR "the installed bioloc did not read ${bag} (${rc}):\n${out}\n${trace}")
endif()
if(NOT trace MATCHES "file=([^ \t\n]*/libbioloc_rosbag\\.so)")
  message(FATAL_ERROR "the installed bioloc opened no libbioloc_rosbag.so:\n${trace}")
endif()
file(REAL_PATH ${CMAKE_MATCH_1} opened)
file(REAL_PATH ${installed_backend} expected)
if(NOT opened STREQUAL expected)
  message(FATAL_ERROR "the installed bioloc opened ${opened}, not ${expected}")
endif()
# ... and the package names it (bioloc::rosbag_backend, a module: for locating, not linking).
file(GLOB exported ${prefix}/lib*/cmake/bioloc/bioloc-targets.cmake)
file(READ ${exported} targets)
if(NOT targets MATCHES "add_library\\(bioloc::rosbag_backend MODULE IMPORTED\\)")
  message(FATAL_ERROR "the package does not export bioloc::rosbag_backend")
endif()

# The consumer sets no C++ standard and no include paths: the package must carry both.
run_step("configuring examples/embed" ${CMAKE_COMMAND} -S ${BIOLOC_SOURCE}/examples/embed
         -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run_step("building examples/embed" ${CMAKE_COMMAND} --build ${WORK}/build)
# Runs an example program and fails unless it prints a mean error of at most `limit` m.
function(expect_mean_error program limit)
  run_step("running ${program}" ${WORK}/build/${program} ${ARGN})
  message(STATUS "${step_output}")
  if(NOT step_output MATCHES "mean error ([0-9.]+) m")
    message(FATAL_ERROR "${program} printed no error figure:\n${step_output}")
  endif()
  if(CMAKE_MATCH_1 GREATER ${limit})
    message(FATAL_ERROR "${program}: a mean error of ${CMAKE_MATCH_1} m (> ${limit})")
  endif()
endfunction()

set(case ${BIOLOC_SOURCE}/data/sim-maze-global)
expect_mean_error(bioloc_embed 0.05 ${case}/map.yaml ${case}/run.log ${case}/groundtruth.tum)
# The 3D-LiDAR loop of docs/LIBRARY.md: clouds through the online projector into updates.
expect_mean_error(bioloc_embed_3d 0.1 ${BIOLOC_SOURCE}/data/octomap/fr_079.bt 30)
file(REMOVE_RECURSE ${WORK})
