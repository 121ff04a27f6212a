# ROS 1 (Debian 12's 1.15) support for ghostlab_io: bag import/export and live topics.
# Detected at configure time; GHOSTLAB_WITH_ROS defaults to ON when everything is found.
# Debian's rosbag_storage headers pull in the ROS 2 flavoured pluginlib/class_loader, whose
# headers sit one folder deeper than usual (/usr/include/pluginlib/pluginlib/...), and
# rosbag_storage.pc requires a pluginlib.pc that does not exist: so rosbag_storage is found
# by hand here and the rest through pkg-config.
find_package(PkgConfig QUIET)
set(_ghostlab_ros_found OFF)
if(PkgConfig_FOUND)
  pkg_check_modules(GHOSTLAB_ROS1 QUIET IMPORTED_TARGET
    roscpp roscpp_serialization rostime cpp_common std_msgs sensor_msgs nav_msgs
    geometry_msgs tf2_msgs)
  find_library(GHOSTLAB_ROSBAG_STORAGE_LIB rosbag_storage)
  find_library(GHOSTLAB_CONSOLE_BRIDGE_LIB console_bridge)
  # What rosbag decompresses chunks with (lz4 in ROS's framing, bz2): the check of a bag's
  # records before rosbag opens it decompresses them the same way (io/ros/RosBagCheck.cpp).
  find_library(GHOSTLAB_ROSLZ4_LIB roslz4)
  find_path(GHOSTLAB_ROSLZ4_INCLUDE roslz4/lz4s.h)
  find_package(BZip2 QUIET)
  find_path(GHOSTLAB_ROSBAG_INCLUDE rosbag/bag.h)
  find_path(GHOSTLAB_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
  find_path(GHOSTLAB_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
  find_path(GHOSTLAB_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
  find_path(GHOSTLAB_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils)
  find_path(GHOSTLAB_AMENT_INDEX_INCLUDE ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp)
  if(GHOSTLAB_ROS1_FOUND AND GHOSTLAB_ROSBAG_STORAGE_LIB AND GHOSTLAB_CONSOLE_BRIDGE_LIB
     AND GHOSTLAB_ROSLZ4_LIB AND GHOSTLAB_ROSLZ4_INCLUDE AND BZip2_FOUND
     AND GHOSTLAB_ROSBAG_INCLUDE AND GHOSTLAB_PLUGINLIB_INCLUDE AND GHOSTLAB_CLASS_LOADER_INCLUDE
     AND GHOSTLAB_RCPPUTILS_INCLUDE AND GHOSTLAB_RCUTILS_INCLUDE AND GHOSTLAB_AMENT_INDEX_INCLUDE)
    set(_ghostlab_ros_found ON)
  endif()
endif()

option(GHOSTLAB_WITH_ROS "Build ROS 1 bag import/export and live topics" ${_ghostlab_ros_found})
if(GHOSTLAB_WITH_ROS AND NOT _ghostlab_ros_found)
  message(FATAL_ERROR "GHOSTLAB_WITH_ROS is ON but ROS 1 was not found; install libroscpp-dev "
    "librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev "
    "libtf2-msgs-dev libstd-msgs-dev pluginlib-dev libclass-loader-dev librcpputils-dev "
    "librcutils-dev libament-index-cpp-dev libroslz4-dev libbz2-dev, or configure with -DGHOSTLAB_WITH_ROS=OFF")
endif()

if(GHOSTLAB_WITH_ROS)
  message(STATUS "GhostLab: ROS 1 support ON (roscpp ${GHOSTLAB_ROS1_roscpp_VERSION})")
  file(GLOB GHOSTLAB_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/Ros*.cpp)
  list(FILTER GHOSTLAB_ROS_SOURCES INCLUDE REGEX "/Ros(BagCheck|BagLog|BagSource|BagWriter|LiveSource)\\.cpp$")
  target_sources(ghostlab_io PRIVATE ${GHOSTLAB_ROS_SOURCES})
  # rosbag_storage as one target: ghostlab_io's, and the bag fuzz target's (which keeps one
  # rosbag::Bag for its whole run, tests/fuzz/targets/RosBagFuzz.cpp).
  add_library(ghostlab_rosbag_storage INTERFACE)
  target_include_directories(ghostlab_rosbag_storage SYSTEM INTERFACE ${GHOSTLAB_ROSBAG_INCLUDE} ${GHOSTLAB_ROSLZ4_INCLUDE}
    ${GHOSTLAB_PLUGINLIB_INCLUDE} ${GHOSTLAB_CLASS_LOADER_INCLUDE} ${GHOSTLAB_RCPPUTILS_INCLUDE}
    ${GHOSTLAB_RCUTILS_INCLUDE} ${GHOSTLAB_AMENT_INDEX_INCLUDE})
  target_link_libraries(ghostlab_rosbag_storage INTERFACE PkgConfig::GHOSTLAB_ROS1
    ${GHOSTLAB_ROSBAG_STORAGE_LIB} ${GHOSTLAB_CONSOLE_BRIDGE_LIB} ${GHOSTLAB_ROSLZ4_LIB} BZip2::BZip2)
  target_link_libraries(ghostlab_io PRIVATE ghostlab_rosbag_storage)
  # Seen by everything linking ghostlab_io (app commands, tests) to compile ROS-only code.
  target_compile_definitions(ghostlab_io PUBLIC GHOSTLAB_WITH_ROS=1)
else()
  message(STATUS "GhostLab: ROS 1 support OFF")
endif()
