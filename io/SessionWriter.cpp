#include "io/SessionWriter.h"

#include <cstdio>
#include <cstring>

#include "io/AtomicFile.h"
#include "io/LabelFile.h"
#include "io/PcdWriter.h"
#include "io/SessionManifest.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

namespace {

std::string frameFileName(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frames/%06zu.pcd", i);
  return buf;
}

/// Frame i's points as a PCD table: sensor-frame xyz, packed rgb, intensity.
PointTable frameTable(const Session& s, std::size_t i) {
  const Frame& f = s.frames()[i];
  const FusedCloud& c = s.cloud();
  PointTable t;
  t.addField("x", FieldType::Float32);
  t.addField("y", FieldType::Float32);
  t.addField("z", FieldType::Float32);
  t.addField("rgb", FieldType::UInt32);
  t.addField("intensity", FieldType::Float32);
  t.resize(f.count);
  t.viewpoint = f.meta.sensorPose;
  for (std::size_t k = 0; k < f.count; ++k) {
    const std::size_t p = f.offset + k;
    std::uint8_t* rec = t.data.data() + k * t.pointStep;
    std::memcpy(rec, f.localXyz.data() + 3 * k, 12);
    const std::uint32_t rgb = std::uint32_t(c.rgb[3 * p]) << 16 | std::uint32_t(c.rgb[3 * p + 1]) << 8 |
                              std::uint32_t(c.rgb[3 * p + 2]);
    std::memcpy(rec + 12, &rgb, 4);
    const float intensity = c.intensityAt(p);
    std::memcpy(rec + 16, &intensity, 4);
  }
  return t;
}

}  // namespace

void writeSession(const Session& s, const fs::path& dir, Progress* progress) {
  SessionManifest m;
  m.name = s.name;
  m.robots = s.robots;
  m.room = s.room;
  m.up = s.up;
  m.points = s.pointCount();
  for (std::size_t i = 0; i < s.frames().size(); ++i)
    m.frames.push_back({s.frames()[i].meta, frameFileName(i), s.frames()[i].count});
  if (s.hasTruth()) m.truthLabels = "labels/truth.label";
  if (s.hasHandLabels()) m.handLabels = "labels/hand.label";
  const std::string manifest = formatManifest(m);  // throws before anything is written

  AtomicDirectory out(dir);
  try {
    fs::create_directory(out.path() / "frames");
    const std::size_t n = s.frames().size();
    for (std::size_t i = 0; i < n; ++i) {
      writeBinaryPcd(out.path() / m.frames[i].file, frameTable(s, i));
      reportProgress(progress, 0.95 * double(i + 1) / double(n));
    }
    if (s.hasTruth() || s.hasHandLabels()) fs::create_directory(out.path() / "labels");
    if (s.hasTruth()) writeLabelFile(out.path() / m.truthLabels, s.truth());
    if (s.hasHandLabels()) writeLabelFile(out.path() / m.handLabels, s.handLabels());
    writeFileAtomically(out.path() / "manifest.json", manifest);
    out.commit();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(out.named(e.what()));
  }
  reportProgress(progress, 1.0);
}

}  // namespace ghostlab::io
