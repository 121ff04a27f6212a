# app: `ghostlab`, a launcher (app/launcher/: it sets malloc's tunables and runs
# ghostlab-main), and ghostlab-main, the GUI and every subcommand. Each subcommand is one
# file that registers itself.
file(GLOB GHOSTLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Files that need the render layer are left out of a build without the UI.
if(NOT GHOSTLAB_WITH_UI)
  list(REMOVE_ITEM GHOSTLAB_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp)
endif()
add_executable(ghostlab_main ${GHOSTLAB_APP_SOURCES})
set_target_properties(ghostlab_main PROPERTIES OUTPUT_NAME ghostlab-main)
target_compile_options(ghostlab_main PRIVATE ${GHOSTLAB_O2_IN_RELEASE})
target_link_libraries(ghostlab_main PRIVATE ghostlab_io CLI11::CLI11)
if(GHOSTLAB_WITH_UI)
  target_link_libraries(ghostlab_main PRIVATE ghostlab_ui)
  target_compile_definitions(ghostlab_main PRIVATE GHOSTLAB_WITH_UI=1)
endif()

add_executable(ghostlab ${CMAKE_CURRENT_SOURCE_DIR}/launcher/Launcher.cpp ${CMAKE_CURRENT_SOURCE_DIR}/HugePages.cpp)
target_include_directories(ghostlab PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(ghostlab ghostlab_main)  # building `ghostlab` builds what it runs

# `ghostlab bench` runs `ghostlab-bench`, built beside it from every app/bench/*.cpp
# (Google Benchmark; each engineer adds a file). It is a program of its own because the
# peers it measures against (PCL's filters and segmentation, OctoMap) and Google Benchmark
# are 10 libraries that pull in 11 more: linked into ghostlab-main they cost every run of
# it, the GUI's included, about 130 ms of dynamic linking per start and 35 MB resident.
if(GHOSTLAB_BUILD_BENCH)
  file(GLOB GHOSTLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(NOT GHOSTLAB_WITH_UI)
    foreach(f UiBench.cpp RenderBench.cpp LiveUiBench.cpp FoxgloveLiveBench.cpp DrawFloorBench.cpp LabelReviewBench.cpp)
      list(REMOVE_ITEM GHOSTLAB_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench/${f})
    endforeach()
  endif()
  add_executable(ghostlab_bench ${GHOSTLAB_BENCH_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/HugePages.cpp)
  set_target_properties(ghostlab_bench PROPERTIES OUTPUT_NAME ghostlab-bench)
  find_package(benchmark REQUIRED)
  find_package(PCL 1.13 REQUIRED COMPONENTS common filters sample_consensus segmentation)
  find_package(octomap REQUIRED)
  # PCL and OctoMap headers stay inside app/bench/*.cpp.
  target_include_directories(ghostlab_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
  target_compile_definitions(ghostlab_bench PRIVATE ${PCL_DEFINITIONS}
    GHOSTLAB_NODE_TOOLS="${PROJECT_SOURCE_DIR}/tests/node")  # the reference Foxglove server, for the live rows
  target_link_libraries(ghostlab_bench PRIVATE ghostlab_io CLI11::CLI11 nlohmann_json::nlohmann_json
    benchmark::benchmark ${PCL_LIBRARIES} ${OCTOMAP_LIBRARIES})
  if(GHOSTLAB_WITH_UI)
    target_link_libraries(ghostlab_bench PRIVATE ghostlab_ui)
    target_compile_definitions(ghostlab_bench PRIVATE GHOSTLAB_WITH_UI=1)
  endif()
  target_compile_definitions(ghostlab_main PRIVATE GHOSTLAB_BUILD_BENCH=1)
  add_dependencies(ghostlab ghostlab_bench)
endif()
