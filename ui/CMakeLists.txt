# ui: VTK scene, ImGui panels, tools, render backends (GLFW window, OSMesa, EGL).
# Every ui/**/*.cpp is part of ghostlab_ui; adding a file needs no edit here.
# VTK, GL, EGL, OSMesa and ImGui headers stay in .cpp files (pimpl): they are slow to compile.
# Folders include one way, from the top down: app -> panels -> tools -> state -> scene ->
# render, colour, timeline, jobs, lod (state: the plain data panels and tools share with the
# window: AppState, LogBook, InputEvent, Shortcuts, VisiblePoints). tests/ui/IncludeLayersTest
# checks it.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingUI
  InteractionStyle InteractionWidgets
  ImagingCore IOImage)
find_package(PkgConfig REQUIRED)
# libimgui-dev ships libimgui.a with the GLFW, OpenGL2 and OpenGL3 backends; --static adds -lstb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET GLOBAL glfw3)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET GLOBAL egl)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --static --libs imgui
  OUTPUT_VARIABLE GHOSTLAB_IMGUI_STATIC_LIBS OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(GHOSTLAB_IMGUI_STATIC_LIBS UNIX_COMMAND "${GHOSTLAB_IMGUI_STATIC_LIBS}")

file(GLOB_RECURSE GHOSTLAB_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ghostlab_ui STATIC ${GHOSTLAB_UI_SOURCES})
target_include_directories(ghostlab_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ghostlab_ui SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS})
# libOSMesa must come before libGL on the link line: VTK's GLEW loads GL through GLX, and
# the OSMesa backend answers glXGetProcAddress itself (ui/render/OsmesaBackend.cpp).
target_link_libraries(ghostlab_ui
  PUBLIC ghostlab_io
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL
          ${VTK_LIBRARIES}
          ${GHOSTLAB_IMGUI_STATIC_LIBS} PkgConfig::GLFW3 OpenGL::GL ${CMAKE_DL_LIBS})
vtk_module_autoinit(TARGETS ghostlab_ui MODULES ${VTK_LIBRARIES})
# The executable must export these two so VTK's GLEW (a shared library) calls ours.
target_link_options(ghostlab_ui INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB")
