# maps/: occupancy grids, ROS map I/O, distance transform, likelihood grids.
bioloc_add_library(bioloc_maps maps)
target_link_libraries(bioloc_maps PUBLIC bioloc_core PRIVATE yaml-cpp)
