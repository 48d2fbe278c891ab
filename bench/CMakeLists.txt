# One Google Benchmark binary per concern: bench/<concern>.cpp -> bench_<concern>.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(concern ${source} NAME_WE)
  add_executable(bench_${concern} ${source})
  target_link_libraries(bench_${concern} PRIVATE bioloc_frontend bioloc_maps bioloc_core
                                                 benchmark::benchmark)
  bioloc_set_warnings(bench_${concern})
endforeach()
