#include "core/labels/LabelAgreement.h"

#include <array>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace ghostlab::labels {

namespace {
using Counts = std::vector<std::uint64_t>;  // 256 x 256, row-major: [a * 256 + b]

Counts confusionOf(const LabelCode* a, const LabelCode* b, std::size_t n) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 16), Counts(),
      [a, b](const tbb::blocked_range<std::size_t>& r, Counts c) {
        if (c.empty()) c.assign(256 * 256, 0);
        for (std::size_t i = r.begin(); i < r.end(); ++i) ++c[std::size_t(a[i]) * 256 + b[i]];
        return c;
      },
      [](Counts x, const Counts& y) {
        if (x.empty()) return y;
        for (std::size_t k = 0; k < y.size() && !y.empty(); ++k) x[k] += y[k];
        return x;
      });
}

void checkSizes(const std::vector<const LabelLayer*>& layers, std::size_t least) {
  if (layers.size() < least)
    throw std::invalid_argument("agreement needs at least " + std::to_string(least) + " label layers");
  for (const LabelLayer* l : layers)
    if (l->size() != layers[0]->size())
      throw std::invalid_argument("label layers of " + std::to_string(layers[0]->size()) + " and " +
                                  std::to_string(l->size()) + " points");
}
}  // namespace

PairAgreement agreement(const LabelLayer& a, const LabelLayer& b) {
  checkSizes({&a, &b}, 2);
  const std::size_t n = a.size();
  Counts c = confusionOf(a.codes.data(), b.codes.data(), n);
  if (c.empty()) c.assign(256 * 256, 0);
  std::array<std::uint64_t, 256> rows{}, cols{};
  for (std::size_t i = 0; i < 256; ++i)
    for (std::size_t j = 0; j < 256; ++j) {
      rows[i] += c[i * 256 + j];
      cols[j] += c[i * 256 + j];
    }
  PairAgreement out;
  out.points = n;
  double pe = 0;
  for (std::size_t k = 0; k < 256; ++k) {
    out.agreed += c[k * 256 + k];
    if (n) pe += (double(rows[k]) / double(n)) * (double(cols[k]) / double(n));
    if (rows[k] || cols[k]) out.classes.push_back(LabelCode(k));
  }
  out.observed = n ? double(out.agreed) / double(n) : 1.0;
  out.expected = n ? pe : 1.0;
  out.kappa = out.expected >= 1.0 ? 1.0 : (out.observed - out.expected) / (1.0 - out.expected);
  for (LabelCode r : out.classes) {
    std::vector<std::uint64_t> row;
    for (LabelCode col : out.classes) row.push_back(c[std::size_t(r) * 256 + col]);
    out.confusion.push_back(std::move(row));
    ClassIou iou;
    iou.code = r;
    iou.inA = rows[r];
    iou.inB = cols[r];
    iou.both = c[std::size_t(r) * 256 + r];
    const std::uint64_t uni = iou.inA + iou.inB - iou.both;
    iou.iou = uni ? double(iou.both) / double(uni) : 1.0;
    out.iou.push_back(iou);
  }
  return out;
}

GroupAgreement fleissAgreement(const std::vector<const LabelLayer*>& layers) {
  checkSizes(layers, 2);
  const std::size_t n = layers[0]->size();
  const std::size_t m = layers.size();
  // Per point: sum_c n_ic^2, accumulated; and the class totals for p_c.
  struct Sums {
    double agreementSum = 0;  // sum_i P_i
    std::uint64_t unanimous = 0;
    std::vector<std::uint64_t> totals;
  };
  const Sums s = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 15), Sums(),
      [&layers, m](const tbb::blocked_range<std::size_t>& r, Sums acc) {
        if (acc.totals.empty()) acc.totals.assign(256, 0);
        std::array<std::uint32_t, 256> count{};
        std::vector<LabelCode> used;
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          used.clear();
          for (const LabelLayer* l : layers) {
            const LabelCode c = l->codes[i];
            if (count[c]++ == 0) used.push_back(c);
          }
          std::uint64_t sq = 0;
          for (LabelCode c : used) {
            sq += std::uint64_t(count[c]) * count[c];
            acc.totals[c] += count[c];
            count[c] = 0;
          }
          acc.agreementSum += double(sq - m) / double(m * (m - 1));
          acc.unanimous += used.size() == 1;
        }
        return acc;
      },
      [](Sums x, const Sums& y) {
        if (x.totals.empty()) return y;
        x.agreementSum += y.agreementSum;
        x.unanimous += y.unanimous;
        for (std::size_t k = 0; k < y.totals.size(); ++k) x.totals[k] += y.totals[k];
        return x;
      });
  GroupAgreement out;
  out.points = n;
  out.unanimous = s.unanimous;
  out.observed = n ? s.agreementSum / double(n) : 1.0;
  double pe = 0;
  for (std::size_t k = 0; k < s.totals.size(); ++k) {
    const double p = double(s.totals[k]) / (double(n) * double(m));
    pe += p * p;
  }
  out.expected = n ? pe : 1.0;
  out.kappa = out.expected >= 1.0 ? 1.0 : (out.observed - out.expected) / (1.0 - out.expected);
  return out;
}

std::vector<std::uint32_t> disputedPoints(const std::vector<const LabelLayer*>& layers) {
  checkSizes(layers, 1);
  std::vector<std::uint32_t> out;
  const std::size_t n = layers[0]->size();
  for (std::size_t i = 0; i < n; ++i) {
    const LabelCode first = layers[0]->codes[i];
    for (std::size_t l = 1; l < layers.size(); ++l)
      if (layers[l]->codes[i] != first) {
        out.push_back(std::uint32_t(i));
        break;
      }
  }
  return out;
}

std::vector<FrameDisputes> disputesByFrame(const std::vector<std::uint32_t>& disputed,
                                           const std::vector<std::size_t>& frameStarts) {
  std::vector<FrameDisputes> out;
  std::size_t f = 0;
  for (std::uint32_t p : disputed) {
    while (f + 1 < frameStarts.size() && frameStarts[f + 1] <= p) ++f;
    if (out.empty() || out.back().frame != f) out.push_back({f, 0});
    ++out.back().points;
  }
  return out;
}

}  // namespace ghostlab::labels
