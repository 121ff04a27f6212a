#pragma once
// The spotlight (SPF) editor's model: the list of boxes an analyst edits, and the maths of a
// 3-D box widget, so the UI only forwards numbers and pointer rays.
//   - add, delete, duplicate, numeric bounds (a box whose min passes its max is swapped
//     back into order, never left empty);
//   - a face handle moves one face along its axis, a corner handle moves the three faces
//     meeting at that corner, the centre handle moves the whole box; no face may pass its
//     opposite face closer than `minSize`;
//   - a drag (BoxDrag) turns pointer rays into those moves: a face follows the point of its
//     axis line closest to the ray, a corner or the centre follows the ray's hit on the
//     plane through the grabbed point facing the viewer (normal = the ray at the grab).
// The boxes are VfaParams::spotlights as they are (explicit SPF).
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <vector>

namespace ghostlab {

/// A handle of the box widget: one of 6 faces, 8 corners, or the centre.
struct BoxHandle {
  enum class Kind { Face, Corner, Centre };
  Kind kind = Kind::Centre;
  /// Face: axis 0..2 and side (false = min face, true = max face).
  int axis = 0;
  bool maxSide = false;
  /// Corner: per axis, whether the corner is on the max side.
  bool cornerMax[3] = {false, false, false};

  static BoxHandle face(int axis, bool maxSide);
  static BoxHandle corner(bool maxX, bool maxY, bool maxZ);
  static BoxHandle centre() { return {}; }
  /// The handle's position on the box (face centre, corner, box centre).
  Eigen::Vector3f position(const Eigen::AlignedBox3f& box) const;
};

/// A pick ray (origin and direction; the direction need not be unit length).
struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitZ();
};

class SpotlightSet {
 public:
  SpotlightSet() = default;
  explicit SpotlightSet(std::vector<Eigen::AlignedBox3f> boxes, float minSize = 0.01f);

  const std::vector<Eigen::AlignedBox3f>& boxes() const { return boxes_; }
  std::size_t size() const { return boxes_.size(); }
  const Eigen::AlignedBox3f& box(std::size_t i) const { return boxes_.at(i); }
  float minSize() const { return minSize_; }

  /// Appends a box (its bounds put in order); returns its index.
  std::size_t add(const Eigen::AlignedBox3f& box);
  /// Appends a box of `size` centred at `centre`; returns its index.
  std::size_t addAt(const Eigen::Vector3f& centre, const Eigen::Vector3f& size);
  void remove(std::size_t i);
  /// Inserts a copy of box i right after it; returns the copy's index.
  std::size_t duplicate(std::size_t i);
  /// Sets box i's bounds from numbers typed in; each axis is put in order and grown to minSize.
  void setBounds(std::size_t i, const Eigen::Vector3f& min, const Eigen::Vector3f& max);
  /// One bound typed in (axis 0..2, min or max side), clamped so the box keeps minSize.
  void setBound(std::size_t i, int axis, bool maxSide, float value);

  /// Moves handle h of box i by `delta` (world units): a face along its axis only, a corner
  /// its three faces, the centre the whole box.
  void moveHandle(std::size_t i, const BoxHandle& h, const Eigen::Vector3f& delta);

 private:
  void check(std::size_t i) const;
  std::vector<Eigen::AlignedBox3f> boxes_;
  float minSize_ = 0.01f;
};

/// One drag of a handle: begin with the box as it was and the ray at the grab, then each
/// update(ray) gives the box as it is now (always computed from the box at the grab, so
/// the drag has no drift). Applied to a SpotlightSet with apply().
class BoxDrag {
 public:
  BoxDrag(const Eigen::AlignedBox3f& start, const BoxHandle& handle, const Ray& grab, float minSize = 0.01f);
  /// The displacement of the grabbed handle for the ray now (world units), or nothing when
  /// the ray is parallel to the face's axis or to the drag plane.
  std::optional<Eigen::Vector3f> displacement(const Ray& now) const;
  /// The box for the ray now (the start box when the ray gives no displacement).
  Eigen::AlignedBox3f update(const Ray& now) const;
  /// Writes update(now) into box i of the set.
  void apply(SpotlightSet& set, std::size_t i, const Ray& now) const;

  const BoxHandle& handle() const { return handle_; }

 private:
  Eigen::AlignedBox3f start_;
  BoxHandle handle_;
  Eigen::Vector3f grabPoint_;   // where the handle was grabbed (on its axis or plane)
  Eigen::Vector3f planeNormal_; // corner/centre: the drag plane's normal
  float minSize_;
};

/// Closest point on the line (p, u) to the ray (o, d), as the parameter t of p + t u; nothing
/// when they are parallel.
std::optional<float> closestOnLine(const Eigen::Vector3f& p, const Eigen::Vector3f& u, const Ray& ray);

}  // namespace ghostlab
