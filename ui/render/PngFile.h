#pragma once
// PNG files of RgbaImages (through VTK's PNG reader and writer), for `ghostlab render`,
// the snapshot tests and screenshots.
#include <filesystem>

#include "ui/render/RgbaImage.h"

namespace ghostlab::ui {

/// Writes an 8-bit RGBA PNG. Throws std::runtime_error naming the file when it cannot be
/// written (missing folder, no permission).
void writePng(const std::filesystem::path& file, const RgbaImage& image);
/// Reads a PNG (grey, RGB or RGBA, 8 bit) as RGBA, top row first. Throws
/// std::runtime_error naming the file when it is missing or not a PNG.
RgbaImage readPng(const std::filesystem::path& file);

}  // namespace ghostlab::ui
