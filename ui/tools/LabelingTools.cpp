#include "ui/tools/LabelingTools.h"

#include <algorithm>
#include <stdexcept>

#include "core/labels/LabelAssignment.h"
#include "core/labels/LabelProposal.h"
#include "core/select/BoxSelection.h"
#include "core/select/SelectionGrowth.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"
#include "ui/colour/ColourModes.h"
#include "ui/tools/ViewCamera.h"

namespace ghostlab::ui {

namespace {
constexpr Rgb8 kSelectionColour{255, 255, 255};

Rgb8 lighter(Rgb8 c) { return Rgb8{std::uint8_t((c.r + 255) / 2), std::uint8_t((c.g + 255) / 2), std::uint8_t((c.b + 255) / 2)}; }

select::ToolKind kindAt(std::size_t i) {
  return i == 0 ? select::ToolKind::Rectangle : i == 1 ? select::ToolKind::Lasso : select::ToolKind::Brush;
}
}  // namespace

LabelingTools::LabelingTools(Session& session, std::string source, Options options, const AppState& state, LogBook& log)
    : session_(session), source_(std::move(source)), options_(std::move(options)), log_(log) {
  paths_ = labelPathsFor(source_, options_.scratchDir);
  exchangePath_ = exportStem() + ".labels.label";
  reviewPath_ = exportStem() + ".merged.label";
  if (!session_.hasHandLabels() && !paths_.saved.empty()) {
    try {
      if (auto saved = readSavedLabels(paths_, session_.pointCount(), session_.classes())) {
        session_.setHandLabels(std::move(*saved));
        log_.info("labels: read " + paths_.saved.string());
      }
    } catch (const std::exception& e) {
      log_.error(std::string("labels: ") + e.what());
    }
  }
  // Who labeled the saved labels, for how long: this session's time adds to theirs.
  if (!paths_.saved.empty()) {
    try {
      if (const auto sc = io::readLabelSidecar(paths_.saved, session_.classes())) {
        clock_ = labels::LabelingClock(sc->provenance.labelingSeconds);
        created_ = sc->provenance.created;
      }
    } catch (const std::exception& e) {
      log_.warning(std::string("labels: ") + e.what() + " (a new sidecar replaces it on saving)");
    }
  }
  labeling_ = std::make_unique<labels::HandLabeling>(session_);
  if (!paths_.home.empty()) autosave_ = std::make_unique<io::LabelAutosave>(paths_.home, options_.autosaveInterval);
  for (std::size_t i = 0; i < 3; ++i) tools_.emplace_back(kindAt(i));
  const std::size_t n = session_.pointCount();
  std::vector<std::uint32_t> picked;
  for (auto i : state.selectedPoints)
    if (i < n) picked.push_back(i);
  if (picked.empty() && options_.blankSelection.size() == n)
    selection_ = select::Selection::fromCountedBits(std::move(options_.blankSelection), 0);
  else
    selection_ = select::Selection::fromIndices(n, picked);
  std::vector<std::uint8_t>().swap(options_.blankSelection);
  if (state.selectedBox) selection_.combine(select::selectInBox(select::PointSet::of(session_.cloud()),
                                                                select::SelectionBox::fromAligned(*state.selectedBox)),
                                            select::SelectMode::Add);
  if (state.selectedBox) lastBox_ = boxFields_ = *state.selectedBox;  // drawn with the selection it made
  brushRadius_ = state.tools.brushRadius;
  parseViewTool(state.tools.tool, active_);
  updateConfusion();
  if (!paths_.home.empty()) try {
    offer_ = io::findRecovery(paths_.home, paths_.saved);
    if (offer_) log_.warning("labels: autosaved labels newer than the saved ones: " + offer_->file.string());
  } catch (const std::exception& e) {
    log_.error(std::string("labels: ") + e.what());
  }
}

LabelingTools::~LabelingTools() = default;

select::PointSet LabelingTools::pointSet() const {
  return select::PointSet::of(session_.cloud(), shown_.empty() ? nullptr : &shown_);
}

select::SelectionTool& LabelingTools::toolFor(select::ToolKind kind) {
  return tools_[kind == select::ToolKind::Rectangle ? 0 : kind == select::ToolKind::Lasso ? 1 : 2];
}

void LabelingTools::fitToCloud() {
  if (selection_.size() != session_.pointCount()) selection_.resize(session_.pointCount());
}

bool LabelingTools::pointer(const ViewPointer& p, const select::Camera& camera, AppState& state) {
  fitToCloud();
  ViewTool tool = ViewTool::Orbit;
  parseViewTool(state.tools.tool, tool);
  if (tool != active_) {  // switched tools: drop a gesture in flight
    for (auto& t : tools_) {
      select::Selection scratch(selection_.size());
      t.handle(select::PointerEvent::cancel(), pointSet(), camera, scratch);
    }
    gesture_ = false;
    boxDraft_.reset();
    active_ = tool;
  }
  outline_.clear();
  outlineTool_ = tool;
  if (tool == ViewTool::Orbit) return false;
  const Eigen::Vector2f at(p.x, p.y);
  const select::Modifiers mods{p.shift, p.ctrl};

  if (tool == ViewTool::Box) {
    bool used = gesture_;
    if (!gesture_ && p.leftDown && p.overView) {
      gesture_ = true;
      used = true;
      boxStart_ = at;
    }
    if (!gesture_) return false;
    // The drag spans the box's footprint on the floor; the box reaches the cloud's top.
    if (!bounds_ || boundsPoints_ != session_.pointCount()) {
      Eigen::AlignedBox3f b;
      const auto& c = session_.cloud();
      for (std::size_t i = 0; i < c.size(); ++i) b.extend(c.point(i));
      if (b.isEmpty()) b = Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones());
      bounds_ = b;
      boundsPoints_ = c.size();
    }
    const Eigen::AlignedBox3f& bounds = *bounds_;
    Eigen::AlignedBox3f box;
    const Eigen::Vector2f corners[4] = {boxStart_, {at.x(), boxStart_.y()}, at, {boxStart_.x(), at.y()}};
    for (const auto& c : corners) {
      Eigen::Vector3f hit;
      if (pixelOnPlane(camera, c, bounds.min().z(), hit)) box.extend(hit);
    }
    if (!box.isEmpty()) {
      box.min().z() = bounds.min().z();
      box.max().z() = bounds.max().z();
      boxDraft_ = box;
    }
    outline_ = {boxStart_, corners[1], at, corners[3]};
    if (!p.leftDown || p.escape) {
      gesture_ = false;
      outline_.clear();
      if (!p.escape && boxDraft_ && (at - boxStart_).norm() >= 2) {
        select::SelectMode mode = select::SelectMode::Replace;
        parseSelectMode(state.tools.mode, mode);
        if (p.shift) mode = select::SelectMode::Add;
        else if (p.ctrl) mode = select::SelectMode::Subtract;
        selectInBox(*boxDraft_, mode, state);
      }
      boxDraft_.reset();
    }
    return used;
  }

