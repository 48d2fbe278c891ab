# frontend/: sensor-data readers and writers (CARMEN logs, TUM trajectories, case
# directories, point clouds). PCL code lives here too, behind PCL-free headers, in as few
# .cpp files as possible (each PCL translation unit takes ~13 s to compile).
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
bioloc_add_library(bioloc_frontend frontend frontend)
target_link_libraries(bioloc_frontend PUBLIC bioloc_maps bioloc_core
                      PUBLIC nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB yaml-cpp
                      PRIVATE pcl_common pcl_sample_consensus)
# ROS 1 bags: only frontend/src/rosbag_file.cpp includes rosbag (it pulls in boost).
target_link_libraries(bioloc_frontend PRIVATE RosbagStorage::RosbagStorage)
# Debian's PCL is built without sanitizers, where Eigen takes malloc's own alignment; under
# ASan Eigen switches to its handmade aligned allocator. The one PCL translation unit must
# allocate and free Eigen storage exactly as the prebuilt libpcl_sample_consensus does, or a
# coefficient vector allocated there is freed here with the wrong function.
set_source_files_properties(${PROJECT_SOURCE_DIR}/frontend/src/cloud_filters.cpp PROPERTIES
                            COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)
