#include "io/KthLayout.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <fstream>
#include <sstream>

#include "core/analysis/BodyFromSightings.h"
#include "core/analysis/UnnamedLog.h"
#include "core/fusion/ScanTracks.h"
#include "io/AtomicFile.h"
#include "io/PcdHeader.h"
#include "io/PcdReader.h"
#include "io/PcdWriter.h"
#include "io/PointDecoding.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

struct KthReader::State {
  fs::path dir;
  std::vector<fs::path> scans;
  std::vector<Robot> robots;
  std::vector<float> gt;       // gt_cloud intensity per point, empty when there is none
  std::size_t gtUsed = 0;
  std::size_t nextScan = 0;
  fs::path gtFile;
  std::vector<int> robotOfScan;
  std::string robotSource;
};

namespace {

bool numericStem(const fs::path& p, unsigned long long& out) {
  const std::string s = p.stem().string();
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoull(s);
  return true;
}

/// robot_ids.txt: "# ..." comment lines, then one "<scan name stem> <robot id>" line per
/// scan, in scan order.
std::vector<int> readRobotIds(const fs::path& file, const std::vector<fs::path>& scans) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<int> ids;
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string stem;
    long long id = -1;
    std::string extra;
    if (!(ls >> stem >> id) || (ls >> extra) || id < 0 || id > 255)
      throw std::runtime_error(file.string() + ": line " + std::to_string(lineNo) +
                               ": expected '<scan name> <robot id 0-255>'");
    if (ids.size() >= scans.size() || scans[ids.size()].stem().string() != stem)
      throw std::runtime_error(file.string() + ": line " + std::to_string(lineNo) + ": scan '" + stem + "' where '" +
                               (ids.size() < scans.size() ? scans[ids.size()].stem().string() : std::string("(none)")) +
                               "' was expected (one line per scan of pcd/, in scan order)");
    ids.push_back(int(id));
  }
  if (ids.size() != scans.size())
    throw std::runtime_error(file.string() + ": names " + std::to_string(ids.size()) + " scans but pcd/ holds " +
                             std::to_string(scans.size()));
  return ids;
}

}  // namespace

namespace {
// The scans of DIR/pcd/, numeric names in numeric order (000010 after 000009, and 10 after 9 too).
std::vector<fs::path> listScans(const fs::path& dir) {
  std::vector<fs::path> scans;
  for (const auto& e : fs::directory_iterator(dir / "pcd"))
    if (e.is_regular_file() && e.path().extension() == ".pcd") scans.push_back(e.path());
  if (scans.empty()) throw std::runtime_error((dir / "pcd").string() + ": holds no .pcd scans");
  std::sort(scans.begin(), scans.end(), [](const fs::path& a, const fs::path& b) {
    unsigned long long x, y;
    if (numericStem(a, x) && numericStem(b, y) && x != y) return x < y;
    return a.filename() < b.filename();
  });
  return scans;
}

std::string robotIdsText(const std::vector<std::string>& stems, const std::vector<int>& robotOfScan) {
  std::ostringstream ids;
  ids << "# ghostlab robot ids: one line per scan of pcd/, in scan order: <scan name> <robot id>\n";
  for (std::size_t i = 0; i < stems.size(); ++i) ids << stems[i] << ' ' << robotOfScan[i] << '\n';
  return ids.str();
}
}  // namespace

void writeKthRobotIds(const fs::path& dir, const std::vector<int>& robotOfScan) {
  const fs::path file = dir / kKthRobotIdsFile;
  if (!KthReader::isKthDir(dir)) throw std::runtime_error(dir.string() + ": not a KTH DynamicMap folder (no pcd/ folder)");
  const std::vector<fs::path> scans = listScans(dir);
  if (scans.size() != robotOfScan.size())
    throw std::runtime_error(file.string() + ": " + std::to_string(robotOfScan.size()) + " robot ids for the " +
                             std::to_string(scans.size()) + " scans of pcd/");
  for (const int id : robotOfScan)
    if (id < 0 || id > 255) throw std::runtime_error(file.string() + ": robot id " + std::to_string(id) + " is outside 0-255");
  std::vector<std::string> stems;
  stems.reserve(scans.size());
  for (const fs::path& f : scans) stems.push_back(f.stem().string());
  writeFileAtomically(file, robotIdsText(stems, robotOfScan));
}

