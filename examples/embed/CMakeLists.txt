# A program outside bioloc that uses the installed package:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<bioloc prefix>
#   cmake --build build-embed && build-embed/bioloc_embed MAP.yaml RUN.log [GT.tum]
#   build-embed/bioloc_embed_3d OCTOMAP.bt [STEPS]    (a 3D LiDAR: cloud -> scan -> update)
cmake_minimum_required(VERSION 3.22)
project(bioloc_embed LANGUAGES CXX)

find_package(bioloc 0.1 CONFIG REQUIRED)

add_executable(bioloc_embed main.cpp)
# No C++ standard set here: bioloc::core requires C++20 of its consumers.
target_link_libraries(bioloc_embed PRIVATE bioloc::frontend)

add_executable(bioloc_embed_3d lidar3d.cpp)
target_link_libraries(bioloc_embed_3d PRIVATE bioloc::frontend)