  select::ToolKind kind;
  screenToolKind(tool, kind);
  select::SelectionTool& t = toolFor(kind);
  select::ToolSettings& ts = t.settings();
  parseSelectMode(state.tools.mode, ts.mode);
  ts.depth = state.tools.visibleOnly ? select::DepthTest::VisibleOnly : select::DepthTest::Through;
  ts.visibility.splatPixels = std::max(1, int(state.pointSize + 0.5f));
  ts.brushRadius = state.tools.brushRadius;
  const select::PointSet points = pointSet();
  bool changed = false, used = false;
  if (p.escape && gesture_) {
    t.handle(select::PointerEvent::cancel(), points, camera, selection_);
    gesture_ = false;
    return true;
  }
  if (kind == select::ToolKind::Brush && p.wheel != 0 && p.overView) {
    t.handle(select::PointerEvent::scroll(p.wheel), points, camera, selection_);
    state.tools.brushRadius = ts.brushRadius;
    used = true;
  }
  if (!gesture_ && p.leftDown && p.overView) {
    gesture_ = true;
    changed |= t.handle(select::PointerEvent::press(at.x(), at.y(), mods), points, camera, selection_);
  } else if (gesture_ && p.leftDown) {
    changed |= t.handle(select::PointerEvent::move(at.x(), at.y(), mods), points, camera, selection_);
  } else if (gesture_ && !p.leftDown) {
    changed |= t.handle(select::PointerEvent::release(at.x(), at.y(), mods), points, camera, selection_);
    gesture_ = false;
    used = true;
  } else if (kind == select::ToolKind::Brush && p.overView) {
    t.handle(select::PointerEvent::move(at.x(), at.y(), mods), points, camera, selection_);  // hover
  }
  used |= gesture_;
  brushRadius_ = ts.brushRadius;
  outline_ = t.outline();
  if (kind == select::ToolKind::Brush && !p.overView && !gesture_) outline_.clear();
  if (changed) selectionChanged(state);
  return used;
}

