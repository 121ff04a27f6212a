#include "ui/app/Viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include <imgui.h>
#include <malloc.h>

#include "core/analysis/UnnamedLog.h"
#include "core/filters/FilterRegistry.h"
#include "core/fusion/ScanTracks.h"
#include "io/KthLayout.h"
#include "core/metrics/FilterEvaluation.h"
#include "core/metrics/FloorPlane.h"
#include "core/model/HugePages.h"
#include "ui/app/EditorBinding.h"
#include "ui/app/ImGuiLayer.h"
#include "ui/app/LiveBinding.h"
#include "ui/app/MapBinding.h"
#include "ui/app/PanelLayoutFile.h"
#include "ui/app/RecentFiles.h"
#include "ui/state/Shortcuts.h"
#include "ui/state/VisiblePoints.h"
#include "ui/colour/ColourModes.h"
#include "ui/jobs/JobRunner.h"
#include "ui/lod/LodSampler.h"
#include "ui/panels/Panels.h"
#include "ui/panels/WindowLayout.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/Scene.h"
#include "ui/timeline/TimelineCut.h"
#include "ui/tools/LabelingShortcuts.h"
#include "ui/tools/LabelingTools.h"
#include "ui/tools/ToolOutline.h"
#include "ui/tools/ViewCamera.h"

namespace ghostlab::ui {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// A gap this much longer than the frame before it: the window waited for input (at rest).
constexpr double kIdleGapMs = 40;
// The longest a window at rest waits for input: with nothing that needs a frame on its
// own, and while something does (unsaved labels the autosave will write, the file
// browser's listing).
// A window at rest sleeps until an event or the next of these deadlines (idleWaitSeconds).
constexpr double kConnectTableSeconds = 1.0, kFileBrowserSeconds = 0.25, kProgressSeconds = 0.1;
constexpr double kMinWaitSeconds = 0.05;  // an overdue autosave: not a busy loop while it writes

// Durations in messages; a deterministic (replayed) run leaves wall-clock times out so the
// same events give the same pixels.
std::string took(double seconds, bool deterministic) {
  if (deterministic) return "";
  char b[32];
  std::snprintf(b, sizeof b, " in %.2f s", seconds);
  return b;
}

/// A failed job's line: "open a.pcd" failing with "a.pcd: no such file" reads "open a.pcd:
/// no such file" (an error that names the job's subject first is not prefixed with it again).
std::string failureLine(const std::string& title, const std::string& error) {
  const auto space = title.find(' ');
  if (space != std::string::npos && error.rfind(title.substr(space + 1) + ":", 0) == 0)
    return title.substr(0, space + 1) + error;
  return title + ": " + error;
}

bool inside(const PanelRect& r, double x, double y) { return x >= r.x && y >= r.y && x < r.x + r.w && y < r.y + r.h; }
ViewRect viewRectOf(const PanelRect& r) {
  const int x0 = int(std::lround(r.x)), y0 = int(std::lround(r.y));
  return {x0, y0, int(std::lround(r.x + r.w)) - x0, int(std::lround(r.y + r.h)) - y0};
}
}  // namespace

// What showLoaded() and open() make on the job thread for show().
struct Viewer::LoadedParts {
  PreparedScene scene;
  UpConvention up = UpConvention::ZUp;  // the session's when the colours were made
  std::vector<std::uint8_t> blankSelection;  // a zero byte a point, touched
  // The Data panel's label counts (a pass over every point's code: 40-60 ms at 36.8 M).
  std::size_t points = 0;
  std::optional<LabelCounts> truthCounts, handCounts;

  /// On the job thread: the parts for `mode` (Impl::openingMode()'s). A mode the session
  /// cannot be coloured in (an outcome, a mistyped name) gives no colours: show() colours it.
  static LoadedParts of(const Session& s, const std::string& mode) {
    LoadedParts p;
    p.up = s.up;
    try {
      const ColourMode m = mode.empty() ? firstLookColourMode(s) : parseColourMode(mode);
      if (m != ColourMode::FilterOutcome) p.scene = prepareScene(s, m);
    } catch (const std::exception&) {
      p.scene = {};
    }
    reserveInHugePages(p.blankSelection, s.pointCount());
    p.blankSelection.resize(s.pointCount(), 0);
    p.points = s.pointCount();
    if (s.hasTruth()) p.truthCounts = countLabels(s.truth().codes, s.robots.size());
    if (s.hasHandLabels()) p.handCounts = countLabels(s.handLabels().codes, s.robots.size());
    return p;
  }

  /// On the job thread, once its parts are made: gives back to the system what the
  /// loader's temporaries left free (see showSession). Here, not on a thread of its own
  /// beside the frames that show the session: trimming for 40-60 ms after a 36.8 M-point
  /// load, it held up those frames' allocations and page faults (measured at 36.8 M: the
  /// show frame's render 60-110 ms with it beside, 26 ms without; the first image's
  /// cloud pass 42-58 ms against 10).
  static void trimAfterLoad() { malloc_trim(0); }
};

struct Viewer::Impl {
  RenderBackend& backend;
  ViewerOptions options;
  AppState state;
  LogBook log;
  RecentFiles recent;
  std::unique_ptr<ImGuiLayer> imgui;

  // The session, then the scene that draws it (destroyed first).
  std::shared_ptr<Session> session;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<LabelingTools> labeling;  // hand-labeling of the open session (null before one)
  std::string source;
  std::uint64_t openJob = 0;  // the last open's job (its source is `opening`)
  std::string opening;
  bool hasSession = false;  // false while the placeholder (empty) session is shown

  TimelineCut cut;
  TimelinePlayer player;
  std::optional<Legend> legend;
  std::string colourError;
  std::vector<MetricsRow> metrics;
  std::optional<Mask> lastMask;
  std::optional<FloorPlaneStats> planeBefore;
  // The floor plane fitted for the view when it is shown before any filter ran (a job;
  // the metrics use the same fit). Reset with planeBefore; one attempt a session.
  bool planeFitStarted = false;
  std::optional<LabelCounts> truthCounts, handCounts;

  MotionCostModel cost;     // one-pass frames (the LOD subsample in motion, small clouds at rest)
  // Progressive steps: contiguous runs of points, cheaper per point than a subsample spread
  // over the cloud (measured on llvmpipe: about 0.06 us against 0.1-0.2 us a point).
  FrameCostModel stepCost{30.0, 0.1};
  bool lastFrameStep = false;  // the last frame drew a progressive step (not its preview)
  // The step size in use. On llvmpipe a step's cost per point grows with its size (measured:
  // about 0.17 us a point at 90 k points, 0.5 us at 400 k), so the linear model gives only
  // the first guess: each step's frame then sizes the next one, during the progression too.
  std::size_t stepPoints = 0;     // 0 = no step measured yet
  std::size_t sceneStep = 0;      // the step size the scene's progression was given
  LodSwitch lod;
  // What the view draws: visibleCount points, listed in `visible` unless it is every point
  // (then no list is kept: 4 bytes a point), and the LOD subsample of them.
  std::vector<std::uint32_t> visible, sample;
  std::size_t visibleCount = 0;
  std::vector<std::uint32_t> sampleVisible(std::size_t budget) const {
    return visible.size() == visibleCount ? stratifiedSample(visible, budget) : stratifiedSampleOfAll(visibleCount, budget);
  }
  enum class Bound { None, Visible, Sample } bound = Bound::None;
  bool visibleDirty = true, colourDirty = true, contextDirty = true;
  bool forceMotion = false, wasCoarse = false;
  // A session was shown this frame: its points are bound from the next frame on (see frame()).
  bool justShown = false;
  /// The colour mode show() will pick, as a job started now can know it: "" for the
  /// session's first look, else the mode the state names.
  std::string openingMode() const {
    return state.colourMode.empty() || state.colourMode == firstLookMode ? std::string() : state.colourMode;
  }

