// The Filters tab's parameter form wired into the viewer: a value changed through the form
// model schedules exactly one debounced re-run of that filter, whose mask is the filter's
// run directly with those parameters, and the metrics row and run history follow; the
// form's saved parameter file run by `ghostlab filter --params` gives the GUI's mask; a bad
// file leaves the form as it was and names the key in the log and the panel.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "FilterCliRun.h"
#include "GuiTestSession.h"
#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FilterRegistry.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/PositionFilter.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"
#include "io/LabelFile.h"
#include "io/SessionSource.h"
#include "ui/app/EditorBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace filters_form_test {

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

using clitest::cliMask;
using Scratch = clitest::Scratch;

/// A binding with its host: what the viewer gives it each frame.
struct Rig {
  std::shared_ptr<Session> session;
  EditorBinding b{/*deterministic=*/true};
  JobRunner jobs;
  LogBook log;
  AppState state;
  std::vector<Mask> shown;
  std::vector<std::optional<MetricsRow>> rows;
  EditorHost host{jobs, session, log, true,
                  [this](Mask k, std::optional<MetricsRow> r) {
                    shown.push_back(std::move(k));
                    rows.push_back(std::move(r));
                  },
                  &state};
  explicit Rig(Session s) : session(std::make_shared<Session>(std::move(s))) { host.session = session; }

  /// One UI frame of dt seconds (no panel drawn: the test edits the form as the panel would).
  void frame(double dt = 0.1) {
    b.beforePanels(state, log);
    b.tabs();
    b.afterPanels(dt, host);
    jobs.waitAll();
    jobs.poll();
  }
  /// Frames until the pause is over and the re-run was shown (at most 2 s).
  void settle() {
    for (int i = 0; i < 20 && (b.scheduler().pending() || b.scheduler().running()); ++i) frame();
  }
  bool logged(const std::string& text) const {
    for (const auto& e : log.entries())
      if (e.text.find(text) != std::string::npos) return true;
    return false;
  }
};

std::size_t removed(const Mask& m) { return std::size_t(std::count(m.begin(), m.end(), std::uint8_t(0))); }

}  // namespace

TEST(FiltersForm, AFrequencyKEditReRunsOnceWithTheFormsParameters) {
  Rig rig(guitest::teamSession());
  const Session& s = *rig.session;
  rig.frame();
  EXPECT_FALSE(rig.b.scheduler().pending());  // drawing the form edits nothing
  ASSERT_TRUE(rig.b.form.select("frequency"));
  // Three quick edits (as a drag gives): one re-run, with the last value.
  for (double k : {0.3, 0.1, 0.0}) {
    ASSERT_TRUE(rig.b.form.set("k", k));
    rig.frame();
  }
  EXPECT_TRUE(rig.b.scheduler().pending());
  EXPECT_EQ(rig.b.scheduler().started(), 0u);  // still inside the 0.4 s pause
  rig.settle();
  EXPECT_EQ(rig.b.scheduler().started(), 1u);
  EXPECT_EQ(rig.b.scheduler().shown(), 1u);
  ASSERT_EQ(rig.shown.size(), 1u);

  FrequencyFilter direct;
  direct.params.k = 0.0f;
  const Mask want = direct.run(s);
  EXPECT_EQ(rig.shown[0], want);
  ASSERT_TRUE(rig.b.lastMask());
  EXPECT_EQ(*rig.b.lastMask(), want);
  EXPECT_NE(want, FrequencyFilter().run(s));  // the edit mattered: not the default's mask
  ASSERT_TRUE(rig.rows[0]);
  EXPECT_EQ(rig.rows[0]->filter, "frequency");
  EXPECT_EQ(rig.rows[0]->eval.counts.removed, removed(want));
  ASSERT_EQ(rig.b.history.size(), 1u);
  EXPECT_EQ(rig.b.history.runs()[0].filter, "frequency");
  const auto* ran = dynamic_cast<const FrequencyFilter*>(rig.b.history.runs()[0].params.get());
  ASSERT_NE(ran, nullptr);
  EXPECT_FLOAT_EQ(ran->params.k, 0.0f);
  // The window's state names the filter and pins its parameters.
  EXPECT_EQ(rig.state.filterName, "frequency");
  const auto fromState = io::parseFilterParams(nlohmann::json::parse(rig.state.filterParamsJson), "state");
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(*fromState).params.k, 0.0f);
  // Nothing more runs without another change.
  for (int i = 0; i < 6; ++i) rig.frame();
  EXPECT_EQ(rig.b.scheduler().started(), 1u);
}