void LabelingTools::selectInBox(const Eigen::AlignedBox3f& box, select::SelectMode mode, AppState& state) {
  fitToCloud();
  const select::Selection hits = select::selectInBox(pointSet(), select::SelectionBox::fromAligned(box));
  selection_.combine(hits, mode);
  selectionChanged(state);
  lastBox_ = boxFields_ = box;
}

void LabelingTools::invertSelection(AppState& state) {
  fitToCloud();
  selection_.invert(shown_.empty() ? nullptr : shown_.data());
  selectionChanged(state);
}

void LabelingTools::clearSelection(AppState& state) {
  selection_.clear();
  lastBox_.reset();
  selectionChanged(state);
}

std::size_t LabelingTools::growSelection(float radius, AppState& state) {
  fitToCloud();
  const std::size_t added = select::growSelection(pointSet(), selection_, radius);
  selectionChanged(state);
  log_.info("selection: grown by " + std::to_string(added) + " points (radius " + std::to_string(radius) + " m)");
  return added;
}

void LabelingTools::selectionChanged(AppState& state) {
  state.selectedPoints = selection_.indices();
  state.selectedBox.reset();  // its points are in selectedPoints now
  changes_.colours = true;
}

bool LabelingTools::assign(LabelCode code) {
  fitToCloud();
  if (selection_.empty()) {
    log_.warning("labels: select points first");
    return false;
  }
  const bool changed = labeling_->assign(selection_, code);
  if (changed) {
    log_.info("labels: " + labeling_->history().undoDescription());
    labelsChanged();
  }
  return changed;
}

bool LabelingTools::undo() {
  const std::string what = labeling_->history().undoDescription();
  if (!labeling_->undo()) return false;
  log_.info("undo: " + what);
  labelsChanged();
  return true;
}

bool LabelingTools::redo() {
  const std::string what = labeling_->history().redoDescription();
  if (!labeling_->redo()) return false;
  log_.info("redo: " + what);
  labelsChanged();
  return true;
}

void LabelingTools::propose(const Mask& keep) {
  try {
    labeling_->propose(keep);
  } catch (const std::exception& e) {  // a mask of another size (the live cloud grew since the filter ran)
    log_.error(std::string("labels: cannot pre-label: ") + e.what());
    return;
  }
  recountProposals();
  changes_.colours = true;
  log_.info("labels: proposed " + std::to_string(proposedGhosts_) + " ghosts and " + std::to_string(proposedStatic_) +
            " static points from the last filter");
}

bool LabelingTools::confirmProposals(bool selectionOnly) {
  if (!labeling_->hasProposals()) return false;
  fitToCloud();
  if (labeling_->proposed().size() != session_.pointCount()) {  // the live cloud grew since
    log_.warning("labels: the cloud grew since the proposals were made: pre-label again");
    clearProposals();
    return false;
  }
  const bool changed = labeling_->confirm(selectionOnly ? &selection_ : nullptr);
  if (changed) {
    log_.info("labels: " + labeling_->history().undoDescription());
    labelsChanged();
  }
  return changed;
}

void LabelingTools::clearProposals() {
  labeling_->clearProposals();
  recountProposals();
  changes_.colours = true;
}

void LabelingTools::recountProposals() {
  proposedStatic_ = proposedGhosts_ = 0;
  const LabelLayer& prop = labeling_->proposed();
  if (prop.empty()) return;
  const LabelLayer& hand = labeling_->labels();
  for (std::size_t i = 0; i < prop.size(); ++i) {
    const LabelCode h = hand.empty() ? label::kUnknown : hand.codes[i];
    if (labels::labelState(h, prop.codes[i]) != labels::LabelState::Proposed) continue;
    if (label::isGhost(prop.codes[i])) ++proposedGhosts_;
    else ++proposedStatic_;
  }
}

void LabelingTools::labelsChanged() {
  changes_.colours = changes_.labels = true;
  if (review_) review_->follow(labeling_->labels());
  if (!filter_.showsEverything()) changes_.shown = true;
  leaveApproved_ = false;
  recountProposals();
  updateConfusion();
}

