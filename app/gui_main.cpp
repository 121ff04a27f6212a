// The default action: `ghostlab [PATH]` opens the GUI on PATH (the built-in demo team when
// none is given). Options for scripted runs: --frames N --screenshot FILE (draw N frames
// once loaded, save, exit), --record FILE (write the input events), --play FILE (replay a
// recording offscreen and save the result), --ui-state FILE (start from a saved UI state).
// With no DISPLAY, or when no window can be made, the headless demo: the default scenario
// is simulated, its report printed and a snapshot of the whole window written.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/CommandHint.h"
#include "app/CommandRegistry.h"
#include "core/model/WorldUp.h"
#include "io/LabelClassFile.h"
#include "io/SessionSource.h"

#if GHOSTLAB_WITH_UI
#include <nlohmann/json.hpp>

#include "ui/app/PanelLayoutFile.h"
#include "ui/app/UserConfigFile.h"
#include "ui/state/VisiblePoints.h"
#include "ui/app/WindowLoop.h"
#include "ui/render/PngFile.h"
#endif

namespace ghostlab::app {

namespace {
struct GuiOptions {
  std::string path;
  int frames = 0;
  std::string screenshot;
  std::string record;
  std::string play;
  std::string uiState;
  std::string up;
  std::string size = "1280x800";
  std::string backend = "osmesa";
  std::string classes;
  std::string annotator;
  std::string review;
  bool headless = false;
  double autosaveSeconds = 60;  // the hand labels' autosave interval (ui::ViewerOptions::autosaveSeconds)
};

bool parseSize(const std::string& s, int& w, int& h) {
  return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w >= 64 && h >= 64 && w <= 8192 && h <= 8192;
}

#if GHOSTLAB_WITH_UI
constexpr const char* kDemoSource = "sim:lap-laser";
constexpr const char* kHeadlessSnapshot = "ghostlab-demo.png";

/// The label classes of --classes (the built-in set when none is given); a bad file is
/// refused with its one-line message (exit code 2).
LabelClasses classesOf(const GuiOptions& o) {
  return o.classes.empty() ? LabelClasses::builtIn() : io::readLabelClasses(o.classes);
}

/// Who labels: --annotator, else "annotator" in the config file
/// ($XDG_CONFIG_HOME/ghostlab/config.json), else $USER.
std::string annotatorOf(const GuiOptions& o) {
  if (!o.annotator.empty()) return o.annotator;
  const std::string config = ui::userConfigFile("config.json");
  if (!config.empty()) {
    std::ifstream in(config);
    if (in) {
      const auto j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
      if (j.is_object() && j.contains("annotator") && j["annotator"].is_string()) return j["annotator"].get<std::string>();
      if (j.is_discarded()) std::fprintf(stderr, "ghostlab: %s: not valid JSON (no annotator taken from it)\n", config.c_str());
    }
  }
  const char* user = std::getenv("USER");
  return user && *user ? user : "";
}

ui::ViewerOptions viewerOptions(const GuiOptions& o, const LabelClasses& classes = LabelClasses::builtIn(),
                                std::string annotator = "") {
  ui::ViewerOptions v;
  v.autosaveSeconds = o.autosaveSeconds;
  v.annotator = std::move(annotator);
  v.review = o.review;
  v.loader = [classes](const std::string& source, Progress& p) {
    Session s = io::loadSession(source, &p);
    s.setClasses(classes);
    return s;
  };
  v.demoSource = kDemoSource;
  return v;
}

// The window keeps the hand labels of simulated teams (which have no folder of their own)
// under $XDG_DATA_HOME/ghostlab/labels (~/.local/share/ghostlab/labels); offscreen runs keep
// none, so their images never depend on labels saved by an earlier session.
std::string windowLabelsDir() {
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return std::string(x) + "/ghostlab/labels";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/share/ghostlab/labels";
  return "";
}

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument(path + ": cannot open the UI state file");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void printDemoReport(const Session& s, const std::string& source) {
  std::printf("GhostLab demo (no display: headless)\n");
  std::printf("  source   %s\n", source.c_str());
  std::printf("  robots   %zu\n", s.robots.size());
  for (const auto& r : s.robots) std::printf("    %d %-14s %s\n", r.id, r.name.c_str(), toString(r.sensor));
  std::printf("  frames   %zu over %.1f s\n", s.frames().size(), s.endTime() - s.startTime());
  std::printf("  points   %zu\n", s.pointCount());
  if (s.hasTruth()) {
    const auto c = ui::countLabels(s.truth().codes, s.robots.size());
    std::printf("  ghosts   %zu (%.2f %%)\n", c.ghosts, s.pointCount() ? 100.0 * double(c.ghosts) / double(s.pointCount()) : 0.0);
    for (std::size_t r = 0; r < c.ghostsOfRobot.size(); ++r)
      std::printf("    showing robot %zu: %zu\n", r, c.ghostsOfRobot[r]);
  }
}

int headlessDemo(const GuiOptions& o, int w, int h, const ui::AppState& state) {
  ui::OffscreenRunOptions run;
  run.backend = o.backend;
  run.source = o.path.empty() ? kDemoSource : o.path;
  run.width = w;
  run.height = h;
  run.state = state;
  // The demo session, simulated once, is reported and rendered.
  const LabelClasses classes = classesOf(o);
  auto session = std::make_shared<Session>(io::loadSession(o.path.empty() ? kDemoSource : o.path));
  session->setClasses(classes);
  printDemoReport(*session, o.path.empty() ? kDemoSource : o.path);
  run.session = session;
  ui::ViewerOptions vo = viewerOptions(o, classes);
  vo.recentFile = "-";
  const std::string out = o.screenshot.empty() ? kHeadlessSnapshot : o.screenshot;
  ui::writePng(out, ui::renderWindowOffscreen(std::move(vo), run));
  std::printf("snapshot: %s (%dx%d, %s backend)\n", out.c_str(), w, h, o.backend.c_str());
  return kOk;
}
#endif
}  // namespace


std::function<int()> setupDefault(CLI::App& cli) {
  auto o = std::make_shared<GuiOptions>();
  cli.add_option("path", o->path,
                 "Session folder, benchmark folder, PCD, PLY or sim:SCENARIO[:SEED] to open in the GUI "
                 "(default: the built-in demo team)");
  cli.add_option("--frames", o->frames, "Draw this many frames once loaded, then exit (with --screenshot)");
  cli.add_option("--screenshot", o->screenshot, "PNG written after the last frame (--frames, --play, headless demo)");
  cli.add_option("--record", o->record, "Write the window's input events to this file (JSON Lines)");
  cli.add_option("--play", o->play, "Replay a recording offscreen and write --screenshot (default: FILE.png)");
  cli.add_option("--ui-state", o->uiState, "Start from this UI state (JSON: panels, colour mode, camera, selection)");
  cli.add_option("--up", o->up, "The world's up: z, y or optical (y down, z forward); default: the source's");
  cli.add_option("--size", o->size, "Window size WIDTHxHEIGHT")->capture_default_str();
  cli.add_option("--backend", o->backend, "Offscreen backend for --play and the headless demo: osmesa or egl")
      ->capture_default_str();
  cli.add_option("--classes", o->classes,
                 "Label class file (JSON: names, ids, colours, keys; io/FORMATS.md); default: the built-in classes");
  cli.add_option("--annotator", o->annotator,
                 "Who labels, kept beside the saved labels (default: \"annotator\" in ~/.config/ghostlab/config.json, "
                 "else $USER)");
  cli.add_option("--review", o->review,
                 "Open the review of a merged label file (ghostlab labels merge A B -o OUT --policy review): "
                 "N next cluster, 1 takes A, 2 takes B, T toggles, Ctrl+S saves the progress");
  cli.add_flag("--headless", o->headless, "Run the headless demo even when a display is available");
  cli.add_option("--autosave", o->autosaveSeconds,
                 "Seconds between autosaves of unsaved hand labels (to SESSION.recovery.label beside the session)")
      ->capture_default_str();
  return [o]() -> int {
    if (const std::string hint = notACommandHint(o->path); !hint.empty()) {
      std::fprintf(stderr, "ghostlab: %s\n", hint.c_str());
      return kBadInput;
    }
    if (!(o->autosaveSeconds >= 0.001 && o->autosaveSeconds <= 86400)) {
      std::fprintf(stderr, "ghostlab: --autosave %g: expected seconds between 0.001 and 86400\n", o->autosaveSeconds);
      return kBadInput;
    }
    int w = 0, h = 0;
    if (!parseSize(o->size, w, h)) {
      std::fprintf(stderr, "ghostlab: --size %s: expected WIDTHxHEIGHT between 64 and 8192\n", o->size.c_str());
      return kBadInput;
    }
#if GHOSTLAB_WITH_UI
    ui::AppState state;
    std::string stateJson;
    if (!o->uiState.empty()) {
      stateJson = readText(o->uiState);
      state = ui::appStateFromJson(stateJson, o->uiState);
    }
    if (!o->up.empty()) {
      if (UpConvention u; !parseUpConvention(o->up, u)) {
        std::fprintf(stderr, "ghostlab: --up %s: expected %s\n", o->up.c_str(), upConventionNames());
        return kBadInput;
      }
      state.up = o->up;
    }
    const LabelClasses classes = classesOf(*o);
    if (!o->play.empty()) {
      const ui::InputRecording rec = ui::readRecording(o->play);
      ui::ViewerOptions vo = viewerOptions(*o, classes);
      vo.recentFile = "-";
      const std::string out = o->screenshot.empty() ? o->play + ".png" : o->screenshot;
      ui::writePng(out, ui::replayOffscreen(std::move(vo), rec, o->backend, o->path));
      std::printf("replayed %llu frames of %s: %s\n", static_cast<unsigned long long>(rec.frames), o->play.c_str(),
                  out.c_str());
      return kOk;
    }
    const char* display = std::getenv("DISPLAY");
    if (!o->headless && display && *display) {
      ui::WindowRunOptions run;
      run.source = o->path;
      run.width = w;
      run.height = h;
      run.frames = o->frames;
      run.screenshot = o->screenshot;
      run.recordPath = o->record;
      run.state = state;
      run.stateJson = stateJson;
      try {
        ui::ViewerOptions vo = viewerOptions(*o, classes, annotatorOf(*o));
        vo.labelsDir = windowLabelsDir();
        // The layout the user left is kept, unless a state was given or the run is a
        // scripted one (--frames: smoke tests and screenshots draw the same whoever runs them).
        if (o->uiState.empty() && o->frames == 0) vo.panelLayoutFile = ui::defaultPanelLayoutFile();
        return ui::runWindow(vo, run);
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "ghostlab: no window (%s): running the headless demo\n", e.what());
      }
    } else if (!o->record.empty()) {
      std::fprintf(stderr, "ghostlab: --record needs a window (no DISPLAY): running the headless demo\n");
    }
    return headlessDemo(*o, w, h, state);
#else
    std::fprintf(stderr, "ghostlab: built without the UI (GHOSTLAB_WITH_UI=OFF); use the subcommands\n");
    return kFailure;
#endif
  };
}

}  // namespace ghostlab::app