  // The colours show() gave the scene (its mode, for the session's up then), until the
  // next recolour: that frame keeps them instead of colouring every point again.
  struct ShownColours {
    ColourMode mode;
    UpConvention up;
  };
  std::optional<ShownColours> colouredAtShow;
  // Inside frame(): a synchronous run applies the jobs a panel starts (open, run a filter)
  // when the frame ends, not at once: a session shown in the middle of the panels would
  // free the session and labeling tools the rest of the frame's panels still point to.
  bool inFrame = false;
  // The robot whose sensor the camera rides with as the timeline moves (a robot view the
  // user has not orbited, panned or zoomed away from since); -1: none.
  int ridingRobot = -1;
  double lastWorkMs = 0;  // the last frame's own time (frame() start to end)
  double recolourMs = 0;
  FrameStats stats;
  std::uint64_t frameNo = 0;
  double inputClock = 0;  // seconds: the sum of the frames' steps, for the labeling time
  bool quit = false, selectTab = true;
  int robotViewIndex = -1;
  std::vector<std::string> screenshotRequests;
  Clock::time_point lastFrameStart{};
  bool dragging = false;

  // The editor tabs (spotlights, colour blocks, runs) and the map tab, with their jobs.
  EditorBinding editors{options.synchronousJobs};
  MapBinding map;
  LiveBinding live;  // the Connect tab's ROS source (builds with ROS) and continuous filter
  std::vector<std::uint64_t> jobsOnCopies;  // filter runs on a copy of a streaming session
  std::size_t liveFramedAt = 0;  // points when the view last framed the streaming cloud
  std::uint64_t editorViewKey = 0;
  std::string firstLookMode;  // the colour mode show() chose for the session (not the user)
  std::string firstLookView;  // the view show() chose for it
  UpConvention sourceUp = UpConvention::ZUp;  // the up the source gave the shown session
  std::string appliedUp;  // the state's up as last applied to the session

  /// Sets the session's up from the state's ("" = the source's): the floor is fitted
  /// again and the colours (height) and context (markers) follow.
  void applyUp() {
    UpConvention u = sourceUp;
    if (!state.up.empty() && !parseUpConvention(state.up, u)) {
      log.error("up '" + state.up + "': expected " + upConventionNames());
      state.up = appliedUp;
      return;
    }
    appliedUp = state.up;
    if (session->up == u) return;
    session->up = u;
    planeBefore.reset();
    planeFitStarted = false;
    colourDirty = contextDirty = true;
  }

  // malloc_trim(0) on a thread of its own (see show()), after dropping the replaced session
  // it is given there: freeing a 36.8 M-point session's frames and arrays is the UI
  // thread's longest frame otherwise. Joined before the next and at the end.
  struct BackgroundTrim {
    std::thread thread;
    void start(std::shared_ptr<Session> drop = nullptr) {
      if (thread.joinable()) thread.join();
      thread = std::thread([drop = std::move(drop)]() mutable {
        drop.reset();  // (the last reference, unless a job still holds one: then the job frees it)
        malloc_trim(0);
      });
    }
    BackgroundTrim() = default;
    BackgroundTrim(const BackgroundTrim&) = delete;
    BackgroundTrim& operator=(const BackgroundTrim&) = delete;
    ~BackgroundTrim() {
      if (thread.joinable()) thread.join();
    }
  } trim;

  // The job runner goes last: its destructor joins workers that may hold the session.
  JobRunner jobs;

  Impl(RenderBackend& b, ViewerOptions o, AppState s)
      : backend(b), options(std::move(o)), state(std::move(s)), recent(options.recentFile) {}

  bool tabOpen(RightTab t) const { return state.panels.right && state.rightTab == t; }
  /// A running job reads the shown session (appending to it now would race): every job but
  /// the live filter's runs and filter runs on a copy.
  bool sessionInUse() {
    bool inUse = false;
    std::vector<std::uint64_t> stillRunning;
    for (const JobView& j : jobs.active()) {
      if (std::find(jobsOnCopies.begin(), jobsOnCopies.end(), j.id) != jobsOnCopies.end()) stillRunning.push_back(j.id);
      else if (!live.ownsJob(j.id)) inUse = true;
    }
    jobsOnCopies = std::move(stillRunning);
    return inUse;
  }

  std::size_t budget() const { return cost.budget(options.targetFrameMs, options.refilledFrameMs, options.minLodPoints); }
  std::size_t selectedCount() const {
    std::size_t n = state.selectedPoints.size();
    if (state.selectedBox && hasSession) {
      const auto& c = session->cloud();
      for (std::size_t i = 0; i < c.size(); ++i)
        if (state.selectedBox->contains(c.point(i))) ++n;
    }
    return n;
  }
};

Viewer::Viewer(RenderBackend& backend, ViewerOptions options, AppState initial)
    : impl_(std::make_unique<Impl>(backend, std::move(options), std::move(initial))) {
  Impl& m = *impl_;
  if (!m.recent.loadError().empty()) m.log.warning(m.recent.loadError());
  std::string layoutError;
  if (auto panels = readPanelLayout(m.options.panelLayoutFile, layoutError)) m.state.panels = *panels;
  if (!layoutError.empty()) m.log.warning(layoutError);
  m.imgui = std::make_unique<ImGuiLayer>(backend);
  m.jobs.setWake(m.options.wake);
  m.live.setWake(m.options.wake);
  m.jobs.setListener([this](const JobOutcome& o) {
    Impl& mm = *impl_;
    const bool live = mm.live.takeOutcome(o.id);
    if (o.status == JobStatus::Failed) mm.log.error(failureLine(o.title, o.error));
    else if (o.status == JobStatus::Cancelled) mm.log.warning(o.title + ": cancelled");
    else if (live) return;  // the live filter's runs, twice a second: the Connect tab shows them
    else mm.log.info(o.title + ": done" + took(o.seconds, mm.options.synchronousJobs));
  });
  // An empty session until the first one loads, so the frame loop is the same throughout.
  m.session = std::make_shared<Session>();
  m.scene = std::make_unique<Scene>(*m.session);
  m.scene->showLegend(false);
  m.player.setSpeed(m.state.playSpeed);
}

Viewer::~Viewer() {
  impl_->jobs.cancelAll();
  // The layout, not the passing windows: Help and the file browser start closed next time.
  PanelsOpen layout = impl_->state.panels;
  layout.help = layout.fileBrowser = false;
  if (const std::string error = writePanelLayout(impl_->options.panelLayoutFile, layout); !error.empty())
    std::fprintf(stderr, "ghostlab: %s\n", error.c_str());  // (the Log goes with the viewer)
}

