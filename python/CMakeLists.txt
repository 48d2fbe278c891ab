# python/: the Python module `bioloc` (pybind11): the extension bioloc._core, built from
# src/*.cpp on bioloc::frontend, and the pure-Python package bioloc/*.py that re-exports it.
# In the build tree both land in ${CMAKE_CURRENT_BINARY_DIR}/bioloc, so
# PYTHONPATH=<build>/python imports it; `install` puts them in Debian's site layout.

# Debian's interpreter (with its numpy, pytest and pybind11), not whatever python3 comes
# first on the PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(NOT DEFINED PYTHON_EXECUTABLE AND DEFINED Python3_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

file(GLOB bioloc_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(bioloc_python ${bioloc_python_sources})
target_link_libraries(bioloc_python PRIVATE bioloc::frontend TBB::tbb)
bioloc_set_warnings(bioloc_python)
set(bioloc_python_package_dir ${CMAKE_CURRENT_BINARY_DIR}/bioloc)
set_target_properties(bioloc_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${bioloc_python_package_dir}
  CXX_VISIBILITY_PRESET hidden
  INSTALL_RPATH "$ORIGIN/../../..")

# The pure-Python part (the package and its subpackages, e.g. bioloc/study/), copied next to
# the extension whenever it changes.
file(GLOB_RECURSE bioloc_python_files CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/bioloc ${CMAKE_CURRENT_SOURCE_DIR}/bioloc/*.py)
foreach(name ${bioloc_python_files})
  set(py ${CMAKE_CURRENT_SOURCE_DIR}/bioloc/${name})
  add_custom_command(OUTPUT ${bioloc_python_package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py}
                             ${bioloc_python_package_dir}/${name}
                     DEPENDS ${py} VERBATIM)
  list(APPEND bioloc_python_copies ${bioloc_python_package_dir}/${name})
endforeach()
add_custom_target(bioloc_python_files ALL DEPENDS ${bioloc_python_copies})
add_dependencies(bioloc_python bioloc_python_files)
# bioloc.version, hashed into the run ids of bioloc.study.
target_compile_definitions(bioloc_python PRIVATE BIOLOC_VERSION="${PROJECT_VERSION}")

if(BIOLOC_INSTALL)
  set(bioloc_python_install_dir ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/bioloc)
  install(TARGETS bioloc_python LIBRARY DESTINATION ${bioloc_python_install_dir})
  foreach(name ${bioloc_python_files})
    get_filename_component(subdir ${name} DIRECTORY)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/bioloc/${name}
            DESTINATION ${bioloc_python_install_dir}/${subdir})
  endforeach()
endif()

if(BIOLOC_BUILD_TESTS AND BIOLOC_BUILD_APPS)
  enable_testing()
  # pytest exits with 5 when it collected no test: that is a failure too (any non-zero is).
  set(bioloc_python_test_env
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};BIOLOC_CLI=$<TARGET_FILE:bioloc>;BIOLOC_DATA_DIR=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --ignore-glob=${CMAKE_CURRENT_SOURCE_DIR}/tests/test_study*.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${bioloc_python_test_env}"
                                                TIMEOUT 300)
  # bioloc.study on real Dask clusters (about a minute on 2 busy cores): its own entry, so
  # its time is visible and bounded on its own.
  file(GLOB bioloc_study_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_study*.py)
  add_test(NAME python_study
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${bioloc_study_tests}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_study PROPERTIES ENVIRONMENT "${bioloc_python_test_env}"
                                               TIMEOUT 240)
endif()
