#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "ui/jobs/JobRunner.h"

using namespace ghostlab;
using namespace ghostlab::ui;

TEST(GuiJobRunner, ResultIsAppliedOnThePollingThread) {
  JobRunner runner;
  std::vector<JobOutcome> outcomes;
  runner.setListener([&](const JobOutcome& o) { outcomes.push_back(o); });
  int value = 0;
  std::thread::id applyThread;
  runner.start("sum", [&](Progress& p) -> JobRunner::Apply {
    int s = 0;
    for (int i = 1; i <= 100; ++i) {
      s += i;
      p.step(i / 100.0);
    }
    return [&value, &applyThread, s] {
      value = s;
      applyThread = std::this_thread::get_id();
    };
  });
  EXPECT_EQ(runner.waitAll(), 1u);
  EXPECT_EQ(value, 5050);
  EXPECT_EQ(applyThread, std::this_thread::get_id());
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].status, JobStatus::Done);
  EXPECT_EQ(outcomes[0].title, "sum");
  EXPECT_FALSE(runner.busy());
}

TEST(GuiJobRunner, CancelStopsTheWorkAndSkipsApply) {
  JobRunner runner;
  std::vector<JobOutcome> outcomes;
  runner.setListener([&](const JobOutcome& o) { outcomes.push_back(o); });
  std::atomic<bool> started{false};
  bool applied = false;
  const auto id = runner.start("endless", [&](Progress& p) -> JobRunner::Apply {
    started = true;
    for (;;) {
      p.step(0.5);  // throws Cancelled once cancel() is called
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return [&] { applied = true; };
  });
  while (!started) std::this_thread::yield();
  ASSERT_EQ(runner.active().size(), 1u);
  EXPECT_EQ(runner.active()[0].id, id);
  runner.cancel(id);
  runner.waitAll();
  EXPECT_FALSE(applied);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].status, JobStatus::Cancelled);
}

TEST(GuiJobRunner, ErrorsAreReportedWithTheirMessage) {
  JobRunner runner;
  std::vector<JobOutcome> outcomes;
  runner.setListener([&](const JobOutcome& o) { outcomes.push_back(o); });
  runner.start("load bad.pcd", [](Progress&) -> JobRunner::Apply {
    throw std::runtime_error("bad.pcd: header has no FIELDS line");
  });
  runner.start("apply throws", [](Progress&) -> JobRunner::Apply {
    return [] { throw std::invalid_argument("result does not fit the session"); };
  });
  runner.waitAll();
  ASSERT_EQ(outcomes.size(), 2u);
  for (const auto& o : outcomes) {
    EXPECT_EQ(o.status, JobStatus::Failed);
    if (o.title == "load bad.pcd") EXPECT_EQ(o.error, "bad.pcd: header has no FIELDS line");
    else EXPECT_EQ(o.error, "result does not fit the session");
  }
}

TEST(GuiJobRunner, DestructorCancelsRunningJobs) {
  std::atomic<bool> sawCancel{false};
  {
    JobRunner runner;
    runner.start("long", [&](Progress& p) -> JobRunner::Apply {
      while (!p.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      sawCancel = true;
      return {};
    });
  }  // must not hang
  EXPECT_TRUE(sawCancel);
}
