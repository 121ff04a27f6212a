#pragma once
// An 8-bit RGBA image as read back from a render backend: rows top to bottom, 4 bytes a
// pixel, alpha always 255 (VTK leaves the background transparent; backends force it opaque).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab::ui {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, row 0 = top

  bool empty() const { return pixels.empty(); }
  const std::uint8_t* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * 4; }
  std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 4; }
};

}  // namespace ghostlab::ui
