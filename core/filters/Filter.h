#pragma once
// A ghost filter: a name, a parameter struct and a keep/remove decision per fused point.
// Filters read geometry, colour, frames and ESTIMATED poses only, never a label layer.
#include <memory>
#include <string>

#include "core/Progress.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

class Filter {
 public:
  virtual ~Filter() = default;
  /// The registry name ("frequency", "vfa", ...).
  virtual std::string name() const = 0;
  virtual std::unique_ptr<Filter> clone() const = 0;
  /// The filter over the points with active[i] != 0 (all points when active is null); the
  /// others are treated as already removed: absent from any statistics and 0 in the result.
  /// Returns one byte per fused point: 1 = keep, 0 = remove.
  virtual Mask runOn(const Session& session, const Mask* active, Progress* progress) const = 0;

  /// What a self-calibrating filter would choose on this session, for the user (one line;
  /// "" when it chooses nothing).
  virtual std::string choices(const Session&) const { return ""; }

  Mask run(const Session& session, Progress* progress = nullptr) const {
    return runOn(session, nullptr, progress);
  }
};

/// A filter whose parameters are a plain struct, edited in place by JSON readers and the GUI.
template <class Params>
class FilterWith : public Filter {
 public:
  using ParamsType = Params;
  FilterWith() = default;
  explicit FilterWith(Params p) : params(std::move(p)) {}
  Params params;
};

}  // namespace ghostlab
