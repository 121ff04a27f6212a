#include "io/ros/RosBagSource.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "io/ros/PoseTrack.h"
#include "io/ros/RosConvert.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros/TransformTree.h"

namespace ghostlab::io {

struct RosBagSource::Impl {
  std::string path, sessionName;
  RosConfig config;
  rosbag::Bag bag;
  RosTopicMap map;
  std::vector<Robot> robots;
  std::optional<Room> room;
  std::vector<PoseTrack> odom, pose, truth;
  TransformTree tf;
  double origin = 0;
  std::unique_ptr<rosbag::View> clouds;
  rosbag::View::iterator it;
  std::size_t cloudCount = 0;
  BagImportStats stats;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(path + ": " + what); }
  void open();
  void readPosesAndTf(std::optional<TeamInfo>& team);
  void setUpRobots(const std::optional<TeamInfo>& team);
};

void RosBagSource::Impl::open() {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    fail(std::string("not a readable ROS bag (") + e.what() + ")");
  }
  std::vector<TopicInfo> topics;
  {
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      TopicInfo t{c->topic, c->datatype};
      if (std::find_if(topics.begin(), topics.end(), [&](const TopicInfo& x) { return x.topic == t.topic; }) ==
          topics.end())
        topics.push_back(t);
    }
  }
  map = RosTopicMap::make(config, topics);

  std::optional<TeamInfo> team;
  readPosesAndTf(team);
  if (team && config.robots.empty()) {
    // A GhostLab bag: keep the exported robot order (namespaces listed in the team info).
    RosTopicMap ordered = map;
    ordered.robots.clear();
    for (const std::string& ns : team->namespaces) {
      auto r = std::find_if(map.robots.begin(), map.robots.end(), [&](const RobotTopics& x) { return x.name == ns; });
      if (r == map.robots.end()) {
        RobotTopics empty;
        empty.name = ns;
        ordered.robots.push_back(empty);
      } else {
        ordered.robots.push_back(*r);
      }
    }
    for (const RobotTopics& r : map.robots)
      if (std::find(team->namespaces.begin(), team->namespaces.end(), r.name) == team->namespaces.end())
        ordered.robots.push_back(r);
    map = ordered;
    // Pose tracks were read by the old indices: read again with the final mapping.
    readPosesAndTf(team);
  }
  if (map.robots.empty()) fail("no sensor_msgs/PointCloud2 topic found (robots are found by namespace, e.g. /robot1/points)");
  setUpRobots(team);

  std::vector<std::string> cloudTopics;
  for (const RobotTopics& r : map.robots) cloudTopics.insert(cloudTopics.end(), r.clouds.begin(), r.clouds.end());
  clouds = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(cloudTopics));
  cloudCount = clouds->size();
  it = clouds->begin();
}

void RosBagSource::Impl::readPosesAndTf(std::optional<TeamInfo>& team) {
  const std::size_t n = map.robots.size();
  odom.assign(n, {});
  pose.assign(n, {});
  truth.assign(n, {});
  std::vector<std::string> topics{map.tfTopic, map.tfStaticTopic, map.teamTopic};
  for (const RobotTopics& r : map.robots)
    for (const std::string* t : {&r.odom, &r.pose, &r.truth})
      if (!t->empty()) topics.push_back(*t);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  for (const rosbag::MessageInstance& m : view) {
    int robot = -1;
    const TopicRole role = map.roleOf(m.getTopic(), robot);
    switch (role) {
      case TopicRole::Odometry:
      case TopicRole::Truth: {
        auto o = m.instantiate<ros1::Odometry>();
        if (!o) fail(m.getTopic() + " is not nav_msgs/Odometry (" + m.getDataType() + ")");
        (role == TopicRole::Odometry ? odom : truth)[std::size_t(robot)].add(
            ros1::stampedPoseOf(o->header.stamp.toSec(), o->pose.pose, o->pose.covariance));
        if (role == TopicRole::Odometry && map.robots[std::size_t(robot)].bodyFrame.empty() && !o->child_frame_id.empty())
          map.robots[std::size_t(robot)].bodyFrame = ros1::str(o->child_frame_id);
        break;
      }
      case TopicRole::Pose: {
        auto p = m.instantiate<ros1::PoseWithCovarianceStamped>();
        if (!p) fail(m.getTopic() + " is not geometry_msgs/PoseWithCovarianceStamped (" + m.getDataType() + ")");
        pose[std::size_t(robot)].add(ros1::stampedPoseOf(p->header.stamp.toSec(), p->pose.pose, p->pose.covariance));
        break;
      }
      case TopicRole::Tf:
      case TopicRole::TfStatic: {
        auto t = m.instantiate<ros1::TFMessage>();
        if (!t) break;  // some other type on /tf: not ours to read
        for (const auto& ts : t->transforms)
          tf.set(ros1::str(ts.header.frame_id), ros1::str(ts.child_frame_id), ros1::isometryOf(ts.transform));
        break;
      }
      case TopicRole::Team: {
        auto s = m.instantiate<ros1::String>();
        if (s) team = decodeTeamInfo(ros1::str(s->data), path);
        break;
      }
      default:
        break;
    }
  }
}

