#include "servowalk/perception/png_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

namespace servowalk::perception {

namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

bool writePng(const std::string& path, const std::uint8_t* pixels, int width, int height,
              PngChannels channels, std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) {
      *error = path + ": " + message;
    }
    return false;
  };
  if (pixels == nullptr || width <= 0 || height <= 0) {
    return fail("empty image");
  }
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    return fail("cannot open for writing");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return fail("libpng could not start");
  }
  // libpng reports errors by longjmp; nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return fail("libpng failed while writing");
  }
  png_init_io(png, file.get());
  const int bytes_per_pixel = static_cast<int>(channels);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == PngChannels::kRgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);  // frames are saved during runs: speed over size
  png_write_info(png, info);
  for (int row = 0; row < height; ++row) {
    png_write_row(png, const_cast<png_bytep>(pixels) +
                           static_cast<std::ptrdiff_t>(row) * width * bytes_per_pixel);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace servowalk::perception
