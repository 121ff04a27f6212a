// "Apply localization" in the Map tab, through the real Viewer: a pointer click on the
// button localizes a mirror-team session (cooperative) in a job, MapBinding applies it on
// the UI thread once no job reads the session, every frame moves to its localized pose,
// the fused cloud is re-registered from the kept sensor-frame points and the view follows.
// Measured (seed 2, 8 stops): mean pose error per robot 0.146 / 0.094 / 0.203 / 0.096 m
// before (the session's filtered odometry), 0.048 / 0.020 / 0.013 / 0.023 m after; the points
// moved 0.26 m on average; about 156 K of the 1.5 M pixels changed. The bounds (half the
// error, under 0.08 m, points moved over 0.05 m, over 2 % of the pixels) leave room for the
// renderer and the numerics without passing a no-op.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ViewerClicks.h"
#include "core/mapping/CooperativeLocalizer.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "tests/ui/SnapshotCompare.h"
#include "ui/state/InputEvent.h"
#include "ui/app/MapBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

using snapshot::differingPixels;

constexpr int kStops = 8;  // of mirror-team's 20: the same team and room, a cheaper run

Session mirrorTeam() {
  sim::ScenarioSpec spec = io::loadScenario("mirror-team");
  spec.maxFramesPerRobot = kStops;
  return sim::simulate(spec, 2);
}

/// Mean distance of each robot's frame estimates from the truth, its first frame (the
/// localizer's anchor) left out.
std::vector<double> meanErrorPerRobot(const Session& s) {
  std::vector<double> sum(s.robots.size(), 0.0);
  std::vector<int> n(s.robots.size(), 0), seen(s.robots.size(), 0);
  for (const Frame& f : s.frames()) {
    const std::size_t r = std::size_t(f.meta.robot);
    if (seen[r]++ == 0 || !f.meta.truth) continue;
    sum[r] += f.meta.estimate.distanceTo(*f.meta.truth);
    ++n[r];
  }
  for (std::size_t r = 0; r < sum.size(); ++r) sum[r] /= std::max(1, n[r]);
  return sum;
}

/// Clicks the button `label` on the last row drawn in the right panel (where the Map tab
/// ends with its localization row).
bool clickLastRowButton(Viewer& v, const char* label) {
  const ImGuiWindow* w = ImGui::FindWindowByName("##right");
  if (!w) return false;
  const float rowY = w->DC.CursorMaxPos.y - 0.5f * ImGui::GetFrameHeight();
  return clicks::clickHovered(v, *w, clicks::buttonIdsInTabs(label), rowY, {0.0f, -6.0f, 6.0f, -12.0f, 12.0f}, 12.0f);
}

}  // namespace

TEST(MapApplyLocalization, ClickingTheButtonMovesTheFramesAndReRegistersTheCloud) {
  auto backend = makeBackend("osmesa", 1280, 1200);  // tall enough for the whole Map tab
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return mirrorTeam(); };
  o.recentFile = "-";
  o.synchronousJobs = true;
  AppState st;
  st.rightTab = RightTab::Map;
  Viewer v(*backend, o, st);
  v.open("mirror-team");
  v.waitForJobs();
  for (int i = 0; i < 3; ++i) v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  ASSERT_EQ(s.frames().size(), std::size_t(4 * kStops));
  const std::vector<double> before = meanErrorPerRobot(s);
  const std::vector<float> xyzBefore = s.cloud().xyz;
  const RgbaImage imageBefore = v.capture();
  ASSERT_FALSE(v.map().tab.report);

  // mirror-team's square room is ambiguous at the first stop without the true starts (see
  // tests/io/LocalizationMirrorTeamTest.cpp); this test is about applying, so it borrows them.
  v.map().tab.anchoring = 1;
  v.frame({}, 0.1);
  ASSERT_TRUE(clickLastRowButton(v, "Apply localization"));
  for (int i = 0; i < 4; ++i) v.frame({}, 0.1);
  v.waitForJobs();
  v.frame({}, 0.1);

  // The tab holds the cooperative report it applied.
  const MapTab& tab = v.map().tab;
  ASSERT_TRUE(tab.report);
  EXPECT_EQ(tab.report->mode, LocalizationMode::Cooperative);
  EXPECT_EQ(tab.report->evaluated, std::size_t(4 * (kStops - 1)));
  EXPECT_EQ(tab.message.rfind("localization applied to 32 scans (cooperative)", 0), 0u) << tab.message;

  // Every frame sits at its localized pose.
  ASSERT_EQ(tab.report->scans.size(), s.frames().size());
  for (const ScanLocalization& sc : tab.report->scans) {
    const Pose2& e = s.frames()[sc.frame].meta.estimate;
    EXPECT_DOUBLE_EQ(e.x, sc.pose.x);
    EXPECT_DOUBLE_EQ(e.y, sc.pose.y);
    EXPECT_DOUBLE_EQ(e.theta, sc.pose.theta);
  }
  // Each robot's pose error drops, to the localizer's few centimetres.
  const std::vector<double> after = meanErrorPerRobot(s);
  double afterSum = 0;
  for (std::size_t r = 0; r < after.size(); ++r) {
    std::printf("robot %zu: mean pose error %.3f m before, %.3f m after\n", r, before[r], after[r]);
    EXPECT_LT(after[r], 0.5 * before[r]) << "robot " << r;
    EXPECT_LT(after[r], 0.08) << "robot " << r;
    afterSum += after[r];
  }
  // Equal counts per robot: the mean of the robots' means is the report's mean.
  EXPECT_NEAR(afterSum / double(after.size()), tab.report->meanPositionError, 1e-9);

  // The cloud moved with the frames: every point is its sensor-frame point under the
  // frame's new sensor pose, and the points moved by the size of the pose corrections.
  ASSERT_EQ(s.cloud().xyz.size(), xyzBefore.size());
  double moved = 0, worst = 0;
  for (const Frame& f : s.frames()) {
    const Eigen::Isometry3d sensor = f.meta.estimate.toIsometry() * s.robots[std::size_t(f.meta.robot)].mount;
    for (std::size_t i = 0; i < f.count; ++i) {
      const Eigen::Vector3d local(f.localXyz[3 * i], f.localXyz[3 * i + 1], f.localXyz[3 * i + 2]);
      const Eigen::Vector3f p = s.cloud().point(f.offset + i);
      worst = std::max(worst, (sensor * local - p.cast<double>()).norm());
      const std::size_t k = 3 * (f.offset + i);
      moved += std::hypot(xyzBefore[k] - p.x(), xyzBefore[k + 1] - p.y());
    }
  }
  EXPECT_LT(worst, 1e-4);
  const double meanMoved = moved / double(s.pointCount());
  std::printf("points moved by %.3f m on average\n", meanMoved);
  EXPECT_GT(meanMoved, 0.05);

  // The view followed: the 3-D view drawn now differs from the one before.
  const std::size_t changed = differingPixels(imageBefore, v.capture());
  std::printf("%zu pixels changed\n", changed);
  EXPECT_GT(changed, std::size_t(1280 * 1200 / 50));
}
