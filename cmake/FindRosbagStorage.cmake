# FindRosbagStorage: ROS 1 bag reading and writing as Debian packages it (librosbag-storage-dev,
# pulled in by librosbag-dev) plus the generated message headers bioloc reads
# (libsensor-msgs-dev, libnav-msgs-dev, libtf2-msgs-dev), and libbz2 (libbz2-dev, a dependency of
# librosbag-storage-dev) for bioloc's own check of compressed chunks.
#
# Why not Debian's own package files: rosbag_storageConfig.cmake loads pluginlib's ament
# configuration (which runs Debian's Python with ament_package) and the message packages'
# configs need catkin, which Debian does not ship; rosbag_storage.pc requires a pluginlib.pc
# that does not exist. The libraries and headers themselves are complete, so they are
# looked up here directly.
#
# Defines RosbagStorage_FOUND and the imported target RosbagStorage::RosbagStorage (headers
# as system headers, so that bioloc's warnings stay on its own code).
include(FindPackageHandleStandardArgs)

find_path(RosbagStorage_INCLUDE_DIR rosbag/bag.h)
find_path(RosbagStorage_MESSAGES_INCLUDE_DIR sensor_msgs/LaserScan.h)
find_path(RosbagStorage_NAV_MSGS_INCLUDE_DIR nav_msgs/Odometry.h)
find_path(RosbagStorage_TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
# rosbag/bag.h includes <pluginlib/class_loader.hpp>, which Debian installs under ROS 2's
# layout (one more directory level), and that header includes class_loader, rcutils,
# rcpputils and ament_index_cpp headers laid out the same way.
set(_rosbag_nested pluginlib class_loader rcutils rcpputils ament_index_cpp)
set(_rosbag_nested_headers pluginlib/class_loader.hpp class_loader/class_loader.hpp
                           rcutils/types.h rcpputils/filesystem_helper.hpp
                           ament_index_cpp/get_package_prefix.hpp)
set(_rosbag_nested_dirs)
foreach(_dir _header IN ZIP_LISTS _rosbag_nested _rosbag_nested_headers)
  find_path(RosbagStorage_${_dir}_INCLUDE_DIR ${_header} PATH_SUFFIXES ${_dir})
  list(APPEND _rosbag_nested_dirs RosbagStorage_${_dir}_INCLUDE_DIR)
endforeach()

set(_rosbag_libraries rosbag_storage roslz4 rostime cpp_common roscpp_serialization
                      console_bridge bz2)
set(_rosbag_library_vars)
foreach(_lib ${_rosbag_libraries})
  find_library(RosbagStorage_${_lib}_LIBRARY ${_lib})
  list(APPEND _rosbag_library_vars RosbagStorage_${_lib}_LIBRARY)
endforeach()

find_package_handle_standard_args(
  RosbagStorage
  REQUIRED_VARS RosbagStorage_INCLUDE_DIR RosbagStorage_MESSAGES_INCLUDE_DIR
                RosbagStorage_NAV_MSGS_INCLUDE_DIR RosbagStorage_TF2_MSGS_INCLUDE_DIR
                ${_rosbag_nested_dirs} ${_rosbag_library_vars}
  REASON_FAILURE_MESSAGE
    "Debian: apt-get install librosbag-dev libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev")

if(RosbagStorage_FOUND AND NOT TARGET RosbagStorage::RosbagStorage)
  add_library(RosbagStorage::RosbagStorage INTERFACE IMPORTED)
  set(_rosbag_include_dirs)
  foreach(_var RosbagStorage_INCLUDE_DIR RosbagStorage_MESSAGES_INCLUDE_DIR
               RosbagStorage_NAV_MSGS_INCLUDE_DIR RosbagStorage_TF2_MSGS_INCLUDE_DIR
               ${_rosbag_nested_dirs})
    list(APPEND _rosbag_include_dirs ${${_var}})
  endforeach()
  list(REMOVE_DUPLICATES _rosbag_include_dirs)
  set(_rosbag_link)
  foreach(_var ${_rosbag_library_vars})
    list(APPEND _rosbag_link ${${_var}})
  endforeach()
  set_target_properties(RosbagStorage::RosbagStorage PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES "${_rosbag_include_dirs}"
                        INTERFACE_LINK_LIBRARIES "${_rosbag_link}")
endif()
mark_as_advanced(RosbagStorage_INCLUDE_DIR RosbagStorage_MESSAGES_INCLUDE_DIR
                 RosbagStorage_NAV_MSGS_INCLUDE_DIR RosbagStorage_TF2_MSGS_INCLUDE_DIR
                 ${_rosbag_nested_dirs} ${_rosbag_library_vars})
