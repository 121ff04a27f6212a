#include "core/filters/OccupancyCalibration.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <tbb/parallel_for.h>

namespace ghostlab {

namespace {

double median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

bool isSinglePlane(const std::vector<float>& xyz) {
  const std::size_t n = xyz.size() / 3;
  if (n < 10) return false;
  // Scalar sums, the six distinct entries only (the same additions, in the same order, as
  // sums of Eigen vectors and outer products: the same bits, at a fraction of the time).
  double sx = 0, sy = 0, sz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sx += double(xyz[3 * i]);
    sy += double(xyz[3 * i + 1]);
    sz += double(xyz[3 * i + 2]);
  }
  const Eigen::Vector3d mean = Eigen::Vector3d(sx, sy, sz) / double(n);
  const double mx = mean.x(), my = mean.y(), mz = mean.z();
  double cxx = 0, cxy = 0, cxz = 0, cyy = 0, cyz = 0, czz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = double(xyz[3 * i]) - mx, dy = double(xyz[3 * i + 1]) - my, dz = double(xyz[3 * i + 2]) - mz;
    cxx += dx * dx;
    cxy += dx * dy;
    cxz += dx * dz;
    cyy += dy * dy;
    cyz += dy * dz;
    czz += dz * dz;
  }
  Eigen::Matrix3d cov;
  cov << cxx, cxy, cxz, cxy, cyy, cyz, cxz, cyz, czz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov / double(n));
  const Eigen::Vector3d ev = es.eigenvalues();
  // Flat, and the plane passes through the sensor (a camera looking at one wall is flat too).
  const double offset = std::abs(es.eigenvectors().col(0).dot(mean));
  return ev(2) > 0 && ev(0) < 1e-3 * ev(2) && offset < 0.02;
}

}  // namespace

std::string OccupancyCalibration::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "voxel %.3f m, clearance %.3f m, hit %.2f per robot, min frames %d (%s: along %.1f cm, across %.1f cm, noise %.1f mm)",
                double(params.resolution), double(params.clearance), double(params.hit), params.minFrames,
                planarShare >= 0.5 ? "single scan planes" : "images", 100 * alongSpacing, 100 * acrossSpacing,
                1000 * rangeNoise);
  return buf;
}

OccupancyCalibration calibrateOccupancy(const Session& session, const OccupancyParams& base, std::size_t sampleFrames) {
  OccupancyCalibration c;
  c.params = base;
  const auto& frames = session.frames();
  if (frames.empty()) return c;
  const std::size_t step = std::max<std::size_t>(1, frames.size() / std::max<std::size_t>(1, sampleFrames));
  std::vector<double> along, noise, moves;
  std::size_t planar = 0, measured = 0;
  // Frames are measured in parallel, each into its own slot, then gathered in frame order
  // (the same samples as one loop).
  struct FrameSamples {
    bool measured = false, planar = false;
    std::vector<double> along, noise;
  };
  std::vector<std::size_t> sampled;
  for (std::size_t f = 0; f < frames.size(); f += step) sampled.push_back(f);
  std::vector<FrameSamples> samples(sampled.size());
  tbb::parallel_for(std::size_t(0), sampled.size(), [&](std::size_t k) {
    const Frame& fr = frames[sampled[k]];
    FrameSamples& out = samples[k];
    const std::vector<float>& p = fr.localXyz;
    const std::size_t n = p.size() / 3;
    if (n < 10) return;
    out.measured = true;
    out.planar = isSinglePlane(p);
    auto at = [&](std::size_t i) { return Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]); };
    // Thin the per-frame samples so big frames do not dominate.
    const std::size_t stride = std::max<std::size_t>(1, n / 400);
    for (std::size_t i = 1; i + 1 < n; i += stride) {
      const Eigen::Vector3d a = at(i - 1), b = at(i), q = at(i + 1);
      const double ra = a.norm(), rb = b.norm(), rq = q.norm();
      if (!(rb > 0.05)) continue;
      if (std::abs(ra - rb) > 0.1 * rb || std::abs(rq - rb) > 0.1 * rb) continue;  // not one surface
      const double s1 = (b - a).norm(), s2 = (q - b).norm();
      out.along.push_back(s1);
      // Nearly straight triple: a planar patch's cross-section.
      const Eigen::Vector3d u = (q - a);
      if (u.norm() < 1e-6 || std::abs(s1 - s2) > 0.5 * std::max(s1, s2)) continue;
      const Eigen::Vector3d mid = 0.5 * (a + q);
      const Eigen::Vector3d ray = b / rb;
      out.noise.push_back(std::abs((b - mid).dot(ray)));
    }
  });
  for (const FrameSamples& fs : samples) {
    measured += fs.measured;
    planar += fs.planar;
    along.insert(along.end(), fs.along.begin(), fs.along.end());
    noise.insert(noise.end(), fs.noise.begin(), fs.noise.end());
  }
  // Sensor moves between a robot's consecutive frames.
  std::map<int, const Frame*> last;
  for (const Frame& fr : frames) {
    auto it = last.find(fr.meta.robot);
    if (it != last.end())
      moves.push_back((fr.meta.sensorPose.translation() - it->second->meta.sensorPose.translation()).norm());
    last[fr.meta.robot] = &fr;
  }
  c.framesMeasured = measured;
  c.planarShare = measured ? double(planar) / double(measured) : 0.0;
  c.alongSpacing = median(along);
  const double mad = median(noise);
  c.rangeNoise = 1.4826 * mad / std::sqrt(1.5);
  const bool planes = c.planarShare >= 0.5;
  c.acrossSpacing = planes ? median(moves) : c.alongSpacing;

  OccupancyParams& o = c.params;
  // Voxels a little larger than the spacing along the lines, so a surface is a connected
  // sheet of cells (for the normals) but a team-mate's points do not share cells with the
  // floor under it; 4 cm at least, 8 cm at most.
  const double r = std::clamp(1.2 * c.alongSpacing, 0.04, 0.08);
  o.resolution = float(r);
  // Rays stop a voxel plus four range-noise sigmas before their end's surface: a surface's
  // own scatter (and its voxelisation) never carves it.
  o.clearance = float(std::max(r + 4.0 * c.rangeNoise, 2.0 * r));
  // Hits count robots, not frames: a team-mate parked in a robot's view for many frames is
  // one piece of evidence. A cell is free once enough other frames saw through it: single
  // scan planes cross a cell rarely (a plane passes it once), so 3 frames per robot that hit
  // it (hit 0.85 against miss -0.4 per frame, at least 2); images cross a cell many times, so
  // 5 (hit 2.0).
  o.hitsPerRobot = 1;
  o.hit = planes ? 0.85f : 2.0f;
  o.miss = -0.4f;
  o.threshold = 0.0f;
  o.minFrames = 2;
  // Frames with no covariance (the benchmark layout) are given the registration error of a
  // filtered team pose: 3 cm and 1 deg.
  o.unknownPoseXY = 0.03f;
  o.unknownPoseThetaDeg = 1.0f;
  o.autoCalibrate = 0;
  return c;
}

}  // namespace ghostlab
