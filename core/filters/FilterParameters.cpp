#include "core/filters/FilterParameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"

namespace ghostlab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The range as the reader writes it: "[", "(" or "(-inf" ... "]" or ")".
struct Range {
  double min, max;
  bool minOpen = false, maxOpen = false, unboundedBelow = false;
};
Range closed(double lo, double hi) { return {lo, hi}; }
Range openBelow(double lo, double hi) { return {lo, hi, true}; }
Range openBoth(double lo, double hi) { return {lo, hi, true, true}; }
Range belowNone(double hi) { return {-kInf, hi, false, false, true}; }

struct Look {
  std::string label, unit, help;
  double step;
  int decimals;
};

ParameterSpec spec(std::string key, const Look& look, ParameterType type, const Range& r) {
  ParameterSpec s;
  s.key = std::move(key);
  s.label = look.label;
  s.unit = look.unit;
  s.help = look.help;
  s.type = type;
  s.min = r.min;
  s.max = r.max;
  s.minOpen = r.minOpen;
  s.maxOpen = r.maxOpen;
  s.unboundedBelow = r.unboundedBelow;
  s.step = look.step;
  s.decimals = type == ParameterType::Real ? look.decimals : 0;
  return s;
}

// A field of F's parameter struct, reached by `at` (a member, or a member of a member).
template <class F, class At>
ParameterSpec field(std::string key, const Look& look, const Range& r, At at) {
  using T = std::remove_reference_t<decltype(at(std::declval<typename F::ParamsType&>()))>;
  ParameterSpec s = spec(std::move(key), look, std::is_integral_v<T> ? ParameterType::Integer : ParameterType::Real, r);
  s.get = [at](const Filter& f) {
    auto& p = const_cast<typename F::ParamsType&>(dynamic_cast<const F&>(f).params);
    return double(at(p));
  };
  s.set = [at](Filter& f, double v) {
    if constexpr (std::is_integral_v<T>)
      at(dynamic_cast<F&>(f).params) = T(std::lround(v));
    else
      at(dynamic_cast<F&>(f).params) = T(v);
  };
  return s;
}

#define GL_FIELD(F, member) [](F::ParamsType & p) -> auto& { return p.member; }

const std::vector<ParameterSpec>& frequencySpecs() {
  static const std::vector<ParameterSpec> v{
      field<FrequencyFilter>("resolution", {"voxel size", "m", "Edge r of the voxels the points are counted in.", 0.005, 3},
                             openBelow(0, 100), GL_FIELD(FrequencyFilter, resolution)),
      field<FrequencyFilter>("k", {"k", "SD",
                                   "A point is removed when its voxel holds fewer than mean - k SD points "
                                   "(over the occupied voxels). Larger k removes less.",
                                   0.01, 2},
                             closed(0, 1e6), GL_FIELD(FrequencyFilter, k)),
  };
  return v;
}

const std::vector<ParameterSpec>& visibilitySpecs() {
  static const std::vector<ParameterSpec> v{
      field<VisibilityFilter>("resolution", {"voxel size", "m", "Edge r of the voxel columns.", 0.005, 3}, openBelow(0, 100),
                              GL_FIELD(VisibilityFilter, resolution)),
      field<VisibilityFilter>("gap", {"gap", "m", "Skip this far directly below a point's voxel before searching (0 = none).", 0.01, 2},
                              closed(0, 1e3), GL_FIELD(VisibilityFilter, gap)),
      field<VisibilityFilter>("depth", {"depth", "m",
                                        "Search this far below the gap for an occupied voxel; 0 = down to the bottom "
                                        "(the paper's rule).",
                                        0.01, 2},
                              closed(0, 1e3), GL_FIELD(VisibilityFilter, depth)),
      field<VisibilityFilter>("min_count", {"min count", "points", "A voxel is occupied with at least this many points.", 0.2, 0},
                              closed(1, double(1 << 30)), GL_FIELD(VisibilityFilter, minCount)),
  };
  return v;
}

const std::vector<ParameterSpec>& positionSpecs() {
  static const std::vector<ParameterSpec> v{
      field<PositionFilter>("k", {"k", "sigma", "A point is removed when it is closer than k sigma_r to a team-mate's position.", 0.01, 2},
                            openBelow(0, 1e3), GL_FIELD(PositionFilter, k)),
      field<PositionFilter>("sigma", {"sigma_r", "m", "The team-mate's size; 0 = each team-mate's footprint radius.", 0.005, 3},
                            closed(0, 1e3), GL_FIELD(PositionFilter, sigma)),
  };
  return v;
}

const std::vector<ParameterSpec>& directionSpecs() {
  static const std::vector<ParameterSpec> v{
      field<DirectionFilter>("half_angle_deg", {"half-angle", "deg",
                                                "Half-angle ha of the cone from the scanning robot towards each team-mate.",
                                                0.1, 1},
                             openBoth(0, 90), GL_FIELD(DirectionFilter, halfAngleDeg)),
      field<DirectionFilter>("beyond", {"beyond", "m",
                                        "How far past the team-mate the cone reaches (walls behind it stay); "
                                        "negative = unbounded (the paper's cone).",
                                        0.01, 2},
                             belowNone(1e6), GL_FIELD(DirectionFilter, beyond)),
  };
  return v;
}

