#pragma once
// The static part of a tf tree (tf_static, or /tf transforms taken as fixed): frames
// linked child -> parent by rigid transforms, and the transform between any two frames of
// one tree. Frame names are compared without a leading '/' (tf1 habit).
#include <string>
#include <unordered_map>

#include <Eigen/Geometry>

namespace ghostlab::io {

class TransformTree {
 public:
  /// Records child's pose in parent (T_parent_child); a later call for the same child replaces it.
  void set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& parentFromChild);
  /// T_target_source: maps points in `source` coordinates into `target`. False when the two
  /// frames are not connected (or a cycle is met). A frame is connected to itself.
  bool lookup(const std::string& target, const std::string& source, Eigen::Isometry3d& targetFromSource) const;
  bool empty() const { return links_.empty(); }
  /// The frame has a parent in the tree.
  bool hasParent(const std::string& child) const { return links_.count(normalise(child)) > 0; }
  static std::string normalise(const std::string& frame);

 private:
  struct Link {
    std::string parent;
    Eigen::Isometry3d parentFromChild;
  };
  /// rootFromFrame along the chain; returns the chain's root.
  std::string toRoot(const std::string& frame, Eigen::Isometry3d& rootFromFrame,
                     std::unordered_map<std::string, Eigen::Isometry3d>* ancestors) const;
  std::unordered_map<std::string, Link> links_;
};

}  // namespace ghostlab::io
