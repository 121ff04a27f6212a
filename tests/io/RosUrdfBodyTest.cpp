// A robot's body and sensor mount from its URDF (parsed by urdfdom): collision boxes,
// cylinders and an STL mesh under the base link, heights from base_footprint, and the fixed
// joints that hang the sensor frame off the base.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "io/ros/UrdfBody.h"
#include "tests/io/TempDir.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {
// A binary STL of one triangle spanning the given corners (80-byte header, count, facets).
void writeStl(const std::string& path, const std::vector<std::array<float, 3>>& v) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = {};
  out.write(header, 80);
  const std::uint32_t n = std::uint32_t(v.size() / 3);
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    const float normal[3] = {0, 0, 1};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) out.write(reinterpret_cast<const char*>(v[3 * t + std::size_t(k)].data()), 12);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}
}  // namespace

TEST(RosUrdfBody, BoxesAndCylindersUnderTheBaseMakeAFloorStandingBody) {
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="rover">
  <link name="base_footprint"/>
  <joint name="fp" type="fixed"><parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
  <link name="base_link">
    <collision><origin xyz="0.05 0 0.1" rpy="0 0 0"/><geometry><box size="0.6 0.4 0.2"/></geometry></collision>
  </link>
  <link name="wheel"><collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/>
    <geometry><cylinder radius="0.1" length="0.05"/></geometry></collision></link>
  <joint name="wheel_joint" type="continuous"><parent link="base_link"/><child link="wheel"/>
    <origin xyz="0.2 0.25 0" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="laser"/>
  <joint name="laser_joint" type="fixed"><parent link="base_link"/><child link="laser"/>
    <origin xyz="0.25 0 0.3" rpy="0 -0.2 0"/></joint>
</robot>)";
  const UrdfRobot r = readUrdf(urdf, "test");
  EXPECT_EQ(r.name, "rover");
  EXPECT_EQ(r.baseLink, "base_link");
  EXPECT_EQ(r.shapes, 2u);
  ASSERT_TRUE(r.body);
  // x: box 0.05 +- 0.3 -> [-0.25, 0.35]; wheel 0.2 +- 0.1 -> [0.1, 0.3]: symmetric half 0.35.
  EXPECT_NEAR(r.body->size.x(), 0.70, 1e-5);
  // y: box +- 0.2, wheel (axis along y after the roll) 0.25 +- 0.025: half 0.275.
  EXPECT_NEAR(r.body->size.y(), 0.55, 1e-5);
  // z in base_link: box [0, 0.2], wheel [-0.1, 0.1]; base_link is 0.1 above the footprint,
  // so from the floor [0, 0.3]: no clearance, 0.3 high.
  EXPECT_NEAR(r.body->wheelClearance, 0.0, 1e-5);
  EXPECT_NEAR(r.body->size.z(), 0.30, 1e-5);
  EXPECT_EQ(r.body->mastSize, Eigen::Vector3f::Zero());
  // Every joint, at its zero position.
  ASSERT_EQ(r.joints.size(), 3u);
  bool laser = false;
  for (const LogTransform& j : r.joints)
    if (j.child == "laser") {
      laser = true;
      EXPECT_EQ(j.parent, "base_link");
      EXPECT_TRUE(j.parentFromChild.translation().isApprox(Eigen::Vector3d(0.25, 0, 0.3)));
      const Eigen::Vector3d forward = j.parentFromChild.linear() * Eigen::Vector3d::UnitX();
      EXPECT_NEAR(std::asin(forward.z()), 0.2, 1e-6);  // a pitch of -0.2 rad about y tilts x up
    }
  EXPECT_TRUE(laser);
}

TEST(RosUrdfBody, AMeshGivesItsFilesBoundsAndAnUnreadableOneIsNamed) {
  test::TempDir dir;
  const std::string stl = (dir / "hull.stl").string();
  writeStl(stl, {{-0.2f, -0.1f, 0.05f}, {0.3f, 0.1f, 0.05f}, {0.0f, 0.0f, 0.45f}});
  const std::string urdf = R"(<robot name="m"><link name="base_link">
    <collision><geometry><mesh filename="file://)" + stl + R"(" scale="2 1 1"/></geometry></collision>
    <collision><geometry><mesh filename="package://nowhere/meshes/x.dae"/></geometry></collision>
  </link></robot>)";
  const UrdfRobot r = readUrdf(urdf, "test");
  EXPECT_EQ(r.shapes, 1u);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("package://nowhere/meshes/x.dae"), std::string::npos) << r.skipped[0];
  ASSERT_TRUE(r.body);
  EXPECT_NEAR(r.body->size.x(), 1.2, 1e-5);  // scaled x [-0.4, 0.6]: symmetric half 0.6
  EXPECT_NEAR(r.body->size.y(), 0.2, 1e-5);
  EXPECT_NEAR(r.body->wheelClearance, 0.05, 1e-5);
  EXPECT_NEAR(r.body->size.z(), 0.40, 1e-5);
}

TEST(RosUrdfBody, AColladaMeshWrittenByAssimpGivesItsBounds) {
  // The STL above, turned into COLLADA by assimp (Debian's assimp-utils): a writer we did not write.
  ASSERT_EQ(std::system("command -v assimp > /dev/null"), 0) << "assimp (assimp-utils) is not installed";
  test::TempDir dir;
  const std::string stl = (dir / "hull.stl").string(), dae = (dir / "hull.dae").string();
  writeStl(stl, {{-0.2f, -0.1f, 0.05f}, {0.3f, 0.1f, 0.05f}, {0.0f, 0.0f, 0.45f}});
  ASSERT_EQ(std::system(("assimp export " + stl + " " + dae + " > /dev/null").c_str()), 0);
  const std::string urdf = R"(<robot name="m"><link name="base_link">
    <collision><geometry><mesh filename=")" + dae + R"(" scale="1 1 2"/></geometry></collision>
  </link></robot>)";
  const UrdfRobot r = readUrdf(urdf, "test");
  EXPECT_EQ(r.shapes, 1u);
  EXPECT_TRUE(r.skipped.empty()) << r.skipped.front();
  ASSERT_TRUE(r.body);
  EXPECT_NEAR(r.body->size.x(), 0.6, 1e-5);  // x [-0.2, 0.3]: symmetric half 0.3
  EXPECT_NEAR(r.body->size.y(), 0.2, 1e-5);
  EXPECT_NEAR(r.body->wheelClearance, 0.10, 1e-5);  // z scaled by 2: [0.1, 0.9]
  EXPECT_NEAR(r.body->size.z(), 0.80, 1e-5);
}

TEST(RosUrdfBody, NotAUrdfIsOneLineNamingTheSource) {
  try {
    readUrdf("<robot name='x'><link name='a'/><joint name='j' type='fixed'><parent link='a'/></joint></robot>",
             "team.bag: /robot1/robot_description");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("team.bag: /robot1/robot_description: not a valid URDF", 0), 0u) << e.what();
  }
}
