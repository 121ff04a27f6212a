#include "io/ros/TransportLatency.h"

#include <algorithm>

namespace ghostlab::io {

double TransportLatency::observe(double stamp, double arrival) {
  age_ = arrival - stamp;
  offset_ = std::min(age_, offset_.value_or(age_));
  last_ = age_ - *offset_;
  sum_ += last_;
  ++count_;
  return last_;
}

}  // namespace ghostlab::io
