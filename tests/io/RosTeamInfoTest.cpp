#include "io/ros/RosTeamInfo.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ghostlab::io {
namespace ros_team_info_test {

TeamInfo twoRobots() {
  TeamInfo info;
  info.name = "hall";
  info.stampOrigin = 1766273000.25;
  for (int i = 0; i < 2; ++i) {
    Robot r;
    r.id = i;
    r.name = i == 0 ? "alpha" : "bravo";
    r.sensor = SensorKind::UpLaser;
    r.displayColour = teamColour(i);
    r.body.wheelClearance = 0.07f;
    r.body.colours = {Rgb8{255, 0, 0}, Rgb8{0, 255, 0}, Rgb8{0, 0, 255}, Rgb8{9, 9, 9}, Rgb8{200, 100, 50}};
    if (i == 0) r.body.centre = {-0.25f, 0.125f};  // a pose at the sensor, the body behind it (the KTH layout)
    if (i == 1) r.hasBody = false;                 // a lone sensor
    info.robots.push_back(r);
    info.namespaces.push_back("/" + r.name);
  }
  Room room;
  room.size = {12, 8, 3};
  room.obstacles.push_back({"crate", Eigen::AlignedBox3f(Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(2, 2, 1)), {10, 20, 30}});
  info.room = room;
  return info;
}

std::string errorOf(const std::string& text) {
  try {
    decodeTeamInfo(text, "log.mcap");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(accepted)";
}

/// The encoded team with the first occurrence of `from` replaced by `to`.
std::string encodedWith(const std::string& from, const std::string& to) {
  std::string text = encodeTeamInfo(twoRobots());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << text;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(RosTeamInfo, RoundTripsTheTeamAndTheRoom) {
  const TeamInfo back = decodeTeamInfo(encodeTeamInfo(twoRobots()), "log.mcap");
  ASSERT_EQ(back.robots.size(), 2u);
  EXPECT_EQ(back.name, "hall");
  EXPECT_DOUBLE_EQ(back.stampOrigin, 1766273000.25);
  EXPECT_EQ(back.namespaces[1], "/bravo");
  EXPECT_EQ(back.robots[1].name, "bravo");
  EXPECT_EQ(back.robots[1].sensor, SensorKind::UpLaser);
  EXPECT_EQ(back.robots[1].displayColour, teamColour(1));
  EXPECT_EQ(back.robots[0].body.colours[4], (Rgb8{200, 100, 50}));
  EXPECT_FLOAT_EQ(back.robots[0].body.wheelClearance, 0.07f);
  EXPECT_EQ(back.robots[0].body.centre, Eigen::Vector2f(-0.25f, 0.125f));
  EXPECT_EQ(back.robots[1].body.centre, Eigen::Vector2f::Zero());
  EXPECT_TRUE(back.robots[0].hasBody);
  EXPECT_FALSE(back.robots[1].hasBody);
  ASSERT_TRUE(back.room.has_value());
  EXPECT_EQ(back.room->size, Eigen::Vector3f(12, 8, 3));
  ASSERT_EQ(back.room->obstacles.size(), 1u);
  EXPECT_EQ(back.room->obstacles[0].box.max(), Eigen::Vector3f(2, 2, 1));
  EXPECT_EQ(back.room->obstacles[0].colour, (Rgb8{10, 20, 30}));
}

// A bag or a stream from elsewhere can carry any JSON on /ghostlab/session. Colours were read
// with nlohmann's get<uint8_t> (-3.2: undefined behaviour; 300: 44) and lengths with get<float>
// (1e300: out of a float's range); each now gets one line naming the source and the field, as
// does a body centre or a has_body of the wrong shape.
TEST(RosTeamInfo, BadColoursLengthsAndFlagsAreOneLineErrors) {
  EXPECT_EQ(errorOf(encodeTeamInfo(twoRobots())), "(accepted)");
  const std::string head = "log.mcap: bad /ghostlab/session team description: ";
  const struct {
    const char* from;
    const char* to;
    const char* error;
  } cases[] = {
      {"[200,100,50]", "[300,100,50]", "robot 'alpha' body colour must be [r, g, b] of 0..255 (found [300,100,50])"},
      {"[10,20,30]", "[-3.2,20,30]", "obstacle 'crate' colour must be [r, g, b] of 0..255 (found [-3.2,20,30])"},
      {"[10,20,30]", "[10,20]", "obstacle 'crate' colour must be [r, g, b] of 0..255 (found [10,20])"},
      {"[12.0,8.0,3.0]", "[1e300,8.0,3.0]", "room size must be a number of metres of at most 1e6 (found 1e+300)"},
      {"\"wheel_clearance\":", "\"wheel_clearance\":-1e39,\"x\":",
       "'wheel_clearance' must be a number of metres of at most 1e6 (found -1e+39)"},
      {"[-0.25,0.125]", "[-0.25]", "robot 'alpha' body centre must be [x, y] (found [-0.25])"},
      {"[-0.25,0.125]", "[-0.25,1e7]", "robot 'alpha' body centre must be a number of metres of at most 1e6 (found 10000000.0)"},
      {"\"has_body\":false", "\"has_body\":0", "robot 'bravo' has_body must be true or false (found 0)"},
  };
  for (const auto& c : cases) EXPECT_EQ(errorOf(encodedWith(c.from, c.to)), head + c.error) << c.to;
  EXPECT_NE(errorOf(encodedWith("\"size\":[", "\"size\":[\"big\",")).find("robot 'alpha' body size must be [x, y, z]"),
            std::string::npos);
}

}  // namespace ros_team_info_test
}  // namespace ghostlab::io
