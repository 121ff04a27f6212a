#include "io/FilterParamsWriter.h"

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"
#include "io/AtomicFile.h"

namespace ghostlab::io {

using json = nlohmann::json;

namespace {
json vec3(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }
json rgb(const Rgb8& c) { return json::array({c.r, c.g, c.b}); }
}  // namespace

json filterParamsToJson(const Filter& filter) {
  json j;
  if (auto* p = dynamic_cast<const FilterPipeline*>(&filter)) {
    j["filter"] = "pipeline";
    j["name"] = p->name();
    j["mode"] = toString(p->mode);
    j["stages"] = json::array();
    for (const auto& s : p->stages) j["stages"].push_back(filterParamsToJson(*s));
    return j;
  }
  j["filter"] = filter.name();
  if (auto* f = dynamic_cast<const FrequencyFilter*>(&filter)) {
    j["resolution"] = f->params.resolution;
    j["k"] = f->params.k;
  } else if (auto* f = dynamic_cast<const VisibilityFilter*>(&filter)) {
    j["resolution"] = f->params.resolution;
    j["gap"] = f->params.gap;
    j["depth"] = f->params.depth;
    j["min_count"] = f->params.minCount;
  } else if (auto* f = dynamic_cast<const PositionFilter*>(&filter)) {
    j["k"] = f->params.k;
    j["sigma"] = f->params.sigma;
  } else if (auto* f = dynamic_cast<const DirectionFilter*>(&filter)) {
    j["half_angle_deg"] = f->params.halfAngleDeg;
    j["beyond"] = f->params.beyond;
  } else if (auto* f = dynamic_cast<const BodyFilter*>(&filter)) {
    j["k"] = f->params.k;
    j["margin"] = f->params.margin;
    j["floor_gap"] = f->params.floorGap;
    j["beacons"] = f->params.beacons;
  } else if (auto* f = dynamic_cast<const OccupancyFilter*>(&filter)) {
    j["resolution"] = f->params.resolution;
    j["hit"] = f->params.hit;
    j["miss"] = f->params.miss;
    j["threshold"] = f->params.threshold;
    j["clearance"] = f->params.clearance;
    j["min_frames"] = f->params.minFrames;
    j["pose_sigmas"] = f->params.poseSigmas;
    j["max_stop"] = f->params.maxStop;
    j["auto_calibrate"] = f->params.autoCalibrate;
    j["hits_per_robot"] = f->params.hitsPerRobot;
    j["unknown_pose_xy"] = f->params.unknownPoseXY;
    j["unknown_pose_theta_deg"] = f->params.unknownPoseThetaDeg;
  } else if (auto* f = dynamic_cast<const VfaFilter*>(&filter)) {
    const VfaParams& p = f->params;
    if (p.autoSpotlights) {
      j["spotlights"] = "auto";
    } else {
      j["spotlights"] = json::array();
      for (const auto& b : p.spotlights) j["spotlights"].push_back({{"min", vec3(b.min())}, {"max", vec3(b.max())}});
    }
    j["spotlight_construction"] = {{"slices", p.spotlight.slices},
                                   {"slice_angle_deg", p.spotlight.sliceAngleDeg},
                                   {"thickness", p.spotlight.thickness},
                                   {"distant_fraction", p.spotlight.distantFraction},
                                   {"padding", p.spotlight.padding},
                                   {"poses_per_robot", p.spotlight.posesPerRobot},
                                   {"max_samples", p.spotlight.maxSamples}};
    if (p.autoColourBlocks) {
      j["colour_blocks"] = "auto";
    } else {
      j["colour_blocks"] = json::array();
      for (const auto& b : p.colourBlocks) j["colour_blocks"].push_back({{"min", rgb(b.min)}, {"max", rgb(b.max)}});
    }
    j["colour_fit"] = {{"k", p.colour.k}, {"min_half_width", p.colour.minHalfWidth}};
  }
  return j;
}

void writeFilterParams(const std::filesystem::path& file, const Filter& filter) {
  writeFileAtomically(file, filterParamsToJson(filter).dump(2) + "\n");
}

}  // namespace ghostlab::io
