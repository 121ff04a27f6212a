#include <gtest/gtest.h>

#include <cmath>

#include "core/metrics/FloorPlane.h"
#include "core/metrics/GhostCounts.h"
#include "core/metrics/PlaneFit.h"

using namespace ghostlab;

TEST(GhostCounts, MatchesHandComputedValues) {
  // 4 ghosts (3 removed), 6 static (1 removed), 2 unknown (1 removed).
  LabelLayer truth;
  truth.codes = {2, 2, 3, 3, 1, 1, 1, 1, 1, 1, 0, 0};
  const Mask keep = {0, 0, 0, 1, 0, 1, 1, 1, 1, 1, 0, 1};
  const GhostCounts c = countGhosts(truth, keep);
  EXPECT_EQ(c.points, 12u);
  EXPECT_EQ(c.removed, 5u);
  EXPECT_EQ(c.ghosts, 4u);
  EXPECT_EQ(c.ghostsRemoved, 3u);
  EXPECT_EQ(c.others, 6u);
  EXPECT_EQ(c.othersRemoved, 1u);
  EXPECT_EQ(c.unknown, 2u);
  EXPECT_DOUBLE_EQ(c.ghostsRemovedPct(), 75.0);
  EXPECT_DOUBLE_EQ(c.otherRemovedPct(), 100.0 / 6.0);
  EXPECT_DOUBLE_EQ(c.filteredPct(), 500.0 / 12.0);
  const double sa = 100.0 - 100.0 / 6.0, da = 75.0;
  EXPECT_DOUBLE_EQ(c.sa(), sa);
  EXPECT_DOUBLE_EQ(c.da(), da);
  EXPECT_DOUBLE_EQ(c.aa(), std::sqrt(sa * da));
  EXPECT_DOUBLE_EQ(c.ha(), 2 * sa * da / (sa + da));
  EXPECT_THROW(countGhosts(truth, Mask(3, 1)), std::invalid_argument);
}

TEST(GhostCounts, EmptyClassesGiveZeroPercent) {
  LabelLayer truth;
  truth.codes = {1, 1};
  const GhostCounts c = countGhosts(truth, Mask{1, 1});
  EXPECT_EQ(c.ghostsRemovedPct(), 0.0);
  EXPECT_EQ(c.sa(), 100.0);
  EXPECT_EQ(c.aa(), 0.0);
  EXPECT_EQ(c.ha(), 0.0);
}

namespace {
// A 4 m x 4 m floor sampled every 5 cm at z = 0, with a 30 x 30 cm bump of points at
// z = +8 mm and +9 mm (alternating) in its middle, and the same bump's mirror below the floor.
void floorWithBump(FusedCloud& c, LabelLayer& truth, float bumpSign) {
  auto add = [&](float x, float y, float z, LabelCode l) {
    c.xyz.insert(c.xyz.end(), {x, y, z});
    c.rgb.insert(c.rgb.end(), {0, 0, 0});
    c.intensity.push_back(0);
    truth.codes.push_back(l);
  };
  for (int i = 0; i <= 80; ++i)
    for (int j = 0; j <= 80; ++j) add(0.05f * float(i), 0.05f * float(j), 0.0f, label::kStatic);
  int k = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j, ++k)
      add(1.85f + 0.03f * float(i) + 0.01f, 1.85f + 0.03f * float(j) + 0.01f, bumpSign * (k % 2 ? 0.009f : 0.008f),
          label::ghostOf(1));
}
}  // namespace

TEST(FloorPlane, SignedErrorIsPositiveAboveThePlane) {
  FusedCloud c;
  LabelLayer truth;
  floorWithBump(c, truth, +1.0f);
  FloorPlaneParams p;
  const FloorPlaneStats st = measureFloorPlane(c, nullptr, &truth, p);
  ASSERT_TRUE(st.found);
  // RANSAC's best model is the floor z = 0 (all 6661 points within 1 cm of it).
  EXPECT_NEAR(st.plane.normal.z(), 1.0f, 1e-6f);
  EXPECT_NEAR(st.plane.offset, 0.0f, 1e-6f);
  EXPECT_EQ(st.inliers, 6661u);
  EXPECT_DOUBLE_EQ(st.inlierPct, 100.0);
  // Mean over the inliers: (50 * 8 + 50 * 9) mm / 6661.
  EXPECT_NEAR(st.meanErrorMm, 850.0 / 6661.0, 1e-4);
  EXPECT_NEAR(st.meanAbsErrorMm, 850.0 / 6661.0, 1e-4);
  EXPECT_NEAR(st.ghostInlierPct, 100.0 * 100.0 / 6661.0, 1e-9);

  // Removing the bump (the ghosts) makes the error 0: a 100 % improvement.
  Mask keep(c.size(), 1);
  for (std::size_t i = 6561; i < c.size(); ++i) keep[i] = 0;
  const FloorPlaneStats after = measureFloorPlane(c, &keep, &truth, p);
  EXPECT_NEAR(after.meanErrorMm, 0.0, 1e-9);
  EXPECT_EQ(after.inliers, 6561u);
  EXPECT_NEAR(improvementPctSmaller(st.meanErrorMm, after.meanErrorMm), 100.0, 1e-9);
  EXPECT_NEAR(improvementPctBigger(50.0, 60.0), 20.0, 1e-12);
}

