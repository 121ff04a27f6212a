// The editor tabs driven headlessly through ImGui (no GL: a context, a font atlas, frames
// ended without rendering): a pointer click on a tab's button edits the model it draws and
// reports the change, and drawing without input edits nothing.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <functional>

#include "core/analysis/FilterParamsForm.h"
#include "core/analysis/RunHistory.h"
#include "core/filters/BodyFilter.h"
#include "core/filters/FrequencyFilter.h"
#include "ui/panels/ColourBlockPanel.h"
#include "ui/panels/EditorTabs.h"
#include "ui/panels/Panels.h"
#include "ui/panels/RunHistoryPanel.h"
#include "ui/panels/SpotlightPanel.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

class NoCommands : public ViewerCommands {
 public:
  void open(const std::string&) override {}
  void runFilter(const std::string&) override {}
  void cancelJob(std::uint64_t) override {}
  void applyView(const std::string&) override {}
  void saveScreenshot(const std::string&) override {}
  void quit() override {}
  void stateChanged() override {}
  void setRobotBody(int, const RobotBody&) override {}
  void reassignScans(int, std::size_t, std::size_t, int) override {}
};

// A headless ImGui context with one window the tab draws into.
class Harness {
 public:
  Harness() {
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(480, 1400);
    io.IniFilename = nullptr;
    unsigned char* px;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~Harness() { ImGui::DestroyContext(ctx_); }

  /// One frame: pointer at (x, y), left button down or up; `draw` draws the tab. Returns
  /// the id `name` would have in the window (as a button at the tab's top level).
  ImGuiID frame(float x, float y, bool down, const std::function<void()>& draw, const char* name = nullptr) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin("tab", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings);
    draw();
    const ImGuiID id = name ? ImGui::GetID(name) : 0;
    ImGui::End();
    ImGui::EndFrame();
    return id;
  }

  /// Moves the pointer down the window's left part until it hovers the button `name`,
  /// then clicks it (press in one frame, release in the next). False when never hovered.
  bool click(const char* name, const std::function<void()>& draw) {
    for (float y = 2; y < ImGui::GetIO().DisplaySize.y; y += 3) {
      for (float x = 6; x < ImGui::GetIO().DisplaySize.x; x += 16) {
        const ImGuiID id = frame(x, y, false, draw, name);
        frame(x, y, false, draw);  // hover settles a frame after the move
        if (GImGui->HoveredIdPreviousFrame == id) {
          frame(x, y, true, draw);
          frame(x, y, false, draw);
          return true;
        }
      }
    }
    ImGuiWindow* w = ImGui::FindWindowByName("tab");
    std::fprintf(stderr, "never hovered: %s (content ends at y = %.0f)\n", name, w ? w->DC.CursorMaxPos.y : -1.0f);
    return false;
  }

 private:
  ImGuiContext* ctx_;
};

struct Fixture {
  AppState state;
  NoCommands commands;
  LogBook log;
  std::vector<MetricsRow> metrics;
  TimelinePlayer player;
  std::vector<std::string> recent;
  PanelContext ctx{state, commands, nullptr, "", log, {}, nullptr, metrics, nullptr, nullptr, player, {}, recent, "", 0, false, ""};
};

}  // namespace

TEST(EditorPanel, AddDuplicateAndDeleteBoxesByClicking) {
  Harness h;
  Fixture f;
  VfaEditor ed;
  ed.autoSpotlights = false;
  SpotlightPanelState ps;
  EditorEvents ev;
  auto draw = [&] {
    const EditorEvents e = drawSpotlightPanel(f.ctx, ed, ps);
    ev.changed |= e.changed;
  };
  for (int i = 0; i < 3; ++i) h.frame(-1, -1, false, draw);
  EXPECT_FALSE(ev.changed);  // drawing alone edits nothing
  EXPECT_EQ(ed.spotlights.size(), 0u);
  ASSERT_TRUE(h.click("Add box", draw));
  ASSERT_EQ(ed.spotlights.size(), 1u);
  EXPECT_TRUE(ev.changed);
  EXPECT_EQ(ps.selected, 0);
  // No session: a 1 m box at the origin.
  EXPECT_EQ(ed.spotlights.box(0).min(), Eigen::Vector3f::Constant(-0.5f));
  EXPECT_EQ(ed.spotlights.box(0).max(), Eigen::Vector3f::Constant(0.5f));
  ASSERT_TRUE(h.click("Duplicate", draw));
  EXPECT_EQ(ed.spotlights.size(), 2u);
  EXPECT_EQ(ps.selected, 1);
  ASSERT_TRUE(h.click("Delete", draw));
  EXPECT_EQ(ed.spotlights.size(), 1u);
  EXPECT_EQ(ps.selected, 0);
  // With the automatic construction chosen, the box list is disabled: a click does nothing.
  ed.autoSpotlights = true;
  h.click("Add box", draw);
  EXPECT_EQ(ed.spotlights.size(), 1u);
}

