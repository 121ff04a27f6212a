#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "ui/app/InputRecording.h"

using namespace ghostlab::ui;

TEST(ReplayRecording, FormatAndParseRoundTrip) {
  InputRecording r;
  r.width = 1024;
  r.height = 700;
  r.source = "sim:demo:7";
  r.stateJson = R"({"colour_mode":"truth"})";
  auto at = [](std::uint64_t f, InputEvent e) {
    e.frame = f;
    return e;
  };
  r.events = {at(0, InputEvent::move(10.5, 20)), at(1, InputEvent::button(input::kLeft, input::kPress)),
              at(1, InputEvent::move(30, 40)), at(2, InputEvent::button(input::kLeft, input::kRelease, input::kShift)),
              at(3, InputEvent::scroll(0, -2)), at(4, InputEvent::key(input::letter('t'), input::kPress, input::kCtrl)),
              at(4, InputEvent::character('t')), at(5, InputEvent::resize(800, 600)),
              at(6, InputEvent::drop({"a.pcd", "b dir/c.ply"}))};
  r.steps = {{0, 0.02}, {3, 0.5}};
  r.frames = 8;

  const InputRecording p = parseRecording(formatRecording(r), "rec.jsonl");
  EXPECT_EQ(p.width, 1024);
  EXPECT_EQ(p.height, 700);
  EXPECT_EQ(p.source, "sim:demo:7");
  EXPECT_EQ(p.stateJson, R"({"colour_mode":"truth"})");
  EXPECT_EQ(p.frames, 8u);
  ASSERT_EQ(p.events.size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const auto &a = r.events[i], &b = p.events[i];
    EXPECT_EQ(a.frame, b.frame) << i;
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.x, b.x) << i;
    EXPECT_EQ(a.y, b.y) << i;
    EXPECT_EQ(a.code, b.code) << i;
    EXPECT_EQ(a.action, b.action) << i;
    EXPECT_EQ(a.mods, b.mods) << i;
    EXPECT_EQ(a.paths, b.paths) << i;
  }
  EXPECT_EQ(p.stepOf(0), 0.02);
  EXPECT_EQ(p.stepOf(3), 0.5);
  EXPECT_DOUBLE_EQ(p.stepOf(1), 1.0 / 30.0);
  EXPECT_EQ(p.eventsOf(1).size(), 2u);
  EXPECT_EQ(p.eventsOf(7).size(), 0u);
  // Formatting the parsed recording gives the same text.
  EXPECT_EQ(formatRecording(p), formatRecording(r));
}

TEST(ReplayRecording, HandWrittenRecordingParses) {
  const char* text =
      "{\"ghostlab_recording\":1,\"width\":640,\"height\":480}\n"
      "\n"
      "{\"f\":2,\"e\":\"move\",\"x\":100,\"y\":50}\n"
      "{\"f\":2,\"e\":\"button\",\"b\":0,\"a\":1}\n"
      "{\"f\":5,\"e\":\"key\",\"k\":84,\"a\":1}\n"
      "{\"f\":10,\"e\":\"end\"}\n";
  const InputRecording r = parseRecording(text, "t.jsonl");
  EXPECT_EQ(r.frames, 10u);
  ASSERT_EQ(r.events.size(), 3u);
  EXPECT_EQ(r.events[1].kind, InputKind::MouseButton);
  EXPECT_EQ(r.events[1].mods, 0);
  EXPECT_EQ(r.events[2].code, 84);
  EXPECT_TRUE(r.source.empty());
}

TEST(ReplayRecording, ErrorsNameFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      parseRecording(text, "r.jsonl");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string h = "{\"ghostlab_recording\":1}\n";
  EXPECT_EQ(message(""), "r.jsonl: empty recording (no header line)");
  EXPECT_EQ(message("{\"f\":1}\n"), "r.jsonl:1: first line must be the header with \"ghostlab_recording\"");
  EXPECT_EQ(message(h + "{\"f\":3,\"e\":\"move\",\"x\":1,\"y\":1}\n{\"f\":2,\"e\":\"char\",\"c\":65}\n"),
            "r.jsonl:3: frame numbers go backwards");
  EXPECT_EQ(message(h + "{\"f\":1,\"e\":\"wiggle\"}\n"), "r.jsonl:2: unknown event \"wiggle\"");
  EXPECT_EQ(message(h + "{\"f\":1,\"e\":\"key\",\"k\":600,\"a\":1}\n"), "r.jsonl:2: key code out of range 0..511");
  EXPECT_EQ(message(h + "{\"e\":\"move\"}\n"), "r.jsonl:2: missing key \"f\" (frame number)");
  EXPECT_EQ(message(h + "{\"f\":1,\"e\":\"move\",\"x\":1}\n").rfind("r.jsonl:2: bad value", 0), 0u);
  EXPECT_EQ(message(h + "not json\n").rfind("r.jsonl:2: not JSON", 0), 0u);
}

TEST(ReplayRecording, RecorderWritesTheFileAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / "ghostlab_replay_rec_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "session.jsonl").string();
  InputRecorder rec(path, 800, 600, "", "");
  rec.frame(0, 0.016);
  rec.event(0, InputEvent::move(1, 2));
  rec.frame(1, 0.016);
  rec.event(1, InputEvent::key(input::kF1, input::kPress));
  rec.save();
  const InputRecording r = readRecording(path);
  EXPECT_EQ(r.frames, 2u);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[1].frame, 1u);
  EXPECT_EQ(r.events[1].code, input::kF1);
  EXPECT_EQ(r.stepOf(1), 0.016);
  std::filesystem::remove_all(dir);
}