const std::vector<ParameterSpec>& bodySpecs() {
  static const std::vector<ParameterSpec> v{
      field<BodyFilter>("k", {"inflation k", "SD", "The body boxes grow by k standard deviations of the pose uncertainty.", 0.05, 2},
                        closed(0, 1e3), GL_FIELD(BodyFilter, k)),
      field<BodyFilter>("margin", {"margin", "m", "Fixed growth on every side and on top (sensor noise, sampling).", 0.005, 3},
                        closed(0, 10), GL_FIELD(BodyFilter, margin)),
      field<BodyFilter>("floor_gap", {"floor gap", "m", "The boxes start this high, so floor points at the robot's feet stay.", 0.005, 3},
                        closed(0, 10), GL_FIELD(BodyFilter, floorGap)),
      field<BodyFilter>("beacons", {"place at beacons", "0/1", "1: a team-mate whose beacon the frame sees gets its box at the sighted "
                                    "beacon, grown by the heading's uncertainty only.", 1, 0},
                        closed(0, 1), GL_FIELD(BodyFilter, beacons)),
  };
  return v;
}

const std::vector<ParameterSpec>& occupancySpecs() {
  static const std::vector<ParameterSpec> v{
      field<OccupancyFilter>("resolution", {"voxel size", "m", "Edge of the occupancy voxels.", 0.005, 3}, openBelow(0, 100),
                             GL_FIELD(OccupancyFilter, resolution)),
      field<OccupancyFilter>("hit", {"hit", "log-odds", "Log-odds added per frame with a point in the voxel.", 0.01, 2},
                             closed(0, 1e3), GL_FIELD(OccupancyFilter, hit)),
      field<OccupancyFilter>("miss", {"miss", "log-odds", "Log-odds added per other frame whose rays pass through the voxel.", 0.01, 2},
                             belowNone(0), GL_FIELD(OccupancyFilter, miss)),
      field<OccupancyFilter>("threshold", {"threshold", "log-odds", "A voxel's points are removed when its log-odds falls below this.", 0.01, 2},
                             belowNone(1e6), GL_FIELD(OccupancyFilter, threshold)),
      field<OccupancyFilter>("min_frames", {"min frames", "frames", "... and at least this many frames saw through it.", 0.2, 0},
                             closed(1, 1e6), GL_FIELD(OccupancyFilter, minFrames)),
      field<OccupancyFilter>("clearance", {"clearance", "m", "Rays stop this far from their end's surface.", 0.005, 3},
                             closed(0, 10), GL_FIELD(OccupancyFilter, clearance)),
      field<OccupancyFilter>("pose_sigmas", {"pose sigmas", "SD", "... plus this many SDs of the frame's pose error at the ray's range.", 0.05, 2},
                             closed(0, 100), GL_FIELD(OccupancyFilter, poseSigmas)),
      field<OccupancyFilter>("max_stop", {"max stop", "m", "Rays stop at most this far before their end.", 0.01, 2},
                             closed(0, 100), GL_FIELD(OccupancyFilter, maxStop)),
      field<OccupancyFilter>("auto_calibrate", {"auto calibrate", "0/1", "1: voxel size, clearance and min frames from the data (point spacing, range noise, scan planes); the values above are then not used.", 1, 0},
                             closed(0, 1), GL_FIELD(OccupancyFilter, autoCalibrate)),
      field<OccupancyFilter>("hits_per_robot", {"hits per robot", "0/1", "1: a voxel's hits count the robots that hit it, not their frames.", 1, 0},
                             closed(0, 1), GL_FIELD(OccupancyFilter, hitsPerRobot)),
      field<OccupancyFilter>("unknown_pose_xy", {"unknown pose xy", "m", "Pose error assumed for frames with no covariance (benchmark layout).", 0.005, 3},
                             closed(0, 10), GL_FIELD(OccupancyFilter, unknownPoseXY)),
      field<OccupancyFilter>("unknown_pose_theta_deg", {"unknown pose heading", "deg", "Heading error assumed for frames with no covariance.", 0.1, 2},
                             closed(0, 90), GL_FIELD(OccupancyFilter, unknownPoseThetaDeg)),
  };
  return v;
}