void Viewer::open(const std::string& requested) {
  Impl& m = *impl_;
  if (m.labeling && !m.labeling->mayLeave()) {  // unsaved labels: ask first (ui/panels/LabelPrompts.cpp)
    m.labeling->askBeforeLeaving(requested.empty() ? "demo" : requested);
    return;
  }
  const std::string src = requested.empty() ? m.options.demoSource : requested;
  if (!m.options.loader) {
    m.log.error("open " + src + ": this viewer has no loader");
    return;
  }
  m.log.info("opening " + src);
  auto loader = m.options.loader;
  m.opening = src;
  const std::string mode = m.openingMode();
  m.openJob = m.jobs.start("open " + src, [this, loader, src, mode](Progress& p) -> JobRunner::Apply {
    auto s = std::make_shared<Session>(loader(src, p));
    auto prepared = std::make_shared<LoadedParts>(LoadedParts::of(*s, mode));
    LoadedParts::trimAfterLoad();
    return [this, s, src, prepared] { showSession(s, src, prepared.get()); };
  });
  if (m.options.synchronousJobs && !m.inFrame) m.jobs.waitAll();
}

void Viewer::showLoaded(std::shared_ptr<Session> s, std::string src) {
  Impl& m = *impl_;
  const std::string mode = m.openingMode();
  m.openJob = m.jobs.start("show " + src, [this, s, src, mode](Progress&) -> JobRunner::Apply {
    auto prepared = std::make_shared<LoadedParts>(LoadedParts::of(*s, mode));
    LoadedParts::trimAfterLoad();
    return [this, s, src, prepared] { showSession(s, src, prepared.get()); };
  });
  if (m.options.synchronousJobs && !m.inFrame) m.jobs.waitAll();
}

void Viewer::show(std::shared_ptr<Session> s, std::string src) { showSession(std::move(s), std::move(src), nullptr); }

void Viewer::showSession(std::shared_ptr<Session> s, std::string src, LoadedParts* prepared) {
  Impl& m = *impl_;
  if (m.labeling) {  // another session replaces the shown one: its selection goes with it
    m.labeling->waitForAutosave();
    m.state.selectedPoints.clear();
    m.state.selectedBox.reset();
  }
  m.labeling.reset();
  // The scene (and its VTK window with the shaders it compiled) stays; the old session
  // lives until the scene no longer points into it.
  std::shared_ptr<Session> old = std::exchange(m.session, std::move(s));
  m.source = src;
  m.hasSession = true;
  m.sourceUp = m.session->up;
  m.applyUp();  // --up / View > Up over what the source says
  // The first look, until the user picks a mode: a mode the state names stays.
  if (m.state.colourMode.empty() || m.state.colourMode == m.firstLookMode) {
    m.firstLookMode = toString(firstLookColourMode(*m.session));
    m.state.colourMode = m.firstLookMode;
  }
  // The scene colours the points in the state's mode at once, so that the next frame's
  // recolour (a second pass over every point: 50-80 ms at 36.8 M) can be left out. A mode
  // that needs what the session lacks (an outcome: no filter has run on it) is coloured
  // by the next frame, which says why.
  m.colouredAtShow.reset();
  ColourMode firstMode = ColourMode::Robot;
  try {
    firstMode = parseColourMode(m.state.colourMode);
    if (prepared && prepared->scene.mode == firstMode && prepared->up == m.session->up &&
        prepared->scene.points == m.session->pointCount() && firstMode != ColourMode::FilterOutcome) {
      m.scene->setSession(*m.session, std::move(prepared->scene));  // colours and bounds made on the job thread
      m.colouredAtShow = Impl::ShownColours{firstMode, m.session->up};
    } else if (firstMode != ColourMode::FilterOutcome) {
      m.scene->setSession(*m.session, firstMode);
      m.colouredAtShow = Impl::ShownColours{firstMode, m.session->up};
    }
  } catch (const std::exception&) {
    m.colouredAtShow.reset();
  }
  if (!m.colouredAtShow) m.scene->setSession(*m.session);
  const bool freedASession = old && old->pointCount() > 0;  // (not the placeholder)
  m.scene->showLegend(false);
  m.cut = TimelineCut(m.session->frames());
  m.player.setRange(m.cut.start(), m.cut.end());
  m.player.seek(std::min(m.state.time, m.cut.end()));
  m.state.time = m.player.time();
  if (m.state.playing) m.player.play();
  else m.player.pause();
  if (m.state.robotShown.size() != m.session->robots.size()) m.state.robotShown.assign(m.session->robots.size(), 1);
  LabelingTools::Options lo;
  lo.scratchDir = m.options.labelsDir;
  lo.autosaveInterval = std::chrono::milliseconds(std::int64_t(m.options.autosaveSeconds * 1000));
  if (prepared) lo.blankSelection = std::move(prepared->blankSelection);
  lo.annotator = m.options.annotator;
  m.labeling = std::make_unique<LabelingTools>(*m.session, src, std::move(lo), m.state, m.log);
  m.selectTab = true;  // tabs that need a session (Labels, Map) exist now: open the state's
  if (!m.options.review.empty()) {  // --review: once, with the first session
    if (m.labeling->openReview(m.options.review)) {
      m.state.colourMode = toString(ColourMode::HandLabels);
      m.colourDirty = true;
      m.state.panels.right = true;
      m.state.rightTab = RightTab::Labels;
    }
    m.options.review.clear();
  }
  m.state.selectedPoints = m.labeling->selection().indices();
  m.state.selectedBox.reset();
  m.truthCounts.reset();
  m.handCounts.reset();
  if (prepared && prepared->points == m.session->pointCount()) {  // (counted on the job thread)
    m.truthCounts = std::move(prepared->truthCounts);
    m.handCounts = std::move(prepared->handCounts);
  } else {
    if (m.session->hasTruth()) m.truthCounts = countLabels(m.session->truth().codes, m.session->robots.size());
    if (m.session->hasHandLabels()) m.handCounts = countLabels(m.session->handLabels().codes, m.session->robots.size());
  }
  m.metrics.clear();
  m.lastMask.reset();
  m.planeBefore.reset();
  m.planeFitStarted = false;
  m.editors.sessionChanged();
  m.map.sessionChanged();
  m.liveFramedAt = 0;
  m.editorViewKey = 0;
  m.visibleDirty = m.colourDirty = m.contextDirty = true;
  m.bound = Impl::Bound::None;
  m.justShown = !m.options.synchronousJobs;
  if (m.state.camera) {
    m.scene->setCamera(*m.state.camera);
  } else {
    // The first look, unless the state names a view the user chose: a depth camera's cloud
    // from its sensor, right way up (firstLookView), else iso.
    const std::string firstView = toString(firstLookView(*m.session));
    const bool chosen = !m.state.view.empty() && m.state.view != m.firstLookView;
    m.firstLookView = firstView;
    applyView(chosen ? m.state.view : firstView);
  }
  if (!src.empty() && src.rfind("sim:", 0) != 0) {
    if (auto err = m.recent.add(src); !err.empty()) m.log.warning(err);
  } else if (!src.empty()) {
    m.recent.add(src);
  }
  m.log.info("opened " + src + ": " + std::to_string(m.session->pointCount()) + " points, " +
             std::to_string(m.session->frames().size()) + " frames, " + std::to_string(m.session->robots.size()) +
             " robots");
  if (m.session->pointCount() == 0) m.log.warning(src + ": the session has no points");
  for (const std::string& note : m.session->importNotes) m.log.warning(src + ": " + note);
  // The loader's temporaries (a simulation, a file's parse) were freed on a job thread:
  // glibc keeps that arena's free pages resident until asked to give them back. A job's
  // session was trimmed by its job, before it is shown (LoadedParts::trimAfterLoad); one
  // handed to show(), or one that replaced a session just freed here (its frames' heap
  // chunks), is trimmed on a thread of its own (40-60 ms after a 36.8 M-point load, not the
  // UI thread's to spend), which frees the replaced session first; deterministic runs
  // free and trim here.
  // The replaced session is freed on that thread too, before its trim (the scene and the
  // tools no longer point into it).
  if (m.options.synchronousJobs) {
    old.reset();
    malloc_trim(0);
  } else if (!prepared || freedASession) {
    m.trim.start(std::move(old));
  }
}

