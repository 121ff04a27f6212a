#include "io/ros/RosLiveSource.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <ros/callback_queue.h>
#include <ros/console.h>
#include <ros/master.h>
#include <ros/ros.h>

#include "core/analysis/BodyFromSightings.h"
#include "io/ros/RosConvert.h"
#include "io/ros/RosTeamInfo.h"

namespace ghostlab::io {

namespace {
constexpr std::uint32_t kCloudQueue = 200;  // clouds buffered by roscpp before it drops
constexpr std::uint32_t kPoseQueue = 1000;

bool isLoopback(const std::string& uri) {
  return uri.find("://127.") != std::string::npos || uri.find("://localhost") != std::string::npos;
}
}  // namespace

struct RosLiveSource::Impl {
  RosLiveOptions opt;
  LiveIngest ingest;
  RosTopicMap map;
  std::unique_ptr<ros::NodeHandle> nh;
  ros::CallbackQueue queue;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::map<std::string, ros::Subscriber> subs;  // by topic
  std::map<std::string, int> slotOfRobotName;
  std::map<std::string, std::string> typeOf;  // datatype by topic, as the master lists them
  std::mutex typesMutex;
  std::thread watcher;
  std::mutex wakeMutex;
  std::condition_variable wake;
  std::atomic<bool> stopping{false}, closed{false}, masterUp{false};
  std::string uri;

  explicit Impl(RosLiveOptions o)
      : opt(std::move(o)), ingest(LiveIngestOptions{opt.config.reorderWindow, opt.config.staleAfter, 2.0}) {}