bool KthReader::isKthDir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "pcd", ec);
}

KthReader::KthReader(fs::path dir) : s_(std::make_unique<State>()) {
  s_->dir = std::move(dir);
  if (!isKthDir(s_->dir)) throw std::runtime_error(s_->dir.string() + ": not a KTH DynamicMap folder (no pcd/ folder)");
  s_->scans = listScans(s_->dir);
  const fs::path idsFile = s_->dir / kKthRobotIdsFile;
  std::error_code idEc;
  int robots = 1;
  if (fs::exists(idsFile, idEc)) {
    s_->robotOfScan = readRobotIds(idsFile, s_->scans);
    s_->robotSource = kKthRobotIdsFile;
  } else {
    std::vector<Eigen::Isometry3d> poses;
    poses.reserve(s_->scans.size());
    for (const fs::path& f : s_->scans) poses.push_back(readPcdHeader(f).viewpoint);
    ScanTracks tracks = inferScanTracks(poses);
    s_->robotOfScan = std::move(tracks.robotOfScan);
    s_->robotSource = "inferred from pose continuity";
  }
  for (const int id : s_->robotOfScan) robots = std::max(robots, id + 1);
  s_->robots = unnamedRobots(robots);

  s_->gtFile = s_->dir / "gt_cloud.pcd";
  std::error_code ec;
  if (fs::exists(s_->gtFile, ec)) {
    const PointTable t = readPcd(s_->gtFile);
    const PointField* fi = t.field("intensity");
    if (!fi) throw std::runtime_error(s_->gtFile.string() + ": has no intensity field (0 static / 1 dynamic)");
    DecodedPoints all = decodePoints(t, s_->gtFile);
    if (all.droppedInvalid > 0)
      throw std::runtime_error(s_->gtFile.string() + ": " + std::to_string(all.droppedInvalid) +
                               " points have non-finite coordinates");
    s_->gt = std::move(all.points.intensity);
  }
}

KthReader::~KthReader() = default;

std::string KthReader::name() const {
  const fs::path d = s_->dir.filename().empty() ? s_->dir.parent_path() : s_->dir;
  return d.filename().string();
}
const std::vector<Robot>& KthReader::robots() const { return s_->robots; }
std::size_t KthReader::frameCountHint() const { return s_->scans.size(); }
const std::string& KthReader::robotSource() const { return s_->robotSource; }

void KthReader::finish(Session& session) {
  if (session.robots.size() < 2) return;
  session.importNotes.push_back(std::to_string(session.robots.size()) + " robots, " + s_->robotSource);
  BodyFromSightingsParams bp;
  bp.nearestOnly = true;  // the layout says nothing of the bodies
  estimateDefaultBodies(session, bp);
}