TEST(FloorPlane, FollowsTheSessionsUp) {
  // The same floor in a camera's optical frame, (x, y, z) -> (x, -z, y): the fit along -y
  // finds it with its normal up (-y) and the same signed errors; the fit along z does not.
  FusedCloud c, optical;
  LabelLayer truth;
  floorWithBump(c, truth, +1.0f);
  optical.xyz.resize(c.xyz.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    optical.xyz[3 * i] = c.xyz[3 * i];
    optical.xyz[3 * i + 1] = -c.xyz[3 * i + 2];
    optical.xyz[3 * i + 2] = c.xyz[3 * i + 1];
  }
  FloorPlaneParams p;
  p.up = UpConvention::Optical;
  const FloorPlaneStats st = measureFloorPlane(optical, nullptr, &truth, p);
  ASSERT_TRUE(st.found);
  EXPECT_NEAR(st.plane.normal.y(), -1.0f, 1e-6f);
  EXPECT_EQ(st.inliers, 6661u);
  EXPECT_NEAR(st.meanErrorMm, 850.0 / 6661.0, 1e-4);
  const FloorPlaneStats zUp = measureFloorPlane(optical, nullptr, &truth, FloorPlaneParams{});
  EXPECT_LT(zUp.inliers, 6661u / 10);
}

TEST(FloorPlane, SignedErrorIsNegativeBelowThePlane) {
  FusedCloud c;
  LabelLayer truth;
  floorWithBump(c, truth, -1.0f);
  const FloorPlaneStats st = measureFloorPlane(c, nullptr, &truth, FloorPlaneParams{});
  ASSERT_TRUE(st.found);
  EXPECT_NEAR(st.plane.offset, 0.0f, 1e-6f);
  EXPECT_NEAR(st.meanErrorMm, -850.0 / 6661.0, 1e-4);
}

TEST(PlaneFit, RecoversATiltedPlaneAndIsRepeatable) {
  // z = 0.1 x - 0.05 y + 1 with +-3 mm deterministic noise, plus 30 % scattered outliers.
  std::vector<float> xyz;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const float x = 0.02f * float(i), y = 0.02f * float(j);
      const float noise = 0.003f * float(((i * 7 + j * 13) % 7) - 3) / 3.0f;
      const bool outlier = (i * 31 + j * 17) % 10 < 3;
      const float z = outlier ? 1.0f + 0.5f * float((i * 7 + j * 3) % 11) / 11.0f + 0.2f : 0.1f * x - 0.05f * y + 1.0f + noise;
      xyz.insert(xyz.end(), {x, y, z});
    }
  PlaneFitParams p;
  p.iterations = 200;
  const PlaneFitResult a = fitPlane(xyz.data(), xyz.size() / 3, nullptr, p);
  const PlaneFitResult b = fitPlane(xyz.data(), xyz.size() / 3, nullptr, p);
  ASSERT_TRUE(a.found);
  const Eigen::Vector3f truthN = Eigen::Vector3f(-0.1f, 0.05f, 1.0f).normalized();
  EXPECT_LT(std::acos(std::min(1.0f, a.refined.normal.dot(truthN))) * 180.0f / float(M_PI), 0.5f);
  EXPECT_NEAR(a.refined.offset, truthN.z() * 1.0f, 0.005f);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.model.normal, b.model.normal);
  EXPECT_GE(a.inliers, std::size_t(0.69 * 40000));
  p.iterations = 0;
  EXPECT_THROW(fitPlane(xyz.data(), 3, nullptr, p), std::invalid_argument);
}
