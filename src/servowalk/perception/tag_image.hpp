#pragma once

#include <cstdint>
#include <vector>

namespace servowalk::perception {

// An 8-bit grayscale image, rows top to bottom, no padding: pixel (u, v) at v * width + u.
struct GrayImage {
  int width = 0;   // px
  int height = 0;  // px
  std::vector<std::uint8_t> pixels;
};

// The printed face of an AprilTag tag36h11: the family bitmap (black square of 8 x 8 cells:
// the black border ring and the 6 x 6 data bits) drawn `pixels_per_cell` pixels a cell and
// surrounded by `border_px` white pixels on every side. Generated from libapriltag's family
// tables, so no file is needed. Row 0 is the top of the tag as AprilTag reads it (its tag
// frame has x to the right of the image, y down). Throws std::invalid_argument for an id
// outside the family (0..586) or non-positive sizes.
[[nodiscard]] GrayImage makeTag36h11Image(int tag_id, int pixels_per_cell, int border_px);

// Number of codes of tag36h11 (valid ids are 0 .. count - 1).
[[nodiscard]] int tag36h11CodeCount();

// Cells across the black square of tag36h11 (8): the tag's edge size is this many cells.
inline constexpr int kTag36h11CellsAcross = 8;

}  // namespace servowalk::perception
