cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's exported VTK::mpi target needs MPI::MPI_C (DESIGN.md, "Facts measured").
project(ghostlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(GHOSTLAB_WITH_UI "Build the VTK/ImGui viewer and offscreen renderer" ON)
option(GHOSTLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GHOSTLAB_BUILD_BENCH "Build the Google Benchmark suite behind `ghostlab bench`" ON)

# Sanitizer builds (CMakePresets.json: asan, tsan, fuzz). "address" is ASan + UBSan, any
# undefined behaviour fatal; "thread" is TSan. tests/sanitizers/ holds their options files.
set(GHOSTLAB_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address (ASan + UBSan) or thread (TSan)")
set_property(CACHE GHOSTLAB_SANITIZE PROPERTY STRINGS "" address thread)
# Coverage-guided fuzz targets (tests/fuzz/): libFuzzer, so clang only.
option(GHOSTLAB_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(GHOSTLAB_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(GHOSTLAB_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT GHOSTLAB_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GHOSTLAB_SANITIZE is '${GHOSTLAB_SANITIZE}': use address, thread or nothing")
endif()
if(GHOSTLAB_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GHOSTLAB_BUILD_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or use `cmake --preset fuzz`")
  endif()
endif()
# The code a fuzz target reaches (core, io and the targets themselves) is instrumented for
# libFuzzer's coverage; only the fuzz targets link libFuzzer's main. The suites and the
# replays need none, and go without its compile time.
set(GHOSTLAB_FUZZ_COVERAGE $<$<BOOL:${GHOSTLAB_BUILD_FUZZ}>:-fsanitize=fuzzer-no-link>)
# A Release build compiles the libraries (core, io, ui) at CMake's -O3 and the app's own files
# (ghostlab-main: one file of option parsing and reporting per subcommand, calling into the
# libraries) at -O2, which g++ compiles in about three quarters of the time (cmd_eval.cpp:
# 19.5 s against 26.0 s). io and ui stay at -O3: with them at -O2, `ghostlab bench`'s
# ros2-import row read 75 to 76 ms in three runs against 45 to 74 ms at -O3 (a noisy shared
# machine, so not settled), and importing a log is what a user waits on.
set(GHOSTLAB_O2_IN_RELEASE $<$<CONFIG:Release>:-O2>)

add_compile_options(-Wall -Wextra)
# GCC 12 reports a false -Wrestrict inside libstdc++'s char_traits for string concatenation
# at -O3 (GCC bug 105329); it names no line of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where the built binary finds assets/ at run time (overridable with GHOSTLAB_ASSETS).
set(GHOSTLAB_SOURCE_ASSETS "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(core)
add_subdirectory(io)
if(GHOSTLAB_WITH_UI)
  add_subdirectory(ui)
endif()
# The fuzz preset builds no app: it is the fuzz targets and the core and io suites under
# ASan + UBSan (tests/fuzz/README.md); the asan preset builds the whole project under ASan.
if(NOT GHOSTLAB_BUILD_FUZZ)
  add_subdirectory(app)
endif()

if(GHOSTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
