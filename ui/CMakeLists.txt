# ui: VTK scene, ImGui panels, tools, render backends (GLFW window, OSMesa, EGL).
file(GLOB_RECURSE GHOSTLAB_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(GHOSTLAB_UI_SOURCES)
  add_library(ghostlab_ui STATIC ${GHOSTLAB_UI_SOURCES})
else()
  add_library(ghostlab_ui INTERFACE)
endif()
