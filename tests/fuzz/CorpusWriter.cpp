// ghostlab-fuzz-corpus OUT: writes the fuzz targets' seed corpora, OUT/<target>/..., from
// the simulator: a small simulated team (two robots, a few frames, a few dozen points per
// frame, so libFuzzer's inputs stay small) written in every format the targets read, by
// GhostLab's writers and, for PCD and PLY, by PCL's (a writer we did not write).
// tests/fuzz/make_corpus.sh runs it and adds the logs the formats' reference writers make.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <zstd.h>

#include "core/ThreadLimit.h"
#include "core/filters/Filter.h"
#include "core/model/Session.h"
#include "core/sim/TeamSimulator.h"
#include "io/FilterParamsReader.h"
#include "io/LabelSidecar.h"
#include "io/FilterParamsWriter.h"
#include "io/KthLayout.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"
#include "io/ros/RecordedLog.h"
#include "io/ros2/CdrMessages.h"
#include "io/ros2/McapReader.h"
#include "io/ros2/Ros2LogWriter.h"
#include "ui/app/InputRecording.h"
#include "ui/state/AppState.h"
#ifdef GHOSTLAB_WITH_ROS
#include "io/ros/RosBagWriter.h"
#endif

namespace fs = std::filesystem;
using namespace ghostlab;

