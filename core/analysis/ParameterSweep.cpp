#include "core/analysis/ParameterSweep.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"

namespace ghostlab {

namespace {

// A setter for field `member` of filters of type F's params.
template <class F, class T>
ParameterSetter fieldSetter(T F::ParamsType::*member) {
  return [member](Filter& f, double v) {
    auto* typed = dynamic_cast<F*>(&f);
    if (!typed) throw std::invalid_argument("sweep: the filter '" + f.name() + "' is not the kind the setter is for");
    if constexpr (std::is_integral_v<T>)
      typed->params.*member = T(std::lround(v));
    else
      typed->params.*member = T(v);
  };
}

template <class F, class T>
ParameterSetter spotlightSetter(T SpotlightParams::*member) {
  return [member](Filter& f, double v) {
    auto* typed = dynamic_cast<F*>(&f);
    if (!typed) throw std::invalid_argument("sweep: the filter '" + f.name() + "' is not vfa");
    typed->params.spotlight.*member = T(v);
  };
}

}  // namespace

ParameterSetter parameterSetter(const Filter& filter, const std::string& key) {
  if (dynamic_cast<const FrequencyFilter*>(&filter)) {
    if (key == "resolution") return fieldSetter<FrequencyFilter>(&FrequencyParams::resolution);
    if (key == "k") return fieldSetter<FrequencyFilter>(&FrequencyParams::k);
  } else if (dynamic_cast<const VisibilityFilter*>(&filter)) {
    if (key == "resolution") return fieldSetter<VisibilityFilter>(&VisibilityParams::resolution);
    if (key == "gap") return fieldSetter<VisibilityFilter>(&VisibilityParams::gap);
    if (key == "depth") return fieldSetter<VisibilityFilter>(&VisibilityParams::depth);
    if (key == "min_count") return fieldSetter<VisibilityFilter>(&VisibilityParams::minCount);
  } else if (dynamic_cast<const PositionFilter*>(&filter)) {
    if (key == "k") return fieldSetter<PositionFilter>(&PositionParams::k);
    if (key == "sigma") return fieldSetter<PositionFilter>(&PositionParams::sigma);
  } else if (dynamic_cast<const DirectionFilter*>(&filter)) {
    if (key == "half_angle_deg") return fieldSetter<DirectionFilter>(&DirectionParams::halfAngleDeg);
    if (key == "beyond") return fieldSetter<DirectionFilter>(&DirectionParams::beyond);
  } else if (dynamic_cast<const BodyFilter*>(&filter)) {
    if (key == "k") return fieldSetter<BodyFilter>(&BodyParams::k);
    if (key == "margin") return fieldSetter<BodyFilter>(&BodyParams::margin);
    if (key == "floor_gap") return fieldSetter<BodyFilter>(&BodyParams::floorGap);
  } else if (dynamic_cast<const OccupancyFilter*>(&filter)) {
    if (key == "resolution") return fieldSetter<OccupancyFilter>(&OccupancyParams::resolution);
    if (key == "hit") return fieldSetter<OccupancyFilter>(&OccupancyParams::hit);
    if (key == "miss") return fieldSetter<OccupancyFilter>(&OccupancyParams::miss);
    if (key == "threshold") return fieldSetter<OccupancyFilter>(&OccupancyParams::threshold);
    if (key == "clearance") return fieldSetter<OccupancyFilter>(&OccupancyParams::clearance);
    if (key == "pose_sigmas") return fieldSetter<OccupancyFilter>(&OccupancyParams::poseSigmas);
    if (key == "max_stop") return fieldSetter<OccupancyFilter>(&OccupancyParams::maxStop);
  } else if (dynamic_cast<const VfaFilter*>(&filter)) {
    if (key == "colour_fit.k")
      return [](Filter& f, double v) { dynamic_cast<VfaFilter&>(f).params.colour.k = float(v); };
    if (key == "spotlight_construction.distant_fraction")
      return spotlightSetter<VfaFilter>(&SpotlightParams::distantFraction);
    if (key == "spotlight_construction.thickness") return spotlightSetter<VfaFilter>(&SpotlightParams::thickness);
    if (key == "spotlight_construction.slice_angle_deg")
      return spotlightSetter<VfaFilter>(&SpotlightParams::sliceAngleDeg);
    if (key == "spotlight_construction.padding") return spotlightSetter<VfaFilter>(&SpotlightParams::padding);
  }
  throw std::invalid_argument("sweep: filter '" + filter.name() + "' has no sweepable parameter '" + key + "'");
}

std::vector<double> evenlySpaced(double from, double to, int count) {
  if (count < 1) throw std::invalid_argument("sweep: count must be >= 1");
  if (count == 1) return {from};
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(from + (to - from) * double(i) / double(count - 1));
  return v;
}

std::vector<SweepPoint> sweepParameter(const Session& session, const Filter& base, const std::string& key,
                                       const std::vector<double>& values, const LabelLayer& truth,
                                       Progress* progress) {
  const ParameterSetter set = parameterSetter(base, key);
  std::vector<SweepPoint> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    reportProgress(progress, double(i) / double(values.size()));
    std::unique_ptr<Filter> f = base.clone();
    set(*f, values[i]);
    const auto t0 = std::chrono::steady_clock::now();
    const Mask keep = f->run(session);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.push_back({values[i], countGhosts(truth, keep), s});
  }
  reportProgress(progress, 1.0);
  return out;
}

}  // namespace ghostlab
