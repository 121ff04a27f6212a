// Colour modes on a hand-built session: exact colours per point for known labels, and the
// legends' entries and counts.
#include <gtest/gtest.h>

#include "tests/ui/RenderTestSession.h"
#include "ui/colour/ColourModes.h"

namespace ghostlab::ui {
namespace {

using testdata::placedSession;

Rgb8 colourOf(const Colouring& c, std::size_t i) { return {c.rgba[4 * i], c.rgba[4 * i + 1], c.rgba[4 * i + 2]}; }

constexpr Rgb8 kRed{220, 30, 30}, kBlue{30, 60, 220};

/// Robot 0 (red) holds points 0..2, robot 1 (blue) points 3..4. Truth: point 1 is a ghost of
/// robot 1 (seen by robot 0), point 3 a ghost of robot 0, point 4 unknown, the rest static.
Session fivePoints() {
  return placedSession({{{1, 1, 0.0f}, 0, label::kStatic},
                        {{2, 2, 0.5f}, 0, label::ghostOf(1)},
                        {{3, 3, 3.5f}, 0, label::kStatic},
                        {{1, 3, 1.75f}, 1, label::ghostOf(0)},
                        {{3, 1, 1.0f}, 1, label::kUnknown}});
}

/// One frame of one robot: points at the given heights, with colours and intensities when given.
Session cloudOnly(std::vector<float> z, bool colour, std::vector<float> intensity) {
  Session s;
  s.name = "cloud";
  Robot r;
  r.name = "sensor";
  r.hasBody = false;
  s.robots.push_back(r);
  FrameData fd;
  for (std::size_t i = 0; i < z.size(); ++i) {
    fd.points.xyz.insert(fd.points.xyz.end(), {float(i), 0.0f, z[i]});
    if (colour) fd.points.rgb.insert(fd.points.rgb.end(), {10, 200, 30});
  }
  fd.points.intensity = std::move(intensity);
  s.append(std::move(fd), PoseSource::AsGiven);
  return s;
}

TEST(ColourModes, TheFirstLookIsTheMostTellingModeTheSessionCanShow) {
  // Truth first; then hand labels once a point is labelled; then the sensor's own colours;
  // then intensity where it varies; else height.
  Session team = fivePoints();
  EXPECT_EQ(firstLookColourMode(team), ColourMode::TruthGhosts);
  Session plain = cloudOnly({0, 1, 2}, false, {});
  EXPECT_EQ(firstLookColourMode(plain), ColourMode::Height);
  EXPECT_EQ(firstLookColourMode(cloudOnly({0, 1, 2}, false, {5, 5, 5})), ColourMode::Height);  // one value: says nothing
  EXPECT_EQ(firstLookColourMode(cloudOnly({0, 1, 2}, false, {5, 9, 5})), ColourMode::Intensity);
  EXPECT_EQ(firstLookColourMode(cloudOnly({0, 1, 2}, true, {5, 9, 5})), ColourMode::Rgb);
  plain.editHandLabels();  // a layer of unknowns is no labelling yet
  EXPECT_EQ(firstLookColourMode(plain), ColourMode::Height);
  plain.editHandLabels().codes[1] = label::kStatic;
  EXPECT_EQ(firstLookColourMode(plain), ColourMode::HandLabels);
}

TEST(ColourModes, IntensitySpansItsPercentilesOnTheRamp) {
  std::vector<float> in(101);
  for (int i = 0; i <= 100; ++i) in[std::size_t(i)] = float(i);
  in[100] = 1e6f;  // one retro-reflector return does not squash the rest
  const Session s = cloudOnly(std::vector<float>(101, 0.0f), false, in);
  const Colouring c = colourBy(s, ColourMode::Intensity);
  EXPECT_EQ(c.legend.title, "Intensity");
  EXPECT_EQ(colourOf(c, 0), palette::heightRamp(0));
  EXPECT_EQ(colourOf(c, 100), palette::heightRamp(1));
  EXPECT_NE(colourOf(c, 50), palette::heightRamp(0));
  EXPECT_NE(colourOf(c, 50), palette::heightRamp(1));
}

TEST(ColourModes, GhostsOfAGreyRobotAreVividNotGreyOnGrey) {
  // An imported robot nobody gave a colour (the benchmark layout's robot0) is grey: its
  // ghosts take its team colour, which stands out from the muted static points.
  Session s = fivePoints();
  s.robots[0].displayColour = Rgb8{200, 200, 200};
  const Colouring c = colourBy(s, ColourMode::TruthGhosts);
  EXPECT_EQ(colourOf(c, 3), teamColour(0));  // a ghost of robot 0
  EXPECT_EQ(colourOf(c, 1), kBlue);          // a saturated display colour stays
  EXPECT_EQ(palette::vividRobotColour(s, 1), kBlue);
}

TEST(ColourModes, HeightFollowsTheSessionsUp) {
  // In a camera's optical frame up is -y: the point with the smallest y is the highest.
  Session s;
  Robot r;
  r.hasBody = false;
  s.robots.push_back(r);
  FrameData fd;
  fd.points.xyz = {0, 1.0f, 2, 0, -1.0f, 2, 0, 0.0f, 5};
  s.append(std::move(fd), PoseSource::AsGiven);
  s.up = UpConvention::Optical;
  const Colouring c = colourBy(s, ColourMode::Height);
  EXPECT_EQ(colourOf(c, 0), palette::heightRamp(0));
  EXPECT_EQ(colourOf(c, 1), palette::heightRamp(1));
}

TEST(ColourModes, NamesRoundTripAndUnknownNamesAreRejected) {
  EXPECT_EQ(allColourModes().size(), 8u);
  for (ColourMode m : allColourModes()) EXPECT_EQ(parseColourMode(toString(m)), m);
  EXPECT_THROW(parseColourMode("rainbow"), std::invalid_argument);
}

TEST(ColourModes, ByRobotUsesEachRobotsDisplayColour) {
  const Session s = fivePoints();
  const Colouring c = colourByRobot(s);
  ASSERT_EQ(c.rgba.size(), 20u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(c.rgba[4 * i + 3], 255) << i;  // opaque
  for (std::size_t i : {0, 1, 2}) EXPECT_EQ(colourOf(c, i), kRed);
  for (std::size_t i : {3, 4}) EXPECT_EQ(colourOf(c, i), kBlue);
  ASSERT_EQ(c.legend.entries.size(), 2u);
  EXPECT_EQ(c.legend.entries[0], (LegendEntry{kRed, "red", 3}));
  EXPECT_EQ(c.legend.entries[1], (LegendEntry{kBlue, "blue", 2}));
}

TEST(ColourModes, BySensorUsesTheSensorPalette) {
  const Session s = fivePoints();
  const Colouring c = colourBySensor(s);
  EXPECT_EQ(colourOf(c, 0), palette::sensorColour(SensorKind::DownLaser));
  EXPECT_EQ(colourOf(c, 4), palette::sensorColour(SensorKind::Stereo));
  ASSERT_EQ(c.legend.entries.size(), 2u);
  EXPECT_EQ(c.legend.entries[0].label, "down-laser");
  EXPECT_EQ(c.legend.entries[0].count, 3u);
  EXPECT_EQ(c.legend.entries[1].count, 2u);
}

TEST(ColourModes, ByHeightMapsFloorToCeilingOntoTheRamp) {
  const Session s = fivePoints();  // room ceiling 3.5 m
  const Colouring c = colourByHeight(s, 0, 0);
  EXPECT_EQ(colourOf(c, 0), (Rgb8{68, 1, 84}));     // z = 0: the ramp's start
  EXPECT_EQ(colourOf(c, 2), (Rgb8{253, 231, 37}));  // z = 3.5: its end
  EXPECT_EQ(colourOf(c, 3), palette::heightRamp(128.0f / 255));  // z = 1.75: bin 128 of 256
  std::size_t total = 0;
  for (const auto& e : c.legend.entries) total += e.count;
  EXPECT_EQ(total, 5u);
}

TEST(ColourModes, RgbCopiesTheSensorColour) {
  const Session s = fivePoints();
  const Colouring c = colourByRgb(s);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(colourOf(c, i), (Rgb8{200, 100, 50}));
}

TEST(ColourModes, TruthShowsGhostsInTheColourOfTheRobotTheyShow) {
  const Session s = fivePoints();
  const Colouring c = colourByTruthGhosts(s);
  EXPECT_EQ(colourOf(c, 0), palette::kStaticMuted);
  EXPECT_EQ(colourOf(c, 1), kBlue);  // robot 0 saw robot 1: blue, whoever scanned it
  EXPECT_EQ(colourOf(c, 3), kRed);
  EXPECT_EQ(colourOf(c, 4), palette::kUnknownMuted);
  ASSERT_EQ(c.legend.entries.size(), 4u);
  EXPECT_EQ(c.legend.entries[0], (LegendEntry{kRed, "ghost of red", 1}));
  EXPECT_EQ(c.legend.entries[1], (LegendEntry{kBlue, "ghost of blue", 1}));
  EXPECT_EQ(c.legend.entries[2], (LegendEntry{palette::kStaticMuted, "static", 2}));
  EXPECT_EQ(c.legend.entries[3], (LegendEntry{palette::kUnknownMuted, "unknown", 1}));
}

TEST(ColourModes, TruthWithoutATruthLayerIsAnError) {
  Session s;  // one robot, one frame, no truth
  s.robots.resize(1);
  FrameData fd;
  fd.points.xyz = {1, 2, 3};
  s.append(std::move(fd), PoseSource::AsGiven);
  ASSERT_FALSE(s.hasTruth());
  EXPECT_THROW(colourByTruthGhosts(s), std::invalid_argument);
}

TEST(ColourModes, HandLabelsDefaultToUnlabelled) {
  Session s = fivePoints();
  Colouring c = colourByHandLabels(s);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(colourOf(c, i), palette::kUnknownMuted);
  ASSERT_EQ(c.legend.entries.size(), 1u);
  EXPECT_EQ(c.legend.entries[0], (LegendEntry{palette::kUnknownMuted, "unlabelled", 5}));
  s.editHandLabels().codes[2] = label::ghostOf(0);
  s.editHandLabels().codes[4] = label::kStatic;
  c = colourByHandLabels(s);
  EXPECT_EQ(colourOf(c, 2), kRed);
  EXPECT_EQ(colourOf(c, 4), palette::kStaticMuted);
  EXPECT_EQ(colourOf(c, 0), palette::kUnknownMuted);
}

TEST(ColourModes, FilterOutcomeSortsPointsIntoTrueAndFalsePositivesAndNegatives) {
  const Session s = fivePoints();
  const Mask keep{0, 0, 1, 1, 0};  // remove static 0, ghost 1, unknown 4; keep static 2, ghost 3
  const Colouring c = colourByFilterOutcome(s, keep, s.truth());
  EXPECT_EQ(colourOf(c, 0), palette::kFalsePositive);
  EXPECT_EQ(colourOf(c, 1), palette::kTruePositive);
  EXPECT_EQ(colourOf(c, 2), palette::kTrueNegative);
  EXPECT_EQ(colourOf(c, 3), palette::kFalseNegative);
  EXPECT_EQ(colourOf(c, 4), palette::kNoTruth);
  ASSERT_EQ(c.legend.entries.size(), 5u);
  for (const auto& e : c.legend.entries) EXPECT_EQ(e.count, 1u) << e.label;
  EXPECT_THROW(colourByFilterOutcome(s, Mask{1, 1}, s.truth()), std::invalid_argument);
  EXPECT_THROW(colourBy(s, ColourMode::FilterOutcome), std::invalid_argument);  // no mask
  ColourOptions o;
  o.keep = &keep;
  EXPECT_EQ(colourBy(s, ColourMode::FilterOutcome, o).rgba, c.rgba);
}

TEST(ColourModes, LargeCloudsAreColouredPointForPoint) {
  // Many frames and points: the parallel table look-up must agree with a serial one.
  Session s;
  s.robots.resize(3);
  for (int r = 0; r < 3; ++r) {
    s.robots[std::size_t(r)].id = r;
    s.robots[std::size_t(r)].displayColour = Rgb8{std::uint8_t(10 * r), std::uint8_t(20 * r), std::uint8_t(30 * r)};
  }
  std::size_t total = 0;
  for (int f = 0; f < 60; ++f) {
    FrameData fd;
    fd.meta.robot = f % 3;
    fd.meta.stamp = f;
    const int n = 5000 + 37 * f;
    fd.points.xyz.assign(3 * std::size_t(n), 0.5f);
    s.append(std::move(fd), PoseSource::AsGiven);
    total += std::size_t(n);
  }
  const Colouring c = colourByRobot(s);
  ASSERT_EQ(c.rgba.size(), 4 * total);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < total; ++i)
    wrong += !(colourOf(c, i) == s.robots[std::size_t(s.robotOfPoint(i).id)].displayColour);
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace ghostlab::ui
