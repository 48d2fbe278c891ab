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
