#include "gridnbv/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

void write_png(const std::string& path, const ImageRgb& img) {
  if (img.width <= 0 || img.height <= 0) throw Error(path, "empty image");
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
    png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y)
      png_write_row(png,
                    const_cast<png_bytep>(&img.data[static_cast<std::size_t>(y) * img.width * 3]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(f) != 0) throw Error(path, "write failed");
  });
}

}  // namespace gridnbv
