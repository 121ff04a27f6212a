// The review mode of LabelingTools: a merge's disputed points stepped through as clusters,
// largest first, each decision one undoable label edit, the progress kept in the merged
// file's sidecar (labels::LabelReview holds the model; this is the window's side of it).
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/labels/LabelMerge.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"
#include "ui/colour/ColourModes.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
std::int64_t nowSeconds() {
  return std::int64_t(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}
std::string radiusText(float metres) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f m", double(metres));
  return b;
}
/// Context around a cluster when the camera frames it (m each side).
constexpr float kFramePadding = 0.25f;
}  // namespace

bool LabelingTools::startReview(const LabelLayer& merged, labels::ReviewState state, const std::filesystem::path& file,
                                std::int64_t created) {
  const float kept = state.radius;
  auto review = std::make_unique<labels::LabelReview>(std::move(state), session_.cloud(), reviewRadius_);
  if (kept > 0 && kept != reviewRadius_)
    log_.info("labels: review: clusters within " + radiusText(kept) + ", the radius it was started with (not " +
              radiusText(reviewRadius_) + ")");
  review_ = std::move(review);
  reviewFile_ = file;
  reviewCreated_ = created;
  reviewShown_ = -1;
  if (labeling_->replace(merged, "open the review " + file.filename().string())) labelsChanged();
  review_->follow(labeling_->labels().empty() ? merged : labeling_->labels());
  changes_.colours = true;
  focusCluster();
  log_.info("labels: review of " + file.string() + ": " + std::to_string(review_->clusters().size()) + " clusters, " +
            std::to_string(review_->disputedCount()) + " disputed points within " + radiusText(review_->radius()) + " (" +
            reviewProgress() + ")");
  return true;
}

bool LabelingTools::openReview(const std::filesystem::path& merged) {
  try {
    const LabelLayer layer = io::importLabels(merged, session_.pointCount(), session_.classes());
    const auto sc = io::readLabelSidecar(merged, session_.classes());
    if (!sc || !sc->review)
      throw std::runtime_error(merged.string() + ": its sidecar " + io::sidecarOf(merged).string() +
                               " holds no review (make one with: ghostlab labels merge A B -o OUT --policy review)");
    return startReview(layer, *sc->review, merged, sc->provenance.created);
  } catch (const std::exception& e) {
    log_.error(std::string("labels: review refused: ") + e.what());
    return false;
  }
}

bool LabelingTools::openReview(const std::filesystem::path& a, const std::filesystem::path& b,
                               const std::filesystem::path& merged) {
  try {
    io::labelFormatOf(merged);  // refuses another extension before any work
    const LabelLayer la = io::importLabels(a, session_.pointCount(), session_.classes());
    const LabelLayer lb = io::importLabels(b, session_.pointCount(), session_.classes());
    labels::MergeResult r = labels::mergeLabels({&la, &lb}, labels::MergePolicy::Review, {a.string(), b.string()});
    return startReview(r.merged, std::move(*r.review), merged, 0);
  } catch (const std::exception& e) {
    log_.error(std::string("labels: review refused: ") + e.what());
    return false;
  }
}

void LabelingTools::closeReview() {
  if (!review_) return;
  log_.info("labels: review closed (" + reviewProgress() + ")");
  review_.reset();
  reviewFile_.clear();
  focus_.reset();
  changes_.colours = true;
}

bool LabelingTools::reviewStep(int delta) {
  if (!review_ || !review_->step(delta)) return false;
  focusCluster();
  changes_.colours = true;
  return true;
}

bool LabelingTools::reviewDecided(labels::LabelChange change) {
  if (!labeling_->apply(std::move(change))) {
    log_.info("labels: review: cluster " + std::to_string(review_->current() + 1) + " has those labels already");
    return false;
  }
  log_.info("labels: " + labeling_->history().undoDescription());
  labelsChanged();
  if (review_->nextUnsettled()) focusCluster();
  else log_.info("labels: review: every disputed point settled; save (Ctrl+S) to write " + reviewFile_.string());
  changes_.colours = true;
  return true;
}

bool LabelingTools::reviewTakeSource(std::size_t s) {
  if (!review_ || review_->clusters().empty()) return false;
  if (s >= review_->sourceCount()) {
    log_.warning("labels: review: there is no labeler " + std::to_string(s + 1) + " (" +
                 std::to_string(review_->sourceCount()) + " in this review)");
    return false;
  }
  LabelLayer& layer = session_.editHandLabels();
  labels::LabelChange change = review_->takeSource(s, layer);
  change.setDescription("review: cluster " + std::to_string(review_->current() + 1) + " takes " +
                        std::string(1, char('A' + std::min<std::size_t>(s, 25))) + " (" +
                        std::filesystem::path(review_->state().sources[s]).filename().string() + ")");
  return reviewDecided(std::move(change));
}

