# io: readers, writers and live sources. PCL is used for PCD/PLY; its headers stay in .cpp files.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
file(GLOB_RECURSE GHOSTLAB_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The ROS 1 transport (bags through rosbag_storage, live topics through roscpp) is built only
# when ROS 1 is found (io/ros/RosSupport.cmake); the rest of io/ros/ is plain C++ shared with
# the ROS 2 logs and always built.
list(FILTER GHOSTLAB_IO_SOURCES EXCLUDE REGEX "/io/ros/Ros(BagCheck|BagLog|BagSource|BagWriter|LiveSource)\\.cpp$")
add_library(ghostlab_io STATIC ${GHOSTLAB_IO_SOURCES})
target_compile_options(ghostlab_io PRIVATE ${GHOSTLAB_FUZZ_COVERAGE})
target_include_directories(ghostlab_io PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ghostlab_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ghostlab_io PRIVATE ${PCL_DEFINITIONS}
  GHOSTLAB_SOURCE_ASSETS="${GHOSTLAB_SOURCE_ASSETS}")
# urdfdom reads robots' URDF (bodies, sensor mounts) in io/ros/UrdfBody.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GHOSTLAB_URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml2)
target_link_libraries(ghostlab_io PUBLIC ghostlab_core nlohmann_json::nlohmann_json
  PRIVATE ${PCL_LIBRARIES} PkgConfig::GHOSTLAB_URDFDOM)

# ROS 2 logs (io/ros2/: MCAP, rosbag2 SQLite, CDR): plain C++ on Debian packages, always built.
pkg_check_modules(GHOSTLAB_ROS2_DEPS REQUIRED IMPORTED_TARGET libzstd liblz4 sqlite3 yaml-cpp libdeflate)
target_link_libraries(ghostlab_io PRIVATE PkgConfig::GHOSTLAB_ROS2_DEPS)
# The Foxglove WebSocket client (live ROS 2 robots through foxglove_bridge): websocketpp 0.8.2
# on standalone asio (libwebsocketpp-dev, libasio-dev; header-only). websocketpp 0.8.2 is not
# valid C++20 (template-ids on constructors), so that one file is compiled as C++17.
find_path(GHOSTLAB_WEBSOCKETPP_INCLUDE websocketpp/client.hpp REQUIRED)
find_path(GHOSTLAB_ASIO_INCLUDE asio.hpp REQUIRED)
find_package(Threads REQUIRED)
target_include_directories(ghostlab_io SYSTEM PRIVATE ${GHOSTLAB_WEBSOCKETPP_INCLUDE} ${GHOSTLAB_ASIO_INCLUDE})
target_link_libraries(ghostlab_io PRIVATE Threads::Threads)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ros2/FoxgloveClient.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

# ROS 1 bags and live topics (optional, detected at configure time).
include(${CMAKE_CURRENT_SOURCE_DIR}/ros/RosSupport.cmake)
