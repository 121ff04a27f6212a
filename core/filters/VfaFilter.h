#pragma once
// Visual focus of attention filter (seed 1, eq. 10): keep p iff p lies in some spotlight
// box (SPF) and its colour in no colour block (IBF).
#include "core/filters/Filter.h"
#include "core/filters/VfaParams.h"

namespace ghostlab {

class VfaFilter : public FilterWith<VfaParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "vfa"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<VfaFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;

  /// The rule itself over raw arrays (xyz interleaved, rgb 3 bytes a point), in parallel:
  /// keep[i] = in some box and in no block. Public for benchmarks and the GUI's previews.
  static void apply(const float* xyz, const std::uint8_t* rgb, std::size_t n,
                    const std::vector<Eigen::AlignedBox3f>& spotlights,
                    const std::vector<ColourBlock>& blocks, std::uint8_t* keep);
};

}  // namespace ghostlab