bool LabelingTools::reviewTakeClass(LabelCode code) {
  if (!review_ || review_->clusters().empty()) return false;
  LabelLayer& layer = session_.editHandLabels();
  labels::LabelChange change = review_->takeClass(code, layer);
  change.setDescription("review: cluster " + std::to_string(review_->current() + 1) + " takes " +
                        session_.classes().nameOf(code));
  return reviewDecided(std::move(change));
}

void LabelingTools::reviewToggleShown() {
  if (!review_) return;
  reviewShown_ = reviewShown_ + 1 >= int(review_->sourceCount()) ? -1 : reviewShown_ + 1;
  changes_.colours = true;
}

std::string LabelingTools::reviewProgress() const {
  if (!review_) return {};
  const std::size_t n = review_->clusters().size();
  const double pct = review_->disputedCount() ? 100.0 * double(review_->settledCount()) / double(review_->disputedCount()) : 100.0;
  char b[160];
  std::snprintf(b, sizeof b, "cluster %zu of %zu, %.0f %% of disputed points settled", n ? review_->current() + 1 : 0, n,
                std::floor(pct));
  return b;
}

std::optional<Eigen::AlignedBox3f> LabelingTools::takeFocus() {
  std::optional<Eigen::AlignedBox3f> f;
  f.swap(focus_);
  return f;
}

void LabelingTools::focusCluster() {
  if (!review_ || review_->clusters().empty()) return;
  Eigen::AlignedBox3f box = review_->clusters()[review_->current()].box;
  box.min().array() -= kFramePadding;
  box.max().array() += kFramePadding;
  focus_ = box;
}

void LabelingTools::paintReview(std::vector<std::uint8_t>& rgba) const {
  const std::size_t n = rgba.size() / 4;
  // Everything dimmed to a third, the cluster under review in full colour.
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = rgba.data() + 4 * i;
    p[0] = std::uint8_t(p[0] / 3), p[1] = std::uint8_t(p[1] / 3), p[2] = std::uint8_t(p[2] / 3);
  }
  const labels::ReviewState& st = review_->state();
  const std::vector<Rgb8> table = reviewShown_ >= 0 ? labelColourTable(session_) : std::vector<Rgb8>{};
  if (reviewShown_ >= 0)  // every disputed point in the shown labeler's colour (dimmed outside the cluster)
    for (std::size_t k = 0; k < st.points.size(); ++k) {
      if (st.points[k] >= n) continue;
      const Rgb8 c = table[st.labels[std::size_t(reviewShown_)][k]];
      putRgb(rgba.data() + 4 * st.points[k], Rgb8{std::uint8_t(c.r / 3), std::uint8_t(c.g / 3), std::uint8_t(c.b / 3)});
    }
  if (review_->clusters().empty()) return;
  for (std::uint32_t k : review_->clusters()[review_->current()].members) {
    const std::uint32_t i = st.points[k];
    if (i >= n) continue;
    std::uint8_t* p = rgba.data() + 4 * i;
    if (reviewShown_ >= 0) putRgb(p, table[st.labels[std::size_t(reviewShown_)][k]]);
    else p[0] = std::uint8_t(p[0] * 3), p[1] = std::uint8_t(p[1] * 3), p[2] = std::uint8_t(p[2] * 3);
  }
}

bool LabelingTools::saveReview() {
  try {
    waitForAutosave();
    const LabelLayer layer = labeling_->labels();
    if (io::labelFormatOf(reviewFile_) == io::LabelFileFormat::Pcd)
      io::exportLabelsPcd(reviewFile_, session_.cloud(), layer, session_.classes());
    else
      io::writeLabelFile(reviewFile_, layer, session_.classes());
    const std::int64_t now = nowSeconds();
    if (reviewCreated_ == 0) reviewCreated_ = now;
    io::LabelSidecar sc;
    sc.provenance = {options_.annotator, reviewCreated_, now, clock_.seconds(), "ghostlab review"};
    sc.review = review_->snapshot();
    io::writeLabelSidecar(reviewFile_, sc, session_.classes());
    labeling_->markSaved();
    if (autosave_) autosave_->savedAt(labeling_->revision());
    log_.info("labels: saved the review " + reviewFile_.string() + " (" + reviewProgress() + ")");
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: saving the review failed: ") + e.what());
    return false;
  }
}

}  // namespace ghostlab::ui