  /// Subscribes every mapped topic not yet subscribed; `fresh` drops and redoes them all
  /// (a restarted master has no record of the old ones).
  void subscribeAll(bool fresh);
  void discover();
  void watch();
  int slotFor(std::size_t mapIndex);
};

int RosLiveSource::Impl::slotFor(std::size_t i) {
  const RobotTopics& r = map.robots[i];
  auto it = slotOfRobotName.find(r.name);
  if (it != slotOfRobotName.end()) return it->second;
  const int slot = ingest.addRobot(r.name, r.sensor, r.bodyFrame, r.body, r.clouds.empty() ? "" : r.clouds.front());
  slotOfRobotName[r.name] = slot;
  // A URDF on the parameter server (robot_state_publisher's habit): the robot's own, else the team's.
  std::string urdf;
  if (!r.name.empty() && ros::param::get("/" + r.name + "/robot_description", urdf) && !urdf.empty())
    ingest.onDescription(slot, urdf, "parameter /" + r.name + "/robot_description");
  else if (ros::param::get("/robot_description", urdf) && !urdf.empty())
    ingest.onDescription(-1, urdf, "parameter /robot_description");
  return slot;
}

void RosLiveSource::Impl::subscribeAll(bool fresh) {
  if (fresh) {
    for (auto& [topic, s] : subs) s.shutdown();
    subs.clear();
  }
  auto want = [this](const std::string& topic) { return !topic.empty() && !subs.count(topic); };
  ros::NodeHandle& n = *nh;
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  auto tfHandler = [this](bool moving) {
    return [this, moving](const boost::shared_ptr<const ros1::TFMessage>& m) {
      for (const auto& t : m->transforms)
        ingest.onTransform(ros1::str(t.header.frame_id), ros1::str(t.child_frame_id), ros1::isometryOf(t.transform),
                           moving, t.header.stamp.toSec());
    };
  };
  if (want(map.descriptionTopic))
    subs[map.descriptionTopic] = n.subscribe<ros1::String>(
        map.descriptionTopic, 2,
        [this](const boost::shared_ptr<const ros1::String>& m) {
          ingest.onDescription(-1, ros1::str(m->data), "topic " + map.descriptionTopic);
        },
        ros::VoidConstPtr(), hints);
  if (want(map.tfTopic))
    subs[map.tfTopic] = n.subscribe<ros1::TFMessage>(map.tfTopic, kPoseQueue, tfHandler(true), ros::VoidConstPtr(), hints);
  if (want(map.tfStaticTopic))
    subs[map.tfStaticTopic] =
        n.subscribe<ros1::TFMessage>(map.tfStaticTopic, kPoseQueue, tfHandler(false), ros::VoidConstPtr(), hints);
  if (want(map.teamTopic)) subs[map.teamTopic] = (n.subscribe<ros1::String>(
      map.teamTopic, 10,
      [this](const boost::shared_ptr<const ros1::String>& m) {
        try {
          ingest.onTeam(decodeTeamInfo(ros1::str(m->data), map.teamTopic));
        } catch (const std::exception&) {
          // A bad team description leaves discovery's names in place.
        }
      },
      ros::VoidConstPtr(), hints));
  for (std::size_t i = 0; i < map.robots.size(); ++i) {
    const int slot = slotFor(i);
    const RobotTopics& r = map.robots[i];
    for (const std::string& topic : r.clouds) {
      if (!want(topic)) continue;
      std::string type;
      {
        std::lock_guard lock(typesMutex);
        auto t = typeOf.find(topic);
        if (t != typeOf.end()) type = t->second;
      }
      if (type.empty()) continue;  // not advertised yet: its type says how to subscribe
      if (type == "sensor_msgs/LaserScan")
        subs[topic] = n.subscribe<ros1::LaserScan>(
            topic, kCloudQueue,
            [this, slot](const boost::shared_ptr<const ros1::LaserScan>& m) {
              LaserScanData d;
              d.angleMin = m->angle_min;
              d.angleMax = m->angle_max;
              d.angleIncrement = m->angle_increment;
              d.timeIncrement = m->time_increment;
              d.scanTime = m->scan_time;
              d.rangeMin = m->range_min;
              d.rangeMax = m->range_max;
              d.ranges.assign(m->ranges.begin(), m->ranges.end());
              d.intensities.assign(m->intensities.begin(), m->intensities.end());
              ingest.onScan(slot, m->header.stamp.toSec(), ros1::str(m->header.frame_id), std::move(d),
                            RosLiveSource::now(), m->header.seq);
            },
            ros::VoidConstPtr(), hints);
      else if (type == "sensor_msgs/PointCloud2")
        subs[topic] = n.subscribe<ros1::PointCloud2>(
            topic, kCloudQueue,
            [this, slot](const boost::shared_ptr<const ros1::PointCloud2>& m) {
              ingest.onCloud(slot, m->header.stamp.toSec(), ros1::str(m->header.frame_id), ros1::viewOf(*m),
                             RosLiveSource::now(), m->header.seq);
            },
            ros::VoidConstPtr(), hints);
    }
    auto descriptionSub = [&](const std::string& topic, int target) {
      if (!want(topic)) return;
      subs[topic] = n.subscribe<ros1::String>(
          topic, 2,
          [this, target, topic](const boost::shared_ptr<const ros1::String>& m) {
            ingest.onDescription(target, ros1::str(m->data), "topic " + topic);
          },
          ros::VoidConstPtr(), hints);
    };
    descriptionSub(r.description, slot);
    auto odomSub = [&](const std::string& topic, LiveIngest::PoseKind kind) {
      if (!want(topic)) return;
      subs[topic] = (n.subscribe<ros1::Odometry>(
          topic, kPoseQueue,
          [this, slot, kind](const boost::shared_ptr<const ros1::Odometry>& m) {
            ingest.onPose(slot, kind, ros1::stampedPoseOf(m->header.stamp.toSec(), m->pose.pose, m->pose.covariance),
                          RosLiveSource::now());
          },
          ros::VoidConstPtr(), hints));
    };
    odomSub(r.odom, LiveIngest::PoseKind::Odometry);
    odomSub(r.truth, LiveIngest::PoseKind::Truth);
    if (want(r.pose))
      subs[r.pose] = (n.subscribe<ros1::PoseWithCovarianceStamped>(
          r.pose, kPoseQueue,
          [this, slot](const boost::shared_ptr<const ros1::PoseWithCovarianceStamped>& m) {
            ingest.onPose(slot, LiveIngest::PoseKind::Estimate,
                          ros1::stampedPoseOf(m->header.stamp.toSec(), m->pose.pose, m->pose.covariance),
                          RosLiveSource::now());
          },
          ros::VoidConstPtr(), hints));
  }
}

void RosLiveSource::Impl::discover() {
  ros::master::V_TopicInfo info;
  if (!ros::master::getTopics(info)) return;
  std::vector<TopicInfo> topics;
  bool newTypes = false;
  {
    std::lock_guard lock(typesMutex);
    for (const auto& t : info) {
      topics.push_back({t.name, t.datatype});
      newTypes |= typeOf.emplace(t.name, t.datatype).second;
    }
  }
  if (!opt.config.robots.empty()) {  // a config fixes the team; its topics are subscribed as they appear
    if (newTypes) subscribeAll(false);
    return;
  }
  // Pose topics may appear after their robot's cloud topic: re-attach on every pass.
  RosTopicMap before = map;
  map.extend(topics);
  bool changed = map.robots.size() != before.robots.size();
  for (std::size_t i = 0; i < before.robots.size() && !changed; ++i)
    changed = before.robots[i].odom != map.robots[i].odom || before.robots[i].pose != map.robots[i].pose ||
              before.robots[i].truth != map.robots[i].truth || before.robots[i].clouds != map.robots[i].clouds;
  if (changed || newTypes) subscribeAll(false);
}

void RosLiveSource::Impl::watch() {
  bool everUp = masterUp;
  while (!stopping) {
    const bool up = ros::master::check();
    if (up && !masterUp) {
      if (everUp) ingest.noteMasterBack();
      subscribeAll(true);  // a (re)started master has no record of our subscriptions
      everUp = true;
    } else if (!up && masterUp) {
      ingest.noteMasterLost();
    }
    masterUp = up;
    if (up) discover();
    std::unique_lock lock(wakeMutex);
    wake.wait_for(lock, std::chrono::duration<double>(opt.pollInterval), [this] { return stopping.load(); });
  }
}

RosLiveSource::RosLiveSource(RosLiveOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& d = *impl_;
  d.uri = d.opt.masterUri;
  if (d.uri.empty()) {
    const char* env = std::getenv("ROS_MASTER_URI");
    d.uri = env && *env ? env : "http://127.0.0.1:11311";
  }
  if (d.uri.rfind("http://", 0) != 0)
    throw std::runtime_error("--master " + d.uri + ": a ROS master URI looks like http://HOST:PORT");
  if (ros::isInitialized()) throw std::runtime_error("a live ROS source is already running in this process");
  ros::M_string remap{{"__master", d.uri}};
  if (isLoopback(d.uri)) remap["__hostname"] = "127.0.0.1";  // stay on loopback with a loopback master
  ros::init(remap, d.opt.nodeName,
            ros::init_options::NoSigintHandler | ros::init_options::AnonymousName | ros::init_options::NoRosout);
  ros::master::setRetryTimeout(ros::WallDuration(0.5));
  // roscpp logs INFO to stdout, where --json reports go: keep it to warnings (stderr).
  if (ros::console::set_logger_level(ROSCONSOLE_DEFAULT_NAME, ros::console::levels::Warn))
    ros::console::notifyLoggerLevelsChanged();
  ros::start();
  d.nh = std::make_unique<ros::NodeHandle>();
  d.nh->setCallbackQueue(&d.queue);
  d.map = RosTopicMap::make(d.opt.config, {});
  d.masterUp = false;
  // Subscribing needs the master; with a config (or just tf/team topics) try now, and the
  // watcher subscribes again whenever the master (re)appears.
  if (ros::master::check()) {
    d.masterUp = true;
    d.subscribeAll(false);
  }
  d.spinner = std::make_unique<ros::AsyncSpinner>(1, &d.queue);
  d.spinner->start();
  d.watcher = std::thread([this] { impl_->watch(); });
}

RosLiveSource::~RosLiveSource() {
  close();
  ros::shutdown();
}

void RosLiveSource::close() {
  Impl& d = *impl_;
  if (d.closed.exchange(true)) return;
  d.stopping = true;
  d.wake.notify_all();
  if (d.watcher.joinable()) d.watcher.join();
  if (d.spinner) d.spinner->stop();
  for (auto& [topic, s] : d.subs) s.shutdown();
  d.subs.clear();
  d.ingest.flush();
}

double RosLiveSource::now() { return ros::WallTime::now().toSec(); }

const std::vector<Robot>& RosLiveSource::robots() const {
  robots_ = impl_->ingest.robots();
  return robots_;
}

bool RosLiveSource::next(FrameData& out, PoseSource& how) {
  if (!impl_->closed) impl_->ingest.tick(now());
  return impl_->ingest.pop(out, how);
}

bool RosLiveSource::wakeOnArrival(std::function<void()> wake) {
  impl_->ingest.setArrivalHook(std::move(wake));
  return true;
}

bool RosLiveSource::holdsFrames() const { return impl_->ingest.holdsFrames(); }

bool RosLiveSource::done() const { return impl_->closed && impl_->ingest.readyCount() == 0; }

std::vector<RobotLiveStatus> RosLiveSource::status() const { return impl_->ingest.status(now()); }
std::vector<std::string> RosLiveSource::notes() const { return impl_->ingest.notes(); }
void RosLiveSource::finish(Session& session) {
  for (std::string& n : notes()) session.importNotes.push_back(std::move(n));
  estimateDefaultBodies(session);  // a body nothing the team published gave, from its sightings
}
LiveFaults RosLiveSource::faults() const { return impl_->ingest.faults(); }
MasterStatus RosLiveSource::master() const { return {impl_->masterUp.load(), impl_->uri}; }

}  // namespace ghostlab::io
