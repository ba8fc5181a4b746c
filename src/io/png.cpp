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

void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

}  // namespace

std::vector<std::uint8_t> encode_png_indexed(int width, int height,
                                             std::span<const std::array<std::uint8_t, 4>> palette,
                                             const std::vector<std::uint8_t>& indices) {
  if (width <= 0 || height <= 0) throw Error("png", "empty image");
  if (palette.empty() || palette.size() > 256)
    throw Error("png", "a palette holds 1 to 256 colours");
  if (indices.size() != static_cast<std::size_t>(width) * height)
    throw Error("png", "indexed image: the indices do not match the size");
  for (const std::uint8_t i : indices)
    if (i >= palette.size()) throw Error("png", "indexed image: an index beyond the palette");
  const int depth = palette.size() <= 2    ? 1
                    : palette.size() <= 4  ? 2
                    : palette.size() <= 16 ? 4
                                           : 8;
  std::vector<png_color> rgb;
  std::vector<png_byte> alpha;
  for (const auto& c : palette) rgb.push_back({c[0], c[1], c[2]}), alpha.push_back(c[3]);
  while (!alpha.empty() && alpha.back() == 255) alpha.pop_back();  // tRNS: only up to the last
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("png", "libpng failed to encode");
  }
  png_set_write_fn(png, &out, append_bytes, nullptr);
  png_set_compression_level(png, 9);
  png_set_IHDR(png, info, width, height, depth, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_PLTE(png, info, rgb.data(), static_cast<int>(rgb.size()));
  if (!alpha.empty())
    png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
  png_write_info(png, info);
  png_set_packing(png);  // one index a byte in, `depth` bits a pixel in the file
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(&indices[static_cast<std::size_t>(y) * width]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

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