TEST(FiltersForm, ABodyInflationAndAPositionRadiusEditEachReRunTheirFilter) {
  Rig rig(guitest::teamSession());
  const Session& s = *rig.session;
  ASSERT_TRUE(rig.b.form.select("body"));
  rig.b.form.set("k", 6.0);
  rig.b.form.set("margin", 0.3);
  rig.b.form.set("floor_gap", 0.0);
  rig.frame();
  rig.settle();
  ASSERT_EQ(rig.shown.size(), 1u);
  const Mask wantBody = BodyFilter(BodyParams{6.0f, 0.3f, 0.0f}).run(s);
  EXPECT_EQ(rig.shown[0], wantBody);
  EXPECT_GT(removed(wantBody), removed(BodyFilter().run(s)));  // inflated boxes down to the floor remove more
  EXPECT_EQ(rig.rows[0]->filter, "body");

  ASSERT_TRUE(rig.b.form.select("position"));
  rig.b.form.set("k", 2.5);
  rig.frame();
  rig.settle();
  EXPECT_EQ(rig.b.scheduler().started(), 2u);
  ASSERT_EQ(rig.shown.size(), 2u);
  PositionFilter pos;
  pos.params.k = 2.5f;
  EXPECT_EQ(rig.shown[1], pos.run(s));
  EXPECT_NE(rig.shown[1], PositionFilter().run(s));
  EXPECT_GT(removed(rig.shown[1]), removed(PositionFilter().run(s)));  // a larger sphere removes more
  EXPECT_EQ(rig.b.history.size(), 2u);
  EXPECT_EQ(rig.b.history.runs()[1].filter, "position");
}

TEST(FiltersForm, TheEditedFilterReRunsEvenWhenAnotherIsPickedDuringThePause) {
  Rig rig(guitest::teamSession());
  ASSERT_TRUE(rig.b.form.select("frequency"));
  rig.b.form.set("k", 0.0);
  rig.frame();
  ASSERT_TRUE(rig.b.form.select("position"));  // picked, not edited
  rig.frame();
  rig.settle();
  ASSERT_EQ(rig.shown.size(), 1u);
  ASSERT_EQ(rig.b.history.size(), 1u);
  EXPECT_EQ(rig.b.history.runs()[0].filter, "frequency");
  EXPECT_EQ(rig.shown[0], FrequencyFilter(FrequencyParams{0.1f, 0.0f}).run(*rig.session));
  EXPECT_EQ(rig.state.filterName, "position");
}

TEST(FiltersForm, TheViewerReRunsAFormEditAndItsRunButtonUsesTheFormsParameters) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = guitest::teamViewerOptions();
  AppState st;
  st.rightTab = RightTab::Filters;
  Viewer v(*backend, o, st);
  v.open("team");
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  v.state().filterName = "position";  // as the radio button picks it
  v.frame({}, 0.1);
  EXPECT_EQ(v.editors().form.selected(), "position");
  v.editors().form.set("k", 2.5);
  for (int i = 0; i < 6; ++i) v.frame({}, 0.1);
  EXPECT_EQ(v.editors().scheduler().started(), 1u);
  PositionFilter pos;
  pos.params.k = 2.5f;
  const Mask want = pos.run(s);
  ASSERT_TRUE(v.editors().lastMask());
  EXPECT_EQ(*v.editors().lastMask(), want);
  EXPECT_EQ(v.state().colourMode, "outcome");
  ASSERT_EQ(v.metrics().size(), 1u);
  EXPECT_EQ(v.metrics()[0].filter, "position");
  EXPECT_EQ(v.metrics()[0].eval.counts.removed, removed(want));
  // Run (on demand) runs the form's parameters too, and lands in the run history.
  // The Run button (where the README's metrics-panel recording clicks it).
  v.frame({InputEvent::move(1113, 347)}, 0.1);
  v.frame({}, 0.1);
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, 0.1);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, 0.1);
  v.frame({}, 0.1);
  ASSERT_EQ(v.metrics().size(), 2u);
  EXPECT_EQ(v.metrics()[1].eval.counts.removed, removed(want));
  ASSERT_EQ(v.editors().history.size(), 2u);
  EXPECT_FLOAT_EQ(dynamic_cast<const PositionFilter&>(*v.editors().history.runs()[1].params).params.k, 2.5f);
  EXPECT_EQ(v.editors().scheduler().started(), 1u);
}

