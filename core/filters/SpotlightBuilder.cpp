#include "core/filters/SpotlightBuilder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "core/filters/DenseGrid.h"

namespace ghostlab {

void validate(const SpotlightParams& p) {
  if (p.slices < 1) throw std::invalid_argument("spotlights: slices must be >= 1");
  if (!(p.sliceAngleDeg > 0.0f && p.sliceAngleDeg <= 180.0f))
    throw std::invalid_argument("spotlights: slice_angle_deg must be in (0, 180]");
  if (!(p.thickness > 0.0f)) throw std::invalid_argument("spotlights: thickness must be > 0");
  if (!(p.distantFraction > 0.0f && p.distantFraction <= 1.0f))
    throw std::invalid_argument("spotlights: distant_fraction must be in (0, 1]");
  if (!(p.padding >= 0.0f)) throw std::invalid_argument("spotlights: padding must be >= 0");
  if (p.posesPerRobot < 1) throw std::invalid_argument("spotlights: poses_per_robot must be >= 1");
  if (p.maxSamples < 100) throw std::invalid_argument("spotlights: max_samples must be >= 100");
}

namespace {

struct Candidate {
  float dist;
  Eigen::Vector3f p;
  std::uint32_t index;  // in the cloud
};

float percentile(std::vector<float>& v, double q) {
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

struct AxisBox {
  int axis;
  float lo, hi;
};

/// The d % most distant candidates bound one box on `axis` (or the thinner of x, y when
/// axis < 0). Needs a few points to say anything.
bool boxFromSlice(std::vector<Candidate>& c, const SpotlightParams& p, int axis, AxisBox& out,
                  std::vector<std::uint32_t>* distant = nullptr) {
  constexpr std::size_t kMinPoints = 8;
  if (c.size() < kMinPoints) return false;
  const std::size_t keep = std::max<std::size_t>(kMinPoints, std::size_t(std::ceil(double(p.distantFraction) * double(c.size()))));
  if (keep < c.size())
    std::nth_element(c.begin(), c.begin() + std::ptrdiff_t(c.size() - keep), c.end(),
                     [](const Candidate& a, const Candidate& b) { return a.dist < b.dist; });
  const auto first = c.end() - std::ptrdiff_t(std::min(keep, c.size()));
  if (distant)
    for (auto it = first; it != c.end(); ++it) distant->push_back(it->index);
  auto rangeOf = [&](int a, float& lo, float& hi) {
    std::vector<float> v;
    v.reserve(std::size_t(c.end() - first));
    for (auto it = first; it != c.end(); ++it) v.push_back(it->p[a]);
    lo = percentile(v, 0.05);
    hi = percentile(v, 0.95);
  };
  float lo, hi;
  if (axis >= 0) {
    rangeOf(axis, lo, hi);
  } else {
    float lx, hx, ly, hy;
    rangeOf(0, lx, hx);
    rangeOf(1, ly, hy);
    if (hx - lx <= hy - ly) {
      axis = 0, lo = lx, hi = hx;
    } else {
      axis = 1, lo = ly, hi = hy;
    }
  }
  out = {axis, lo - p.padding, hi + p.padding};
  return true;
}

}  // namespace

std::vector<Eigen::AlignedBox3f> buildSpotlights(const Session& session, const SpotlightParams& params,
                                                 const Mask* active, SpotlightTrace* trace) {
  validate(params);
  const FusedCloud& cloud = session.cloud();
  const Eigen::AlignedBox3f bounds = activeBounds(cloud, active);
  if (bounds.isEmpty()) return {};
  const std::size_t n = cloud.size();
  const std::size_t total = activeCount(active, n);
  const std::size_t stride = std::max<std::size_t>(1, total / std::size_t(params.maxSamples));
  std::vector<Eigen::Vector3f> sample;
  std::vector<std::uint32_t> sampleIndex;
  sample.reserve(total / stride + 1);
  for (std::size_t i = 0, seen = 0; i < n; ++i) {
    if (active && !(*active)[i]) continue;
    if (seen++ % stride == 0) {
      sample.push_back(cloud.point(i));
      sampleIndex.push_back(std::uint32_t(i));
    }
  }
  const Eigen::Vector3f pad = Eigen::Vector3f::Constant(params.padding);
  auto boxOf = [&](const AxisBox& b) {
    Eigen::Vector3f lo = bounds.min() - pad, hi = bounds.max() + pad;
    lo[b.axis] = b.lo;
    hi[b.axis] = b.hi;
    return Eigen::AlignedBox3f(lo, hi);
  };
  // One slice: its box, and in the trace its points, distant points and box.
  auto slice = [&](std::vector<Candidate>& c, int axis, SpotlightSlice::Kind kind, int robot, std::size_t frame,
                   int index, const Eigen::Vector3f& centre, std::vector<AxisBox>& boxes,
                   std::vector<SpotlightSlice>* records) {
    SpotlightSlice* rec = nullptr;
    if (records) {
      rec = &records->emplace_back();
      rec->kind = kind;
      rec->robot = robot;
      rec->frame = frame;
      rec->index = index;
      rec->centre = centre;
      for (const Candidate& k : c) rec->points.push_back(k.index);
    }
    AxisBox b;
    if (!boxFromSlice(c, params, axis, b, rec ? &rec->distant : nullptr)) return;
    boxes.push_back(b);
    if (rec) {
      rec->hasBox = true;
      rec->box = boxOf(b);
    }
  };

  // The slices to take: n per robot pose, each a horizontal wedge and a vertical slab.
  struct Task {
    int robot;
    std::size_t frame;
    int index;
    Eigen::Vector3f centre;
  };
  std::vector<Task> tasks;
  for (const Robot& robot : session.robots) {
    std::vector<std::size_t> mine;
    for (std::size_t f = 0; f < session.frames().size(); ++f)
      if (session.frames()[f].meta.robot == robot.id) mine.push_back(f);
    if (mine.empty()) continue;
    const std::size_t poses = std::min<std::size_t>(std::size_t(params.posesPerRobot), mine.size());
    for (std::size_t k = 0; k < poses; ++k) {
      const std::size_t f = mine[(k * mine.size()) / poses];
      const Eigen::Vector3f c = session.frames()[f].meta.sensorPose.translation().cast<float>();
      for (int i = 0; i < params.slices; ++i) tasks.push_back({robot.id, f, i, c});
    }
  }

  // Every slice in parallel (each over the whole sample), results kept in task order. The
  // wedge tests compare squares, so only the points taken pay a square root.
  const float h = 0.5f * params.sliceAngleDeg * float(M_PI) / 180.0f;
  const float cosH = std::cos(h);
  const float cos2 = cosH * cosH;
  const float halfW = 0.5f * params.thickness;
  struct TaskOut {
    std::vector<AxisBox> boxes;
    std::vector<SpotlightSlice> records;
  };
  std::vector<TaskOut> outs(tasks.size());
  tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t t) {
    const Task& task = tasks[t];
    const Eigen::Vector3f& c = task.centre;
    const int i = task.index;
    TaskOut& out = outs[t];
    std::vector<SpotlightSlice>* records = trace ? &out.records : nullptr;
    std::vector<Candidate> down, up, wedge;
    // Horizontal slice: wedge at azimuth 2 pi i / n, thickness w about the sensor height.
    const float az = 2.0f * float(M_PI) * float(i) / float(params.slices);
    const float ux = std::cos(az), uy = std::sin(az);
    for (std::size_t j = 0; j < sample.size(); ++j) {
      const Eigen::Vector3f& p = sample[j];
      if (std::abs(p.z() - c.z()) > halfW) continue;  // the thin test first: it rejects most
      const float vx = p.x() - c.x(), vy = p.y() - c.y();
      const float r2 = vx * vx + vy * vy, dot = vx * ux + vy * uy;
      // dot >= |v_xy| cos h, i.e. (cos h >= 0) dot >= 0 and dot^2 >= r2 cos^2 h; else dot^2 <= r2 cos^2 h.
      const bool inWedge = cosH >= 0.0f ? dot >= 0.0f && dot * dot >= r2 * cos2 : dot >= 0.0f || dot * dot <= r2 * cos2;
      if (inWedge) wedge.push_back({std::sqrt(r2), p, sampleIndex[j]});
    }
    slice(wedge, -1, SpotlightSlice::Kind::Horizontal, task.robot, task.frame, i, c, out.boxes, records);
    // Vertical slice: slab through the robot at azimuth pi i / n, its downward and upward wedges.
    const float vaz = float(M_PI) * float(i) / float(params.slices);
    const float mx = -std::sin(vaz), my = std::cos(vaz);
    for (std::size_t j = 0; j < sample.size(); ++j) {
      const Eigen::Vector3f& p = sample[j];
      const float vx = p.x() - c.x(), vy = p.y() - c.y(), vz = p.z() - c.z();
      if (std::abs(vx * mx + vy * my) > halfW) continue;
      const float r2 = vx * vx + vy * vy + vz * vz;
      // +-v.z >= r cos h, as for the wedge.
      const bool steep = cosH >= 0.0f ? vz * vz >= r2 * cos2 : vz * vz <= r2 * cos2;
      if (cosH >= 0.0f ? !steep : false) continue;
      const float r = std::sqrt(r2);
      if (-vz >= r * cosH) down.push_back({r, p, sampleIndex[j]});
      else if (vz >= r * cosH) up.push_back({r, p, sampleIndex[j]});
    }
    slice(down, 2, SpotlightSlice::Kind::Down, task.robot, task.frame, i, c, out.boxes, records);
    slice(up, 2, SpotlightSlice::Kind::Up, task.robot, task.frame, i, c, out.boxes, records);
  });
  std::vector<AxisBox> boxes;
  for (TaskOut& o : outs) {
    boxes.insert(boxes.end(), o.boxes.begin(), o.boxes.end());
    if (trace)
      for (SpotlightSlice& r : o.records) trace->slices.push_back(std::move(r));
  }

  // Merge boxes on the same axis whose thin ranges overlap.
  std::sort(boxes.begin(), boxes.end(), [](const AxisBox& a, const AxisBox& b) {
    return a.axis != b.axis ? a.axis < b.axis : a.lo < b.lo;
  });
  std::vector<AxisBox> merged;
  for (const AxisBox& b : boxes) {
    if (!merged.empty() && merged.back().axis == b.axis && b.lo <= merged.back().hi)
      merged.back().hi = std::max(merged.back().hi, b.hi);
    else
      merged.push_back(b);
  }
  std::vector<Eigen::AlignedBox3f> out;
  for (const AxisBox& b : merged) out.push_back(boxOf(b));
  if (trace) trace->boxes = out;
  return out;
}

}  // namespace ghostlab