void Viewer::runFilter(const std::string& name) {
  Impl& m = *impl_;
  if (!m.hasSession || m.session->pointCount() == 0) {
    m.log.warning("filter " + name + ": no points to filter");
    return;
  }
  std::shared_ptr<Filter> filter = m.editors.formFilter(name);  // the Filters tab's parameters
  try {
    if (!filter) filter = makeFilter(name);
  } catch (const std::exception& e) {
    m.log.error(e.what());
    return;
  }
  // A streaming session keeps growing on this thread: the run reads a copy of it as it is
  // now (live intake goes on), and its mask covers that prefix.
  const bool onCopy = m.live.streaming(m.source);
  auto shown = m.session;
  auto session = onCopy ? std::make_shared<Session>(*m.session) : m.session;
  std::optional<FloorPlaneStats> before = onCopy ? std::nullopt : m.planeBefore;
  const std::uint64_t jobId = m.jobs.start("filter " + name, [this, shown, session, filter, before, name](Progress& p) -> JobRunner::Apply {
    const auto t0 = Clock::now();
    Mask keep = filter->run(*session, &p);
    // A deterministic viewer (replays, tests) leaves wall-clock times out of what it shows.
    const double seconds = impl_->options.synchronousJobs ? 0.0 : msSince(t0) / 1000.0;
    const LabelLayer* truth = session->hasTruth() ? &session->truth()
                              : session->hasHandLabels() ? &session->handLabels() : nullptr;
    std::optional<MetricsRow> row;
    std::optional<FloorPlaneStats> b = before;
    if (truth) {
      FloorPlaneParams params;
      params.up = session->up;
      if (!b) b = measureFloorPlane(session->cloud(), nullptr, truth, params);
      row = MetricsRow{name, evaluateMask(*session, name, keep, *truth, *b, params)};
      row->eval.seconds = seconds;
      row->eval.pointsPerSecond = seconds > 0 ? double(session->pointCount()) / seconds : 0;
    }
    return [this, shown, session, filter, keep = std::move(keep), row, b, name, seconds]() mutable {
      Impl& mm = *impl_;
      if (shown != mm.session) return;  // another session was opened meanwhile
      keep.resize(mm.session->pointCount(), 1);  // frames streamed in since (a run on a copy): not filtered
      std::size_t removed = std::size_t(std::count(keep.begin(), keep.end(), std::uint8_t(0)));
      mm.log.info("filter " + name + ": removed " + std::to_string(removed) + " of " + std::to_string(keep.size()) +
                  " points" + took(seconds, mm.options.synchronousJobs));
      mm.lastMask = std::move(keep);
      if (b) mm.planeBefore = b;
      if (row) {
        mm.editors.history.add(*filter, row->eval, session->hasTruth() ? "truth" : "hand");
        mm.metrics.push_back(std::move(*row));
      }
      mm.state.colourMode = "outcome";
      mm.colourDirty = true;
    };
  });
  if (onCopy) m.jobsOnCopies.push_back(jobId);
  if (m.options.synchronousJobs && !m.inFrame) m.jobs.waitAll();
}

void Viewer::cancelJob(std::uint64_t id) { impl_->jobs.cancel(id); }

void Viewer::fitFloorPlane() {
  Impl& m = *impl_;
  m.planeFitStarted = true;
  // As a filter run does: a streaming session is read as a copy of it now.
  auto shown = m.session;
  auto session = m.live.streaming(m.source) ? std::make_shared<Session>(*m.session) : m.session;
  const std::uint64_t id = m.jobs.start("fit the floor plane", [this, shown, session](Progress&) -> JobRunner::Apply {
    const LabelLayer* truth = session->hasTruth() ? &session->truth()
                              : session->hasHandLabels() ? &session->handLabels() : nullptr;
    FloorPlaneParams params;
    params.up = session->up;
    const FloorPlaneStats fit = measureFloorPlane(session->cloud(), nullptr, truth, params);
    return [this, shown, fit] {
      Impl& mm = *impl_;
      if (shown != mm.session) return;  // another session was opened meanwhile
      if (!fit.found) {
        mm.log.warning("floor plane: none found (no plane of enough points in the lowest 0.3 m)");
        return;
      }
      mm.planeBefore = fit;
      mm.contextDirty = true;
      char b[96];
      std::snprintf(b, sizeof b, "floor plane: %.1f %% of the points within 1 cm, mean error %.1f mm", fit.inlierPct,
                    fit.meanAbsErrorMm);
      mm.log.info(b);
    };
  });
  if (session != m.session) m.jobsOnCopies.push_back(id);
  if (m.options.synchronousJobs && !m.inFrame) m.jobs.waitAll();
}

void Viewer::applyView(const std::string& view) {
  Impl& m = *impl_;
  try {
    m.ridingRobot = -1;
    if (view == "reset") {
      m.scene->resetCamera();
      m.state.view = toString(firstLookView(*m.session));
    } else if (view == "focus") {
      Eigen::AlignedBox3f box;
      if (m.state.selectedBox) box = *m.state.selectedBox;
      for (auto i : m.state.selectedPoints)
        if (i < m.session->pointCount()) box.extend(m.session->cloud().point(i));
      if (box.isEmpty()) box = m.scene->sceneBounds().cast<float>();
      m.scene->focusOn(box);
    } else {
      const ViewSpec spec = parseViewSpec(view);
      m.scene->setView(spec);
      m.state.view = view;
      m.ridingRobot = spec.preset == ViewPreset::Robot ? spec.robot : -1;
    }
    m.state.camera.reset();
    m.forceMotion = false;
  } catch (const std::exception& e) {
    m.log.error("view " + view + ": " + e.what());
  }
}

void Viewer::saveScreenshot(const std::string& path) {
  Impl& m = *impl_;
  std::string p = path;
  if (p.empty()) {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    p = (std::filesystem::path(m.options.screenshotDir) / ("ghostlab-" + std::string(stamp) + ".png")).string();
  }
  m.screenshotRequests.push_back(p);
}

void Viewer::quit() {
  Impl& m = *impl_;
  if (m.labeling && !m.labeling->mayLeave()) {  // unsaved labels: ask first
    m.labeling->askBeforeLeaving("quit");
    return;
  }
  m.quit = true;
}

