#pragma once

#include <cstdint>
#include <string>

namespace servowalk::perception {

// Pixel layout of an 8-bit image handed to writePng: rows top to bottom, no padding.
enum class PngChannels { kGray = 1, kRgb = 3 };

// Writes a width x height 8-bit image (rows top-down, `channels` bytes a pixel) as a PNG file.
// Returns false, and writes `error` when not null, if the file cannot be written.
bool writePng(const std::string& path, const std::uint8_t* pixels, int width, int height,
              PngChannels channels, std::string* error = nullptr);

}  // namespace servowalk::perception
