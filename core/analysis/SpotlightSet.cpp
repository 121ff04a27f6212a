#include "core/analysis/SpotlightSet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostlab {

BoxHandle BoxHandle::face(int axis, bool maxSide) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("box handle: axis must be 0, 1 or 2");
  BoxHandle h;
  h.kind = Kind::Face;
  h.axis = axis;
  h.maxSide = maxSide;
  return h;
}

BoxHandle BoxHandle::corner(bool maxX, bool maxY, bool maxZ) {
  BoxHandle h;
  h.kind = Kind::Corner;
  h.cornerMax[0] = maxX;
  h.cornerMax[1] = maxY;
  h.cornerMax[2] = maxZ;
  return h;
}

Eigen::Vector3f BoxHandle::position(const Eigen::AlignedBox3f& box) const {
  Eigen::Vector3f p = box.center();
  if (kind == Kind::Face) {
    p[axis] = maxSide ? box.max()[axis] : box.min()[axis];
  } else if (kind == Kind::Corner) {
    for (int a = 0; a < 3; ++a) p[a] = cornerMax[a] ? box.max()[a] : box.min()[a];
  }
  return p;
}

namespace {

Eigen::AlignedBox3f ordered(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float minSize) {
  Eigen::Vector3f lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (int k = 0; k < 3; ++k)
    if (hi[k] - lo[k] < minSize) {
      const float c = 0.5f * (lo[k] + hi[k]);
      lo[k] = c - 0.5f * minSize;
      hi[k] = c + 0.5f * minSize;
    }
  return {lo, hi};
}

// Moves one face of `box` by d along `axis`, never closer than minSize to its opposite face.
void moveFace(Eigen::AlignedBox3f& box, int axis, bool maxSide, float d, float minSize) {
  if (maxSide)
    box.max()[axis] = std::max(box.max()[axis] + d, box.min()[axis] + minSize);
  else
    box.min()[axis] = std::min(box.min()[axis] + d, box.max()[axis] - minSize);
}

Eigen::AlignedBox3f moved(Eigen::AlignedBox3f box, const BoxHandle& h, const Eigen::Vector3f& delta, float minSize) {
  switch (h.kind) {
    case BoxHandle::Kind::Face:
      moveFace(box, h.axis, h.maxSide, delta[h.axis], minSize);
      break;
    case BoxHandle::Kind::Corner:
      for (int a = 0; a < 3; ++a) moveFace(box, a, h.cornerMax[a], delta[a], minSize);
      break;
    case BoxHandle::Kind::Centre:
      box.translate(delta);
      break;
  }
  return box;
}

}  // namespace

SpotlightSet::SpotlightSet(std::vector<Eigen::AlignedBox3f> boxes, float minSize) : minSize_(minSize) {
  if (!(minSize > 0.0f)) throw std::invalid_argument("spotlights: min_size must be > 0");
  for (const auto& b : boxes) add(b);
}

void SpotlightSet::check(std::size_t i) const {
  if (i >= boxes_.size())
    throw std::out_of_range("spotlights: no box " + std::to_string(i) + " (there are " +
                            std::to_string(boxes_.size()) + ")");
}

std::size_t SpotlightSet::add(const Eigen::AlignedBox3f& box) {
  boxes_.push_back(ordered(box.min(), box.max(), minSize_));
  return boxes_.size() - 1;
}

std::size_t SpotlightSet::addAt(const Eigen::Vector3f& centre, const Eigen::Vector3f& size) {
  const Eigen::Vector3f half = 0.5f * size.cwiseAbs();
  return add(Eigen::AlignedBox3f(centre - half, centre + half));
}

void SpotlightSet::remove(std::size_t i) {
  check(i);
  boxes_.erase(boxes_.begin() + std::ptrdiff_t(i));
}

std::size_t SpotlightSet::duplicate(std::size_t i) {
  check(i);
  const Eigen::AlignedBox3f copy = boxes_[i];
  boxes_.insert(boxes_.begin() + std::ptrdiff_t(i) + 1, copy);
  return i + 1;
}

void SpotlightSet::setBounds(std::size_t i, const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  check(i);
  boxes_[i] = ordered(min, max, minSize_);
}

void SpotlightSet::setBound(std::size_t i, int axis, bool maxSide, float value) {
  check(i);
  if (axis < 0 || axis > 2) throw std::invalid_argument("spotlights: axis must be 0, 1 or 2");
  Eigen::AlignedBox3f& b = boxes_[i];
  if (maxSide)
    b.max()[axis] = std::max(value, b.min()[axis] + minSize_);
  else
    b.min()[axis] = std::min(value, b.max()[axis] - minSize_);
}

void SpotlightSet::moveHandle(std::size_t i, const BoxHandle& h, const Eigen::Vector3f& delta) {
  check(i);
  boxes_[i] = moved(boxes_[i], h, delta, minSize_);
}

std::optional<float> closestOnLine(const Eigen::Vector3f& p, const Eigen::Vector3f& u, const Ray& ray) {
  // Minimise |p + t u - (o + s d)| over t, s.
  const Eigen::Vector3f& d = ray.direction;
  const Eigen::Vector3f w = p - ray.origin;
  const float a = u.dot(u), b = u.dot(d), c = d.dot(d), e = u.dot(w), f = d.dot(w);
  const float den = a * c - b * b;
  if (!(std::abs(den) > 1e-9f * a * c)) return std::nullopt;
  return (b * f - c * e) / den;
}

namespace {
std::optional<Eigen::Vector3f> hitPlane(const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Ray& ray) {
  const float den = n.dot(ray.direction);
  if (!(std::abs(den) > 1e-9f * ray.direction.norm())) return std::nullopt;
  const float s = n.dot(p - ray.origin) / den;
  return ray.origin + s * ray.direction;
}
}  // namespace

BoxDrag::BoxDrag(const Eigen::AlignedBox3f& start, const BoxHandle& handle, const Ray& grab, float minSize)
    : start_(start), handle_(handle), minSize_(minSize) {
  const Eigen::Vector3f p = handle.position(start);
  grabPoint_ = p;
  planeNormal_ = grab.direction.normalized();
  if (handle.kind == BoxHandle::Kind::Face) {
    const auto t = closestOnLine(p, Eigen::Vector3f::Unit(handle.axis), grab);
    if (t) grabPoint_ = p + *t * Eigen::Vector3f::Unit(handle.axis);
  } else if (const auto hit = hitPlane(p, planeNormal_, grab)) {
    grabPoint_ = *hit;
  }
}

std::optional<Eigen::Vector3f> BoxDrag::displacement(const Ray& now) const {
  if (handle_.kind == BoxHandle::Kind::Face) {
    const Eigen::Vector3f u = Eigen::Vector3f::Unit(handle_.axis);
    const auto t = closestOnLine(grabPoint_, u, now);
    if (!t) return std::nullopt;
    return *t * u;
  }
  const auto hit = hitPlane(grabPoint_, planeNormal_, now);
  if (!hit) return std::nullopt;
  return *hit - grabPoint_;
}

Eigen::AlignedBox3f BoxDrag::update(const Ray& now) const {
  const auto d = displacement(now);
  return d ? moved(start_, handle_, *d, minSize_) : start_;
}

void BoxDrag::apply(SpotlightSet& set, std::size_t i, const Ray& now) const {
  const Eigen::AlignedBox3f b = update(now);
  set.setBounds(i, b.min(), b.max());
}

}  // namespace ghostlab