const std::vector<ParameterSpec>& vfaSpecs() {
  static const std::vector<ParameterSpec> v{
      field<VfaFilter>("spotlight_construction.slices", {"slices", "per robot", "n horizontal and n vertical slices around each robot.", 0.1, 0},
                       closed(1, 360), GL_FIELD(VfaFilter, spotlight.slices)),
      field<VfaFilter>("spotlight_construction.slice_angle_deg", {"slice angle", "deg", "Angular width of a slice.", 0.5, 1},
                       openBelow(0, 180), GL_FIELD(VfaFilter, spotlight.sliceAngleDeg)),
      field<VfaFilter>("spotlight_construction.thickness", {"slice thickness", "m", "Thickness w of a slice.", 0.005, 3},
                       openBelow(0, 100), GL_FIELD(VfaFilter, spotlight.thickness)),
      field<VfaFilter>("spotlight_construction.distant_fraction",
                       {"distant share", "", "The most distant share d of a slice's points (0.2 = 20 %) bounds its box.", 0.005, 3},
                       openBelow(0, 1), GL_FIELD(VfaFilter, spotlight.distantFraction)),
      field<VfaFilter>("spotlight_construction.padding", {"box padding", "m", "Boxes grow by this much on their thin axis.", 0.005, 3},
                       closed(0, 10), GL_FIELD(VfaFilter, spotlight.padding)),
      field<VfaFilter>("spotlight_construction.poses_per_robot", {"poses per robot", "poses",
                                                                  "Robot positions (evenly spaced frames) the slices are taken at.", 0.1, 0},
                       closed(1, 1e5), GL_FIELD(VfaFilter, spotlight.posesPerRobot)),
      field<VfaFilter>("spotlight_construction.max_samples", {"max samples", "points", "Cloud points sampled (evenly) for the construction.", 100, 0},
                       closed(100, double(1 << 30)), GL_FIELD(VfaFilter, spotlight.maxSamples)),
      field<VfaFilter>("colour_fit.k", {"colour k", "SD", "A fitted colour block is mean +- k SD per channel.", 0.01, 2},
                       closed(0, 100), GL_FIELD(VfaFilter, colour.k)),
      field<VfaFilter>("colour_fit.min_half_width", {"min half-width", "levels", "A block is at least mean +- this per channel (flat colours).", 0.1, 1},
                       closed(0, 255), GL_FIELD(VfaFilter, colour.minHalfWidth)),
  };
  return v;
}

#undef GL_FIELD

const std::vector<ParameterSpec>& pipelineSpecs() {
  static const std::vector<ParameterSpec> v = [] {
    ParameterSpec s = spec("mode", {"combination", "",
                                    "union: removed when any stage removes it; intersection: only when every stage does; "
                                    "sequence: each stage filters what the previous ones kept.",
                                    1, 0},
                           ParameterType::Choice, closed(0, 2));
    s.choices = {"union", "intersection", "sequence"};
    s.get = [](const Filter& f) { return double(int(dynamic_cast<const FilterPipeline&>(f).mode)); };
    s.set = [](Filter& f, double v) {
      dynamic_cast<FilterPipeline&>(f).mode = PipelineMode(std::clamp(int(std::lround(v)), 0, 2));
    };
    return std::vector<ParameterSpec>{s};
  }();
  return v;
}

std::string number(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

bool ParameterSpec::valid(double v) const {
  if (!std::isfinite(v)) return false;
  if (type == ParameterType::Choice) return v >= 0 && v < double(choices.size()) && v == std::floor(v);
  if (type == ParameterType::Integer && v != std::floor(v)) return false;
  const bool lo = unboundedBelow || (minOpen ? v > min : v >= min);
  const bool hi = maxOpen ? v < max : v <= max;
  return lo && hi;
}

double ParameterSpec::clamp(double v) const {
  if (type == ParameterType::Choice)
    return std::clamp(std::round(std::isfinite(v) ? v : 0.0), 0.0, double(std::max<std::size_t>(choices.size(), 1) - 1));
  if (std::isnan(v)) v = unboundedBelow ? 0.0 : min;
  if (type == ParameterType::Integer) v = std::round(v);
  const double inside = std::pow(10.0, -decimals);  // one shown step (1 for integers)
  if (!unboundedBelow) {
    const double lo = minOpen ? min + inside : min;
    if (v < lo) v = lo;
  }
  const double hi = maxOpen ? max - inside : max;
  if (v > hi) v = hi;
  return v;
}

std::string ParameterSpec::rangeText() const {
  if (type == ParameterType::Choice) {
    std::string s;
    for (const auto& c : choices) s += (s.empty() ? "" : ", ") + c;
    return s;
  }
  std::string s = unboundedBelow ? "(-inf" : std::string(minOpen ? "(" : "[") + number(min);
  s += ", " + number(max) + (maxOpen ? ")" : "]");
  if (!unit.empty()) s += " " + unit;
  return s;
}

const std::vector<ParameterSpec>& parameterSpecs(const Filter& f) {
  static const std::vector<ParameterSpec> none;
  if (dynamic_cast<const FrequencyFilter*>(&f)) return frequencySpecs();
  if (dynamic_cast<const VisibilityFilter*>(&f)) return visibilitySpecs();
  if (dynamic_cast<const PositionFilter*>(&f)) return positionSpecs();
  if (dynamic_cast<const DirectionFilter*>(&f)) return directionSpecs();
  if (dynamic_cast<const BodyFilter*>(&f)) return bodySpecs();
  if (dynamic_cast<const OccupancyFilter*>(&f)) return occupancySpecs();
  if (dynamic_cast<const VfaFilter*>(&f)) return vfaSpecs();
  if (dynamic_cast<const FilterPipeline*>(&f)) return pipelineSpecs();
  return none;
}

}  // namespace ghostlab
