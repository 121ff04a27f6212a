#include "core/model/Labels.h"

#include <algorithm>

namespace ghostlab {

std::size_t LabelLayer::countGhosts() const {
  return std::size_t(std::count_if(codes.begin(), codes.end(), label::isGhost));
}
std::size_t LabelLayer::countStatic() const {
  return std::size_t(std::count(codes.begin(), codes.end(), label::kStatic));
}
std::size_t LabelLayer::countUnknown() const {
  return std::size_t(std::count(codes.begin(), codes.end(), label::kUnknown));
}

}  // namespace ghostlab
