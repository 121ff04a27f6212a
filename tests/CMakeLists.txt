# One GoogleTest executable per layer; ctest runs every case (gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)

set(GHOSTLAB_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})

# Code that only tests (the suites, the fuzz replays, the corpus writer) is compiled at -O1
# in a Release build: what it tests is the libraries and the app, which keep their own flags
# (-O3, and -O2 for the app's files: the top CMakeLists.txt), and g++ 12 compiles a test file at -O1 in about half the time (Ros2Db3Test.cpp: 13.8 s
# against 25.7 s). CI builds on 2 cores.
set(GHOSTLAB_TEST_CODE_OPTIONS $<$<CONFIG:Release>:-O1>)

# The app the cases that run `ghostlab` start: none in the fuzz preset (GHOSTLAB_REQUIRE_APP).
if(TARGET ghostlab)
  set(_ghostlab_binary "$<TARGET_FILE:ghostlab>")
else()
  set(_ghostlab_binary "")
endif()

# Every test file is compiled in a unity batch of 8. A new file that fails to compile only in
# its batch (a redefinition, an ambiguous name) puts its helpers and using-directives in a
# namespace named for the file, as io/AutosaveTest.cpp does.

function(ghostlab_test_suite name)
  cmake_parse_arguments(S "" "" "SOURCES;LIBS" ${ARGN})
  # TestMain.cpp in place of gtest_main: it honours GHOSTLAB_THREADS (core/ThreadLimit.h).
  add_executable(${name} ${S_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/TestMain.cpp)
  target_link_libraries(${name} PRIVATE ${S_LIBS} GTest::gtest GTest::gmock)
  target_compile_options(${name} PRIVATE ${GHOSTLAB_TEST_CODE_OPTIONS})
  # A unity build: 8 files to a translation unit, so gtest's, Eigen's and nlohmann's headers
  # are parsed once for the 8 (a test file spends half its compile time on headers).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # g++ takes a file #included into a batch for a header, and warns that a test's fixture
  # "has a base whose type uses the anonymous namespace" (-Wsubobject-linkage): true of a
  # header, not of a test file.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  target_compile_definitions(${name} PRIVATE
    GHOSTLAB_TEST_DATA="${GHOSTLAB_TEST_DATA}"
    GHOSTLAB_BINARY="${_ghostlab_binary}")
  # Each case is labelled with its suite's name (ctest -L io_tests; the fuzz preset runs core and io).
  # Under TSan the cases are listed when ctest runs, with the preset's TSAN_OPTIONS (the
  # suppressions for libraries we do not build), not by the build without them.
  if(GHOSTLAB_SANITIZE STREQUAL "thread")
    set(_discovery DISCOVERY_MODE PRE_TEST)
  else()
    set(_discovery "")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 ${_discovery} PROPERTIES TIMEOUT 600 LABELS ${name})
endfunction()

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
ghostlab_test_suite(core_tests SOURCES ${CORE_TEST_SOURCES} LIBS ghostlab_core)

file(GLOB IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
if(IO_TEST_SOURCES)
  ghostlab_test_suite(io_tests SOURCES ${IO_TEST_SOURCES} LIBS ghostlab_io)
  # io tests write their fixture clouds with PCL itself (binary_compressed, PLY), so the
  # readers are checked against files they did not write.
  find_package(PCL 1.13 REQUIRED COMPONENTS common io)
  target_include_directories(io_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(io_tests PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(io_tests PRIVATE ${PCL_LIBRARIES})
endif()

file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
# (The fuzz preset runs the core and io suites under the sanitizers: it builds no app suite.)
if(APP_TEST_SOURCES AND NOT GHOSTLAB_BUILD_FUZZ)
  ghostlab_test_suite(app_tests SOURCES ${APP_TEST_SOURCES} LIBS ghostlab_io)
  add_dependencies(app_tests ghostlab)  # (and through it ghostlab-main and ghostlab-bench)
  if(GHOSTLAB_BUILD_BENCH)  # (the sanitizer presets build none)
    target_compile_definitions(app_tests PRIVATE GHOSTLAB_HAS_BENCH=1)
  endif()
endif()

if(GHOSTLAB_WITH_UI)
  file(GLOB UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
  if(UI_TEST_SOURCES)
    ghostlab_test_suite(ui_tests SOURCES ${UI_TEST_SOURCES} LIBS ghostlab_ui)
    add_dependencies(ui_tests ghostlab)
    # The snapshot fixtures (tests/ui/SnapshotFixtures) are clouds PCL's own writers make.
    find_package(PCL 1.13 REQUIRED COMPONENTS common io)
    target_include_directories(ui_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(ui_tests PRIVATE ${PCL_DEFINITIONS})
    target_link_libraries(ui_tests PRIVATE ${PCL_LIBRARIES})
  endif()
endif()
add_subdirectory(fuzz)