namespace {

void put(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string slurp(const fs::path& file) {
  std::ifstream f(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// The first `frames` frames of each robot of a simulated team, every k-th point of each
/// (at most `points` per frame), with their truth.
Session smallTeam(const std::string& scenario, std::uint64_t seed, std::size_t frames, std::size_t points) {
  const Session full = sim::simulate(io::loadScenario(scenario), seed);
  Session s;
  s.name = "fuzz-" + scenario;
  s.robots = full.robots;
  s.room = full.room;
  std::vector<std::size_t> taken(full.robots.size(), 0);
  for (const Frame& f : full.frames()) {
    const auto r = std::size_t(f.meta.robot);
    if (taken[r] >= frames || f.count == 0) continue;
    ++taken[r];
    FrameData d;
    d.meta = f.meta;
    const std::size_t step = std::max<std::size_t>(1, f.count / points);
    for (std::size_t i = 0; i < f.count; i += step) {
      d.points.xyz.insert(d.points.xyz.end(), f.localXyz.begin() + std::ptrdiff_t(3 * i),
                          f.localXyz.begin() + std::ptrdiff_t(3 * i + 3));
      if (full.hasTruth()) d.truth.push_back(full.truth().codes[f.offset + i]);
    }
    s.append(std::move(d), PoseSource::AsGiven);
  }
  return s;
}

template <class Point>
void writePclClouds(const fs::path& dir, const std::string& stem, const pcl::PointCloud<Point>& cloud) {
  fs::create_directories(dir);
  pcl::io::savePCDFileASCII((dir / (stem + "-ascii.pcd")).string(), cloud);
  pcl::io::savePCDFileBinary((dir / (stem + "-binary.pcd")).string(), cloud);
  pcl::io::savePCDFileBinaryCompressed((dir / (stem + "-compressed.pcd")).string(), cloud);
}

void pcdAndPly(const Session& s, const fs::path& out) {
  const FusedCloud& c = s.cloud();
  const std::size_t n = std::min<std::size_t>(c.size(), 64);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::PointCloud<pcl::PointXYZRGBA> rgba;
  pcl::PointCloud<pcl::PointXYZI> xyzi;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = c.point(i);
    xyz.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::PointXYZRGBA q;
    q.x = p.x(); q.y = p.y(); q.z = p.z();
    q.r = std::uint8_t(40 * i); q.g = 200; q.b = std::uint8_t(255 - i); q.a = 255;
    rgba.push_back(q);
    pcl::PointXYZI r;
    r.x = p.x(); r.y = p.y(); r.z = p.z(); r.intensity = float(i);
    xyzi.push_back(r);
  }
  // An organized cloud as depth-camera drivers write them: 8 x 6 pixels, NaN holes.
  pcl::PointCloud<pcl::PointXYZRGBA> organized(8, 6);
  for (std::size_t i = 0; i < organized.size(); ++i) {
    pcl::PointXYZRGBA& q = organized[i];
    const bool hole = i % 5 == 0;
    q.x = hole ? NAN : 0.01f * float(i % 8);
    q.y = hole ? NAN : 0.01f * float(i / 8);
    q.z = hole ? NAN : 1.0f + 0.001f * float(i);
    q.r = q.g = q.b = std::uint8_t(i * 5);
    q.a = 255;
  }
  organized.sensor_origin_ = Eigen::Vector4f(0.1f, 0.2f, 0.3f, 0);
  for (const char* t : {"pcd", "kth_scan"}) {
    const fs::path dir = out / t;
    writePclClouds(dir, "xyz", xyz);
    writePclClouds(dir, "rgba", rgba);
    writePclClouds(dir, "xyzi", xyzi);
    writePclClouds(dir, "organized", organized);
  }
  const fs::path ply = out / "ply";
  fs::create_directories(ply);
  pcl::io::savePLYFileASCII((ply / "xyz-ascii.ply").string(), xyz);
  pcl::io::savePLYFileBinary((ply / "xyz-binary.ply").string(), xyz);
  pcl::io::savePLYFileASCII((ply / "rgba-ascii.ply").string(), rgba);
  pcl::io::savePLYFileBinary((ply / "xyzi-binary.ply").string(), xyzi);
}

void sessionFiles(const Session& s, const fs::path& out, const fs::path& work) {
  const fs::path dir = work / "session";
  io::writeSession(s, dir);
  put(out / "session_manifest" / "manifest.json", slurp(dir / "manifest.json"));
  // Label files: the prefix is the two-byte point count the targets expect.
  const std::size_t n = std::min<std::size_t>(s.pointCount(), 0xFFFF);
  const std::string count{char(n & 0xFF), char(n >> 8)};
  io::writeLabelFile(work / "truth.label", s.truth());
  put(out / "label_kitti" / "truth", count + slurp(work / "truth.label"));
  put(out / "label_kitti" / "bad-wrong-count", std::string{char(3), char(0)} + slurp(work / "truth.label"));
  io::exportLabelsPcd(work / "labels.pcd", s.cloud(), s.truth());
  put(out / "label_pcd" / "truth", count + slurp(work / "labels.pcd"));
  // The benchmark layout, with robot ids.
  const fs::path kth = work / "kth";
  io::writeKth(s, kth, nullptr, /*robotIds=*/true);
  // The target names its one scan 000000.pcd: its robot_ids.txt is the comments and that
  // scan's line, renamed.
  std::istringstream ids(slurp(kth / io::kKthRobotIdsFile));
  std::string comments, line;
  std::map<std::string, std::string> robotOf;
  while (std::getline(ids, line)) {
    if (!line.empty() && line[0] == '#') comments += line + "\n";
    else if (const auto space = line.find(' '); space != std::string::npos) robotOf[line.substr(0, space)] = line.substr(space + 1);
  }
  int i = 0;
  for (const auto& e : fs::directory_iterator(kth / "pcd")) {
    if (i++ >= 3) break;
    const std::string stem = e.path().stem().string();
    std::string input = slurp(e.path());
    if (i == 1) input += "\n#robot_ids.txt\n" + comments + "000000 " + robotOf.at(stem) + "\n";
    put(out / "kth_scan" / ("scan-" + stem), input);
  }
}

void jsonFiles(const fs::path& out) {
  for (const std::string& name : io::scenarioNames()) {
    const fs::path file = fs::path(GHOSTLAB_SOURCE_ASSETS) / "scenarios" / (name + ".json");
    if (fs::exists(file)) put(out / "scenario_json" / (name + ".json"), slurp(file));
  }
  for (const auto& e : fs::directory_iterator(fs::path(GHOSTLAB_SOURCE_ASSETS) / "presets")) {
    const auto filter = io::readFilterParams(e.path());
    put(out / "filter_params" / e.path().filename(), io::filterParamsToJson(*filter).dump(2));
  }
  {
    io::LabelSidecar sidecar;
    sidecar.provenance = {"alice", 1766273000, 1766276600, 812.5, "ghostlab 0.1.0"};
    put(out / "label_sidecar" / "hand.label.json", io::formatLabelSidecar(sidecar));
    sidecar.review = labels::ReviewState{{"a.label", "b.label"}, {3, 9, 40}, {{1, 2, 0}, {2, 1, 243}}, {1, 0, 0}, 1};
    put(out / "label_sidecar" / "review.label.json", io::formatLabelSidecar(sidecar));
  }
  // A ROS topic config (`live --config`) with every key it reads, as a user writes one.
  put(out / "ros_config" / "team.json", R"({
  "reorder_window": 0.25,
  "stale_after": 2.0,
  "robots": [
    {"name": "alpha", "points": "/alpha/points", "odom": "/alpha/odom", "pose": "/alpha/amcl_pose",
     "truth": "/alpha/ground_truth", "body_frame": "alpha/base_link", "description": "/alpha/robot_description",
     "body": {"size": [0.5, 0.4, 0.3], "wheel_clearance": 0.05}, "sensor": "down-laser"},
    {"name": "bravo", "points": ["/bravo/front/points", "/bravo/rear/points"], "sensor": "stereo"}
  ]
}
)");
  put(out / "label_classes" / "classes.json", slurp(fs::path(GHOSTLAB_SOURCE_ASSETS) / "labels" / "classes.json"));
  ui::AppState state;
  put(out / "ui_state" / "default.json", ui::toJson(state));
  state.colourMode = "truth";
  state.view = "robot:0@1.5";
  state.robotShown = {1, 0};
  state.selectedPoints = {1, 5, 9};
  state.selectedBox = Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3));
  state.filterName = "occupancy";
  state.filterParamsJson = R"({"filter":"occupancy"})";
  put(out / "ui_state" / "edited.json", ui::toJson(state));
  ui::InputRecording rec;
  rec.source = "sim:lap-laser";
  rec.stateJson = ui::toJson(ui::AppState{});
  rec.frames = 6;
  rec.steps[2] = 0.05;
  std::vector<ui::InputEvent> events{ui::InputEvent::move(10, 20), ui::InputEvent::button(0, 1),
                                     ui::InputEvent::scroll(0, -1), ui::InputEvent::key(65, 1, 2),
                                     ui::InputEvent::character(0x41), ui::InputEvent::resize(800, 600),
                                     ui::InputEvent::drop({"a.pcd", "b.ply"})};
  for (std::size_t k = 0; k < events.size(); ++k) events[k].frame = k;
  rec.events = events;
  put(out / "input_recording" / "all-kinds.json", ui::formatRecording(rec));
}