TEST(FiltersForm, TheWindowPicksTheRecommendedPipelineFirstAndItsRunButtonRunsIt) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = guitest::teamViewerOptions();
  AppState st;
  st.rightTab = RightTab::Filters;
  Viewer v(*backend, o, st);
  v.open("team");
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  // Offered after the registry's filters (their radio buttons keep their places), and picked.
  const auto& names = v.editors().form.names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.back(), "recommended");
  EXPECT_EQ(names.front(), "frequency");
  EXPECT_EQ(v.editors().form.selected(), "recommended");
  EXPECT_EQ(v.state().filterName, "recommended");
  for (int i = 0; i < 6; ++i) v.frame({}, 0.1);
  EXPECT_EQ(v.editors().scheduler().started(), 0u);  // picked, not run
  EXPECT_TRUE(v.metrics().empty());
  // The Run button (under the recommended pipeline's three-line description).
  v.frame({InputEvent::move(1113, 360)}, 0.1);
  v.frame({}, 0.1);
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, 0.1);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, 0.1);
  for (int i = 0; i < 3; ++i) v.frame({}, 0.1);
  ASSERT_EQ(v.metrics().size(), 1u);
  EXPECT_EQ(v.metrics()[0].filter, "recommended");
  const Mask want = io::filterFromSpec("recommended")->run(s);
  EXPECT_GT(removed(want), 0u);
  EXPECT_EQ(v.metrics()[0].eval.counts.removed, removed(want));
  ASSERT_EQ(v.editors().history.size(), 1u);
  EXPECT_EQ(v.editors().history.runs()[0].filter, "recommended");
}

TEST(FiltersForm, ParametersFromAUiStateAreTakenWithoutAReRun) {
  Rig rig(guitest::teamSession());
  rig.state.filterName = "direction";
  rig.state.filterParamsJson = R"({"filter": "direction", "half_angle_deg": 22.5, "beyond": -1})";
  rig.frame();
  EXPECT_EQ(rig.b.form.selected(), "direction");
  EXPECT_FLOAT_EQ(dynamic_cast<const DirectionFilter&>(rig.b.form.filter()).params.halfAngleDeg, 22.5f);
  for (int i = 0; i < 6; ++i) rig.frame();
  EXPECT_EQ(rig.b.scheduler().started(), 0u);
  // A bad one is reported with its key and changes nothing.
  rig.state.filterParamsJson = R"({"filter": "direction", "half_angle_deg": 95})";
  rig.frame();
  EXPECT_TRUE(rig.logged("'half_angle_deg'"));
  EXPECT_FLOAT_EQ(dynamic_cast<const DirectionFilter&>(rig.b.form.filter()).params.halfAngleDeg, 22.5f);
}

TEST(FiltersFormCli, TheSavedFormReRunsHeadlessWithTheGuisMask) {
  const std::string source = "sim:lap-laser:2";
  Rig rig(io::loadSession(source));
  ASSERT_GT(rig.session->pointCount(), 10000u);
  Scratch tmp("filters-form");
  // fd in sequence, both stages tuned; then position with its radius and sigma.
  struct Case {
    std::string filter;
    std::vector<std::pair<std::string, double>> values;
  };
  const std::vector<Case> cases{
      {"fd", {{"mode", 2}, {"stages[0].k", 0.8}, {"stages[0].resolution", 0.085}, {"stages[1].half_angle_deg", 13.5}}},
      {"position", {{"k", 1.6}, {"sigma", 0.27}}}};
  std::size_t runs = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.filter);
    ASSERT_TRUE(rig.b.form.select(c.filter));
    for (const auto& [key, value] : c.values) ASSERT_TRUE(rig.b.form.set(key, value)) << key;
    rig.frame();
    rig.settle();
    ASSERT_EQ(rig.shown.size(), ++runs);
    const Mask& gui = rig.shown.back();
    const std::filesystem::path file = tmp.dir / (c.filter + ".json");
    std::snprintf(rig.b.filters.paramsPath, sizeof rig.b.filters.paramsPath, "%s", file.string().c_str());
    rig.b.tabs()->filterEvents.save = true;  // as the "Save parameters..." button asks
    rig.b.afterPanels(0.1, rig.host);
    EXPECT_FALSE(rig.b.filters.messageIsError) << rig.b.filters.message;
    ASSERT_TRUE(std::filesystem::exists(file));
    const Mask headless = cliMask(source, file, tmp.dir / ("out-" + c.filter));
    ASSERT_EQ(headless.size(), gui.size());
    EXPECT_EQ(headless, gui);
    EXPECT_GT(removed(gui), 0u);
    EXPECT_LT(removed(gui), gui.size());
    EXPECT_NE(gui, makeFilter(c.filter)->run(*rig.session));  // the tuned values, not the defaults
  }
  EXPECT_EQ(rig.b.scheduler().started(), 2u);  // saving does not re-run
}

