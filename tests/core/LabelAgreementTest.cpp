// Agreement figures checked against values computed by hand (in the comments), and two
// labelers simulated from a simulated team's truth with seeded mistakes, whose figures
// must come out as the mistake rates predict.
#include "core/labels/LabelAgreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sim/TeamSimulator.h"

namespace ghostlab::labels {
namespace {

constexpr LabelCode U = label::kUnknown, S = label::kStatic, G = label::ghostOf(0);

LabelLayer layer(std::vector<LabelCode> codes) { return LabelLayer{std::move(codes), {}}; }

// point  0 1 2 3 4 5 6 7 8 9
// A      S S S G G U S G S S
// B      S S G G G U S S S U
// Confusion (rows A, columns B; U S G):  U [1 0 0]  S [1 4 1]  G [0 1 2]
// N = 10, agreed 7: po = 0.7. Rows 1 6 3, columns 2 5 3: pe = (2 + 30 + 9) / 100 = 0.41.
// kappa = (0.7 - 0.41) / 0.59 = 0.4915254. IoU: U 1 / (1 + 2 - 1) = 0.5,
// S 4 / (6 + 5 - 4) = 4/7, G 2 / (3 + 3 - 2) = 0.5. Disputed: 2, 7, 9.
const LabelLayer kA = layer({S, S, S, G, G, U, S, G, S, S});
const LabelLayer kB = layer({S, S, G, G, G, U, S, S, S, U});

TEST(LabelAgreement, CohenKappaIouAndConfusionAreTheHandComputedOnes) {
  const PairAgreement p = agreement(kA, kB);
  EXPECT_EQ(p.points, 10u);
  EXPECT_EQ(p.agreed, 7u);
  EXPECT_DOUBLE_EQ(p.observed, 0.7);
  EXPECT_NEAR(p.expected, 0.41, 1e-12);
  EXPECT_NEAR(p.kappa, 0.29 / 0.59, 1e-12);
  EXPECT_EQ(p.classes, (std::vector<LabelCode>{U, S, G}));
  EXPECT_EQ(p.confusion, (std::vector<std::vector<std::uint64_t>>{{1, 0, 0}, {1, 4, 1}, {0, 1, 2}}));
  ASSERT_EQ(p.iou.size(), 3u);
  EXPECT_DOUBLE_EQ(p.iou[0].iou, 0.5);
  EXPECT_DOUBLE_EQ(p.iou[1].iou, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(p.iou[2].iou, 0.5);
  EXPECT_EQ(p.iou[1].inA, 6u);
  EXPECT_EQ(p.iou[1].inB, 5u);
  EXPECT_EQ(p.iou[1].both, 4u);
}

TEST(LabelAgreement, DisputedPointsAndFrames) {
  const auto d = disputedPoints({&kA, &kB});
  EXPECT_EQ(d, (std::vector<std::uint32_t>{2, 7, 9}));
  // Frames of points 0-3, 4-7, 8-9 and an empty last one: one disputed point in each of the first three.
  const auto f = disputesByFrame(d, {0, 4, 8, 10});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].frame, 0u);
  EXPECT_EQ(f[1].frame, 1u);
  EXPECT_EQ(f[2].frame, 2u);
  EXPECT_EQ(f[2].points, 1u);
  EXPECT_TRUE(disputedPoints({&kA, &kA}).empty());
}

TEST(LabelAgreement, FleissKappaOfTwoAndOfThree) {
  // Two raters, the points above: P_i is 1 where they agree and 0 where not: P = 0.7.
  // Class shares over 20 ratings: U 3, S 11, G 6: Pe = 0.0225 + 0.3025 + 0.09 = 0.415.
  // kappa = (0.7 - 0.415) / 0.585 = 0.4871795.
  const GroupAgreement two = fleissAgreement({&kA, &kB});
  EXPECT_NEAR(two.observed, 0.7, 1e-12);
  EXPECT_NEAR(two.expected, 0.415, 1e-12);
  EXPECT_NEAR(two.kappa, 0.285 / 0.585, 1e-12);
  EXPECT_EQ(two.unanimous, 7u);

  // Three raters, four points:   A S S G S   B S S G G   C S G G G
  // P_i: SSS 1, SSG (4 + 1 - 3) / 6 = 1/3, GGG 1, SGG 1/3: P = 2/3. Shares S 6/12, G 6/12:
  // Pe = 0.5. kappa = (2/3 - 1/2) / (1/2) = 1/3.
  const LabelLayer a = layer({S, S, G, S}), b = layer({S, S, G, G}), c = layer({S, G, G, G});
  const GroupAgreement three = fleissAgreement({&a, &b, &c});
  EXPECT_NEAR(three.observed, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(three.expected, 0.5, 1e-12);
  EXPECT_NEAR(three.kappa, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(three.unanimous, 2u);
  EXPECT_EQ(disputedPoints({&a, &b, &c}), (std::vector<std::uint32_t>{1, 3}));
}

TEST(LabelAgreement, OneClassEverywhereIsFullAgreementAndSizesMustMatch) {
  const LabelLayer s = layer({S, S, S});
  EXPECT_DOUBLE_EQ(agreement(s, s).kappa, 1.0);
  EXPECT_DOUBLE_EQ(fleissAgreement({&s, &s, &s}).kappa, 1.0);
  const LabelLayer shorter = layer({S, S});
  EXPECT_THROW(agreement(s, shorter), std::invalid_argument);
  EXPECT_THROW(fleissAgreement({&s}), std::invalid_argument);
}

/// Expected 2 x 2 agreement of two labelers of ghosts (class 1) and static (class 0) with
/// independent mistakes: labeler k misses a ghost with probability miss[k] and calls a
/// static point a ghost with probability false[k]. Returns the expected confusion counts.
struct Expected {
  double gg = 0, gs = 0, sg = 0, ss = 0;  // first letter: labeler 1, second: labeler 2
};
Expected expectedConfusion(double ghosts, double statics, double miss1, double false1, double miss2, double false2) {
  Expected e;
  e.gg = ghosts * (1 - miss1) * (1 - miss2) + statics * false1 * false2;
  e.gs = ghosts * (1 - miss1) * miss2 + statics * false1 * (1 - false2);
  e.sg = ghosts * miss1 * (1 - miss2) + statics * (1 - false1) * false2;
  e.ss = ghosts * miss1 * miss2 + statics * (1 - false1) * (1 - false2);
  return e;
}
double kappaOf(const Expected& e) {
  const double n = e.gg + e.gs + e.sg + e.ss;
  const double po = (e.gg + e.ss) / n;
  const double pe = ((e.gg + e.gs) * (e.gg + e.sg) + (e.sg + e.ss) * (e.gs + e.ss)) / (n * n);
  return (po - pe) / (1 - pe);
}
double ghostIouOf(const Expected& e) { return e.gg / (e.gg + e.gs + e.sg); }

TEST(LabelAgreement, SeededLabelersOfASimulatedTeamAgreeAsTheirMistakeRatesPredict) {
  sim::ScenarioSpec spec;
  spec.robots = {sim::teamRobot(0, SensorKind::DownLaser), sim::teamRobot(1, SensorKind::DownLaser),
                 sim::teamRobot(2, SensorKind::DownLaser)};
  spec.maxFramesPerRobot = 40;
  const Session s = sim::simulate(spec, 11);
  const LabelLayer& truth = s.truth();
  // Ghosts of any robot are one class here (a labeler's mistake is ghost <-> static).
  LabelLayer t = truth;
  std::size_t ghosts = 0, statics = 0;
  for (LabelCode& c : t.codes) {
    if (label::isGhost(c)) c = G, ++ghosts;
    else if (label::isStatic(c)) ++statics;
  }
  ASSERT_EQ(ghosts + statics, t.size()) << "the simulator labels every point";
  ASSERT_GT(ghosts, 500u);
  // Labeler A misses 20 % of the ghosts and calls 0.5 % of static points ghosts; B misses
  // 10 % and calls 1 % (seeded, independent).
  const double missA = 0.20, falseA = 0.005, missB = 0.10, falseB = 0.01;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  LabelLayer a = t, b = t;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool ghost = t.codes[i] == G;
    if (u(rng) < (ghost ? missA : falseA)) a.codes[i] = ghost ? S : G;
    if (u(rng) < (ghost ? missB : falseB)) b.codes[i] = ghost ? S : G;
  }
  const double n = double(t.size());
  // A vs B, and each against the truth (a labeler with no mistakes: miss 0, false 0).
  const Expected ab = expectedConfusion(double(ghosts), double(statics), missA, falseA, missB, falseB);
  const Expected at = expectedConfusion(double(ghosts), double(statics), missA, falseA, 0, 0);
  const Expected bt = expectedConfusion(double(ghosts), double(statics), missB, falseB, 0, 0);
  const PairAgreement pab = agreement(a, b), pat = agreement(a, t), pbt = agreement(b, t);
  // Tolerances: 4 standard deviations. For kappa the large-sample one,
  // sd = sqrt(po (1 - po) / (N (1 - pe)^2)); for IoU the binomial one over the union,
  // sd = sqrt(iou (1 - iou) / union).
  auto kappaTol = [n](const Expected& e) {
    const double po = (e.gg + e.ss) / n;
    const double pe = ((e.gg + e.gs) * (e.gg + e.sg) + (e.sg + e.ss) * (e.gs + e.ss)) / (n * n);
    return 4 * std::sqrt(po * (1 - po) / (n * (1 - pe) * (1 - pe)));
  };
  auto iouTol = [](const Expected& e) {
    const double iou = ghostIouOf(e);
    return 4 * std::sqrt(iou * (1 - iou) / (e.gg + e.gs + e.sg));
  };
  auto ghostIou = [](const PairAgreement& p) {
    for (const ClassIou& c : p.iou)
      if (c.code == G) return c.iou;
    return -1.0;
  };
  EXPECT_NEAR(pab.kappa, kappaOf(ab), kappaTol(ab));
  EXPECT_NEAR(pat.kappa, kappaOf(at), kappaTol(at));
  EXPECT_NEAR(pbt.kappa, kappaOf(bt), kappaTol(bt));
  EXPECT_NEAR(ghostIou(pab), ghostIouOf(ab), iouTol(ab));
  EXPECT_NEAR(ghostIou(pat), ghostIouOf(at), iouTol(at));
  EXPECT_NEAR(ghostIou(pbt), ghostIouOf(bt), iouTol(bt));
  // B, with fewer misses, agrees better with the truth than A does.
  EXPECT_GT(pbt.kappa, pat.kappa);
  // Two labelers: Fleiss' kappa is close to Cohen's (equal for equal marginals).
  const GroupAgreement f = fleissAgreement({&a, &b});
  EXPECT_NEAR(f.kappa, pab.kappa, 0.02);
  std::printf("seeded labelers: %zu points, %zu ghosts; kappa A-B %.4f (expected %.4f +- %.4f), A-truth %.4f (%.4f), "
              "B-truth %.4f (%.4f); ghost IoU A-B %.4f (%.4f +- %.4f), A-truth %.4f (%.4f), B-truth %.4f (%.4f); "
              "Fleiss A,B %.4f\n",
              t.size(), ghosts, pab.kappa, kappaOf(ab), kappaTol(ab), pat.kappa, kappaOf(at), pbt.kappa, kappaOf(bt),
              ghostIou(pab), ghostIouOf(ab), iouTol(ab), ghostIou(pat), ghostIouOf(at), ghostIou(pbt), ghostIouOf(bt),
              f.kappa);
}

}  // namespace
}  // namespace ghostlab::labels
