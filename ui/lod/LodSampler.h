#pragma once
// Level of detail for software GL: while the camera moves only a subsample of the drawn
// points is sent to the GPU, sized from a frame-time model, and the full set at rest.
//
// Frame-time model (measured on llvmpipe, 2 cores, 1280x800; DESIGN.md "Facts measured"):
// ms(frame) = baseMs + usPerPoint * points / 1000. The budget for a target frame time is
// (targetMs - baseMs) * 1000 / usPerPoint points. The model refines itself from the frame
// times it observes, so a faster or slower machine converges on its own budget.
#include <array>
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
  /// A frame's cost a point beyond the base, or a negative value when the frame says
  /// nothing of it (under 20 000 points, or no dearer than the base).
  double perPointOf(double frameMs, std::size_t points) const;

 private:
  double baseMs_, usPerPoint_;
};

/// The one-pass frames' cost (the LOD subsample in motion, a small cloud at rest), learnt
/// apart for frames that drew their subset from a copy written again first (a new
/// subsample, new colours): VTK uploads that copy again, which on llvmpipe about doubles
/// a point's cost. Measured in a live intake at 1.5 M points/s, where every intake
/// re-samples and recolours: 250-350 K points took 25-40 ms from the kept copy and
/// 45-100 ms from a rewritten one. One model fed both settles on the cheap frames (a frame
/// over twice the model only nudges it) and sizes the dear ones at up to twice the target.
///
/// The refilled frames' cost is the second dearest per point among the last 8 of them, not
/// an average: it varies with what else the 2 cores run (a continuous filter beside the
/// stream: 45 to 82 ms for the same 220 K points), and the budget is there to bound the
/// worst frame. Not the dearest: one frame alone, such as the first upload of a copy onto
/// fresh memory (3x a later one's cost measured), would shrink the subsample for the next
/// 8. While refilled frames are frequent (2 of the last 8 observed) the budget is the
/// smaller of the two, each for its own target (the refilled frames aim lower: their cost
/// still doubles from one moment to the next); an orbit, which refills on its first frame
/// only, keeps the kept copy's budget.
class MotionCostModel {
 public:
  void observe(double frameMs, std::size_t points, bool refilled);
  /// Points for a one-pass frame of targetMs, or of refilledTargetMs while refilled frames
  /// are frequent (at least minPoints).
  std::size_t budget(double targetMs, double refilledTargetMs, std::size_t minPoints = 1000) const;
  /// Points for a frame of targetMs that writes its copy afresh (a progressive preview).
  std::size_t refilledBudget(double targetMs, std::size_t minPoints = 1000) const;
  bool refillsOften() const;
  const FrameCostModel& kept() const { return kept_; }
  /// The per-point cost of a refilled frame: the second dearest of the last 8 observed, or
  /// the plain-VTK model's before two are.
  double refilledUsPerPoint() const;

 private:
  FrameCostModel kept_;
  static constexpr std::size_t kWindow = 8;
  std::array<double, kWindow> refilledUs_{};  // the last refilled frames' costs (0: none yet)
  std::size_t nextRefilled_ = 0;
  std::uint8_t history_ = 0;  // bit k: the k-th last observed frame was refilled
};

/// The next progressive step's size from the last one's: `points` drawn in a frame of
/// `frameMs`, of which `baseMs` is the frame's own cost. Aims at `targetMs` assuming a cost
/// linear in points, but grows by at most a fifth a step (a step's cost per point rises
/// with its size on llvmpipe, so a guess far above what was measured overshoots) and
/// shrinks by at most three quarters; never below `minPoints`. A base at or above the
/// target sizes the step by the whole frame's points per ms (it grew a fifth a step before,
/// however slow the step was).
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
