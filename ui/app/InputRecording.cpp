#include "ui/app/InputRecording.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/AtomicFile.h"
#include "io/JsonReader.h"

namespace ghostlab::ui {

using nlohmann::json;

double InputRecording::stepOf(std::uint64_t frame) const {
  auto it = steps.find(frame);
  return it == steps.end() ? 1.0 / 30.0 : it->second;
}

std::vector<InputEvent> InputRecording::eventsOf(std::uint64_t frame) const {
  std::vector<InputEvent> out;
  for (const auto& e : events)
    if (e.frame == frame) out.push_back(e);
  return out;
}

namespace {
const char* kindName(InputKind k) {
  switch (k) {
    case InputKind::MouseMove: return "move";
    case InputKind::MouseButton: return "button";
    case InputKind::Scroll: return "scroll";
    case InputKind::Key: return "key";
    case InputKind::Char: return "char";
    case InputKind::Resize: return "resize";
    case InputKind::Drop: return "drop";
  }
  return "?";
}

json toJson(const InputEvent& e) {
  json j{{"f", e.frame}, {"e", kindName(e.kind)}};
  switch (e.kind) {
    case InputKind::MouseMove: j["x"] = e.x; j["y"] = e.y; break;
    case InputKind::MouseButton: j["b"] = e.code; j["a"] = e.action; j["m"] = e.mods; break;
    case InputKind::Scroll: j["dx"] = e.x; j["dy"] = e.y; break;
    case InputKind::Key: j["k"] = e.code; j["a"] = e.action; j["m"] = e.mods; break;
    case InputKind::Char: j["c"] = e.code; break;
    case InputKind::Resize: j["w"] = int(e.x); j["h"] = int(e.y); break;
    case InputKind::Drop: j["paths"] = e.paths; break;
  }
  return j;
}
}  // namespace

InputRecording parseRecording(const std::string& text, const std::string& source) {
  InputRecording r;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool header = false;
  std::uint64_t lastFrame = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(source + ":" + std::to_string(lineNo) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      fail(std::string("not JSON: ") + e.what());
    }
    if (!j.is_object()) fail("expected a JSON object");
    // A whole number in [lo, hi] (io::wholeNumberIn: nlohmann's get<int> of 1e121 or of 2^40 is
    // undefined behaviour, found by fuzzing: tests/fuzz/regressions/input_recording).
    auto whole = [&](const char* key, long long lo, long long hi) -> long long {
      const json& v = j.at(key);
      if (!v.is_number_integer()) fail(std::string("\"") + key + "\" must be a whole number");
      const auto i = io::wholeNumberIn(v, lo, hi);
      if (!i) fail(std::string("\"") + key + "\" out of range " + std::to_string(lo) + ".." + std::to_string(hi));
      return *i;
    };
    auto wholeOr = [&](const char* key, long long fallback, long long lo, long long hi) {
      return j.contains(key) ? whole(key, lo, hi) : fallback;
    };
    constexpr long long kIntMax = 2147483647;
    try {
      if (!header) {
        if (!j.contains("ghostlab_recording")) fail("first line must be the header with \"ghostlab_recording\"");
        if (whole("ghostlab_recording", 0, kIntMax) != 1) fail("unsupported recording version");
        r.width = int(wholeOr("width", 1280, 0, 1 << 16));
        r.height = int(wholeOr("height", 800, 0, 1 << 16));
        if (r.width < 64 || r.height < 64) fail("window size below 64x64");
        r.source = j.value("source", std::string());
        if (j.contains("state")) r.stateJson = j["state"].dump();
        header = true;
        continue;
      }
      if (!j.contains("f")) fail("missing key \"f\" (frame number)");
      const auto f = std::uint64_t(whole("f", 0, 1LL << 53));
      if (f < lastFrame) fail("frame numbers go backwards");
      lastFrame = f;
      const bool isEnd = j.contains("e") && j["e"] == "end";
      r.frames = std::max(r.frames, isEnd ? f : f + 1);
      if (!j.contains("e")) {
        if (!j.contains("dt")) fail("a line needs \"e\" (event) or \"dt\" (time step)");
        const double dt = j["dt"].get<double>();
        if (!(dt >= 0 && dt < 10)) fail("time step out of range [0, 10) s");
        r.steps[f] = dt;
        continue;
      }
      const std::string e = j["e"].get<std::string>();
      InputEvent ev;
      ev.frame = f;
      if (e == "move") {
        ev = InputEvent::move(j.at("x").get<double>(), j.at("y").get<double>());
      } else if (e == "button") {
        ev = InputEvent::button(int(whole("b", -kIntMax, kIntMax)), int(whole("a", 0, 2)), int(wholeOr("m", 0, 0, 255)));
        if (ev.code < 0 || ev.code > 4) fail("mouse button out of range 0..4");
      } else if (e == "scroll") {
        ev = InputEvent::scroll(j.value("dx", 0.0), j.at("dy").get<double>());
      } else if (e == "key") {
        ev = InputEvent::key(int(whole("k", -kIntMax, kIntMax)), int(whole("a", 0, 2)), int(wholeOr("m", 0, 0, 255)));
        if (ev.code < 0 || ev.code >= input::kKeyCount) fail("key code out of range 0..511");
      } else if (e == "char") {
        ev = InputEvent::character(unsigned(whole("c", 0, 0x10FFFF)));
      } else if (e == "resize") {
        ev = InputEvent::resize(int(whole("w", 0, 1 << 16)), int(whole("h", 0, 1 << 16)));
        if (ev.x < 64 || ev.y < 64) fail("resize below 64x64");
      } else if (e == "drop") {
        ev = InputEvent::drop(j.at("paths").get<std::vector<std::string>>());
      } else if (e == "end") {
        continue;
      } else {
        fail("unknown event \"" + e + "\"");
      }
      ev.frame = f;
      r.events.push_back(std::move(ev));
    } catch (const json::exception& ex) {
      fail(std::string("bad value: ") + ex.what());
    }
  }
  if (!header) throw std::runtime_error(source + ": empty recording (no header line)");
  return r;
}

InputRecording readRecording(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open the recording");
  std::ostringstream s;
  s << f.rdbuf();
  return parseRecording(s.str(), path);
}

std::string formatRecording(const InputRecording& r) {
  std::string out;
  json h{{"ghostlab_recording", 1}, {"width", r.width}, {"height", r.height}, {"source", r.source}};
  if (!r.stateJson.empty()) h["state"] = json::parse(r.stateJson);
  out += h.dump() + "\n";
  auto ev = r.events.begin();
  const std::uint64_t frames = r.frames;
  for (std::uint64_t f = 0; f < frames; ++f) {
    if (auto s = r.steps.find(f); s != r.steps.end()) out += json{{"f", f}, {"dt", s->second}}.dump() + "\n";
    for (; ev != r.events.end() && ev->frame == f; ++ev) out += toJson(*ev).dump() + "\n";
  }
  for (; ev != r.events.end(); ++ev) out += toJson(*ev).dump() + "\n";
  out += json{{"f", frames}, {"e", "end"}}.dump() + "\n";
  return out;
}

void writeRecording(const std::string& path, const InputRecording& r) {
  io::writeFileAtomically(path, formatRecording(r));
}

InputRecorder::InputRecorder(std::string path, int width, int height, std::string source, std::string stateJson)
    : path_(std::move(path)) {
  rec_.width = width;
  rec_.height = height;
  rec_.source = std::move(source);
  rec_.stateJson = std::move(stateJson);
}

}  // namespace ghostlab::ui
