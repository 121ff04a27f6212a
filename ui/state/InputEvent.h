#pragma once
// Window input as plain data, independent of GLFW, so the same events drive the UI in a
// window, in a headless replay and in tests. Key, button, action and modifier numbers are
// GLFW's (a recording made in the window replays anywhere).
#include <cstdint>
#include <string>
#include <vector>

namespace ghostlab::ui {

enum class InputKind : std::uint8_t { MouseMove, MouseButton, Scroll, Key, Char, Resize, Drop };

namespace input {
// Actions (GLFW_RELEASE, GLFW_PRESS, GLFW_REPEAT).
inline constexpr int kRelease = 0, kPress = 1, kRepeat = 2;
// Mouse buttons.
inline constexpr int kLeft = 0, kRight = 1, kMiddle = 2;
// Modifier bits (GLFW_MOD_*).
inline constexpr int kShift = 1, kCtrl = 2, kAlt = 4, kSuper = 8;
// Keys (GLFW_KEY_*). Printable keys are their upper-case ASCII code.
inline constexpr int kSpace = 32, kApostrophe = 39, kComma = 44, kMinus = 45, kPeriod = 46, kSlash = 47;
inline constexpr int k0 = 48, k1 = 49, k2 = 50, k3 = 51, k4 = 52, k5 = 53, k6 = 54, k7 = 55, k8 = 56, k9 = 57;
inline constexpr int kEqual = 61;
constexpr int letter(char c) { return c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c; }
inline constexpr int kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kInsert = 260, kDelete = 261;
inline constexpr int kRightArrow = 262, kLeftArrow = 263, kDownArrow = 264, kUpArrow = 265;
inline constexpr int kPageUp = 266, kPageDown = 267, kHome = 268, kEnd = 269;
inline constexpr int kF1 = 290, kF2 = 291, kF3 = 292, kF4 = 293, kF5 = 294, kF6 = 295;
inline constexpr int kF7 = 296, kF8 = 297, kF9 = 298, kF10 = 299, kF11 = 300, kF12 = 301;
inline constexpr int kKp0 = 320, kKp1 = 321, kKp2 = 322, kKp3 = 323, kKp4 = 324, kKp5 = 325;
inline constexpr int kKp6 = 326, kKp7 = 327, kKp8 = 328, kKp9 = 329, kKpEnter = 335;
inline constexpr int kLeftShift = 340, kLeftCtrl = 341, kLeftAlt = 342, kLeftSuper = 343;
inline constexpr int kRightShift = 344, kRightCtrl = 345, kRightAlt = 346, kRightSuper = 347;
inline constexpr int kKeyCount = 512;
}  // namespace input

struct InputEvent {
  std::uint64_t frame = 0;  // frame number at which the event was delivered
  InputKind kind = InputKind::MouseMove;
  double x = 0, y = 0;      // MouseMove: cursor (window pixels); Scroll: offsets; Resize: w, h
  int code = 0;             // MouseButton: button; Key: key; Char: code point
  int action = 0;           // input::kPress / kRelease / kRepeat
  int mods = 0;             // input::kShift | kCtrl | ...
  std::vector<std::string> paths;  // Drop

  static InputEvent move(double x, double y) { return {0, InputKind::MouseMove, x, y, 0, 0, 0, {}}; }
  static InputEvent button(int b, int action, int mods = 0) { return {0, InputKind::MouseButton, 0, 0, b, action, mods, {}}; }
  static InputEvent scroll(double dx, double dy) { return {0, InputKind::Scroll, dx, dy, 0, 0, 0, {}}; }
  static InputEvent key(int k, int action, int mods = 0) { return {0, InputKind::Key, 0, 0, k, action, mods, {}}; }
  static InputEvent character(unsigned c) { return {0, InputKind::Char, 0, 0, int(c), 0, 0, {}}; }
  static InputEvent resize(int w, int h) { return {0, InputKind::Resize, double(w), double(h), 0, 0, 0, {}}; }
  static InputEvent drop(std::vector<std::string> p) { return {0, InputKind::Drop, 0, 0, 0, 0, 0, std::move(p)}; }
};

}  // namespace ghostlab::ui
