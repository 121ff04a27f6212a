// ghostlab export: write a session (a session dir, KTH folder, PCD/PLY, sim:NAME[:SEED] or,
// with ROS, a .bag) as a ROS 1 bag, a ROS 2 log (a lone MCAP or a rosbag2 folder), a
// GhostLab session log or the KTH DynamicMap layout.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/CommandRegistry.h"
#include "app/ProgressBar.h"
#include "io/KthLayout.h"
#include "io/SessionSource.h"
#include "io/SessionWriter.h"
#include "io/ros2/Ros2LogWriter.h"
#if GHOSTLAB_WITH_ROS
#include "io/ros/RosBagSource.h"
#include "io/ros/RosBagWriter.h"
#endif

namespace ghostlab::app {
namespace {

struct ExportOptions {
  std::string session, format, out;
};

Session loadForExport(const std::string& arg, Progress& progress) {
#if GHOSTLAB_WITH_ROS
  if (std::filesystem::path(arg).extension() == ".bag") {
    io::RosBagSource bag(arg);
    return io::readAll(bag, &progress);
  }
#endif
  return io::loadSession(arg, &progress);
}

int runExport(const ExportOptions& o) {
#if !GHOSTLAB_WITH_ROS
  if (o.format == "rosbag") {
    std::fprintf(stderr, "ghostlab export: --format rosbag needs a build with ROS 1 (GHOSTLAB_WITH_ROS)\n");
    return kBadInput;
  }
#endif
  Progress progress;
  Session session;
  try {
    ProgressBar bar(progress, "reading " + o.session);
    session = loadForExport(o.session, progress);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  try {
    ProgressBar bar(progress, "writing " + o.out);
    if (o.format == "session") io::writeSession(session, o.out, &progress);
    else if (o.format == "kth") io::writeKth(session, o.out, &progress);
    else if (o.format == "mcap") io::writeMcapLog(session, o.out, &progress);
    else if (o.format == "rosbag2") io::writeRosbag2Log(session, o.out, &progress);
#if GHOSTLAB_WITH_ROS
    else io::writeRosBag(session, o.out, &progress);
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kFailure;
  }
  std::printf("%s: %zu robots, %zu frames, %zu points -> %s (%s)\n", o.session.c_str(), session.robots.size(),
              session.frames().size(), session.pointCount(), o.out.c_str(), o.format.c_str());
  return kOk;
}

RegisterCommand reg("export", 60, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* c = parent.add_subcommand(
      "export", "Write a session as a ROS 1 bag, a ROS 2 log (MCAP or rosbag2), a session log or the KTH DynamicMap layout");
  c->add_option("session", opts->session, "Session dir, KTH folder, PCD/PLY, sim:NAME[:SEED], a .bag or a ROS 2 log (rosbag2 folder, .mcap, .db3)")->required();
  c->add_option("--format", opts->format,
                "rosbag (FILE.bag), mcap (FILE.mcap, ROS 2), rosbag2 (directory, ROS 2), session (directory) or kth (directory)")
      ->required()
      ->check(CLI::IsMember({"rosbag", "mcap", "rosbag2", "session", "kth"}));
  c->add_option("-o,--output", opts->out, "Output file (rosbag, mcap) or directory")->required();
  return [opts] { return runExport(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
