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
  if (o.filter.empty() == o.params.empty()) {
    std::fprintf(stderr, "ghostlab filter: give exactly one of --filter NAME and --params FILE\n");
    return kBadInput;
  }
  const std::unique_ptr<Filter> filter = o.params.empty() ? io::filterFromSpec(o.filter) : io::readFilterParams(o.params);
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
  std::printf("%s: %s kept %zu of %zu points (%.2f %% removed) in %.3f s; wrote %s\n", o.session.c_str(),
              filter->name().c_str(), kept, c.size(), c.size() ? 100.0 * double(c.size() - kept) / double(c.size()) : 0.0,
              secs, out.string().c_str());
  return kOk;
}

const RegisterCommand reg("filter", 30, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<FilterOptions>();
  CLI::App* sub = parent.add_subcommand("filter", "Run one ghost filter or pipeline; write the kept cloud and the keep/remove mask");
  sub->add_option("session", opts->session, "Session path (dir, KTH folder, PCD, PLY) or sim:NAME[:SEED]")->required();
  sub->add_option("--filter", opts->filter, "Filter name or preset (frequency, visibility, position, direction, fd, vfa, occupancy, body)");
  sub->add_option("--params", opts->params, "Parameter file (JSON, as the GUI saves)");
  sub->add_option("-o,--out", opts->out, "Output directory: kept.pcd, mask.label, params.json")->required();
  return [opts] { return run(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
