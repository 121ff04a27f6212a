// The main of every GoogleTest program (in place of gtest_main): GHOSTLAB_THREADS is honoured
// as by `ghostlab` itself (core/ThreadLimit.h), so `ctest --preset tsan`, which sets it to 1,
// runs TBB's loops on one thread while GhostLab's own threads still run in parallel.
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/ThreadLimit.h"

int main(int argc, char** argv) {
  std::unique_ptr<tbb::global_control> limit;
  try {
    limit = ghostlab::limitThreads(ghostlab::threadLimitFromEnvironment());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
