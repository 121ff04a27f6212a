#pragma once
// Level of detail for software GL: while the camera moves only a subsample of the drawn
// points is sent to the GPU, sized from a frame-time model, and the full set at rest.
//
// Frame-time model (measured on llvmpipe, 2 cores, 1280x800; DESIGN.md "Facts measured"):
// ms(frame) = baseMs + usPerPoint * points / 1000. The budget for a target frame time is
// (targetMs - baseMs) * 1000 / usPerPoint points. The model refines itself from the frame
// times it observes, so a faster or slower machine converges on its own budget.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab::ui {

class FrameCostModel {
 public:
  FrameCostModel(double baseMs = 30.0, double usPerPoint = 0.37) : baseMs_(baseMs), usPerPoint_(usPerPoint) {}
  double baseMs() const { return baseMs_; }
  double usPerPoint() const { return usPerPoint_; }
  /// Predicted frame time for drawing `points`.
  double predictMs(std::size_t points) const { return baseMs_ + usPerPoint_ * double(points) * 1e-3; }
  /// Most points that fit in `targetMs` (at least `minPoints`).
  std::size_t budget(double targetMs, std::size_t minPoints = 1000) const;
  /// Folds one measured frame into the per-point cost (exponential average, base kept:
  /// frames with few points say little about the per-point cost and are ignored; one more
  /// than twice slower than the model moves it by 10 % only, so load spikes do not swing it).
  void observe(double frameMs, std::size_t points);

 private:
  double baseMs_, usPerPoint_;
};

/// The next progressive step's size from the last one's: `points` drawn in a frame of
/// `frameMs`, of which `baseMs` is the frame's own cost. Aims at `targetMs` assuming a cost
/// linear in points, but grows by at most a fifth a step (a step's cost per point rises
/// with its size on llvmpipe, so a guess far above what was measured overshoots) and
/// shrinks by at most three quarters; never below `minPoints`.
std::size_t nextStepPoints(std::size_t points, double frameMs, double baseMs, double targetMs, std::size_t minPoints);

/// A deterministic stratified subsample of `drawn`: the list is cut into `budget` equal
/// strata and one element is picked from each at a hashed offset. Same input, same output
/// (no flicker between frames), no regular stride that could alias with scan lines, order
/// kept. Returns `drawn` unchanged when it already fits.
std::vector<std::uint32_t> stratifiedSample(const std::vector<std::uint32_t>& drawn, std::size_t budget);
/// The same for drawn = 0, 1, ..., n-1 (every point), without the list.
std::vector<std::uint32_t> stratifiedSampleOfAll(std::size_t n, std::size_t budget);

/// Decides per frame whether to draw the subsample or the full set: coarse while the camera
/// moves or a drag is held in the view, full once it has been still for `restFrames` frames
/// (counted in frames so a replay decides exactly as the recorded session did).
class LodSwitch {
 public:
  explicit LodSwitch(int restFrames = 2) : restFrames_(restFrames) {}
  /// Call once per frame with whether the camera changed or the view is being dragged.
  void frame(bool moving) { still_ = moving ? 0 : still_ + 1; }
  bool coarse() const { return still_ < restFrames_; }
  int restFrames() const { return restFrames_; }

 private:
  int restFrames_;
  int still_ = 1 << 20;  // at rest at start
};

}  // namespace ghostlab::ui
