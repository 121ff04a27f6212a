# core: the model and the algorithms. Eigen and TBB only: no UI, no file formats, no OpenGL.
file(GLOB_RECURSE GHOSTLAB_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ghostlab_core STATIC ${GHOSTLAB_CORE_SOURCES})
target_include_directories(ghostlab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ghostlab_core PUBLIC Eigen3::Eigen TBB::tbb Threads::Threads)
