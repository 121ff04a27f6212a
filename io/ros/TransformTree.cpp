#include "io/ros/TransformTree.h"

namespace ghostlab::io {

std::string TransformTree::normalise(const std::string& f) {
  return (!f.empty() && f.front() == '/') ? f.substr(1) : f;
}

void TransformTree::set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& t) {
  links_[normalise(child)] = Link{normalise(parent), t};
}

std::string TransformTree::toRoot(const std::string& frame, Eigen::Isometry3d& rootFromFrame,
                                  std::unordered_map<std::string, Eigen::Isometry3d>* ancestors) const {
  rootFromFrame = Eigen::Isometry3d::Identity();
  std::string cur = frame;
  // frameFrom[cur] is T_cur_frame; walking up: T_parent_frame = T_parent_cur * T_cur_frame.
  if (ancestors) (*ancestors)[cur] = rootFromFrame;
  for (std::size_t hops = 0; hops <= links_.size(); ++hops) {
    auto it = links_.find(cur);
    if (it == links_.end()) return cur;
    rootFromFrame = it->second.parentFromChild * rootFromFrame;
    cur = it->second.parent;
    if (ancestors) (*ancestors)[cur] = rootFromFrame;
  }
  return {};  // a cycle
}

bool TransformTree::lookup(const std::string& targetIn, const std::string& sourceIn, Eigen::Isometry3d& out) const {
  const std::string target = normalise(targetIn), source = normalise(sourceIn);
  if (target == source) {
    out = Eigen::Isometry3d::Identity();
    return true;
  }
  // Every ancestor A of source with T_A_source; then walk up from target until one is met.
  std::unordered_map<std::string, Eigen::Isometry3d> up;
  Eigen::Isometry3d tmp;
  if (toRoot(source, tmp, &up).empty()) return false;
  Eigen::Isometry3d frameFromTarget = Eigen::Isometry3d::Identity();  // T_cur_target
  std::string cur = target;
  for (std::size_t hops = 0; hops <= links_.size() + 1; ++hops) {
    auto hit = up.find(cur);
    if (hit != up.end()) {
      // T_target_source = T_cur_target^-1 * T_cur_source
      out = frameFromTarget.inverse() * hit->second;
      return true;
    }
    auto it = links_.find(cur);
    if (it == links_.end()) return false;
    frameFromTarget = it->second.parentFromChild * frameFromTarget;
    cur = it->second.parent;
  }
  return false;
}

}  // namespace ghostlab::io
