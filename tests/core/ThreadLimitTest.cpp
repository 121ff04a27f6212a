// GHOSTLAB_THREADS (core/ThreadLimit.h): what it accepts, what it refuses, and that the limit
// reaches TBB and ends with the object that holds it.
#include "core/ThreadLimit.h"

#include <cstdlib>
#include <stdexcept>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

namespace {

// Sets GHOSTLAB_THREADS for one test and puts back what it was (ctest --preset tsan sets it).
class ThreadsVariable {
 public:
  explicit ThreadsVariable(const char* value) {
    if (const char* old = std::getenv("GHOSTLAB_THREADS")) old_ = old, hadOld_ = true;
    if (value) setenv("GHOSTLAB_THREADS", value, 1);
    else unsetenv("GHOSTLAB_THREADS");
  }
  ~ThreadsVariable() {
    if (hadOld_) setenv("GHOSTLAB_THREADS", old_.c_str(), 1);
    else unsetenv("GHOSTLAB_THREADS");
  }

 private:
  std::string old_;
  bool hadOld_ = false;
};

}  // namespace

TEST(ThreadLimit, UnsetOrEmptyMeansNoLimit) {
  {
    ThreadsVariable v(nullptr);
    EXPECT_EQ(ghostlab::threadLimitFromEnvironment(), 0);
  }
  ThreadsVariable v("");
  EXPECT_EQ(ghostlab::threadLimitFromEnvironment(), 0);
  EXPECT_EQ(ghostlab::limitThreads(0), nullptr);
}

TEST(ThreadLimit, ReadsAWholeNumber) {
  {
    ThreadsVariable v("1");
    EXPECT_EQ(ghostlab::threadLimitFromEnvironment(), 1);
  }
  ThreadsVariable v("12");
  EXPECT_EQ(ghostlab::threadLimitFromEnvironment(), 12);
}

TEST(ThreadLimit, RefusesWhatIsNotACountOfThreads) {
  for (const char* bad : {"0", "-1", "two", "2x", " 2", "5000", "99999999999"}) {
    ThreadsVariable v(bad);
    try {
      ghostlab::threadLimitFromEnvironment();
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("GHOSTLAB_THREADS is '") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(ThreadLimit, HoldsTbbToTheCountWhileItLives) {
  using tbb::global_control;
  const auto before = global_control::active_value(global_control::max_allowed_parallelism);
  {
    const auto limit = ghostlab::limitThreads(1);
    ASSERT_NE(limit, nullptr);
    EXPECT_EQ(global_control::active_value(global_control::max_allowed_parallelism), 1u);
  }
  EXPECT_EQ(global_control::active_value(global_control::max_allowed_parallelism), before);
}

TEST(ThreadLimit, OneThreadRunsTbbLoopsOnTheCallingThreadAlone) {
  const auto limit = ghostlab::limitThreads(1);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  tbb::parallel_for(0, 20000, [&](int) {
    std::lock_guard lock(mutex);
    threads.insert(std::this_thread::get_id());
  });
  ASSERT_EQ(threads.size(), 1u);
  EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
}
