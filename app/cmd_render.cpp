// ghostlab render: draw a session through the same scene code as the window, offscreen
// (OSMesa or EGL surfaceless; no X display needed), and write a PNG.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>
#include <string>

#include "app/CommandRegistry.h"
#include "core/model/WorldUp.h"
#include "app/ProgressBar.h"
#include "core/filters/Filter.h"
#include "io/FilterParamsReader.h"
#include "io/SessionSource.h"
#include "ui/colour/ColourModes.h"
#include "ui/render/PngFile.h"
#include "ui/app/WindowLoop.h"
#include "io/LabelClassFile.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/CameraPose.h"
#include "ui/scene/Scene.h"

namespace ghostlab::app {
namespace {

struct RenderOptions {
  std::string path;
  std::string out;
  std::string view;         // "" = the session's first look (firstLookView)
  std::string up;           // "" = the source's
  std::string colourBy;
  std::string filter;
  std::string params;
  std::string size = "800x600";
  std::string backend = "osmesa";
  float pointSize = 2;
  std::optional<double> robotsAt;
  std::optional<double> until;
  bool trajectories = false;
  bool noLegend = false;
  bool timing = false;
  bool ui = false;          // the whole window, panels included (ui/app/Viewer)
  std::string uiState;      // --ui-state FILE: panels, colour mode, camera, selection
  std::string play;         // --play FILE: replay a recorded interaction, then render
  std::string classes;      // --classes FILE: the label classes (as the GUI's)
  std::string review;       // --ui/--play --review FILE: open a merged file's review
};

std::pair<int, int> parseSize(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0 ||
      w > 16384 || h > 16384)
    throw std::invalid_argument("--size '" + s + "': expected WIDTHxHEIGHT, e.g. 800x600");
  return {w, h};
}

// --ui / --play: the GUI's own frame loop offscreen (ui/app/WindowLoop.h). The command's
// view, colour, point size, timeline and trajectory options go into the UI state.
int runUiRender(const RenderOptions& o, int w, int h) {
  if (!o.filter.empty() || !o.params.empty())
    throw std::invalid_argument("--ui: run filters through the recorded interaction (--play), not --filter/--params");
  ui::ViewerOptions vo;
  const LabelClasses classes = o.classes.empty() ? LabelClasses::builtIn() : io::readLabelClasses(o.classes);
  vo.loader = [classes](const std::string& source, Progress& p) {
    Session s = io::loadSession(source, &p);
    s.setClasses(classes);
    return s;
  };
  vo.recentFile = "-";
  vo.review = o.review;
  if (!o.play.empty()) {
    const ui::InputRecording rec = ui::readRecording(o.play);
    ui::writePng(o.out, ui::replayOffscreen(std::move(vo), rec, o.backend, o.path));
    return kOk;
  }
  ui::OffscreenRunOptions run;
  run.backend = o.backend;
  run.source = o.path;
  run.width = w;
  run.height = h;
  if (!o.uiState.empty()) run.state = ui::readAppState(o.uiState);
  if (!o.view.empty()) run.state.view = o.view;
  if (!o.up.empty()) run.state.up = o.up;
  if (!o.colourBy.empty()) run.state.colourMode = o.colourBy;
  if (o.pointSize != 2) run.state.pointSize = o.pointSize;
  if (o.until) run.state.time = *o.until;
  if (o.trajectories) run.state.showTrajectories = true;
  ui::writePng(o.out, ui::renderWindowOffscreen(std::move(vo), run));
  return kOk;
}

int runRender(const RenderOptions& o) {
  // Everything the user can get wrong is checked before the (slow) load.
  const auto [w, h] = parseSize(o.size);
  if (o.backend != "osmesa" && o.backend != "egl")
    throw std::invalid_argument("--backend '" + o.backend + "': expected osmesa or egl");
  if (o.ui || !o.play.empty()) return runUiRender(o, w, h);
  if (!o.review.empty()) throw std::invalid_argument("--review shows the review mode in the window: add --ui (or --play)");
  // A bad class file is refused before the (slow) load.
  const LabelClasses classes = o.classes.empty() ? LabelClasses::builtIn() : io::readLabelClasses(o.classes);
  UpConvention up = UpConvention::ZUp;
  if (!o.up.empty() && !parseUpConvention(o.up, up))
    throw std::invalid_argument("--up '" + o.up + "': expected " + upConventionNames());
  std::optional<ui::ViewSpec> view;
  if (!o.view.empty()) view = ui::parseViewSpec(o.view);
  std::optional<ui::ColourMode> mode;
  if (!o.colourBy.empty()) mode = ui::parseColourMode(o.colourBy);
  std::unique_ptr<Filter> filter;
  if (!o.params.empty()) {
    filter = io::readFilterParams(o.params);
    if (!o.filter.empty() && filter->name() != o.filter)
      throw std::invalid_argument("--params " + o.params + " is for filter '" + filter->name() + "', not '" +
                                  o.filter + "'");
  } else if (!o.filter.empty()) {
    filter = io::filterFromSpec(o.filter);
  }
  if (!mode && filter) mode = ui::ColourMode::FilterOutcome;
  if (mode && *mode == ui::ColourMode::FilterOutcome && !filter)
    throw std::invalid_argument("--color-by outcome needs --filter NAME or --params FILE");
  const auto outDir = std::filesystem::path(o.out).parent_path();
  if (!outDir.empty() && !std::filesystem::is_directory(outDir))
    throw std::invalid_argument("-o " + o.out + ": the folder " + outDir.string() + " does not exist");

  Progress progress;
  Session session;
  {
    ProgressBar bar(progress, "loading " + o.path);
    session = io::loadSession(o.path, &progress);
  }
  if (!o.up.empty()) session.up = up;
  session.setClasses(classes);
  if (!mode) mode = ui::firstLookColourMode(session);  // as the window opens it
  if (!view) view = ui::firstLookView(session);
  std::optional<Mask> keep;
  if (filter) {
    ProgressBar bar(progress, "filtering with " + o.filter);
    keep = filter->run(session, &progress);
  }
  ui::ColourOptions co;
  if (keep) co.keep = &*keep;
  const auto t0 = std::chrono::steady_clock::now();
  ui::Colouring colouring = ui::colourBy(session, *mode, co);
  const auto t1 = std::chrono::steady_clock::now();

  auto backend = ui::makeBackend(o.backend, w, h);
  ui::Scene scene(session);
  scene.setColouring(std::move(colouring));
  scene.setPointSize(o.pointSize);
  scene.setView(*view);
  scene.showLegend(!o.noLegend);
  scene.showTrajectories(o.trajectories);
  if (o.robotsAt) scene.showRobotsAt(*o.robotsAt);
  // The drawn set: the timeline cut, and with a filter in a mode other than its outcome,
  // only the points it keeps.
  if (o.until || (keep && *mode != ui::ColourMode::FilterOutcome)) {
    std::vector<std::uint32_t> drawn;
    drawn.reserve(session.pointCount());
    for (const Frame& f : session.frames()) {
      if (o.until && f.meta.stamp > *o.until) continue;
      for (std::size_t i = f.offset; i < f.offset + f.count; ++i)
        if (!keep || *mode == ui::ColourMode::FilterOutcome || (*keep)[i]) drawn.push_back(std::uint32_t(i));
    }
    scene.setDrawnPoints(std::move(drawn));
  }
  const auto t2 = std::chrono::steady_clock::now();
  scene.render(*backend);
  backend->present();
  const auto t3 = std::chrono::steady_clock::now();
  // A second frame of the same scene: the cost of a redraw once the data is on the "GPU".
  scene.render(*backend);
  backend->present();
  const auto t4 = std::chrono::steady_clock::now();
  ui::writePng(o.out, backend->readPixels());
  if (o.timing) {
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::printf("%s: %zu points (%zu drawn), %dx%d, %s: colour %.1f ms, first frame %.0f ms, redraw %.0f ms\n",
                o.out.c_str(), session.pointCount(), scene.drawnPointCount(), w, h, backend->name(), ms(t0, t1),
                ms(t2, t3), ms(t3, t4));
  }
  return kOk;
}

RegisterCommand reg("render", 60, [](CLI::App& parent) -> std::function<int()> {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* c = parent.add_subcommand("render", "Render a session offscreen (no display needed) to a PNG");
  c->add_option("path", o->path, "Session folder, benchmark folder, PCD, PLY, or sim:SCENARIO[:SEED]")->required();
  c->add_option("-o,--output", o->out, "PNG file to write")->required();
  c->add_option("--view", o->view,
                "top, front, side, iso or robot:ID@TIME (default: iso; a depth camera's cloud: front, from its sensor)");
  c->add_option("--up", o->up,
                "The world's up: z, y or optical (y down, z forward); default: the source's (optical for an "
                "organized cloud with the identity VIEWPOINT, else z unless the floor says otherwise)");
  c->add_option("--color-by", o->colourBy,
                "robot, sensor, height, rgb, intensity, truth, labels or outcome (default: the session's first look, "
                "as the window opens it: truth, else hand labels, else rgb, else intensity, else height; outcome "
                "with --filter)");
  c->add_option("--filter", o->filter,
                "Run this filter (a name, a preset or a parameter file); colour by its outcome against the truth");
  c->add_option("--params", o->params, "The filter's parameters (JSON, as `ghostlab filter` and the GUI save them)");
  c->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--backend", o->backend, "osmesa or egl")->capture_default_str();
  c->add_option("--point-size", o->pointSize, "Point size in pixels")->capture_default_str();
  c->add_option("--robots-at", o->robotsAt, "Draw robot bodies and sensor frusta at this time (s)");
  c->add_option("--until", o->until, "Draw only frames up to this time (s): the timeline cut");
  c->add_flag("--trajectories", o->trajectories, "Draw the robots' estimated trajectories");
  c->add_flag("--no-legend", o->noLegend, "Leave the legend out");
  c->add_flag("--timing", o->timing, "Print colouring and frame times");
  c->add_flag("--ui", o->ui, "Render the whole window, panels included (the GUI's frame loop, offscreen)");
  c->add_option("--ui-state", o->uiState, "With --ui: the UI state to start from (JSON: panels, colour mode, camera, selection)");
  c->add_option("--classes", o->classes,
                 "Label class file (JSON: names, ids, colours; io/FORMATS.md), as the GUI's --classes; default: the built-in classes");
  c->add_option("--review", o->review, "With --ui or --play: open the review of a merged label file (labels merge --policy review)");
  c->add_option("--play", o->play, "Replay a recorded interaction (ghostlab --record FILE) and render its last frame; PATH overrides its source");
  return [o] {
    try {
      return runRender(*o);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ghostlab render: %s\n", e.what());
      return int(kBadInput);
    } catch (const std::runtime_error& e) {  // a file that cannot be read: the user's to fix
      std::fprintf(stderr, "ghostlab render: %s\n", e.what());
      return int(kBadInput);
    }
  };
});

}  // namespace
}  // namespace ghostlab::app
