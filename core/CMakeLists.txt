# core: the model and the algorithms. Eigen and TBB only: no UI, no file formats, no OpenGL.
# Ceres (Debian's libceres-dev, with glog) solves the team pose graph; it is private to core
# and included by core/mapping/TeamPoseGraph.cpp alone.
file(GLOB_RECURSE GHOSTLAB_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ghostlab_core STATIC ${GHOSTLAB_CORE_SOURCES})
target_compile_options(ghostlab_core PRIVATE ${GHOSTLAB_FUZZ_COVERAGE})
target_include_directories(ghostlab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ghostlab_core PUBLIC Eigen3::Eigen TBB::tbb Threads::Threads)
find_package(Ceres REQUIRED)
target_link_libraries(ghostlab_core PRIVATE Ceres::ceres)
