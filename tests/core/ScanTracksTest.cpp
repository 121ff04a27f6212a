// Robots told apart without ids: the scans of family members, stripped of their robot,
// go back to their robots by pose continuity.
#include <gtest/gtest.h>

#include "core/analysis/UnnamedLog.h"
#include "core/fusion/ScanTracks.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"

namespace ghostlab {
namespace {

TEST(ScanTracks, AgreementMatchesOneToOne) {
  EXPECT_DOUBLE_EQ(trackAgreement({0, 1, 0, 1}, {5, 6, 5, 6}), 1.0);
  EXPECT_DOUBLE_EQ(trackAgreement({0, 0, 0, 0}, {5, 6, 5, 6}), 0.5);  // two robots read as one
  EXPECT_DOUBLE_EQ(trackAgreement({0, 1, 2, 3}, {5, 5, 5, 5}), 0.25);  // one robot split in four
}

TEST(ScanTracks, InterleavedRobotsOnCrossingLinesAreKeptApart) {
  // Two robots at the same height and tilt driving towards each other along x, 0.6 m apart
  // in y, their scans interleaved.
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> truth;
  for (int k = 0; k < 40; ++k)
    for (int r = 0; r < 2; ++r) {
      Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
      p.translation() = Eigen::Vector3d(r == 0 ? 0.05 * k : 2.0 - 0.05 * k, 0.6 * r, 0.4);
      if (r == 1) p.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      poses.push_back(p);
      truth.push_back(r);
    }
  const ScanTracks t = inferScanTracks(poses);
  EXPECT_EQ(t.robots, 2);
  EXPECT_DOUBLE_EQ(trackAgreement(t.robotOfScan, truth), 1.0);
}

// The target: >= 99 % of scans get their true robot on family members.
TEST(ScanTracks, FamilyMembersWithoutIdsGetTheirRobotsBack) {
  std::size_t scans = 0;
  double agreeing = 0;
  for (std::uint64_t seed : {3u, 5u, 11u, 12u, 14u, 16u}) {
    const sim::FamilyDraw d = sim::drawFamily(seed);
    const Session s = sim::simulate(d.spec, seed);
    ScanTracks tracks;
    const Session unnamed = asUnnamedLog(s, &tracks);
    const double a = trackAgreement(tracks.robotOfScan, robotOfFrames(s));
    EXPECT_GE(a, 0.99) << "seed " << seed;
    EXPECT_EQ(int(unnamed.robots.size()), tracks.robots);
    EXPECT_EQ(unnamed.pointCount(), s.pointCount());
    EXPECT_EQ(unnamed.truth().countGhosts(), s.truth().countGhosts());
    scans += s.frames().size();
    agreeing += a * double(s.frames().size());
  }
  EXPECT_GE(agreeing / double(scans), 0.99);
}

}  // namespace
}  // namespace ghostlab
