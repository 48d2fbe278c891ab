# core/: the localizers and their data types. Eigen and TBB only (plus the header-only
# robin-map hash table), by design: no PCL, no OctoMap, no file formats.
bioloc_add_library(bioloc_core core core)
target_link_libraries(bioloc_core PUBLIC Eigen3::Eigen TBB::tbb tsl::robin_map)