void LabelingTools::updateConfusion() {
  confusion_.reset();
  if (session_.hasTruth() && !labeling_->labels().empty() && session_.truth().size() == labeling_->labels().size())
    confusion_.emplace(session_.truth(), labeling_->labels());
}

void LabelingTools::setViewFilter(const labels::ViewFilter& f) {
  try {
    labels::shownPoints(session_, labeling_->labels(), f);  // validates the robot and frame
  } catch (const std::exception& e) {
    log_.error(std::string("labeling view: ") + e.what());
    return;
  }
  filter_ = f;
  changes_.shown = true;
}

void LabelingTools::restrictDrawn(std::vector<std::uint32_t>& drawn) {
  fitToCloud();
  const std::size_t n = session_.pointCount();
  if (!filter_.showsEverything()) {
    const Mask shown = labels::shownPoints(session_, labeling_->labels(), filter_);
    std::erase_if(drawn, [&](std::uint32_t i) { return !shown[i]; });
  }
  if (drawn.size() == n) {
    shown_.clear();
  } else {
    shown_.assign(n, 0);
    for (auto i : drawn) shown_[i] = 1;
  }
  // A hidden point leaves the selection: what is selected is what can be seen.
  if (!shown_.empty() && selection_.size() == n) {
    const std::size_t before = selection_.count();
    selection_.restrictTo(shown_.data());
    if (selection_.count() != before) changes_.colours = true;
  }
}

void LabelingTools::restrictDrawnToEveryPoint() {
  fitToCloud();
  shown_.clear();
}

void LabelingTools::paint(std::vector<std::uint8_t>& rgba, bool handLabelColours) const {
  if (review_) paintReview(rgba);
  const std::size_t n = std::min(rgba.size() / 4, selection_.size());
  if (handLabelColours && labeling_->hasProposals()) {
    const LabelLayer& prop = labeling_->proposed();
    const LabelLayer& hand = labeling_->labels();
    for (std::size_t i = 0; i < n && i < prop.size(); ++i) {
      const LabelCode h = hand.empty() ? label::kUnknown : hand.codes[i];
      if (labels::labelState(h, prop.codes[i]) != labels::LabelState::Proposed) continue;
      const int r = label::ghostRobot(prop.codes[i]);
      const Rgb8 base = r >= 0 && std::size_t(r) < session_.robots.size() ? session_.robots[std::size_t(r)].displayColour
                                                                          : palette::kStaticMuted;
      putRgb(rgba.data() + 4 * i, lighter(base));
    }
  }
  if (selection_.empty()) return;
  const auto& bits = selection_.bits();
  for (std::size_t i = 0; i < n; ++i)
    if (bits[i]) putRgb(rgba.data() + 4 * i, kSelectionColour);
}

bool LabelingTools::compareWith(const std::filesystem::path& file) {
  try {
    const LabelLayer other = io::importLabels(file, session_.pointCount(), session_.classes());
    if (const std::string note = io::foreignLabelNote(file, other); !note.empty()) log_.warning("labels: " + note);
    const LabelLayer hand = labeling_->labels().empty() ? LabelLayer{std::vector<LabelCode>(session_.pointCount(), label::kUnknown), {}}
                                                        : labeling_->labels();
    Agreement a;
    a.other = file.string();
    a.pair = labels::agreement(hand, other);
    a.disputed = a.pair.points - a.pair.agreed;
    a.labelsRevision = labeling_->revision();
    if (session_.hasTruth()) {
      a.handTruth = labels::agreement(hand, session_.truth());
      a.otherTruth = labels::agreement(other, session_.truth());
    }
    agreement_ = std::move(a);
    log_.info("labels: compared with " + file.string());
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: compare refused: ") + e.what());
    return false;
  }
}

