// appendAll with a point limit (the live window's intake): it stops after the frame that
// reaches the limit, and the frames left come with the next call, in order.
#include <gtest/gtest.h>

#include "io/FrameSource.h"

namespace ghostlab::io {
namespace {

/// Five frames of 100 points of one robot, frame k's points at x = k; more may come.
class FiveFrames : public FrameSource {
 public:
  FiveFrames() {
    Robot r;
    r.name = "only";
    robots_.push_back(r);
  }
  std::string name() const override { return "five"; }
  const std::vector<Robot>& robots() const override { return robots_; }
  bool done() const override { return false; }
  bool next(FrameData& out, PoseSource& how) override {
    if (k_ == 5) return false;
    out = {};
    out.meta.stamp = double(k_);
    for (int i = 0; i < 100; ++i) out.points.xyz.insert(out.points.xyz.end(), {float(k_), float(i), 0});
    how = PoseSource::AsGiven;
    ++k_;
    return true;
  }

 private:
  std::vector<Robot> robots_;
  int k_ = 0;
};

TEST(AppendLimit, StopsAfterTheFrameThatReachesTheLimit) {
  FiveFrames source;
  Session s;
  EXPECT_EQ(appendAll(source, s, nullptr, 250), 3u);  // 100, 200, then 300 >= 250
  EXPECT_EQ(s.pointCount(), 300u);
  EXPECT_EQ(appendAll(source, s, nullptr, 100), 1u);
  EXPECT_EQ(appendAll(source, s), 1u);  // no limit: the rest
  ASSERT_EQ(s.frames().size(), 5u);
  for (std::size_t f = 0; f < 5; ++f) EXPECT_EQ(s.cloud().xyz[3 * s.frames()[f].offset], float(f)) << f;
  EXPECT_EQ(appendAll(source, s, nullptr, 250), 0u);
}

}  // namespace
}  // namespace ghostlab::io
