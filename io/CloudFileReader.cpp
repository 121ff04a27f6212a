#include "io/CloudFileReader.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/analysis/UpFromFloor.h"
#include "io/PcdReader.h"
#include "io/PlyReader.h"
#include "io/PointDecoding.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

struct CloudFileReader::State {
  fs::path file;
  std::vector<Robot> robots;
  FrameData frame;
  bool taken = false;
  bool organized = false;          // HEIGHT > 1: an image of points (a depth camera's)
  bool identityViewpoint = true;   // no VIEWPOINT, or the identity
};

CloudFileReader::CloudFileReader(fs::path file) : s_(std::make_unique<State>()) {
  s_->file = std::move(file);
  std::string ext = s_->file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  PointTable t;
  if (ext == ".pcd") t = readPcd(s_->file);
  else if (ext == ".ply") t = readPly(s_->file);
  else throw std::runtime_error(s_->file.string() + ": not a .pcd or .ply file");
  DecodedPoints d = decodePoints(t, s_->file);
  if (d.points.empty())
    throw std::runtime_error(s_->file.string() + ": no valid point (" + std::to_string(d.droppedInvalid) + " of " +
                             std::to_string(t.size()) + " are NaN or infinite)");
  s_->organized = t.height > 1;
  s_->identityViewpoint = t.viewpoint.isApprox(Eigen::Isometry3d::Identity(), 1e-9);
  Robot r;
  r.id = 0;
  r.name = "sensor";
  r.sensor = s_->organized ? SensorKind::DepthCamera : SensorKind::Unknown;
  r.hasBody = false;  // a cloud file says nothing of a robot carrying its sensor
  s_->robots.push_back(r);
  FrameMeta& m = s_->frame.meta;
  m.robot = 0;
  m.stamp = 0;
  m.sensorPose = Eigen::Isometry3d::Identity();
  m.droppedInvalid = d.droppedInvalid;
  s_->frame.points = std::move(d.points);
}

CloudFileReader::~CloudFileReader() = default;

std::string CloudFileReader::name() const { return s_->file.stem().string(); }
const std::vector<Robot>& CloudFileReader::robots() const { return s_->robots; }
std::size_t CloudFileReader::pointCountHint() const { return s_->taken ? 0 : s_->frame.points.size(); }

bool CloudFileReader::next(FrameData& out, PoseSource& how) {
  if (s_->taken) return false;
  out = std::move(s_->frame);
  how = PoseSource::AsGiven;
  s_->taken = true;
  return true;
}

void CloudFileReader::finish(Session& session) {
  // An organized cloud with the identity VIEWPOINT is what depth-camera drivers and PCL's
  // grabbers write: the optical frame (z forward, y down). Any other cloud with the
  // identity viewpoint lets its floor tell; one with a real viewpoint is a z-up world's.
  if (!s_->identityViewpoint) session.up = UpConvention::ZUp;
  else if (s_->organized) session.up = UpConvention::Optical;
  else session.up = upFromFloor(session.cloud());
}

}  // namespace ghostlab::io
