// ghostlab filter SESSION --filter NAME [--params FILE] -o OUT: runs one filter (or
// pipeline) and writes OUT/kept.pcd (the kept points: x y z rgb intensity, world frame),
// OUT/mask.label (one uint32 per fused point, in fused order: 1 keep, 0 remove) and
// OUT/params.json (every parameter used, readable by --params).
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/CommandRegistry.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"
#include "io/LabelFile.h"
#include "io/PcdWriter.h"
#include "io/PointTable.h"
#include "io/SessionSource.h"

namespace ghostlab::app {
namespace {

struct FilterOptions {
  std::string session, filter, params, out;
};

int run(const FilterOptions& o) {
  if (!o.filter.empty() && !o.params.empty()) {
    std::fprintf(stderr, "ghostlab filter: give at most one of --filter NAME and --params FILE\n");
    return kBadInput;
  }
  // No --filter and no --params: the recommended pipeline (assets/presets/recommended.json).
  const std::unique_ptr<Filter> filter = !o.params.empty() ? io::readFilterParams(o.params)
                                                           : io::filterFromSpec(o.filter.empty() ? "recommended" : o.filter);
  const Session session = io::loadSession(o.session);
  const auto t0 = std::chrono::steady_clock::now();
  const Mask keep = filter->run(session);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  namespace fs = std::filesystem;
  const fs::path out(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error(o.out + ": cannot create the output directory: " + ec.message());
  const FusedCloud& c = session.cloud();
  std::size_t kept = 0;
  for (std::uint8_t k : keep) kept += k;
  io::PointTable t;
  t.addField("x", io::FieldType::Float32);
  t.addField("y", io::FieldType::Float32);
  t.addField("z", io::FieldType::Float32);
  t.addField("rgb", io::FieldType::Float32);
  t.addField("intensity", io::FieldType::Float32);
  t.resize(kept);
  const io::PointField *fx = t.field("x"), *fy = t.field("y"), *fz = t.field("z"), *frgb = t.field("rgb"),
                       *fi = t.field("intensity");
  for (std::size_t i = 0, j = 0; i < c.size(); ++i) {
    if (!keep[i]) continue;
    t.set(j, *fx, c.xyz[3 * i]);
    t.set(j, *fy, c.xyz[3 * i + 1]);
    t.set(j, *fz, c.xyz[3 * i + 2]);
    const std::uint32_t packed = (std::uint32_t(c.rgb[3 * i]) << 16) | (std::uint32_t(c.rgb[3 * i + 1]) << 8) | c.rgb[3 * i + 2];
    float asFloat;
    std::memcpy(&asFloat, &packed, 4);
    t.set(j, *frgb, asFloat);
    t.set(j, *fi, c.intensityAt(i));
    ++j;
  }
  io::writeBinaryPcdAtomically(out / "kept.pcd", t);
  io::writeLabelValues(out / "mask.label", std::vector<std::uint32_t>(keep.begin(), keep.end()));
  io::writeFilterParams(out / "params.json", *filter);
  if (const std::string c = filter->choices(session); !c.empty()) std::printf("%s chose: %s\n", filter->name().c_str(), c.c_str());
  std::printf("%s: %s kept %zu of %zu points (%.2f %% removed) in %.3f s; wrote %s\n", o.session.c_str(),
              filter->name().c_str(), kept, c.size(), c.size() ? 100.0 * double(c.size() - kept) / double(c.size()) : 0.0,
              secs, out.string().c_str());
  return kOk;
}

const RegisterCommand reg("filter", 30, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<FilterOptions>();
  CLI::App* sub = parent.add_subcommand("filter", "Run one ghost filter or pipeline; write the kept cloud and the keep/remove mask");
  sub->footer(
      "With neither --filter nor --params the recommended pipeline runs (preset 'recommended'): the body filter\n"
      "(team-mates' bodies at their estimated poses, or at their beacons where the frame sights one; on logs with\n"
      "no robot ids the robots are inferred from pose continuity and their bodies estimated from sightings),\n"
      "united with self-calibrating occupancy carving restricted to 0.15 m around the team-mates' bodies.\n\n"
      "Occupancy carving with auto_calibrate = 1 (preset 'occupancy-auto') derives from the data:\n"
      "  single plane or image: a frame whose sensor-frame points have a smallest principal spread below 1e-3\n"
      "    of the largest is a scan plane (2-D laser, tilted or not); the log is planar when half its frames are;\n"
      "  along-line spacing s: median distance of consecutive points on one surface (ranges within 10 %);\n"
      "  range noise sigma: on planar patches (nearly straight triples along a scan line), 1.4826 MAD / sqrt(1.5)\n"
      "    of the middle point's deviation along its ray;\n"
      "  voxel = clamp(1.2 s, 0.04, 0.08) m; clearance (end margin) = max(voxel + 4 sigma, 2 voxel);\n"
      "  hits count robots, not frames; free-crossing threshold: hit 0.85 per robot against miss -0.4 per frame\n"
      "    (3 frames seeing through per robot that hit it) for scan planes, hit 2.0 (5 frames) for images;\n"
      "    at least 2 frames; frames with no covariance are given 3 cm and 1 deg of pose error.\n"
      "The values chosen are printed (`... chose: voxel ...`).");
  sub->add_option("session", opts->session, "Session path (dir, KTH folder, PCD, PLY) or sim:NAME[:SEED]")->required();
  sub->add_option("--filter", opts->filter, "Filter name or preset (frequency, visibility, position, direction, fd, vfa, occupancy, body, occupancy-auto, recommended); default: recommended");
  sub->add_option("--params", opts->params, "Parameter file (JSON, as the GUI saves)");
  sub->add_option("-o,--out", opts->out, "Output directory: kept.pcd, mask.label, params.json")->required();
  return [opts] { return run(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
