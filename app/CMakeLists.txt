# app: the `ghostlab` executable. Each subcommand is one file that registers itself.
file(GLOB GHOSTLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ghostlab ${GHOSTLAB_APP_SOURCES})
target_link_libraries(ghostlab PRIVATE ghostlab_io CLI11::CLI11)
if(GHOSTLAB_WITH_UI)
  target_link_libraries(ghostlab PRIVATE ghostlab_ui)
  target_compile_definitions(ghostlab PRIVATE GHOSTLAB_WITH_UI=1)
endif()