std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
    for (std::size_t k = 0; k < 4; ++k) out += i + k <= bytes.size() ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string zstdFrame(const std::string& bytes) {
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

/// The MCAP log of the team, and from its messages the CDR and PointCloud2 corpora, and
/// work/team.jsonl: every message a line (topic, type, t, base64 CDR and its zstd frame),
/// from which make_corpus.sh has tests/ros2/write_rosbag2.py (Python's sqlite3) write the
/// team as rosbag2 folders.
void rosFiles(const Session& s, const fs::path& out, const fs::path& work) {
  fs::create_directories(out / "mcap");
  io::writeMcapLog(s, out / "mcap" / "team.mcap");
  static const std::vector<std::string> kTypes{"sensor_msgs/PointCloud2", "sensor_msgs/LaserScan", "nav_msgs/Odometry",
                                               "geometry_msgs/PoseWithCovarianceStamped", "geometry_msgs/PoseStamped",
                                               "tf2_msgs/TFMessage", "std_msgs/String"};
  io::ros2::McapReader reader(out / "mcap" / "team.mcap");
  std::set<std::uint16_t> ids;
  for (const auto& c : reader.channels()) ids.insert(c.id);
  std::set<std::string> seenTopics;
  std::ofstream jsonl(work / "team.jsonl");
  auto stream = reader.messages(ids, false);
  io::ros2::McapMessage m;
  while (stream->next(m)) {
    const io::ros2::McapChannel* channel = nullptr;
    for (const auto& c : reader.channels())
      if (c.id == m.channelId) channel = &c;
    const io::ros2::McapSchema* schema = reader.schemaOf(*channel);
    std::string type = io::rosDatatype(schema->name);
    const std::string payload(reinterpret_cast<const char*>(m.data), m.size);
    jsonl << R"({"topic":")" << channel->topic << R"(","type":")" << schema->name << R"(","t":")" << m.logTime
          << R"(","data":")" << base64(payload) << R"(","zdata":")" << base64(zstdFrame(payload)) << "\"}\n";
    std::size_t k = 0;
    while (k < kTypes.size() && kTypes[k] != type) ++k;
    if (k == kTypes.size() || !seenTopics.insert(channel->topic).second) continue;
    std::string stem = channel->topic.substr(1);
    std::replace(stem.begin(), stem.end(), '/', '-');
    put(out / "cdr_message" / stem, std::string(1, char(k)) + payload);
    // Foxglove frames: the message as a server sends it (opcode 1, subscription, receive time).
    std::string frame = std::string(1, char(1)) + std::string(1, char(0x01)) + u32(7);
    const std::uint64_t t = m.logTime;
    frame += std::string(reinterpret_cast<const char*>(&t), 8) + payload;
    put(out / "foxglove_frame" / ("data-" + stem), frame);
    if (k == 0) {
      io::LogMessage msg;
      msg.datatype = type;
      io::ros2::decodeCdrMessage(m.data, m.size, msg);
      const io::CloudView& c = msg.cloud;
      std::string b = u32(c.height) + u32(c.width) + u32(c.pointStep) + u32(c.rowStep) + char(c.bigEndian) +
                      char(c.fields.size());
      for (const auto& f : c.fields) b += char(f.name.size()) + f.name + u32(f.offset) + char(f.datatype) + u32(f.count);
      b.append(reinterpret_cast<const char*>(c.data), c.dataSize);
      put(out / "pointcloud2" / stem, b);
    }
  }
  // Foxglove text frames, as foxglove_bridge sends them on connecting.
  put(out / "foxglove_frame" / "server-info", std::string(1, char(0)) +
      R"({"op":"serverInfo","name":"foxglove_bridge","capabilities":["time"],"supportedEncodings":["cdr"],"metadata":{}})");
  put(out / "foxglove_frame" / "advertise", std::string(1, char(0)) +
      R"({"op":"advertise","channels":[{"id":1,"topic":"/alpha/points","encoding":"cdr","schemaName":"sensor_msgs/msg/PointCloud2","schema":"std_msgs/Header header\nuint32 height","schemaEncoding":"ros2msg"}]})");
  put(out / "foxglove_frame" / "status", std::string(1, char(0)) + R"({"op":"status","level":1,"message":"slow"})");
  put(out / "foxglove_frame" / "unadvertise", std::string(1, char(0)) + R"({"op":"unadvertise","channelIds":[1,2]})");
#ifdef GHOSTLAB_WITH_ROS
  fs::create_directories(out / "ros_bag");
  io::writeRosBag(s, (out / "ros_bag" / "team.bag").string());
#endif
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ghostlab-fuzz-corpus OUT_DIR\n";
    return 2;
  }
  try {
    // GHOSTLAB_THREADS, as every test program honours it (tests/TestMain.cpp): the TSan
    // preset's 1 keeps the simulator's TBB loops on this thread.
    const auto limit = limitThreads(threadLimitFromEnvironment());
    const fs::path out = argv[1];
    const fs::path work = out / ".work";
    fs::remove_all(work);
    fs::create_directories(work);
    const Session laser = smallTeam("lap-laser", 1, 3, 24);
    const Session stereo = smallTeam("lap-stereo", 1, 2, 24);
    pcdAndPly(stereo, out);
    sessionFiles(laser, out, work);
    jsonFiles(out);
    rosFiles(laser, out, work);
    // OUT/.work/session stays: make_corpus.sh hands it to the reference writers.
    std::cout << "wrote the seed corpora under " << out.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "ghostlab-fuzz-corpus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
