#include "servowalk/perception/tag_image.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace servowalk::perception {

namespace {

struct FamilyDeleter {
  void operator()(apriltag_family_t* family) const { tag36h11_destroy(family); }
};
// Debian's libapriltag exports neither image_u8_destroy nor matd_destroy; image_u8_create
// allocates the struct and its buffer with calloc, so free() releases them.
struct ImageDeleter {
  void operator()(image_u8_t* image) const {
    std::free(image->buf);
    std::free(image);
  }
};

}  // namespace

int tag36h11CodeCount() {
  const std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create());
  return static_cast<int>(family->ncodes);
}

GrayImage makeTag36h11Image(int tag_id, int pixels_per_cell, int border_px) {
  const std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create());
  if (tag_id < 0 || tag_id >= static_cast<int>(family->ncodes)) {
    throw std::invalid_argument("tag36h11 has ids 0.." + std::to_string(family->ncodes - 1) +
                                " (got " + std::to_string(tag_id) + ")");
  }
  if (pixels_per_cell <= 0 || border_px < 0) {
    throw std::invalid_argument("tag image: pixels_per_cell must be positive, border_px >= 0");
  }
  // apriltag_to_image draws total_width cells (10): the black square of width_at_border cells
  // (8) inside a one-cell white ring, which is dropped here in favour of border_px.
  const std::unique_ptr<image_u8_t, ImageDeleter> bitmap(apriltag_to_image(family.get(), tag_id));
  const int ring = (family->total_width - family->width_at_border) / 2;
  const int cells = family->width_at_border;
  GrayImage image;
  image.width = cells * pixels_per_cell + 2 * border_px;
  image.height = image.width;
  image.pixels.assign(static_cast<std::size_t>(image.width) * image.height, 255);
  for (int v = 0; v < cells * pixels_per_cell; ++v) {
    for (int u = 0; u < cells * pixels_per_cell; ++u) {
      const std::uint8_t cell =
          bitmap->buf[(ring + v / pixels_per_cell) * bitmap->stride + ring + u / pixels_per_cell];
      image.pixels[static_cast<std::size_t>(v + border_px) * image.width + u + border_px] = cell;
    }
  }
  return image;
}

}  // namespace servowalk::perception