void Viewer::afterEditorPanels(double dt) {
  Impl& m = *impl_;
  const std::shared_ptr<Session> session = m.hasSession ? m.session : nullptr;
  EditorHost eh{m.jobs, session, m.log, m.options.synchronousJobs,
                [this](Mask keep, std::optional<MetricsRow> row) {
                  Impl& mm = *impl_;
                  mm.lastMask = std::move(keep);
                  if (row) mm.metrics.push_back(std::move(*row));
                  mm.state.colourMode = "outcome";
                  mm.colourDirty = true;
                },
                &m.state};
  m.editors.afterPanels(dt, eh);
  MapHost mh{m.jobs, session, m.log, [this] {
               Impl& mm = *impl_;
               mm.scene->pointsMoved();  // the frames moved: same memory, new xyz
               mm.colouredAtShow.reset();
               mm.planeBefore.reset();
               mm.planeFitStarted = false;
               mm.visibleDirty = mm.colourDirty = mm.contextDirty = true;
               mm.bound = Impl::Bound::None;
               mm.scene->focusOn(mm.scene->sceneBounds().cast<float>());  // the view follows
               mm.state.camera.reset();
             }};
  m.map.afterPanels(mh);
  LiveHost lh{m.log, session, m.source, m.sessionInUse(), [this](std::shared_ptr<Session> s, std::string src) { show(std::move(s), std::move(src)); },
              [this](std::size_t) {  // frames streamed in: refresh the scene incrementally
                Impl& mm = *impl_;
                const bool atEnd = mm.player.time() >= mm.cut.end() - 1e-9;
                mm.scene->refreshPoints();
                mm.colouredAtShow.reset();  // (the new points are grey until recoloured)
                // The view follows the growing cloud: re-framed each time it doubled (a few times in all).
                if (!mm.state.camera && !mm.dragging && mm.session->pointCount() > 2 * mm.liveFramedAt) {
                  applyView(mm.state.view);
                  mm.liveFramedAt = mm.session->pointCount();
                }
                mm.cut = TimelineCut(mm.session->frames());
                mm.player.setRange(mm.cut.start(), mm.cut.end());
                if (atEnd) mm.player.seek(mm.cut.end());
                mm.state.time = mm.player.time();
                if (mm.state.robotShown.size() < mm.session->robots.size()) mm.state.robotShown.resize(mm.session->robots.size(), 1);
                // Only the new points' labels are counted: the intake's frame no longer reads
                // every point's.
                if (mm.session->hasTruth() && mm.truthCounts)
                  countNewLabels(*mm.truthCounts, mm.session->truth().codes, mm.session->robots.size());
                else if (mm.session->hasTruth())
                  mm.truthCounts = countLabels(mm.session->truth().codes, mm.session->robots.size());
                // A stream shows what it has as it comes (truth, colours): the first look follows
                // until the user picks a mode.
                if (mm.state.colourMode == mm.firstLookMode) {
                  mm.firstLookMode = toString(firstLookColourMode(*mm.session));
                  mm.state.colourMode = mm.firstLookMode;
                }
                if (mm.lastMask) mm.lastMask->resize(mm.session->pointCount(), 1);  // new frames: not filtered yet
                mm.visibleDirty = mm.colourDirty = mm.contextDirty = true;
                mm.bound = Impl::Bound::None;
              }};
  lh.jobs = &m.jobs;
  lh.deterministic = m.options.synchronousJobs;
  lh.filtered = [this](Mask keep) {  // the continuous filter's latest mask: outcome colours follow
    Impl& mm = *impl_;
    mm.lastMask = std::move(keep);
    mm.state.colourMode = "outcome";
    mm.colourDirty = true;
  };
  m.live.afterPanels(lh);
}

void Viewer::stateChanged() {
  Impl& m = *impl_;
  m.colourDirty = m.visibleDirty = m.contextDirty = true;
  if (m.hasSession && m.state.up != m.appliedUp) {  // View > Up: the presets turn with it
    const UpConvention before = m.session->up;
    m.applyUp();
    if (m.session->up != before) applyView(m.state.view.empty() ? toString(firstLookView(*m.session)) : m.state.view);
  }
}

void Viewer::setRobotBody(int robot, const RobotBody& body) {
  Impl& m = *impl_;
  if (!m.hasSession || robot < 0 || std::size_t(robot) >= m.session->robots.size()) return;
  if (m.jobs.busy()) {  // a job reads the session's robots: edit once it is done
    m.log.warning("robot body: a job is running on the session; edit the body again when it is done");
    return;
  }
  Robot& r = m.session->robots[std::size_t(robot)];
  r.body = body;
  r.bodySource = "edited";
  m.contextDirty = true;  // the body boxes; the Data panel shows it "(edited)"
}

void Viewer::reassignScans(int from, std::size_t first, std::size_t last, int to) {
  Impl& m = *impl_;
  if (!m.hasSession) return;
  const std::string src = m.source;
  if (!io::KthReader::isKthDir(src)) {
    m.log.error("robot ids: " + src + " is not a benchmark-layout folder (robot_ids.txt goes beside its pcd/)");
    return;
  }
  const int robots = int(m.session->robots.size());
  if (from < 0 || from >= robots || to < 0 || to > robots || from == to) {
    m.log.error("robot ids: robot " + std::to_string(from) + " -> " + std::to_string(to) + ": no such change (robots 0-" +
                std::to_string(robots - 1) + ", or " + std::to_string(robots) + " for a new one)");
    return;
  }
  const std::vector<int> before = robotOfFrames(*m.session);
  const std::vector<int> after = ghostlab::reassignScans(before, from, first, last, to);
  std::size_t moved = 0;
  for (std::size_t i = first; i <= last && i < before.size(); ++i) moved += before[i] == from;
  try {
    io::writeKthRobotIds(src, after);
  } catch (const std::exception& e) {
    m.log.error(std::string("robot ids: ") + e.what());
    return;
  }
  m.log.info("robot ids: " + std::to_string(moved) + " scans of robot" + std::to_string(from) + " (scans " +
             std::to_string(first) + "-" + std::to_string(std::min(last, before.size() - 1)) + ") to robot" +
             std::to_string(to) + "; saved " + (std::filesystem::path(src) / io::kKthRobotIdsFile).string());
  open(src);
}

namespace {
void runAction(Action a, Viewer& v, AppState& s, TimelinePlayer& player, const Session& session, int& robotView,
               std::function<void(const std::string&)> view, std::function<void()> changed,
               std::function<void(const std::string&)> shot, std::function<void()> quit) {
  switch (a) {
    case Action::ViewTop: view("top"); break;
    case Action::ViewFront: view("front"); break;
    case Action::ViewSide: view("side"); break;
    case Action::ViewIso: view("iso"); break;
    case Action::ViewNextRobot:
      if (!session.robots.empty()) {
        robotView = (robotView + 1) % int(session.robots.size());
        view("robot:" + std::to_string(robotView) + "@" + std::to_string(player.time()));
      }
      break;
    case Action::ResetView: view("reset"); break;
    case Action::Focus: view("focus"); break;
    case Action::PlayPause: player.toggle(); break;
    case Action::StepBack: player.pause(); player.seek(player.time() - 1); break;
    case Action::StepForward: player.pause(); player.seek(player.time() + 1); break;
    case Action::PointSizeUp: s.pointSize = std::min(20.0f, s.pointSize + 1); changed(); break;
    case Action::PointSizeDown: s.pointSize = std::max(1.0f, s.pointSize - 1); changed(); break;
    case Action::NextColourMode: {
      const auto& modes = allColourModes();
      std::size_t i = 0;
      while (i < modes.size() && s.colourMode != toString(modes[i])) ++i;
      s.colourMode = toString(modes[(i + 1) % modes.size()]);
      changed();
      break;
    }
    case Action::ToggleDataPanel: s.panels.data = !s.panels.data; break;
    case Action::ToggleRightPanel: s.panels.right = !s.panels.right; break;
    case Action::ToggleLog: s.panels.log = true; s.panels.logExpanded = !s.panels.logExpanded; break;
    case Action::ToggleHelp: s.panels.help = !s.panels.help; break;
    case Action::ToggleFileBrowser: s.panels.fileBrowser = !s.panels.fileBrowser; break;
    case Action::Screenshot: shot(""); break;
    case Action::Quit: quit(); break;
  }
  (void)v;
}
}  // namespace

