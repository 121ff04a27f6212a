# Fuzz targets: one per reader of outside input (tests/fuzz/README.md). Each targets/*.cpp
# defines LLVMFuzzerTestOneInput. Built two ways:
# - with GHOSTLAB_BUILD_FUZZ (clang, `cmake --preset fuzz`): fuzz_<name>, a libFuzzer
#   program under ASan + UBSan, and a ctest smoke per target (a fixed budget from its seed
#   corpus, which ghostlab-fuzz-corpus writes from the simulator);
# - always: fuzz_regressions, a GoogleTest program that runs every target on the inputs
#   kept in regressions/<name>/ (each a finding that was fixed) and on the seed corpus.

# name source [extra sources...]
set(GHOSTLAB_FUZZ_TARGETS
  "pcd PcdFuzz.cpp"
  "ply PlyFuzz.cpp"
  "session_manifest SessionManifestFuzz.cpp"
  "label_kitti LabelKittiFuzz.cpp"
  "label_pcd LabelPcdFuzz.cpp"
  "scenario_json ScenarioJsonFuzz.cpp"
  "filter_params FilterParamsFuzz.cpp"
  "label_classes LabelClassesFuzz.cpp"
  "label_sidecar LabelSidecarFuzz.cpp"
  "ui_state UiStateFuzz.cpp"
  "input_recording InputRecordingFuzz.cpp"
  "kth_scan KthScanFuzz.cpp"
  "pointcloud2 PointCloud2Fuzz.cpp"
  "cdr_message CdrMessageFuzz.cpp"
  "mcap McapFuzz.cpp"
  "foxglove_frame FoxgloveFrameFuzz.cpp"
  "rosbag2 Rosbag2Fuzz.cpp"
  "ros_config RosConfigFuzz.cpp")
if(GHOSTLAB_WITH_ROS)
  list(APPEND GHOSTLAB_FUZZ_TARGETS "ros_bag RosBagFuzz.cpp")
endif()

# The UI state and the input recordings are plain C++ inside ui/: compiled in here, so the
# targets need neither VTK nor a UI build.
set(GHOSTLAB_FUZZ_UI_SOURCES
  ${PROJECT_SOURCE_DIR}/ui/state/AppState.cpp
  ${PROJECT_SOURCE_DIR}/ui/scene/CameraPose.cpp
  ${PROJECT_SOURCE_DIR}/ui/app/InputRecording.cpp)
add_library(ghostlab_fuzz_ui STATIC ${GHOSTLAB_FUZZ_UI_SOURCES})
target_include_directories(ghostlab_fuzz_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ghostlab_fuzz_ui PRIVATE ${GHOSTLAB_FUZZ_COVERAGE} ${GHOSTLAB_TEST_CODE_OPTIONS})
target_link_libraries(ghostlab_fuzz_ui PUBLIC ghostlab_io)

find_package(PCL 1.13 REQUIRED COMPONENTS common io)
add_executable(ghostlab_fuzz_corpus CorpusWriter.cpp)
set_target_properties(ghostlab_fuzz_corpus PROPERTIES OUTPUT_NAME ghostlab-fuzz-corpus)
target_compile_options(ghostlab_fuzz_corpus PRIVATE ${GHOSTLAB_TEST_CODE_OPTIONS})
target_include_directories(ghostlab_fuzz_corpus SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ghostlab_fuzz_corpus PRIVATE ${PCL_DEFINITIONS}
  GHOSTLAB_SOURCE_ASSETS="${GHOSTLAB_SOURCE_ASSETS}" $<$<BOOL:${GHOSTLAB_WITH_ROS}>:GHOSTLAB_WITH_ROS>)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GHOSTLAB_FUZZ_ZSTD REQUIRED IMPORTED_TARGET libzstd)  # the rosbag2 seeds' MESSAGE frames
target_link_libraries(ghostlab_fuzz_corpus PRIVATE ghostlab_fuzz_ui ${PCL_LIBRARIES} PkgConfig::GHOSTLAB_FUZZ_ZSTD)

