#pragma once
// Colour modes of the fused cloud: pure functions (no GL) from a session (and a filter
// mask) to one RGB triple per fused point, plus the legend that explains the colours.
// Every mode is a table look-up per point (by frame, by label code, by height bin) run in
// parallel with TBB, so recolouring millions of points costs milliseconds.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/Labels.h"
#include "core/model/Robot.h"
#include "core/model/Session.h"

namespace ghostlab::ui {

enum class ColourMode {
  Robot,          // "robot":   the colour of the robot that scanned the point
  Sensor,         // "sensor":  one colour per sensor kind
  Height,         // "height":  z from floor to ceiling through a perceptual ramp
  Rgb,            // "rgb":     the sensor's own colour (grey for lasers)
  Intensity,      // "intensity": the return intensity, 1st to 99th percentile on the ramp
  TruthGhosts,    // "truth":   ground-truth ghosts vivid in the colour of the robot they
                  //            show, static points muted, unknown darker
  HandLabels,     // "labels":  hand labels, same scheme as truth (unknown = unlabelled)
  FilterOutcome,  // "outcome": a filter's mask against the truth: true/false pos./neg.
};

/// The mode a session opens in, the most telling one it can show: truth when it has
/// ground truth, else its hand labels when some point is labelled, else its own colours
/// when a frame brought rgb, else intensity when it varies, else height. The window, the
/// headless demo and `ghostlab render` (without --color-by) all start from this.
ColourMode firstLookColourMode(const Session& s);

/// Every mode, in menu order.
const std::vector<ColourMode>& allColourModes();
/// The command-line name of a mode ("robot", "sensor", ...).
const char* toString(ColourMode mode);
/// Parses toString's names; throws std::invalid_argument naming the bad value and the
/// valid ones.
ColourMode parseColourMode(std::string_view name);

struct LegendEntry {
  Rgb8 colour;
  std::string label;
  std::size_t count = 0;  // points with this colour
  bool operator==(const LegendEntry&) const = default;
};

struct Legend {
  std::string title;
  std::vector<LegendEntry> entries;  // entries with count 0 are left out
};

/// Sets one point's colour in a Colouring::rgba buffer at `p`, its alpha as it is (the
/// overlays that edit colours in place).
inline void putRgb(std::uint8_t* p, Rgb8 c) {
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}
/// Writes one point's 4 bytes at `p`: the colour, opaque (the colour modes).
inline void putColour(std::uint8_t* p, Rgb8 c) {
  putRgb(p, c);
  p[3] = 255;
}

struct Colouring {
  /// 4 per fused point, fused-cloud order: the colour, then 255 (opaque). The layout VTK
  /// draws, so the scene shares it as it is (a separate RGB copy was 3 bytes a point).
  std::vector<std::uint8_t> rgba;
  Legend legend;
};

/// Fixed colours the modes use (exposed so tests and the GUI agree on them).
namespace palette {
inline constexpr Rgb8 kStaticMuted{150, 150, 150};
inline constexpr Rgb8 kUnknownMuted{90, 90, 96};
inline constexpr Rgb8 kTruePositive{40, 200, 60};    // ghost removed
inline constexpr Rgb8 kFalsePositive{230, 60, 40};   // static removed
inline constexpr Rgb8 kFalseNegative{250, 200, 30};  // ghost kept
inline constexpr Rgb8 kTrueNegative{150, 150, 150};  // static kept
inline constexpr Rgb8 kNoTruth{90, 90, 96};          // truth unknown
/// Colour of a sensor kind in the Sensor mode.
Rgb8 sensorColour(SensorKind kind);
/// The height ramp at t in [0, 1] (clamped).
Rgb8 heightRamp(float t);
/// The colour that stands for robot r where it must stand out (its ghosts, its sensor
/// marker): its display colour, or its team colour when the display colour is a grey
/// (an imported robot nobody gave a colour) that the muted static points would swallow.
Rgb8 vividRobotColour(const Session& s, int r);
}  // namespace palette

/// Inputs some modes need beyond the session.
struct ColourOptions {
  /// FilterOutcome: the filter's keep mask (1 keep, 0 remove), one per fused point.
  const Mask* keep = nullptr;
  /// FilterOutcome: the truth to judge against (default: the session's truth layer).
  const LabelLayer* truth = nullptr;
  /// Height: z range mapped to the ramp; zMin >= zMax means the room's floor to ceiling
  /// (or the cloud's z extent when the room is unknown).
  float zMin = 0, zMax = 0;
};

Colouring colourByRobot(const Session& s);
Colouring colourBySensor(const Session& s);
Colouring colourByHeight(const Session& s, float zMin, float zMax);
Colouring colourByRgb(const Session& s);
Colouring colourByIntensity(const Session& s);
/// Throws std::invalid_argument when the session has no truth layer.
Colouring colourByTruthGhosts(const Session& s);
/// All "unlabelled" when the session has no hand labels.
Colouring colourByHandLabels(const Session& s);
/// The colour of each label code (256 entries), as the truth and hand-label modes paint:
/// the class file's colours, ghosts of robot r in r's colour unless the ghost class has one.
std::vector<Rgb8> labelColourTable(const Session& s);
/// Throws std::invalid_argument when the mask or the truth does not have one entry per point.
Colouring colourByFilterOutcome(const Session& s, const Mask& keep, const LabelLayer& truth);

/// Colours into `out`, reusing its memory (no allocation once out.rgba has the size): the
/// recolour path of the window. Throws like colourBy.
void colourInto(const Session& s, ColourMode mode, const ColourOptions& options, Colouring& out);

/// Dispatches on `mode`. Throws std::invalid_argument when the mode needs an input that is
/// missing (FilterOutcome without a mask, TruthGhosts on a session without truth).
Colouring colourBy(const Session& s, ColourMode mode, const ColourOptions& options = {});

}  // namespace ghostlab::ui
