# libFuzzer targets, one per parser: each tests/fuzz/<name>.cpp becomes the executable
# <name>, seeded from corpus/<name>/. Built only with BIOLOC_BUILD_FUZZERS=ON and clang;
# use the `fuzz` preset, which also instruments the libraries (-fsanitize=fuzzer-no-link),
# and scripts/fuzz.sh to run them. docs/ROBUSTNESS.md has the details.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BIOLOC_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                      "`cmake --preset fuzz` or -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "The bioloc libraries are not built with -fsanitize=fuzzer-no-link: the "
                  "fuzzers will run without coverage feedback from them. Use the fuzz preset.")
endif()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_target(bioloc_fuzzers)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bioloc_frontend)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  bioloc_set_warnings(${name})
  add_dependencies(bioloc_fuzzers ${name})
endforeach()
