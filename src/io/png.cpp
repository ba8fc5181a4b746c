#include "gridnbv/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

namespace {

// One PNG through libpng: rows handed out by row(y), written atomically.
template <class Row>
void write_png_rows(const std::string& path, int w, int h, int bit_depth, int color_type, Row row) {
  if (w <= 0 || h <= 0) throw Error(path, "empty image");
  write_path_atomic(path, [&](const std::string& tmp) {
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(path, "cannot open for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(f);
      throw Error(path, "libpng failed to write");
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, bit_depth, color_type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; ++y) png_write_row(png, row(y));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(f) != 0) throw Error(path, "write failed");
  });
}

}  // namespace

void write_png(const std::string& path, const ImageRgb& img) {
  write_png_rows(path, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, [&](int y) {
    return const_cast<png_bytep>(&img.data[static_cast<std::size_t>(y) * img.width * 3]);
  });
}

void write_png_gray16(const std::string& path, int width, int height,
                      const std::vector<std::uint16_t>& values) {
  if (values.size() != static_cast<std::size_t>(width) * height)
    throw Error(path, "16-bit image: the values do not match the size");
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * 2);
  write_png_rows(path, width, height, 16, PNG_COLOR_TYPE_GRAY, [&](int y) {
    for (int x = 0; x < width; ++x) {  // PNG samples are big-endian
      const std::uint16_t v = values[static_cast<std::size_t>(y) * width + x];
      row[2 * x] = static_cast<std::uint8_t>(v >> 8), row[2 * x + 1] = v & 0xff;
    }
    return row.data();
  });
}

}  // namespace gridnbv