set(GHOSTLAB_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
# The CI smoke's budget per target. In 10 s under ASan each target reads its seeds and kept
# findings (1 to 15 seeds, 0 to 9 findings) and then about 2,000 mutations of them (the bag
# and MCAP targets) to 200,000 (CDR): enough to catch a reader broken on its seeds or near
# them. A long run, to find new bugs, is tests/fuzz/README.md's hour.
set(GHOSTLAB_FUZZ_SMOKE_SECONDS 10 CACHE STRING "Seconds of fuzzing per target in the fuzz-smoke tests")
set(_regression_sources "")
set(_target_list "")
foreach(entry ${GHOSTLAB_FUZZ_TARGETS})
  separate_arguments(entry)
  list(GET entry 0 name)
  list(GET entry 1 source)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/targets/${source})
  # In fuzz_regressions each target's entry point gets a name of its own.
  set(copy ${CMAKE_CURRENT_BINARY_DIR}/regression/${name}.cpp)
  file(WRITE ${copy}.in "#define LLVMFuzzerTestOneInput ghostlab_fuzz_${name}\n#include \"${source}\"\n")
  configure_file(${copy}.in ${copy} COPYONLY)
  list(APPEND _regression_sources ${copy})
  string(APPEND _target_list "GHOSTLAB_FUZZ_TARGET(${name})\n")
  if(GHOSTLAB_BUILD_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_link_libraries(fuzz_${name} PRIVATE ghostlab_fuzz_ui)
    target_compile_options(fuzz_${name} PRIVATE ${GHOSTLAB_FUZZ_COVERAGE})
    if(name STREQUAL "ros_bag")
      target_link_libraries(fuzz_${name} PRIVATE ghostlab_rosbag_storage)  # its one kept rosbag::Bag
    endif()
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
      set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
    else()
      set(dict "")
    endif()
    # The smoke: GHOSTLAB_FUZZ_SMOKE_SECONDS of fuzzing from the seed corpus (and the kept
    # regressions), into a scratch corpus so the seeds stay as written. Any finding fails the test.
    add_test(NAME fuzz-smoke/${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}>
        ${GHOSTLAB_FUZZ_CORPUS}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
        ${GHOSTLAB_FUZZ_SMOKE_SECONDS} ${dict})
    set_tests_properties(fuzz-smoke/${name} PROPERTIES FIXTURES_REQUIRED fuzz-corpus TIMEOUT 300 LABELS fuzz)
  endif()
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/FuzzTargets.inc.in "${_target_list}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/FuzzTargets.inc.in ${CMAKE_CURRENT_BINARY_DIR}/FuzzTargets.inc COPYONLY)

add_executable(fuzz_regressions FuzzRegressionTest.cpp ${_regression_sources} ${PROJECT_SOURCE_DIR}/tests/TestMain.cpp)
target_include_directories(fuzz_regressions PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(fuzz_regressions PRIVATE ${GHOSTLAB_TEST_CODE_OPTIONS})
target_link_libraries(fuzz_regressions PRIVATE ghostlab_fuzz_ui GTest::gtest)
if(GHOSTLAB_WITH_ROS)
  target_link_libraries(fuzz_regressions PRIVATE ghostlab_rosbag_storage)
endif()
target_compile_definitions(fuzz_regressions PRIVATE
  GHOSTLAB_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions"
  GHOSTLAB_FUZZ_CORPUS="${GHOSTLAB_FUZZ_CORPUS}")
# (Under TSan listed when ctest runs, with the preset's suppressions: tests/CMakeLists.txt.)
if(GHOSTLAB_SANITIZE STREQUAL "thread")
  set(_discovery DISCOVERY_MODE PRE_TEST)
else()
  set(_discovery "")
endif()
gtest_discover_tests(fuzz_regressions DISCOVERY_TIMEOUT 120 ${_discovery} PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED fuzz-corpus LABELS fuzz)

# The seed corpus, written once per test run from the simulator.
add_test(NAME fuzz-corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh $<TARGET_FILE:ghostlab_fuzz_corpus> ${GHOSTLAB_FUZZ_CORPUS})
set_tests_properties(fuzz-corpus PROPERTIES FIXTURES_SETUP fuzz-corpus TIMEOUT 300 LABELS fuzz)
