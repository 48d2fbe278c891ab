# maps/: occupancy grids, ROS map I/O, distance transform, likelihood grids, OctoMap slices,
# and bioloc/io/: the one output module every writer goes through (atomic files and
# directories, checked paths, signal cleanup). It lives here because maps/ is the lowest
# layer that touches files; core/ has no file I/O.
# OctoMap stays inside this library: no public header of maps/ includes an OctoMap header.
bioloc_add_library(bioloc_maps maps maps)
target_link_libraries(bioloc_maps PUBLIC bioloc_core PRIVATE yaml-cpp octomap ZLIB::ZLIB)