bool KthReader::next(FrameData& out, PoseSource& how) {
  if (s_->nextScan >= s_->scans.size()) {
    if (!s_->gt.empty() && s_->gtUsed != s_->gt.size())
      throw std::runtime_error(s_->gtFile.string() + ": holds " + std::to_string(s_->gt.size()) +
                               " points but the scans in pcd/ hold " + std::to_string(s_->gtUsed) +
                               " (expected all scans concatenated)");
    return false;
  }
  const fs::path file = s_->scans[s_->nextScan];
  const PointTable t = readPcd(file);
  DecodedPoints d = decodePoints(t, file);

  out = FrameData{};
  FrameMeta& m = out.meta;
  m.robot = s_->robotOfScan[s_->nextScan];
  m.stamp = double(s_->nextScan);  // the layout has no stamps: one scan per second
  m.sensorPose = t.viewpoint;
  m.estimate = Pose2::fromIsometry(t.viewpoint);
  m.odometry = m.estimate;
  m.covariance.setZero();
  m.droppedInvalid = d.droppedInvalid;

  const std::size_t n = d.points.size();
  // World -> sensor frame, in double.
  const Eigen::Isometry3d inv = t.viewpoint.inverse();
  for (std::size_t i = 0; i < n; ++i) {
    float* p = d.points.xyz.data() + 3 * i;
    const Eigen::Vector3d l = inv * Eigen::Vector3d(p[0], p[1], p[2]);
    p[0] = float(l.x()), p[1] = float(l.y()), p[2] = float(l.z());
  }
  if (!s_->gt.empty()) {
    // gt_cloud.pcd is the scans' valid points concatenated, in scan order.
    if (s_->gtUsed + n > s_->gt.size())
      throw std::runtime_error(s_->gtFile.string() + ": holds " + std::to_string(s_->gt.size()) +
                               " points, fewer than the scans in pcd/");
    out.truth.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      out.truth.push_back(s_->gt[s_->gtUsed + i] >= 0.5f ? label::ghostOf(0) : label::kStatic);
    s_->gtUsed += n;
  }
  out.points = std::move(d.points);
  how = PoseSource::AsGiven;
  ++s_->nextScan;
  return true;
}

void writeKth(const Session& s, const fs::path& dir, Progress* progress, bool robotIds) {
  AtomicDirectory out(dir);
  try {
    fs::create_directory(out.path() / "pcd");
    const FusedCloud& c = s.cloud();
    const std::size_t frames = s.frames().size();
    for (std::size_t i = 0; i < frames; ++i) {
      const Frame& f = s.frames()[i];
      PointTable t;
      t.addField("x", FieldType::Float32);
      t.addField("y", FieldType::Float32);
      t.addField("z", FieldType::Float32);
      t.addField("intensity", FieldType::Float32);
      t.resize(f.count);
      t.viewpoint = f.meta.sensorPose;
      for (std::size_t k = 0; k < f.count; ++k) {
        std::uint8_t* rec = t.data.data() + k * t.pointStep;
        std::memcpy(rec, c.xyz.data() + 3 * (f.offset + k), 12);
        const float intensity = c.intensityAt(f.offset + k);
        std::memcpy(rec + 12, &intensity, 4);
      }
      char name[32];
      std::snprintf(name, sizeof name, "%06zu.pcd", i);
      writeBinaryPcd(out.path() / "pcd" / name, t);
      reportProgress(progress, 0.9 * double(i + 1) / double(frames));
    }
    if (robotIds) {
      std::vector<std::string> stems(frames);
      std::vector<int> robots(frames);
      for (std::size_t i = 0; i < frames; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%06zu", i);
        stems[i] = name;
        robots[i] = s.frames()[i].meta.robot;
      }
      writeFileAtomically(out.path() / kKthRobotIdsFile, robotIdsText(stems, robots));
    }
    if (s.hasTruth()) {
      PointTable t;
      t.addField("x", FieldType::Float32);
      t.addField("y", FieldType::Float32);
      t.addField("z", FieldType::Float32);
      t.addField("intensity", FieldType::Float32);
      t.resize(s.pointCount());
      for (std::size_t k = 0; k < s.pointCount(); ++k) {
        std::uint8_t* rec = t.data.data() + k * t.pointStep;
        std::memcpy(rec, c.xyz.data() + 3 * k, 12);
        const float dyn = label::isGhost(s.truth().codes[k]) ? 1.0f : 0.0f;
        std::memcpy(rec + 12, &dyn, 4);
      }
      writeBinaryPcd(out.path() / "gt_cloud.pcd", t);
    }
    out.commit();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(out.named(e.what()));
  }
  reportProgress(progress, 1.0);
}

}  // namespace ghostlab::io