TEST(EditorPanel, AddBlockByClickingAndDrawTheDistribution) {
  Harness h;
  Fixture f;
  VfaEditor ed;
  ed.autoColourBlocks = false;
  ColourBlockPanelState ps;
  EditorEvents ev;
  auto draw = [&] {
    const EditorEvents e = drawColourBlockPanel(f.ctx, ed, ps, {});
    ev.changed |= e.changed;
  };
  for (int i = 0; i < 3; ++i) h.frame(-1, -1, false, draw);
  EXPECT_FALSE(ev.changed);
  ASSERT_TRUE(h.click("Add block", draw));
  ASSERT_EQ(ed.colourBlocks.size(), 1u);
  EXPECT_EQ(ed.colourBlocks.block(0), (ColourBlock{{0, 0, 0}, {32, 32, 32}}));
  EXPECT_TRUE(ev.changed);
  ASSERT_TRUE(h.click("Duplicate", draw));
  EXPECT_EQ(ed.colourBlocks.size(), 2u);
}

TEST(EditorPanel, RunHistoryTabListsRunsAndRequestsASweep) {
  Harness h;
  Fixture f;
  RunHistory history;
  FilterEvaluation e;
  e.counts.points = 10;
  history.add(FrequencyFilter{}, e);
  RunHistoryPanelState ps;
  RunHistoryEvents ev;
  auto draw = [&] {
    const RunHistoryEvents r = drawRunHistoryPanel(f.ctx, history, ps);
    ev.sweepRequested |= r.sweepRequested;
  };
  for (int i = 0; i < 3; ++i) h.frame(-1, -1, false, draw);
  EXPECT_FALSE(ev.sweepRequested);
  // Without a session the sweep button is disabled.
  h.click("Run sweep", draw);
  EXPECT_FALSE(ev.sweepRequested);
  EXPECT_EQ(sweepValues(ps), (std::vector<double>{0, 0.25, 0.5, 0.75, 1, 1.25, 1.5, 1.75, 2}));
  EXPECT_EQ(history.size(), 1u);
}

TEST(EditorPanel, FiltersTabPicksAFilterResetsItsFormAndRequestsSaveAndLoad) {
  Harness h;
  Fixture f;
  VfaEditor ed;
  SpotlightPanelState sp;
  ColourBlockPanelState cb;
  RunHistoryPanelState rp;
  RunHistory history;
  std::vector<Eigen::AlignedBox3f> inUse;
  FilterParamsForm form;
  FiltersTabState fs;
  EditorTabs tabs{ed, sp, cb, rp, history, inUse, {}, {}, {}, form, fs, {}};
  f.ctx.editorTabs = &tabs;
  auto draw = [&] { drawFiltersTab(f.ctx); };
  for (int i = 0; i < 3; ++i) h.frame(-1, -1, false, draw);
  EXPECT_EQ(form.revision(), 0u);  // drawing the form edits nothing
  EXPECT_FALSE(tabs.filterEvents.save || tabs.filterEvents.load);
  ASSERT_TRUE(h.click("body", draw));  // the radio button
  EXPECT_EQ(form.selected(), "body");
  EXPECT_EQ(f.state.filterName, "body");
  // Reset is offered once a value is off its default, and restores it.
  form.set("margin", 0.25);
  const auto r = form.revision();
  ASSERT_TRUE(h.click("Reset to defaults", draw));
  EXPECT_EQ(form.revision(), r + 1);
  EXPECT_FLOAT_EQ(dynamic_cast<const BodyFilter&>(form.filter()).params.margin, BodyParams{}.margin);
  h.click("Reset to defaults", draw);  // disabled at the defaults
  EXPECT_EQ(form.revision(), r + 1);
  ASSERT_TRUE(h.click("Save parameters...", draw));
  EXPECT_TRUE(tabs.filterEvents.save);
  EXPECT_FALSE(tabs.filterEvents.load);
  ASSERT_TRUE(h.click("Load parameters...", draw));
  EXPECT_TRUE(tabs.filterEvents.load);
}
