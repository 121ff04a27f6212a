#pragma once
// Reads the currently bound read framebuffer into an RgbaImage: top row first, alpha
// forced to 255. Shared by the backends; the caller binds the framebuffer and picks the
// read buffer (a GLenum: GL_FRONT, GL_BACK, GL_COLOR_ATTACHMENT0).
#include "ui/render/RgbaImage.h"

namespace ghostlab::ui {

RgbaImage readBoundFramebuffer(int width, int height, unsigned readBuffer);

}  // namespace ghostlab::ui
