#include "ui/render/FramebufferReadback.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstring>

namespace ghostlab::ui {

RgbaImage readBoundFramebuffer(int width, int height, unsigned readBuffer) {
  RgbaImage img;
  img.width = width;
  img.height = height;
  img.pixels.resize(std::size_t(width) * height * 4);
  glFinish();
  glReadBuffer(readBuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
  // GL's row 0 is the bottom one.
  const std::size_t row = std::size_t(width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = img.pixels.data() + y * row;
    std::uint8_t* b = img.pixels.data() + (height - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  // VTK clears with a background alpha of 0: the image is meant opaque.
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
  return img;
}

}  // namespace ghostlab::ui