void RosBagSource::Impl::setUpRobots(const std::optional<TeamInfo>& team) {
  robots.clear();
  double first = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < map.robots.size(); ++i) {
    RobotTopics& rt = map.robots[i];
    Robot r;
    r.id = int(i);
    r.name = rt.name;
    r.sensor = rt.sensor;
    if (team) {
      for (std::size_t k = 0; k < team->namespaces.size(); ++k)
        if (team->namespaces[k] == rt.name) {
          r = team->robots[k];
          r.id = int(i);
        }
    }
    // The first cloud says which frame the sensor is in.
    if (!rt.clouds.empty()) {
      rosbag::View v(bag, rosbag::TopicQuery(rt.clouds));
      if (v.begin() != v.end()) {
        auto c = v.begin()->instantiate<ros1::PointCloud2>();
        if (!c) fail(rt.clouds.front() + " is not sensor_msgs/PointCloud2 (" + v.begin()->getDataType() + ")");
        first = std::min(first, c->header.stamp.toSec());
        const std::string cloudFrame = ros1::str(c->header.frame_id);
        std::string body = rt.bodyFrame;
        if (body.empty()) body = rt.name.empty() ? "base_link" : rt.name + "/base_link";
        Eigen::Isometry3d mount;
        if (tf.lookup(body, cloudFrame, mount)) r.mount = mount;
        else if (!cloudFrame.empty() && TransformTree::normalise(cloudFrame) != TransformTree::normalise(body) && !tf.empty())
          ++stats.missingMounts;
      }
    }
    robots.push_back(r);
  }
  for (const auto* tracks : {&odom, &pose, &truth})
    for (const PoseTrack& t : *tracks)
      if (!t.empty()) first = std::min(first, t.firstStamp());
  origin = team ? team->stampOrigin : (std::isfinite(first) ? first : 0.0);
  if (team) {
    room = team->room;
    sessionName = team->name;
  }
  if (sessionName.empty()) sessionName = std::filesystem::path(path).stem().string();
}

RosBagSource::RosBagSource(const std::string& path, const RosConfig& config) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->config = config;
  impl_->open();
}

RosBagSource::~RosBagSource() = default;

std::string RosBagSource::name() const { return impl_->sessionName; }
const std::vector<Robot>& RosBagSource::robots() const { return impl_->robots; }
std::optional<Room> RosBagSource::room() const { return impl_->room; }
std::size_t RosBagSource::frameCountHint() const { return impl_->cloudCount; }
const RosTopicMap& RosBagSource::topics() const { return impl_->map; }
const BagImportStats& RosBagSource::stats() const { return impl_->stats; }
double RosBagSource::stampOrigin() const { return impl_->origin; }

bool RosBagSource::next(FrameData& out, PoseSource& how) {
  Impl& d = *impl_;
  if (!d.clouds || d.it == d.clouds->end()) return false;
  const rosbag::MessageInstance& m = *d.it;
  int robot = -1;
  d.map.roleOf(m.getTopic(), robot);
  auto cloud = m.instantiate<ros1::PointCloud2>();
  const std::size_t index = d.stats.clouds++;
  if (!cloud) d.fail(m.getTopic() + " is not sensor_msgs/PointCloud2 (" + m.getDataType() + ")");
  const double ts = cloud->header.stamp.toSec();
  DecodedCloud decoded;
  try {
    decoded = decodePointCloud(ros1::viewOf(*cloud));
  } catch (const CloudError& e) {
    d.fail(m.getTopic() + " message " + std::to_string(index) + " (stamp " + std::to_string(ts) + "): " + e.what());
  }
  ++d.it;

  out = FrameData{};
  FrameMeta& meta = out.meta;
  meta.robot = robot;
  meta.stamp = ts - d.origin;
  meta.droppedInvalid = decoded.droppedInvalid;
  const std::size_t r = std::size_t(robot);
  const Robot& rb = d.robots[r];
  StampedPose p;
  bool clamped = false;
  std::optional<Pose2> odomPose;
  if (d.odom[r].at(ts, p, &clamped)) odomPose = Pose2::fromIsometry(p.isometry());
  if (d.pose[r].at(ts, p, &clamped)) {
    how = PoseSource::AsGiven;
    const Eigen::Isometry3d body = p.isometry();
    meta.estimate = Pose2::fromIsometry(body);
    meta.covariance = p.covariance;
    meta.sensorPose = body * rb.mount;
    meta.odometry = odomPose.value_or(meta.estimate);
  } else if (odomPose) {
    how = PoseSource::Filter;
    meta.odometry = *odomPose;
  } else {
    how = PoseSource::AsGiven;
    meta.sensorPose = rb.mount;
  }
  if (clamped) ++d.stats.clampedPoses;
  if (d.truth[r].at(ts, p)) meta.truth = Pose2::fromIsometry(p.isometry());
  out.points = std::move(decoded.points);
  out.truth = std::move(decoded.labels);
  d.stats.points += out.points.size();
  d.stats.droppedInvalid += decoded.droppedInvalid;
  return true;
}

}  // namespace ghostlab::io
