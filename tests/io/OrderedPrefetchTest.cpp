// OrderedPrefetch: results in job order whatever order the workers finish in, never more
// than the window ahead of the consumer, a job's exception in its turn, buffers reused
// from the pool, and a consumer that stops early.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <set>
#include <thread>

#include "io/ros2/OrderedPrefetch.h"

using ghostlab::io::ros2::OrderedPrefetch;
using Buffer = OrderedPrefetch::Buffer;

namespace {

/// Job k writes k's bytes; odd jobs sleep a little so workers finish out of order.
std::shared_ptr<const Buffer> writeIndex(std::size_t k, const std::shared_ptr<Buffer>& out, Buffer&) {
  if (k % 2 == 1) std::this_thread::sleep_for(std::chrono::microseconds(300));
  out->assign(8, std::uint8_t(k));
  return out;
}

/// Waits (up to 10 s, for a loaded machine) until `n` jobs have started.
void awaitStarted(const std::atomic<std::size_t>& started, std::size_t n) {
  for (int i = 0; i < 10000 && started.load() < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace

TEST(OrderedPrefetch, HandsResultsBackInJobOrder) {
  auto pool = std::make_shared<OrderedPrefetch::Pool>(16);
  OrderedPrefetch p(40, writeIndex, nullptr, 3, 4, pool);
  for (std::size_t k = 0; k < 40; ++k) {
    auto b = p.take();
    ASSERT_TRUE(b);
    ASSERT_EQ(b->size(), 8u);
    EXPECT_EQ((*b)[0], std::uint8_t(k)) << "job " << k;
  }
  EXPECT_EQ(p.take(), nullptr);
}

TEST(OrderedPrefetch, StaysWithinTheWindow) {
  std::atomic<std::size_t> started{0};
  auto pool = std::make_shared<OrderedPrefetch::Pool>(16);
  OrderedPrefetch p(
      20,
      [&](std::size_t k, const std::shared_ptr<Buffer>& out, Buffer& s) {
        ++started;
        return writeIndex(k, out, s);
      },
      nullptr, 3, 3, pool);
  awaitStarted(started, 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(started.load(), 3u);  // the window, however long the consumer waits
  p.take();
  awaitStarted(started, 4);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(started.load(), 4u);
}

TEST(OrderedPrefetch, RethrowsAJobsErrorInItsTurn) {
  auto pool = std::make_shared<OrderedPrefetch::Pool>(16);
  OrderedPrefetch p(
      6,
      [](std::size_t k, const std::shared_ptr<Buffer>& out, Buffer& s) {
        if (k == 3) throw std::runtime_error("chunk 3 is damaged");
        return writeIndex(k, out, s);
      },
      nullptr, 2, 4, pool);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ((*p.take())[0], std::uint8_t(k));
  try {
    p.take();
    FAIL() << "job 3's error was not rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chunk 3 is damaged");
  }
  EXPECT_EQ((*p.take())[0], 4u);  // the jobs after it still ran
}

TEST(OrderedPrefetch, ReusesPooledBuffersSizedByTheHint) {
  auto pool = std::make_shared<OrderedPrefetch::Pool>(16);
  std::set<const Buffer*> seen;
  {
    OrderedPrefetch p(
        50,
        [](std::size_t k, const std::shared_ptr<Buffer>& out, Buffer& scratch) {
          EXPECT_GE(out->capacity(), 4096u);  // reserved on the consumer's thread
          EXPECT_GE(scratch.capacity(), 512u);
          out->assign(4096, std::uint8_t(k));
          return std::shared_ptr<const Buffer>(out);
        },
        [](std::size_t) { return OrderedPrefetch::Sizes{4096, 512}; }, 2, 4, pool);
    for (std::size_t k = 0; k < 50; ++k) seen.insert(p.take().get());  // each dropped at once
  }
  // The window's results and scratch, a few more in flight: never one buffer per job.
  EXPECT_LE(seen.size(), 12u);
}

TEST(OrderedPrefetch, AConsumerThatStopsEarlyStopsTheWorkers) {
  std::atomic<std::size_t> ran{0};
  auto pool = std::make_shared<OrderedPrefetch::Pool>(16);
  {
    OrderedPrefetch p(
        1000,
        [&](std::size_t k, const std::shared_ptr<Buffer>& out, Buffer& s) {
          ++ran;
          return writeIndex(k, out, s);
        },
        nullptr, 2, 4, pool);
    p.take();
  }  // destroyed with 999 results not taken
  EXPECT_LE(ran.load(), 6u);
}

TEST(OrderedPrefetch, NoJobsNoThreads) {
  auto pool = std::make_shared<OrderedPrefetch::Pool>(4);
  OrderedPrefetch p(0, writeIndex, nullptr, 2, 4, pool);
  EXPECT_EQ(p.take(), nullptr);
}
