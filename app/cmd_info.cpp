// ghostlab info PATH [--json]: what a session holds: robots, frames, points, ghost and
// static points (when the truth is known), bounds, dropped invalid points, and the pose
// error of odometry and of the filtered pose against the truth (when known).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/CommandRegistry.h"
#include "app/ProgressBar.h"
#include "core/model/PoseError.h"
#include "io/SessionSource.h"

namespace ghostlab::app {
namespace {

struct InfoOptions {
  std::string path;
  bool json = false;
};

struct RobotCounts {
  std::size_t frames = 0, points = 0, ghosts = 0, statics = 0, dropped = 0;
};

struct SessionCounts {
  std::vector<RobotCounts> robots;
  std::size_t ghosts = 0, statics = 0, dropped = 0;
};

SessionCounts countSession(const Session& s) {
  SessionCounts c;
  c.robots.resize(s.robots.size());
  for (const Frame& f : s.frames()) {
    RobotCounts& r = c.robots[std::size_t(f.meta.robot)];
    ++r.frames;
    r.points += f.count;
    r.dropped += f.meta.droppedInvalid;
    c.dropped += f.meta.droppedInvalid;
    if (s.hasTruth())
      for (std::size_t i = f.offset; i < f.offset + f.count; ++i) {
        const LabelCode code = s.truth().codes[i];
        r.ghosts += label::isGhost(code);
        r.statics += label::isStatic(code);
      }
  }
  for (const RobotCounts& r : c.robots) {
    c.ghosts += r.ghosts;
    c.statics += r.statics;
  }
  return c;
}

nlohmann::json statsJson(const PoseErrorStats& p) {
  return {{"frames", p.frames},
          {"mean_position_m", p.meanPosition},
          {"rms_position_m", p.rmsPosition},
          {"mean_heading_deg", p.meanHeadingDeg}};
}

nlohmann::json poseJson(const PoseErrorStats& odo, const PoseErrorStats& est) {
  if (odo.frames == 0) return nullptr;
  return {{"odometry", statsJson(odo)}, {"filtered", statsJson(est)}};
}

void printJson(const std::string& path, const Session& s, const SessionCounts& c, const PoseErrorReport& pe) {
  using nlohmann::json;
  json robots = json::array();
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Robot& r = s.robots[i];
    const RobotCounts& rc = c.robots[i];
    robots.push_back({{"id", r.id},
                      {"name", r.name},
                      {"sensor", toString(r.sensor)},
                      {"body", {{"size", {r.body.size.x(), r.body.size.y(), r.body.size.z()}},
                                {"source", r.bodySource.empty() ? "session" : r.bodySource}}},
                      {"frames", rc.frames},
                      {"points", rc.points},
                      {"ghost_points", s.hasTruth() ? json(rc.ghosts) : json(nullptr)},
                      {"dropped_invalid", rc.dropped},
                      {"pose_error", poseJson(pe.robots[i].odometry, pe.robots[i].estimate)}});
  }
  json bounds = nullptr;
  if (!s.cloud().empty()) {
    const auto b = s.cloud().bounds();
    bounds = {{"min", {b.min().x(), b.min().y(), b.min().z()}}, {"max", {b.max().x(), b.max().y(), b.max().z()}}};
  }
  json out{{"path", path},
           {"name", s.name},
           {"robots", robots},
           {"frames", s.frames().size()},
           {"points", s.pointCount()},
           {"truth", s.hasTruth()},
           {"ghost_points", s.hasTruth() ? json(c.ghosts) : json(nullptr)},
           {"static_points", s.hasTruth() ? json(c.statics) : json(nullptr)},
           {"hand_labeled_points", s.hasHandLabels() ? json(s.handLabels().size() - s.handLabels().countUnknown()) : json(nullptr)},
           {"dropped_invalid", c.dropped},
           {"bounds", bounds},
           {"duration_s", s.endTime() - s.startTime()},
           {"pose_error", poseJson(pe.odometry, pe.estimate)},
           {"notes", s.importNotes}};
  std::cout << out.dump(2) << "\n";
}

/// Columns padded to their widest cell; numbers right-aligned, text left-aligned.
void printTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w;
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], r[i].size());
    }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const bool text = i < 4;  // id, name, sensor, body
      const std::string pad(w[i] - r[i].size(), ' ');
      line += text ? r[i] + pad : pad + r[i];
      if (i + 1 < r.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::printf("  %s\n", line.c_str());
  }
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string poseCell(const PoseErrorStats& p) {
  if (p.frames == 0) return "-";
  return fmt("%.3f m", p.meanPosition) + fmt(" / %.2f deg", p.meanHeadingDeg);
}

