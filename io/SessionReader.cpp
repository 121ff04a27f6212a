#include "io/SessionReader.h"

#include <cstring>
#include <stdexcept>

#include "io/LabelFile.h"
#include "io/PcdReader.h"
#include "io/SessionManifest.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

struct SessionReader::State {
  fs::path dir;
  SessionManifest manifest;
  LabelLayer truth;  // whole-session truth, sliced per frame
  std::size_t nextFrame = 0, nextPoint = 0;
};

bool SessionReader::isSessionDir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::is_regular_file(dir / "manifest.json", ec);
}

SessionReader::SessionReader(fs::path dir) : s_(std::make_unique<State>()) {
  s_->dir = std::move(dir);
  std::error_code ec;
  if (!fs::exists(s_->dir, ec)) throw std::runtime_error(s_->dir.string() + ": no such file or directory");
  if (!isSessionDir(s_->dir)) throw std::runtime_error(s_->dir.string() + ": not a session directory (no manifest.json)");
  s_->manifest = readManifest(s_->dir / "manifest.json");
  if (!s_->manifest.truthLabels.empty())
    s_->truth = readLabelFile(s_->dir / s_->manifest.truthLabels, s_->manifest.points);
  if (!s_->manifest.handLabels.empty() && !fs::is_regular_file(s_->dir / s_->manifest.handLabels, ec))
    throw std::runtime_error((s_->dir / s_->manifest.handLabels).string() + ": no such label file (named in manifest.json)");
}

SessionReader::~SessionReader() = default;

std::string SessionReader::name() const { return s_->manifest.name; }
const std::vector<Robot>& SessionReader::robots() const { return s_->manifest.robots; }
std::optional<Room> SessionReader::room() const { return s_->manifest.room; }
std::size_t SessionReader::frameCountHint() const { return s_->manifest.frames.size(); }
std::size_t SessionReader::pointCountHint() const { return s_->manifest.points; }

bool SessionReader::next(FrameData& out, PoseSource& how) {
  if (s_->nextFrame >= s_->manifest.frames.size()) return false;
  const ManifestFrame& mf = s_->manifest.frames[s_->nextFrame];
  const fs::path file = s_->dir / mf.file;
  const PointTable t = readPcd(file);
  if (t.size() != mf.points)
    throw std::runtime_error(file.string() + ": holds " + std::to_string(t.size()) + " points but manifest.json says " +
                             std::to_string(mf.points));
  const PointField* fx = t.field("x");
  const PointField* fy = t.field("y");
  const PointField* fz = t.field("z");
  const PointField* frgb = t.field("rgb");
  const PointField* fi = t.field("intensity");
  for (const PointField* f : {fx, fy, fz, frgb, fi})
    if (!f || sizeOf(f->type) != 4 || f->count != 1)
      throw std::runtime_error(file.string() + ": a session frame needs 4-byte fields x y z rgb intensity");
  out = FrameData{};
  out.meta = mf.meta;
  const std::size_t n = t.size();
  out.points.xyz.resize(3 * n);
  out.points.rgb.resize(3 * n);
  out.points.intensity.resize(n);
  const std::uint8_t* rec = t.data.data();
  for (std::size_t k = 0; k < n; ++k, rec += t.pointStep) {
    // Copied bit for bit: no NaN check, a session frame holds what was fused.
    std::memcpy(&out.points.xyz[3 * k], rec + fx->offset, 4);
    std::memcpy(&out.points.xyz[3 * k + 1], rec + fy->offset, 4);
    std::memcpy(&out.points.xyz[3 * k + 2], rec + fz->offset, 4);
    std::uint32_t rgb;
    std::memcpy(&rgb, rec + frgb->offset, 4);
    out.points.rgb[3 * k] = std::uint8_t(rgb >> 16);
    out.points.rgb[3 * k + 1] = std::uint8_t(rgb >> 8);
    out.points.rgb[3 * k + 2] = std::uint8_t(rgb);
    std::memcpy(&out.points.intensity[k], rec + fi->offset, 4);
  }
  if (!s_->truth.empty()) {
    const auto first = s_->truth.codes.begin() + std::ptrdiff_t(s_->nextPoint);
    out.truth.assign(first, first + std::ptrdiff_t(n));
  }
  how = PoseSource::AsGiven;
  ++s_->nextFrame;
  s_->nextPoint += n;
  return true;
}

void SessionReader::finish(Session& session) {
  session.up = s_->manifest.up;
  if (s_->manifest.handLabels.empty()) return;
  const fs::path file = s_->dir / s_->manifest.handLabels;
  LabelLayer hand = readLabelFile(file, s_->manifest.points);
  if (session.pointCount() == hand.size()) {
    session.setHandLabels(std::move(hand));
  } else {
    // Appended to a session that already had points: ours are the last ones.
    LabelLayer& layer = session.editHandLabels();
    std::copy(hand.codes.begin(), hand.codes.end(), layer.codes.end() - std::ptrdiff_t(hand.size()));
  }
}

Session readSession(const fs::path& dir, Progress* progress) {
  SessionReader reader(dir);
  return readAll(reader, progress);
}

}  // namespace ghostlab::io
