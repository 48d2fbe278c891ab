# frontend/: sensor-data readers and writers (CARMEN logs, TUM trajectories, case
# directories, point clouds). PCL code lives here too, behind PCL-free headers, in as few
# .cpp files as possible (each PCL translation unit takes ~13 s to compile).
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
bioloc_add_library(bioloc_frontend frontend frontend)
target_link_libraries(bioloc_frontend PUBLIC bioloc_maps bioloc_core
                      PUBLIC nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB yaml-cpp
                      PRIVATE pcl_common pcl_sample_consensus)
# Debian's PCL is built without sanitizers, where Eigen takes malloc's own alignment; under
# ASan Eigen switches to its handmade aligned allocator. The one PCL translation unit must
# allocate and free Eigen storage exactly as the prebuilt libpcl_sample_consensus does, or a
# coefficient vector allocated there is freed here with the wrong function.
set_source_files_properties(${PROJECT_SOURCE_DIR}/frontend/src/cloud_filters.cpp PROPERTIES
                            COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)

# ROS 1 bags: the bag backend (frontend/src/rosbag_backend.hpp) is the only code that links
# librosbag-storage, which maps 14 shared libraries of its own (boost, class_loader, roslib,
# libpython3.11, ...): most of a process's start-up when they are linked. A shared build
# makes it the module libbioloc_rosbag.so, opened with dlopen() the first time a bag is
# read, in bioloc/ beside libbioloc_frontend (here and in the install prefix alike); a
# static build (the sanitizer and fuzz presets) links it in.
file(GLOB bioloc_rosbag_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rosbag_backend/*.cpp)
target_compile_definitions(bioloc_frontend PRIVATE BIOLOC_VERSION="${PROJECT_VERSION}")
if(BUILD_SHARED_LIBS)
  add_library(bioloc_rosbag MODULE ${bioloc_rosbag_sources})
  # Headers only from bioloc (the message structs, InputError); the libraries it calls are
  # librosbag-storage's.
  target_include_directories(bioloc_rosbag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(bioloc_rosbag PRIVATE bioloc_maps bioloc_core
                                              RosbagStorage::RosbagStorage)
  target_compile_features(bioloc_rosbag PRIVATE cxx_std_20)
  target_compile_definitions(bioloc_rosbag PRIVATE BIOLOC_VERSION="${PROJECT_VERSION}")
  set_target_properties(bioloc_rosbag PROPERTIES
    CXX_EXTENSIONS OFF
    EXPORT_NAME rosbag_backend
    # Where libbioloc_frontend looks for it, wherever a parent project puts the libraries.
    LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:bioloc_frontend>/bioloc
    # Installed in <libdir>/bioloc; bioloc's own libraries are one level up.
    INSTALL_RPATH "$ORIGIN/..")
  bioloc_set_warnings(bioloc_rosbag)
  # Whatever builds bioloc::frontend (the CLI, the tests, the Python module) builds the
  # backend it opens.
  add_dependencies(bioloc_frontend bioloc_rosbag)
  target_compile_definitions(bioloc_frontend PRIVATE BIOLOC_ROSBAG_MODULE=1)
  target_link_libraries(bioloc_frontend PRIVATE ${CMAKE_DL_LIBS})
else()
  target_sources(bioloc_frontend PRIVATE ${bioloc_rosbag_sources})
  target_include_directories(bioloc_frontend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(bioloc_frontend PRIVATE RosbagStorage::RosbagStorage)
  target_compile_definitions(bioloc_frontend PRIVATE BIOLOC_ROSBAG_MODULE=0)
endif()
