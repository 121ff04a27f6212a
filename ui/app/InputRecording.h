#pragma once
// A recorded interaction: the window size and data it started from, then every input event
// with the frame it arrived at, and each frame's time step. Stored as JSON Lines (one JSON
// object a line) so a recording is readable and easy to write by hand for a test:
//   {"ghostlab_recording":1,"width":1280,"height":800,"source":"sim:demo","state":{...}}
//   {"f":3,"dt":0.033}
//   {"f":3,"e":"move","x":640,"y":400}
//   {"f":4,"e":"button","b":0,"a":1,"m":0}
//   {"f":9,"e":"scroll","dx":0,"dy":-1}
//   {"f":12,"e":"key","k":84,"a":1,"m":0}
//   {"f":12,"e":"char","c":116}
//   {"f":20,"e":"resize","w":1024,"h":768}
//   {"f":21,"e":"drop","paths":["a.pcd"]}
//   {"f":40,"e":"end"}
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ui/state/InputEvent.h"

namespace ghostlab::ui {

struct InputRecording {
  int width = 1280, height = 800;
  std::string source;      // what was open ("" = the demo team)
  std::string stateJson;   // the UI state at the first frame (AppState JSON), may be empty
  std::vector<InputEvent> events;        // in frame order
  std::map<std::uint64_t, double> steps;  // frame -> time step (s); missing = 1/30
  std::uint64_t frames = 0;              // frames the recording spans

  double stepOf(std::uint64_t frame) const;
  /// The events of one frame, in order.
  std::vector<InputEvent> eventsOf(std::uint64_t frame) const;
};

/// Throws std::runtime_error naming the file and line for a malformed recording.
InputRecording readRecording(const std::string& path);
InputRecording parseRecording(const std::string& text, const std::string& source);
std::string formatRecording(const InputRecording& r);
/// Written atomically (temporary file, then rename).
void writeRecording(const std::string& path, const InputRecording& r);

/// Appends events as they arrive in the window and writes the file at the end.
class InputRecorder {
 public:
  InputRecorder(std::string path, int width, int height, std::string source, std::string stateJson);
  void frame(std::uint64_t frame, double step) { rec_.steps[frame] = step; rec_.frames = frame + 1; }
  void event(std::uint64_t frame, InputEvent e) {
    e.frame = frame;
    rec_.events.push_back(std::move(e));
  }
  const std::string& path() const { return path_; }
  void save() const { writeRecording(path_, rec_); }

 private:
  std::string path_;
  InputRecording rec_;
};

}  // namespace ghostlab::ui