TEST(FiltersForm, LoadingABadFileLeavesTheFormAsItWasAndNamesTheKey) {
  Rig rig(guitest::teamSession());
  Scratch tmp("filters-form");
  ASSERT_TRUE(rig.b.form.select("fd"));
  rig.b.form.set("stages[0].k", 0.75);
  rig.frame();
  rig.settle();
  const std::uint64_t started = rig.b.scheduler().started();
  const std::string before = io::filterParamsToJson(rig.b.form.filter()).dump();
  const auto revision = rig.b.form.revision();
  const auto names = rig.b.form.names();

  struct Bad {
    std::string text, key, problem;
  };
  const std::vector<Bad> bad{
      {R"({"filter": "pipeline", "name": "fd", "stages": [{"filter": "frequency", "k": -2}]})", "'stages[0].k'", "outside"},
      {R"({"filter": "body", "inflation": 3})", "'inflation'", "not a parameter of filter 'body'"},
      {R"({"filter": "position", "k": "big"})", "'k'", ""},
      {R"({"filter": "frequency", "k": 0.5)", "", ""}};  // not JSON
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(bad[i].text);
    const auto file = tmp.dir / ("bad" + std::to_string(i) + ".json");
    std::ofstream(file) << bad[i].text;
    std::snprintf(rig.b.filters.paramsPath, sizeof rig.b.filters.paramsPath, "%s", file.string().c_str());
    const std::size_t errors = rig.log.errorCount();
    rig.b.tabs()->filterEvents.load = true;  // as the "Load parameters..." button asks
    rig.b.afterPanels(0.1, rig.host);
    EXPECT_EQ(io::filterParamsToJson(rig.b.form.filter()).dump(), before);
    EXPECT_EQ(rig.b.form.revision(), revision);
    EXPECT_EQ(rig.b.form.selected(), "fd");
    EXPECT_EQ(rig.b.form.names(), names);
    EXPECT_TRUE(rig.b.filters.messageIsError);
    EXPECT_NE(rig.b.filters.message.find(file.filename().string()), std::string::npos) << rig.b.filters.message;
    EXPECT_NE(rig.b.filters.message.find(bad[i].key), std::string::npos) << rig.b.filters.message;
    EXPECT_NE(rig.b.filters.message.find(bad[i].problem), std::string::npos) << rig.b.filters.message;
    EXPECT_EQ(rig.log.errorCount(), errors + 1);
    EXPECT_TRUE(rig.logged(rig.b.filters.message));
  }
  for (int i = 0; i < 6; ++i) rig.frame();
  EXPECT_EQ(rig.b.scheduler().started(), started);  // nothing re-ran

  // A good file is taken, picked and re-run.
  const auto good = tmp.dir / "good.json";
  std::ofstream(good) << R"({"filter": "body", "k": 1.5, "margin": 0.02})";
  std::snprintf(rig.b.filters.paramsPath, sizeof rig.b.filters.paramsPath, "%s", good.string().c_str());
  rig.b.tabs()->filterEvents.load = true;
  rig.b.afterPanels(0.1, rig.host);
  EXPECT_FALSE(rig.b.filters.messageIsError) << rig.b.filters.message;
  EXPECT_EQ(rig.b.form.selected(), "body");
  EXPECT_FLOAT_EQ(dynamic_cast<const BodyFilter&>(rig.b.form.filter()).params.k, 1.5f);
  rig.settle();
  EXPECT_EQ(rig.b.scheduler().started(), started + 1);
  EXPECT_EQ(rig.shown.back(), BodyFilter(BodyParams{1.5f, 0.02f, BodyParams{}.floorGap}).run(*rig.session));
}

}  // namespace filters_form_test
