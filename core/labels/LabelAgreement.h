#pragma once
// How far labelers agree, point by point: per class IoU, Cohen's kappa for two labelers
// and Fleiss' kappa for more, the confusion matrix, and the points (and, given the frames'
// first points, the frames) where they differ. Every point counts, unknown included: a
// point one labeler left unknown and another labeled is a disagreement.
//
// Cohen:  po = sum_c n_cc / N,  pe = sum_c (n_c. / N)(n_.c / N),  kappa = (po - pe) / (1 - pe)
// Fleiss: P_i = (sum_c n_ic^2 - m) / (m (m - 1)),  P = mean P_i,  p_c = sum_i n_ic / (N m),
//         Pe = sum_c p_c^2,  kappa = (P - Pe) / (1 - Pe)
// with m labelers and n_ic the labelers giving point i class c. When pe (Pe) is 1, every
// labeler gave every point one class: kappa is 1 (they agree) by convention.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/Labels.h"

namespace ghostlab::labels {

struct ClassIou {
  LabelCode code = label::kUnknown;
  std::uint64_t inA = 0, inB = 0;       // points each gave the class
  std::uint64_t both = 0;               // points both gave it (the intersection)
  double iou = 0;                       // both / (inA + inB - both)
};

struct PairAgreement {
  std::uint64_t points = 0, agreed = 0;
  double observed = 0, expected = 0, kappa = 0;  // po, pe, Cohen's kappa
  std::vector<LabelCode> classes;                // the codes either labeler used, ascending
  std::vector<std::vector<std::uint64_t>> confusion;  // [row: A's class][column: B's class]
  std::vector<ClassIou> iou;                     // per code of `classes`
};

/// The agreement of two layers of one size (std::invalid_argument otherwise).
PairAgreement agreement(const LabelLayer& a, const LabelLayer& b);

struct GroupAgreement {
  std::uint64_t points = 0, unanimous = 0;
  double observed = 0, expected = 0, kappa = 0;  // P, Pe, Fleiss' kappa
};

/// Fleiss' kappa of two or more layers of one size (std::invalid_argument otherwise).
GroupAgreement fleissAgreement(const std::vector<const LabelLayer*>& layers);

/// The points where the layers do not all give the same label, ascending.
std::vector<std::uint32_t> disputedPoints(const std::vector<const LabelLayer*>& layers);

struct FrameDisputes {
  std::size_t frame = 0;
  std::uint64_t points = 0;  // disputed points of the frame
};
/// The disputed points per frame (frames with none left out), frame f holding the points
/// from frameStarts[f] to the next start; `disputed` ascending.
std::vector<FrameDisputes> disputesByFrame(const std::vector<std::uint32_t>& disputed,
                                           const std::vector<std::size_t>& frameStarts);

}  // namespace ghostlab::labels
