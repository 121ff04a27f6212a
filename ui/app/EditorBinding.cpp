#include "ui/app/EditorBinding.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/filters/FilterRegistry.h"
#include "core/filters/SpotlightBuilder.h"
#include "core/metrics/FilterEvaluation.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"
#include "ui/scene/SpotlightBoxes.h"

namespace ghostlab::ui {

namespace {
// The Filters tab's line under Save/Load parameters, and the same line in the Log.
void reportParams(FiltersTabState& tab, LogBook& log, std::string message, bool error) {
  tab.message = std::move(message);
  tab.messageIsError = error;
  if (error) log.error("filter parameters: " + tab.message);
  else log.info("filter parameters: " + tab.message);
}

using Steady = std::chrono::steady_clock;

const LabelLayer* labelsOf(const Session& s, std::string& name) {
  if (s.hasTruth()) {
    name = "truth";
    return &s.truth();
  }
  if (s.hasHandLabels()) {
    name = "hand";
    return &s.handLabels();
  }
  return nullptr;
}

/// Measures a mask as the Metrics tab lists it; the floor plane of the unfiltered cloud is
/// computed once per session and kept in `plane`.
std::optional<MetricsRow> measure(const Session& s, const std::string& name, const Mask& keep, double seconds,
                                  std::optional<FloorPlaneStats>& plane) {
  std::string labels;
  const LabelLayer* truth = labelsOf(s, labels);
  if (!truth) return std::nullopt;
  FloorPlaneParams params;
  params.up = s.up;
  if (!plane) plane = measureFloorPlane(s.cloud(), nullptr, truth, params);
  MetricsRow row{name, evaluateMask(s, name, keep, *truth, *plane, params)};
  row.eval.seconds = seconds;
  row.eval.pointsPerSecond = seconds > 0 ? double(s.pointCount()) / seconds : 0;
  return row;
}

std::string took(double seconds, bool deterministic) {
  if (deterministic) return "";
  char b[32];
  std::snprintf(b, sizeof b, " in %.2f s", seconds);
  return b;
}

void paint(Colouring& c, std::size_t i, Rgb8 rgb) {
  if (4 * i + 3 < c.rgba.size()) putRgb(c.rgba.data() + 4 * i, rgb);
}
}  // namespace

EditorBinding::EditorBinding(bool deterministic, double pauseSeconds)
    : deterministic_(deterministic),
      rerun_(deterministic ? static_cast<const Clock&>(frameClock_) : static_cast<const Clock&>(steadyClock_),
             pauseSeconds) {
  // The recommended pipeline (assets/presets/recommended.json, what `ghostlab filter` runs with
  // no --filter) is offered after the registry's filters and picked first. Without the preset
  // (an install missing its assets) the form keeps its first filter.
  try {
    form.offerPreset(io::filterFromSpec("recommended"));  // its values are its defaults
    form.select("recommended");
  } catch (const std::exception&) {
  }
  formRevision_ = form.revision();  // the form's starting point, not an edit: no run
}

EditorTabs* EditorBinding::tabs() {
  tabs_.emplace(EditorTabs{editor, spotlights, colourBlocks, runs, history, inUse_, {}, {}, {}, form, filters, {}});
  return &*tabs_;
}

void EditorBinding::sessionChanged() {
  spotlights.steps.reset();
  spotlights.showSteps = false;
  spotlights.step = 0;
  colourBlocks.highlightMask.clear();
  colourBlocks.highlightKey.clear();
  colourBlocks.histogram.reset();
  colourBlocks.histogramOf = nullptr;
  colourBlocks.highlightOf = nullptr;
  runs.sweep.clear();
  drag_.reset();
  lastMask_.reset();
  inUse_.clear();
  plane_ = std::make_shared<std::optional<FloorPlaneStats>>();
  ++sessionEpoch_;
}

void EditorBinding::changed() {
  rerunOf_ = RerunOf::Vfa;
  rerun_.changed();
}

void EditorBinding::mirrorVfa() {
  if (auto* f = dynamic_cast<VfaFilter*>(form.filterNamed("vfa"))) f->params = editor.params();
}

void EditorBinding::beforePanels(AppState& state, LogBook& log) {
  if (state.filterParamsJson != stateParams_) {
    stateParams_ = state.filterParamsJson;
    if (!stateParams_.empty()) {
      try {
        auto f = io::parseFilterParams(nlohmann::json::parse(stateParams_), "UI state filter_params");
        if (auto* v = dynamic_cast<const VfaFilter*>(f.get())) editor = VfaEditor::fromParams(v->params);
        form.adopt(std::move(f));
        formRevision_ = form.revision();  // the state's parameters, not an edit: no re-run
        stateName_ = form.selected();
      } catch (const std::exception& e) {
        log.error(std::string("filter parameters: ") + e.what());
      }
    }
  }
  followState(state, false);
}

void EditorBinding::followState(AppState& state, bool paramsChanged) {
  // A filter picked elsewhere (the Filters menu, a UI state) is picked in the form too.
  if (!state.filterName.empty() && state.filterName != stateName_) form.select(state.filterName);
  mirrorVfa();
  if (!paramsChanged && stateName_ == form.selected() && state.filterName == stateName_) return;
  stateName_ = state.filterName = form.selected();
  state.filterParamsJson = stateParams_ = io::filterParamsToJson(form.filter()).dump();
}

std::unique_ptr<Filter> EditorBinding::formFilter(const std::string& name) {
  mirrorVfa();
  const Filter* f = form.filterNamed(name);
  return f ? f->clone() : nullptr;
}

void EditorBinding::saveParams(LogBook& log) {
  const std::string path = filters.paramsPath;
  mirrorVfa();
  try {
    if (path.empty()) throw std::runtime_error("no file named");
    io::writeFilterParams(path, form.filter());
    reportParams(filters, log, "saved " + form.selected() + " to " + path, false);
  } catch (const std::exception& e) {
    reportParams(filters, log, std::string("save failed: ") + e.what(), true);
  }
}

void EditorBinding::loadParams(LogBook& log) {
  const std::string path = filters.paramsPath;
  try {
    if (path.empty()) throw std::runtime_error("no file named");
    auto f = io::readFilterParams(path);  // throws naming the file and the key; the form is untouched
    if (auto* v = dynamic_cast<const VfaFilter*>(f.get())) {
      editor = VfaEditor::fromParams(v->params);
      if (spotlights.selected >= int(editor.spotlights.size())) spotlights.selected = -1;
    }
    form.adopt(std::move(f));
    reportParams(filters, log, "loaded " + form.selected() + " from " + path, false);
  } catch (const std::exception& e) {
    reportParams(filters, log, std::string("load failed: ") + e.what(), true);
  }
}

void EditorBinding::afterPanels(double dt, EditorHost& host) {
  frameClock_.advance(dt);
  if (tabs_) {
    if (tabs_->spotlightEvents.changed || tabs_->colourBlockEvents.changed) changed();
    if (tabs_->filterEvents.save) saveParams(host.log);
    if (tabs_->filterEvents.load) loadParams(host.log);
    if (tabs_->runEvents.sweepRequested) startSweep(host);
    if (tabs_->runEvents.rerun) startHistoryRerun(*tabs_->runEvents.rerun, host);
    tabs_.reset();
  }
  bool paramsChanged = false;
  if (form.revision() != formRevision_) {  // a value of the form changed (edit, reset, load)
    formRevision_ = form.revision();
    if (auto* v = dynamic_cast<const VfaFilter*>(&form.filter())) {  // the editor owns the VFA
      editor.construction = v->params.spotlight;
      editor.colourFit = v->params.colour;
      rerunOf_ = RerunOf::Vfa;
    } else {
      rerunOf_ = RerunOf::Form;
      rerunName_ = form.selected();  // the filter edited, even if another is picked before the run
    }
    rerun_.changed();
    paramsChanged = true;
  }
  if (host.state) followState(*host.state, paramsChanged);
  if (!host.session || host.session->pointCount() == 0) return;
  if (auto ticket = rerun_.poll()) startRerun(*ticket, host);
}

void EditorBinding::startRerun(const RerunTicket& ticket, EditorHost& host) {
  auto session = host.session;
  auto plane = plane_;
  // The parameters as they are now.
  std::shared_ptr<const Filter> filter;
  std::optional<VfaEditor> ed;
  if (rerunOf_ == RerunOf::Vfa) {
    ed = editor;
    filter = std::make_shared<VfaFilter>(editor.filter());
  } else {
    const Filter* f = form.filterNamed(rerunName_);
    filter = (f ? *f : form.filter()).clone();
  }
  const std::string name = filter->name();
  const std::uint64_t epoch = sessionEpoch_;
  host.jobs.start("re-run " + name, [this, session, plane, filter, ed, name, ticket, epoch, show = host.show,
                                     &log = host.log, det = host.deterministic](Progress&) -> JobRunner::Apply {
    const auto t0 = Steady::now();
    std::optional<std::vector<Eigen::AlignedBox3f>> boxes;  // the spotlights a VFA used
    if (ed) boxes = ed->autoSpotlights ? buildSpotlights(*session, ed->construction) : ed->spotlights.boxes();
    Mask keep = filter->run(*session, ticket.progress.get());
    // A deterministic binding (replays, tests) leaves wall-clock times out of what it shows.
    const double seconds = det ? 0.0 : std::chrono::duration<double>(Steady::now() - t0).count();
    std::optional<FloorPlaneStats> p = *plane;
    std::optional<MetricsRow> row = measure(*session, name, keep, seconds, p);
    return [this, session, plane, p, filter, name, boxes = std::move(boxes), keep = std::move(keep), row, ticket,
            epoch, show, &log, det, seconds]() mutable {
      if (!rerun_.finish(ticket) || epoch != sessionEpoch_) return;  // stale: a newer change or session
      if (p) *plane = p;
      if (boxes) inUse_ = std::move(*boxes);
      const std::size_t removed = std::size_t(std::count(keep.begin(), keep.end(), std::uint8_t(0)));
      log.info("re-run " + name + ": removed " + std::to_string(removed) + " of " + std::to_string(keep.size()) +
               " points" + took(seconds, det));
      if (row) {
        std::string labels;
        labelsOf(*session, labels);
        history.add(*filter, row->eval, labels);
      }
      lastMask_ = keep;
      show(std::move(keep), row);
    };
  });
}

void EditorBinding::startSweep(EditorHost& host) {
  if (!host.session || host.session->pointCount() == 0) {
    host.log.warning("sweep: no points to filter");
    return;
  }
  std::string labels;
  if (!labelsOf(*host.session, labels)) {
    host.log.warning("sweep: the session has no truth or hand labels to count against");
    return;
  }
  std::shared_ptr<Filter> base;
  try {
    base = makeFilter(runs.sweepFilter);
    parameterSetter(*base, runs.sweepKey);  // a bad key fails here, not in the job
  } catch (const std::exception& e) {
    host.log.error(std::string("sweep: ") + e.what());
    return;
  }
  auto session = host.session;
  const std::vector<double> values = sweepValues(runs);
  const std::string key = runs.sweepKey;
  const std::uint64_t epoch = sessionEpoch_;
  host.jobs.start("sweep " + runs.sweepFilter + " " + key, [this, session, base, values, key, epoch](Progress& p) -> JobRunner::Apply {
    std::string l;
    auto pts = sweepParameter(*session, *base, key, values, *labelsOf(*session, l), &p);
    return [this, pts = std::move(pts), epoch]() mutable {
      if (epoch == sessionEpoch_) runs.sweep = std::move(pts);
    };
  });
}

void EditorBinding::startHistoryRerun(std::uint64_t id, EditorHost& host) {
  const RunRecord* rec = history.find(id);
  if (!rec || !rec->params || !host.session) return;
  std::shared_ptr<const Filter> filter(rec->params->clone());
  auto session = host.session;
  auto plane = plane_;
  const std::string name = rec->filter;
  const std::uint64_t epoch = sessionEpoch_;
  host.jobs.start("re-run #" + std::to_string(id) + " " + name,
                  [this, session, plane, filter, name, epoch, show = host.show](Progress& pr) -> JobRunner::Apply {
                    const auto t0 = Steady::now();
                    Mask keep = filter->run(*session, &pr);
                    const double seconds = deterministic_ ? 0.0 : std::chrono::duration<double>(Steady::now() - t0).count();
                    std::optional<FloorPlaneStats> p = *plane;
                    auto row = measure(*session, name, keep, seconds, p);
                    return [this, session, plane, p, filter, keep = std::move(keep), row, epoch, show]() mutable {
                      if (epoch != sessionEpoch_) return;
                      if (p) *plane = p;
                      if (row) {
                        std::string labels;
                        labelsOf(*session, labels);
                        history.add(*filter, row->eval, labels);
                      }
                      lastMask_ = keep;
                      show(std::move(keep), row);
                    };
                  });
}

bool EditorBinding::pointer(const PointerState& p, bool inView, bool editable, const Eigen::Matrix4d& worldToClip,
                            int width, int height) {
  const bool down = p.down[0];
  const bool pressed = down && !wasDown_;
  wasDown_ = down;
  if (!down) {
    drag_.reset();
    return false;
  }
  if (pressed && inView && editable && !editor.autoSpotlights && editor.spotlights.size() > 0) {
    if (auto pick = pickHandle(editor.spotlights, spotlights.selected, worldToClip, width, height, p.x, p.y, 12.0)) {
      dragBox_ = pick->box;
      spotlights.selected = int(pick->box);
      drag_.emplace(editor.spotlights.box(pick->box), pick->handle, pickRay(worldToClip, width, height, p.x, p.y),
                    editor.spotlights.minSize());
    }
  }
  if (!drag_) return false;
  if (dragBox_ >= editor.spotlights.size()) {  // deleted meanwhile
    drag_.reset();
    return false;
  }
  if (p.dx != 0 || p.dy != 0) {
    const Eigen::AlignedBox3f before = editor.spotlights.box(dragBox_);
    drag_->apply(editor.spotlights, dragBox_, pickRay(worldToClip, width, height, p.x, p.y));
    if (!before.isApprox(editor.spotlights.box(dragBox_), 0.0f)) rerun_.changed();
  }
  return true;
}

std::vector<SceneBox> EditorBinding::sceneBoxes(bool spotlightsTab) const {
  if (!spotlightsTab) return {};
  std::vector<SceneBox> out;
  if (spotlights.showSteps && spotlights.steps && spotlights.steps->stepCount() > 0) {
    const std::size_t i = std::size_t(std::clamp(spotlights.step, 0, int(spotlights.steps->stepCount()) - 1));
    for (const auto& b : spotlights.steps->boxesThrough(i))
      out.push_back({b, spotlightColours::kBox, 0.08f});
    for (const auto& b : stepSceneBoxes(spotlights.steps->step(i))) out.push_back(b);
    return out;
  }
  if (!editor.autoSpotlights) {
    float handle = 0.05f;
    for (const auto& b : editor.spotlights.boxes()) handle = std::max(handle, 0.06f * b.sizes().maxCoeff());
    return spotlightSceneBoxes(editor.spotlights, spotlights.selected, std::min(handle, 0.25f));
  }
  return spotlightSceneBoxes(SpotlightSet(inUse_), -1, 0.0f);
}

std::uint64_t EditorBinding::viewKey(bool spotlightsTab, bool colourTab) const {
  // FNV-1a over what the boxes and overlay depend on.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  auto mixv = [&](auto v) { mix(&v, sizeof v); };
  mixv(spotlightsTab);
  mixv(colourTab);
  mixv(sessionEpoch_);
  if (spotlightsTab) {
    mixv(editor.autoSpotlights);
    mixv(spotlights.selected);
    mixv(spotlights.showSteps);
    mixv(spotlights.step);
    mixv(spotlights.steps ? spotlights.steps->stepCount() : std::size_t(0));
    for (const auto& b : editor.autoSpotlights ? inUse_ : editor.spotlights.boxes()) {
      mix(b.min().data(), 3 * sizeof(float));
      mix(b.max().data(), 3 * sizeof(float));
    }
  }
  if (colourTab) {
    mixv(colourBlocks.highlight);
    mixv(colourBlocks.highlightMask.size());
    mixv(colourBlocks.highlightCount);
    mixv(colourBlocks.highlightOf);
    // What the mask was computed for (the panel recomputes it when this changes): cheaper
    // than hashing one byte a point every frame.
    if (!colourBlocks.highlightKey.empty())
      mix(colourBlocks.highlightKey.data(), colourBlocks.highlightKey.size() * sizeof(float));
  }
  return h;
}

void EditorBinding::overlay(Colouring& c, bool spotlightsTab, bool colourTab) const {
  if (spotlightsTab && spotlights.showSteps && spotlights.steps && spotlights.steps->stepCount() > 0) {
    const auto& s = spotlights.steps->step(std::size_t(std::clamp(spotlights.step, 0, int(spotlights.steps->stepCount()) - 1)));
    for (auto i : s.points) paint(c, i, spotlightColours::kStepPoint);
    for (auto i : s.distant) paint(c, i, spotlightColours::kStepDistant);
  }
  if (colourTab && colourBlocks.highlight && !colourBlocks.highlightMask.empty() &&
      colourBlocks.highlightMask.size() * 4 == c.rgba.size()) {
    for (std::size_t i = 0; i < colourBlocks.highlightMask.size(); ++i)
      if (colourBlocks.highlightMask[i]) paint(c, i, Rgb8{255, 0, 255});
  }
}

}  // namespace ghostlab::ui