void Viewer::frame(const std::vector<InputEvent>& events, double dt) {
  Impl& m = *impl_;
  const auto t0 = Clock::now();
  m.inFrame = true;
  struct FrameEnd {  // (also when the frame throws)
    bool& inFrame;
    ~FrameEnd() { inFrame = false; }
  } frameEnd{m.inFrame};
  if (m.frameNo > 0) {
    // A deterministic run reports the time steps it is given, not the wall clock.
    const double ms = m.options.synchronousJobs ? dt * 1000.0
                                                : std::chrono::duration<double, std::milli>(t0 - m.lastFrameStart).count();
    m.stats.frameMs = ms;
    m.stats.fps = ms > 0 ? 1000.0 / ms : 0;
    m.stats.workMs = m.options.synchronousJobs ? ms : m.lastWorkMs;
    m.stats.idle = !m.options.synchronousJobs && ms > m.lastWorkMs + kIdleGapMs;
    // Only frames whose cost was the cloud's (not a recolour or a load) teach the model.
    if (!m.options.synchronousJobs) {
      // (A preview teaches neither: besides its points a progressive render copies buffers
      // and draws the context apart, which the one-pass model would take for dearer points.)
      if (m.lastFrameStep) m.stepCost.observe(ms, m.scene->pointsDrawnLastRender());
      else if (!m.scene->lastRenderWasPreview())
        m.cost.observe(ms, m.scene->pointsDrawnLastRender(), m.scene->lastRenderRefilled());
    }
    if (!m.options.synchronousJobs && m.lastFrameStep)
      m.stepPoints = nextStepPoints(m.scene->pointsDrawnLastRender(), ms, m.stepCost.baseMs(), m.options.stepFrameMs,
                                    m.options.minLodPoints);
  }
  m.lastFrameStart = t0;
  m.log.setFrame(m.frameNo);
  // A session on its way: the frames meanwhile draw nothing, the scene readies the first
  // progressive frame's buffer in one of them.
  if (m.options.progressive && !m.options.synchronousJobs && m.openJob)
    for (const JobView& j : m.jobs.active())
      if (j.id == m.openJob) m.scene->prepareProgressive();
  m.jobs.poll();

  // Labeling time is counted on the frames' own steps (a replay counts as it was recorded).
  m.inputClock += dt;
  for (const auto& e : events) {
    if (m.labeling && e.kind != InputKind::Resize && e.kind != InputKind::Drop) m.labeling->noteInput(m.inputClock);
    if (e.kind == InputKind::Resize && !m.backend.hasWindow()) m.backend.resize(int(e.x), int(e.y));
    if (e.kind == InputKind::Drop && !e.paths.empty()) {
      if (e.paths.size() > 1) m.log.warning("dropped " + std::to_string(e.paths.size()) + " files: opening the first");
      open(e.paths.front());
    }
  }
  const int w = m.backend.width(), h = m.backend.height();
  m.imgui->beginFrame(events, w, h, dt);
  const PointerState& ptr = m.imgui->pointer();

  // --- panels -----------------------------------------------------------------------
  const WindowLayout layout = layoutWindow(m.state.panels, float(w), float(h));
  // The 3-D view fills the centre the panels leave free; picking maps through the same rect.
  m.scene->setViewport(viewRectOf(layout.centre));
  PanelContext ctx{m.state, *this, m.hasSession ? m.session.get() : nullptr, m.source, m.log, m.jobs.active(),
                   m.legend ? &*m.legend : nullptr, m.metrics, m.truthCounts ? &*m.truthCounts : nullptr,
                   m.handCounts ? &*m.handCounts : nullptr, m.player, m.stats, m.recent.items(), m.backend.name(),
                   m.state.selectedPoints.size(), m.selectTab, m.colourError};
  m.selectTab = false;
  ctx.openJob = m.openJob;
  ctx.opening = m.opening;
  ctx.robotIdsEditable = m.hasSession && io::KthReader::isKthDir(m.source);
  ctx.labeling = m.labeling.get();
  ctx.lastFilterMask = m.lastMask ? &*m.lastMask : nullptr;
  if (m.labeling) ctx.selected = m.labeling->selection().count();
  m.editors.beforePanels(m.state, m.log);
  ctx.editorTabs = m.editors.tabs();
  ctx.mapTab = m.map.tabForPanel();
  ctx.connectTab = m.live.tabForPanel();
  const double timeBefore = m.player.time();
  drawMenuBar(ctx);
  if (m.state.panels.data) drawDataPanel(ctx, layout.left);
  if (m.state.panels.right) drawRightPanel(ctx, layout.right);
  // Their inner edges resize them; the new layout applies from the next frame.
  if (m.state.panels.data)
    drawPanelEdge("##data-panel-edge", layout.left, true, m.state.panels.dataWidth, kDataPanelWidth);
  if (m.state.panels.right)
    drawPanelEdge("##right-panel-edge", layout.right, false, m.state.panels.rightWidth, kRightPanelWidth);
  if (m.state.panels.timeline) drawTimelinePanel(ctx, layout.timeline);
  if (m.state.panels.log) drawLogPanel(ctx, layout.log);
  if (m.state.panels.statusBar) drawStatusBar(ctx, layout.status);
  drawViewOverlay(ctx, layout.centre);
  drawHelpPanel(ctx);
  drawFileBrowser(ctx);
  bool acknowledged = false;
  drawErrorMessage(ctx, acknowledged);
  if (acknowledged) m.log.acknowledgeError();
  drawLabelPrompts(ctx);
  afterEditorPanels(dt);

  // --- shortcuts and camera ---------------------------------------------------------
  if (!ptr.imguiWantsKeyboard && m.labeling) {
    const RightTab tabBefore = m.state.rightTab;
    for (int key : ptr.keysPressed) runLabelShortcut(key, ptr.mods, *m.labeling, m.state);
    if (m.state.rightTab != tabBefore) m.selectTab = true;
  }
  if (!ptr.imguiWantsKeyboard) {
    for (int key : ptr.keysPressed)
      for (const auto& sc : shortcuts())
        if (sc.key == key && (ptr.mods & (input::kCtrl | input::kAlt)) == sc.mods)
          runAction(sc.action, *this, m.state, m.player, *m.session, m.robotViewIndex,
                    [this](const std::string& v) { applyView(v); }, [this] { stateChanged(); },
                    [this](const std::string& p) { saveScreenshot(p); }, [this] { quit(); });
  }
  bool moving = m.forceMotion;
  // The selection tools take the left button and (the brush) the wheel over the view.
  bool toolUsed = false;
  if (m.labeling && m.hasSession) {
    ViewPointer vp;
    const Eigen::Vector2f origin = viewOrigin(*m.scene, w, h);  // the tools work in the view's pixels
    vp.x = float(ptr.x) - origin.x(), vp.y = float(ptr.y) - origin.y();
    vp.leftDown = ptr.down[0];
    vp.overView = !ptr.imguiWantsMouse && inside(layout.centre, ptr.x, ptr.y);
    vp.shift = ptr.mods & input::kShift;
    vp.ctrl = ptr.mods & input::kCtrl;
    vp.wheel = float(ptr.wheel);
    vp.escape = std::find(ptr.keysPressed.begin(), ptr.keysPressed.end(), input::kEscape) != ptr.keysPressed.end();
    toolUsed = m.labeling->pointer(vp, selectionCamera(*m.scene, w, h), m.state);
  }
  const bool orbitTool = m.state.tools.tool == "orbit";
  const bool anyDown = ptr.down[0] || ptr.down[1] || ptr.down[2];
  const bool boxDrag = m.editors.pointer(ptr, !ptr.imguiWantsMouse && inside(layout.centre, ptr.x, ptr.y) && !m.dragging,
                                         m.tabOpen(RightTab::Spotlights), m.scene->worldToClip(w, h), w, h);
  if (!anyDown || boxDrag) m.dragging = false;
  else if (!m.dragging && !ptr.imguiWantsMouse && inside(layout.centre, ptr.x, ptr.y)) m.dragging = true;
  if (m.dragging && !toolUsed && (orbitTool || !ptr.down[0])) {
    moving = true;
    if (ptr.dx != 0 || ptr.dy != 0) {
      if (ptr.down[0]) m.scene->orbit(-ptr.dx * 200.0 / std::max(1, w), ptr.dy * 200.0 / std::max(1, h));
      else m.scene->pan(ptr.dx / std::max(1, h), -ptr.dy / std::max(1, h));
      m.state.camera.reset();
      m.ridingRobot = -1;
    }
  }
  if (ptr.wheel != 0 && !toolUsed && !ptr.imguiWantsMouse && inside(layout.centre, ptr.x, ptr.y)) {
    if (ptr.mods & input::kCtrl) {
      m.state.pointSize = std::clamp(m.state.pointSize + float(ptr.wheel), 1.0f, 20.0f);
      m.contextDirty = true;
    } else {
      m.scene->dolly(std::pow(1.1, ptr.wheel));
      m.ridingRobot = -1;
      moving = true;
    }
  }

  // --- timeline ---------------------------------------------------------------------
  m.player.advance(dt);
  m.state.playing = m.player.playing();
  m.state.playSpeed = m.player.speed();
  if (m.player.time() != timeBefore || (m.hasSession && m.player.time() != std::min(m.state.time, m.cut.end()))) {
    m.state.time = m.player.time();
    m.visibleDirty = m.contextDirty = true;
    if (m.ridingRobot >= 0 && m.hasSession) {  // the camera goes with the robot's sensor
      ViewSpec spec;
      spec.preset = ViewPreset::Robot, spec.robot = m.ridingRobot, spec.time = m.state.time;
      try {
        m.scene->setView(spec);
        m.state.view = toString(spec);
        moving = moving || m.player.playing();  // a replay from the robot is motion: the LOD keeps it fluid
      } catch (const std::exception& e) {
        m.ridingRobot = -1;
        m.log.error("view " + toString(spec) + ": " + e.what());
      }
    }
  }

  // --- labels -----------------------------------------------------------------------
  if (m.labeling) {
    m.labeling->tick(Clock::now());
    const LabelingChanges ch = m.labeling->takeChanges();
    if (ch.colours) m.colourDirty = true;
    if (const auto box = m.labeling->takeFocus(); box && m.hasSession) {  // the review frames its cluster
      m.scene->focusOn(*box);
      m.state.camera.reset();
      m.ridingRobot = -1;
    }
    if (ch.shown) m.visibleDirty = true;
    if (ch.labels) {
      if (m.session->hasHandLabels()) m.handCounts = countLabels(m.session->handLabels().codes, m.session->robots.size());
      if (m.state.labelsFromHand) m.visibleDirty = true;
    }
  }

  // --- scene content ----------------------------------------------------------------
  const bool spotTab = m.tabOpen(RightTab::Spotlights), blockTab = m.tabOpen(RightTab::ColourBlocks);
  if (const std::uint64_t key = m.editors.viewKey(spotTab, blockTab); key != m.editorViewKey) {
    m.scene->setBoxes(m.editors.sceneBoxes(spotTab));
    m.editorViewKey = key;
    m.colourDirty = true;  // the overlay may have changed
  }
  if (m.colourDirty) {
    const auto c0 = Clock::now();
    m.colourError.clear();
    try {
      ColourOptions opts;
      if (m.lastMask) opts.keep = &*m.lastMask;
      const ColourMode mode = parseColourMode(m.state.colourMode);
      if (mode == ColourMode::FilterOutcome && !m.lastMask) throw std::invalid_argument("outcome: run a filter first");
      const bool colouredAlready = m.colouredAtShow && m.colouredAtShow->mode == mode &&
                                   m.colouredAtShow->up == m.session->up && !m.lastMask;
      m.colouredAtShow.reset();
      // In place: no allocation, VTK keeps sharing the buffer. (Not again for the colours
      // show() gave the scene: the same mode on the same points.)
      if (!colouredAlready) m.scene->recolour(mode, opts);
      if ((spotTab || blockTab) && m.hasSession) {  // the editors' highlights over the colours
        Colouring c = colourBy(*m.session, mode, opts);
        m.editors.overlay(c, spotTab, blockTab);
        m.scene->setColouring(std::move(c));
      }
    } catch (const std::exception& e) {
      if (m.hasSession) m.colourError = e.what();  // (nothing open: nothing to colour, nothing to say)
      m.scene->recolour(ColourMode::Robot);
    }
    m.legend = m.scene->legend();
    if (m.labeling) {  // the selection highlight, and proposals apart from confirmed labels
      const bool hand = m.colourError.empty() && m.state.colourMode == toString(ColourMode::HandLabels);
      m.scene->editColours([&](std::vector<std::uint8_t>& rgba) { m.labeling->paint(rgba, hand); });
      m.labeling->extendLegend(*m.legend, hand);
    }
    m.recolourMs = msSince(c0);
    m.stats.lastRecolourMs = m.options.synchronousJobs ? 0 : m.recolourMs;
    m.colourDirty = false;
  }
  if (m.visibleDirty) {
    if (everyPointVisible(*m.session, m.state, m.cut) && (!m.labeling || m.labeling->viewFilter().showsEverything())) {
      std::vector<std::uint32_t>().swap(m.visible);
      if (m.labeling) m.labeling->restrictDrawnToEveryPoint();
      m.visibleCount = m.session->pointCount();
    } else {
      m.visible = visiblePoints(*m.session, m.state, m.cut);
      if (m.labeling) m.labeling->restrictDrawn(m.visible);
      m.visibleCount = m.visible.size();
    }
    m.sample = m.sampleVisible(m.budget());
    m.visibleDirty = false;
    m.bound = Impl::Bound::None;
  }
  m.lod.frame(moving);
  // At rest, a cloud too big for one frame is drawn progressively: the preview, then
  // budget-sized steps, so no frame blocks the UI thread for long. It starts on the first
  // still frame: redrawing the subsample while the LOD switch waits out its rest frames
  // would cost a frame at the motion budget, the preview costs no more than a step.
  // Until a step has been measured, steps are no bigger than the subsample the cost model
  // has seen: the first ones also pay what the model cannot know (first uploads, first
  // draws through new buffers), 80 ms for a 200 K-point first step measured.
  const std::size_t step = m.stepPoints ? m.stepPoints
                                        : std::min(m.stepCost.budget(m.options.stepFrameMs, m.options.minLodPoints),
                                                   m.cost.budget(m.options.stepFrameMs, m.options.stepFrameMs,
                                                                 m.options.minLodPoints));
  const bool progressiveRest = m.options.progressive && m.visibleCount > step;
  const bool coarse = m.lod.coarse() && m.sample.size() < m.visibleCount && (moving || !progressiveRest);
  const Impl::Bound want = coarse ? Impl::Bound::Sample : Impl::Bound::Visible;
  const bool showingFrame = m.justShown;
  if (m.justShown) {
    // The frame that shows a new session (the scene's set-up, its colours, what is visible)
    // draws none of its points: the next frame draws the first image. Done in one frame,
    // the two took 120-160 ms on a 2.3 M-point session. (Deterministic runs, which report
    // the time steps they are given, draw it at once.)
    m.scene->setDrawnPoints({});
    m.scene->setProgressive(0, {});
    m.sceneStep = 0;
    m.bound = Impl::Bound::None;
    m.justShown = false;
  } else if (m.bound != want) {
    if (want == Impl::Bound::Sample && m.sample.size() != std::min(m.visibleCount, m.budget()))
      m.sample = m.sampleVisible(m.budget());  // the budget moved with the measured frames
    if (want == Impl::Bound::Visible && m.visibleCount == m.session->pointCount()) m.scene->drawAllPoints();
    else m.scene->setDrawnPoints(want == Impl::Bound::Sample ? m.sample : m.visible);
    if (want == Impl::Bound::Visible && progressiveRest) {
      // The preview is a subsample spread over the cloud, dearer per point than a step's
      // contiguous run, and always a copy written afresh: it is sized for a step's time by
      // the model of subsample frames that refilled their copy.
      const std::size_t previewSize = std::min(step, m.cost.refilledBudget(m.options.stepFrameMs, m.options.minLodPoints));
      if (m.sample.size() != previewSize) m.sample = m.sampleVisible(previewSize);
      m.scene->setProgressive(step, m.sample);
      m.sceneStep = step;
    } else {
      m.scene->setProgressive(0, {});
      m.sceneStep = 0;
    }
    m.bound = want;
  } else if (m.sceneStep && m.stepPoints && m.stepPoints != m.sceneStep && !m.scene->converged()) {
    m.scene->setProgressive(m.stepPoints, m.sample);  // the progression goes on with the new size
    m.sceneStep = m.stepPoints;
  }
  m.stats.drawnPoints = showingFrame ? 0 : coarse ? m.sample.size() : m.visibleCount;
  m.stats.coarse = coarse;
  const bool filling = !coarse && m.sceneStep && !m.scene->converged();
  m.stats.fillSteps = filling ? m.scene->progressSteps() : 0;
  m.stats.fillStep = filling ? std::min(m.scene->progressDone() + 1, m.stats.fillSteps) : 0;
  m.wasCoarse = coarse;
  if (m.contextDirty) {
    m.scene->setPointSize(m.state.pointSize);
    m.scene->showRobotsAt(m.hasSession && m.state.showBodies ? std::optional<double>(m.state.time) : std::nullopt);
    m.scene->showTrajectories(m.hasSession && m.state.showTrajectories);
    std::optional<Eigen::Vector4d> plane;
    if (m.state.showFloorPlane && m.planeBefore && m.planeBefore->found) {
      const auto& p = m.planeBefore->plane;
      plane = Eigen::Vector4d(p.normal.x(), p.normal.y(), p.normal.z(), p.offset);
    } else if (m.state.showFloorPlane && m.hasSession && !m.planeFitStarted) {
      fitFloorPlane();
    }
    m.scene->setFloorPlane(plane);
    m.contextDirty = false;
  }

  // --- draw -------------------------------------------------------------------------
  if (m.labeling && m.hasSession) drawToolOutline(*m.labeling, selectionCamera(*m.scene, w, h), viewOrigin(*m.scene, w, h));
  // An interactive viewer's first frame only sets VTK up in the context (its framebuffers:
  // page faults on fresh memory) and clears; the next draws. The two in one frame took
  // 70-110 ms on this VM when the memory was new to it. (Deterministic runs draw at once.)
  if (m.frameNo == 0 && !m.options.synchronousJobs) m.scene->prepare(m.backend);
  else m.scene->render(m.backend);
  m.lastFrameStep = m.scene->progressive() && m.scene->pointsDrawnLastRender() > 0 && !m.scene->lastRenderWasPreview();
  m.imgui->render();
  ++m.frameNo;

  for (const auto& p : m.screenshotRequests) {
    try {
      writePng(p, m.backend.readPixels());
      m.log.info("screenshot saved to " + p);
    } catch (const std::exception& e) {
      m.log.error(std::string("screenshot: ") + e.what());
    }
  }
  m.screenshotRequests.clear();
  if (m.options.synchronousJobs) m.jobs.waitAll();  // (what the panels started, applied now)
  m.lastWorkMs = msSince(t0);
}