/// "0.50 x 0.50 x 0.30 m (URDF)": the body box and where it came from.
std::string bodyCell(const Robot& r) {
  char b[96];
  std::snprintf(b, sizeof b, "%.2f x %.2f x %.2f m", r.body.size.x(), r.body.size.y(), r.body.size.z());
  return r.bodySource.empty() ? std::string(b) : std::string(b) + " (" + r.bodySource + ")";
}

void printText(const std::string& path, const Session& s, const SessionCounts& c, const PoseErrorReport& pe) {
  std::printf("%s (%s)\n", path.c_str(), s.name.c_str());
  const bool truth = s.hasTruth();
  std::vector<std::vector<std::string>> rows{
      {"id", "robot", "sensor", "body", "frames", "points", "ghosts", "dropped", "odometry error", "filtered error"}};
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotCounts& rc = c.robots[i];
    const Robot& r = s.robots[i];
    rows.push_back({std::to_string(r.id), r.name, toString(r.sensor), bodyCell(r), std::to_string(rc.frames), std::to_string(rc.points), truth ? std::to_string(rc.ghosts) : "-",
                    std::to_string(rc.dropped), poseCell(pe.robots[i].odometry), poseCell(pe.robots[i].estimate)});
  }
  rows.push_back({"", "all", "", "", std::to_string(s.frames().size()), std::to_string(s.pointCount()),
                  truth ? std::to_string(c.ghosts) : "-", std::to_string(c.dropped), poseCell(pe.odometry),
                  poseCell(pe.estimate)});
  printTable(rows);
  std::printf("frames          %zu\n", s.frames().size());
  std::printf("points          %zu\n", s.pointCount());
  if (truth) {
    const double n = s.pointCount() > 0 ? double(s.pointCount()) : 1.0;
    std::printf("ghost points    %zu (%.2f %%)\n", c.ghosts, 100.0 * double(c.ghosts) / n);
    std::printf("static points   %zu (%.2f %%)\n", c.statics, 100.0 * double(c.statics) / n);
  } else {
    std::printf("ghost points    unknown (no truth labels)\n");
  }
  if (s.hasHandLabels())
    std::printf("hand-labeled    %zu\n", s.handLabels().size() - s.handLabels().countUnknown());
  std::printf("dropped invalid %zu\n", c.dropped);
  if (!s.cloud().empty()) {
    const auto b = s.cloud().bounds();
    std::printf("bounds          (%.3f, %.3f, %.3f) .. (%.3f, %.3f, %.3f) m\n", b.min().x(), b.min().y(), b.min().z(),
                b.max().x(), b.max().y(), b.max().z());
  }
  if (pe.known()) {
    std::printf("pose error      odometry: mean %.3f m, rms %.3f m, heading %.2f deg (%zu frames)\n",
                pe.odometry.meanPosition, pe.odometry.rmsPosition, pe.odometry.meanHeadingDeg, pe.odometry.frames);
    std::printf("                filtered: mean %.3f m, rms %.3f m, heading %.2f deg\n", pe.estimate.meanPosition,
                pe.estimate.rmsPosition, pe.estimate.meanHeadingDeg);
  } else {
    std::printf("pose error      unknown (no true poses)\n");
  }
  for (const std::string& n : s.importNotes) std::printf("note            %s\n", n.c_str());
}

int runInfo(const InfoOptions& o) {
  Session s;
  try {
    Progress progress;
    ProgressBar bar(progress, "reading " + o.path);
    s = io::loadSession(o.path, &progress);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ghostlab: %s: %s\n", o.path.c_str(), e.what());
    return kBadInput;
  }
  const SessionCounts c = countSession(s);
  const PoseErrorReport pe = poseError(s);
  if (o.json) printJson(o.path, s, c, pe);
  else printText(o.path, s, c, pe);
  return kOk;
}

RegisterCommand reg("info", 20, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<InfoOptions>();
  CLI::App* c = parent.add_subcommand(
      "info", "Describe a session: robots, frames, points, ghosts, bounds, dropped points and pose error");
  c->add_option("path", opts->path,
                "Session directory, KTH DynamicMap folder, .pcd or .ply file, or sim:SCENARIO[:SEED]")
      ->required();
  c->add_flag("--json", opts->json, "Machine-readable output");
  return [opts] { return runInfo(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