void LabelingTools::writeSidecar(const std::filesystem::path& labelFile) {
  const std::int64_t now = std::int64_t(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  if (created_ == 0) created_ = now;
  io::LabelSidecar sc;
  sc.provenance = {options_.annotator, created_, now, clock_.seconds(), "ghostlab 0.1.0"};
  io::writeLabelSidecar(labelFile, sc, session_.classes());
}

bool LabelingTools::save() {
  if (review_) return saveReview();
  if (labeling_->labels().empty()) {
    log_.warning("labels: nothing to save (no hand labels yet)");
    return false;
  }
  if (paths_.saved.empty()) {
    log_.warning("labels: a simulated team has no labels folder here: export the labels (File > Export labels)");
    return false;
  }
  try {
    waitForAutosave();
    saveHandLabels(paths_, labeling_->labels(), session_.classes());
    writeSidecar(paths_.saved);
    labeling_->markSaved();
    if (autosave_) autosave_->savedAt(labeling_->revision());
    offer_.reset();
    log_.info("labels: saved " + paths_.saved.string());
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: save failed: ") + e.what());
    return false;
  }
}

bool LabelingTools::importLabels(const std::filesystem::path& file) {
  try {
    const LabelLayer layer = io::importLabels(file, session_.pointCount(), session_.classes());
    if (labeling_->replace(layer, "import " + file.filename().string())) labelsChanged();
    log_.info("labels: imported " + file.string());
    if (const std::string note = io::foreignLabelNote(file, layer); !note.empty()) log_.warning("labels: " + note);
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: import refused: ") + e.what());
    return false;
  }
}

bool LabelingTools::exportLabels(const std::filesystem::path& file) {
  try {
    const LabelLayer layer = labeling_->labels().empty() ? LabelLayer{std::vector<LabelCode>(session_.pointCount(), label::kUnknown)}
                                                         : labeling_->labels();
    io::exportLabels(file, session_.cloud(), layer, session_.classes());
    writeSidecar(file);
    log_.info("labels: exported " + file.string());
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: export failed: ") + e.what());
    return false;
  }
}

void LabelingTools::tick(io::LabelAutosave::Clock::time_point now) {
  if (!autosave_ || labeling_->labels().empty() || !labeling_->modified()) return;
  std::error_code ec;
  if (paths_.home.has_parent_path() && !std::filesystem::is_directory(paths_.home.parent_path(), ec))
    std::filesystem::create_directories(paths_.home.parent_path(), ec);  // the labels folder, on first need
  autosave_->tick(now, labeling_->revision(), labeling_->labels(), session_.classes());
}

std::optional<io::LabelAutosave::Clock::time_point> LabelingTools::autosaveDue() const {
  if (!autosave_ || labeling_->labels().empty() || !labeling_->modified()) return std::nullopt;
  return autosave_->dueFor(labeling_->revision());
}

void LabelingTools::waitForAutosave() {
  if (autosave_ && !autosave_->wait()) log_.error("labels: autosave failed: " + autosave_->lastError());
}

LabelPrompt LabelingTools::prompt() const {
  if (offer_) return LabelPrompt::Recover;
  if (leaving_) return LabelPrompt::UnsavedBeforeLeaving;
  return LabelPrompt::None;
}

bool LabelingTools::acceptRecovery() {
  if (!offer_) return false;
  try {
    const LabelLayer layer = io::recoverLabels(*offer_, session_.pointCount(), session_.classes());
    if (labeling_->replace(layer, "recover autosaved labels")) labelsChanged();
    log_.info("labels: recovered " + offer_->file.string());
    offer_.reset();
    return true;
  } catch (const std::exception& e) {
    log_.error(std::string("labels: recovery refused: ") + e.what());
    offer_.reset();
    return false;
  }
}

void LabelingTools::declineRecovery() {
  if (!offer_) return;
  try {
    io::discardRecovery(paths_.home);
    log_.info("labels: discarded the autosaved labels");
  } catch (const std::exception& e) {
    log_.error(std::string("labels: ") + e.what());
  }
  offer_.reset();
}

std::optional<std::string> LabelingTools::answerLeaving(bool leave) {
  std::optional<std::string> resume;
  resume.swap(leaving_);
  if (!leave) return std::nullopt;
  leaveApproved_ = true;
  return resume;
}

void LabelingTools::extendLegend(Legend& legend, bool handLabelColours) const {
  if (handLabelColours && proposedGhosts_ + proposedStatic_ > 0) {
    if (proposedGhosts_) {
      const Rgb8 c = session_.robots.empty() ? palette::kStaticMuted : lighter(session_.robots.front().displayColour);
      legend.entries.push_back({c, "proposed ghost (lighter)", proposedGhosts_});
    }
    if (proposedStatic_) legend.entries.push_back({lighter(palette::kStaticMuted), "proposed static", proposedStatic_});
  }
  if (!selection_.empty()) legend.entries.push_back({kSelectionColour, "selected", selection_.count()});
}

LabelingChanges LabelingTools::takeChanges() {
  LabelingChanges c = changes_;
  changes_ = {};
  return c;
}

}  // namespace ghostlab::ui
