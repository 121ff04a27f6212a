#include <gtest/gtest.h>

#include <stdexcept>

#include "ui/state/AppState.h"

using namespace ghostlab;
using namespace ghostlab::ui;

TEST(GuiAppState, JsonRoundTripKeepsEveryField) {
  AppState s;
  s.panels.data = false;
  s.panels.help = true;
  s.panels.logExpanded = true;
  s.rightTab = RightTab::Metrics;
  s.colourMode = "outcome";
  s.pointSize = 4;
  s.robotShown = {1, 0, 1};
  s.sensorShown[std::size_t(SensorKind::Stereo)] = false;
  s.labelsShown.staticPts = false;
  s.labelsFromHand = true;
  s.showFloorPlane = true;
  s.time = 12.5;
  s.playSpeed = 2;
  s.view = "top";
  s.camera = CameraPose{{1, 2, 3}, {2, 2, 0}, {0, 0, 1}, 45};
  s.selectedPoints = {3, 5, 8};
  s.selectedBox = Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 0.5f));
  s.filterName = "frequency";
  s.filterParamsJson = R"({"k":1.5})";

  const AppState r = appStateFromJson(toJson(s), "state.json");
  EXPECT_FALSE(r.panels.data);
  EXPECT_TRUE(r.panels.help);
  EXPECT_TRUE(r.panels.logExpanded);
  EXPECT_EQ(r.rightTab, RightTab::Metrics);
  EXPECT_EQ(r.colourMode, "outcome");
  EXPECT_EQ(r.pointSize, 4);
  EXPECT_EQ(r.robotShown, (std::vector<std::uint8_t>{1, 0, 1}));
  EXPECT_FALSE(r.robotVisible(1));
  EXPECT_TRUE(r.robotVisible(2));
  EXPECT_FALSE(r.sensorVisible(SensorKind::Stereo));
  EXPECT_TRUE(r.sensorVisible(SensorKind::DownLaser));
  EXPECT_FALSE(r.labelsShown.staticPts);
  EXPECT_TRUE(r.labelsFromHand);
  EXPECT_TRUE(r.showFloorPlane);
  EXPECT_EQ(r.time, 12.5);
  EXPECT_EQ(r.playSpeed, 2);
  EXPECT_EQ(r.view, "top");
  ASSERT_TRUE(r.camera);
  EXPECT_EQ(r.camera->position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.camera->viewAngleDeg, 45);
  EXPECT_EQ(r.selectedPoints, (std::vector<std::uint32_t>{3, 5, 8}));
  ASSERT_TRUE(r.selectedBox);
  EXPECT_EQ(r.selectedBox->max(), Eigen::Vector3f(1, 2, 0.5f));
  EXPECT_EQ(r.filterName, "frequency");
  EXPECT_EQ(r.filterParamsJson, R"({"k":1.5})");
}

TEST(GuiAppState, MissingKeysKeepDefaults) {
  const AppState r = appStateFromJson(R"({"colour_mode":"height"})", "s.json");
  const AppState d;
  EXPECT_EQ(r.colourMode, "height");
  EXPECT_EQ(r.pointSize, d.pointSize);
  EXPECT_TRUE(r.panels.data);
  EXPECT_FALSE(r.camera);
  EXPECT_TRUE(r.robotVisible(7));  // no list = every robot shown
}

TEST(GuiAppState, ErrorsNameTheFileAndTheKey) {
  auto message = [](const std::string& text) {
    try {
      appStateFromJson(text, "ui.json");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"colour":"robot"})"), "ui.json: key \"colour\": unknown key");
  EXPECT_EQ(message(R"({"panels":{"dat":true}})"), "ui.json: panels: key \"dat\": unknown key");
  EXPECT_EQ(message(R"({"point_size":0})"), "ui.json: key \"point_size\": must be in [1, 20]");
  EXPECT_EQ(message(R"({"right_tab":"x"})"),
            "ui.json: key \"right_tab\": unknown tab \"x\" (filters, metrics, spotlights, colour-blocks, map, labels, runs, connect)");
  EXPECT_EQ(message(R"({"selection":{"box":[1,2,3]}})"),
            "ui.json: selection: key \"box\": needs 6 numbers: xmin ymin zmin xmax ymax zmax");
  EXPECT_NE(message("{"), "no error");
  EXPECT_EQ(message(R"({"point_size":"big"})").rfind("ui.json: key \"point_size\": bad value", 0), 0u);
  // Numbers nlohmann would convert unchecked (-3.2 to a point index: undefined behaviour; 2^40:
  // wrapped; 1e300 to a float: out of its range).
  for (const char* bad : {R"({"selection":{"points":[4,-3.2]}})", R"({"selection":{"points":[1099511627776]}})"})
    EXPECT_EQ(message(bad), "ui.json: selection: key \"points\": bad value: a number that is not whole or is out of range") << bad;
  EXPECT_EQ(message(R"({"selection":{"box":[0,0,0,1e300,1,1]}})"),
            "ui.json: selection: key \"box\": bad value: a number that is not whole or is out of range");
  EXPECT_EQ(message(R"({"selection":{"points":[4, 7]}})"), "no error");
}