RgbaImage Viewer::capture() { return impl_->backend.readPixels(); }
void Viewer::waitForJobs() { impl_->jobs.waitAll(); }
bool Viewer::quitRequested() const { return impl_->quit; }
bool Viewer::busy() const { return impl_->jobs.busy(); }
double Viewer::idleWaitSeconds() const {
  const Impl& m = *impl_;
  double wait = std::numeric_limits<double>::infinity();
  if (m.live.streaming(m.source)) {
    wait = std::min(wait, m.live.idleWaitSeconds());
    if (m.tabOpen(RightTab::Connect)) wait = std::min(wait, kConnectTableSeconds);
  }
  if (m.labeling) {
    if (const auto due = m.labeling->autosaveDue()) {
      const double left = std::chrono::duration<double>(*due - io::LabelAutosave::Clock::now()).count();
      wait = std::min(wait, std::max(kMinWaitSeconds, left));
    }
  }
  if (m.state.panels.fileBrowser) wait = std::min(wait, kFileBrowserSeconds);
  if (m.jobs.busy()) wait = std::min(wait, kProgressSeconds);
  return wait;
}
std::uint64_t Viewer::frameNumber() const { return impl_->frameNo; }
AppState& Viewer::state() { return impl_->state; }
const LogBook& Viewer::log() const { return impl_->log; }
const FrameStats& Viewer::stats() const { return impl_->stats; }
const Session* Viewer::session() const { return impl_->hasSession ? impl_->session.get() : nullptr; }
const std::vector<MetricsRow>& Viewer::metrics() const { return impl_->metrics; }
std::size_t Viewer::lodBudget() const { return impl_->budget(); }
bool Viewer::coarse() const { return impl_->wasCoarse; }
bool Viewer::converged() const { return impl_->scene->converged(); }
double Viewer::lastRecolourMs() const { return impl_->recolourMs; }
void Viewer::simulateMotion(bool moving) { impl_->forceMotion = moving; }
LabelingTools* Viewer::labeling() { return impl_->labeling.get(); }
EditorBinding& Viewer::editors() { return impl_->editors; }
MapBinding& Viewer::map() { return impl_->map; }
LiveBinding& Viewer::live() { return impl_->live; }
const Mask* Viewer::filterMask() const { return impl_->lastMask ? &*impl_->lastMask : nullptr; }
Eigen::Matrix4d Viewer::worldToClip() const {
  return impl_->scene->worldToClip(impl_->backend.width(), impl_->backend.height());
}

}  // namespace ghostlab::ui
