#include "gridnbv/io/gif.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

namespace {
std::uint8_t palette_index(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  if (mx - mn < 12)
    return static_cast<std::uint8_t>(216 + std::min(39, (r + g + b) / 3 * 40 / 256));  // a grey
  auto q = [](int v) { return (v * 5 + 127) / 255; };
  return static_cast<std::uint8_t>(q(r) * 36 + q(g) * 6 + q(b));
}
}  // namespace

void write_gif(const std::string& path, const std::vector<ImageRgb>& frames, int delay_cs) {
  if (frames.empty()) throw Error(path, "no frames");
  const int w = frames.front().width, h = frames.front().height;
  for (const auto& f : frames)
    if (f.width != w || f.height != h) throw Error(path, "frames differ in size");
  write_path_atomic(path, [&](const std::string& tmp) {
    int err = 0;
    GifFileType* gif = EGifOpenFileName(tmp.c_str(), false, &err);
    if (!gif) throw Error(path, std::string("cannot open: ") + GifErrorString(err));
    GifColorType colors[256];
    for (int i = 0; i < 216; ++i)
      colors[i] = {static_cast<GifByteType>(i / 36 * 51), static_cast<GifByteType>(i / 6 % 6 * 51),
                   static_cast<GifByteType>(i % 6 * 51)};
    for (int i = 0; i < 40; ++i) {
      const auto v = static_cast<GifByteType>(i * 255 / 39);
      colors[216 + i] = {v, v, v};
    }
    ColorMapObject* map = GifMakeMapObject(256, colors);
    bool ok = EGifPutScreenDesc(gif, w, h, 8, 0, map) == GIF_OK;
    // Loop forever (NETSCAPE2.0 application extension).
    const unsigned char loop[3] = {1, 0, 0};
    ok = ok && EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
         EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_OK &&
         EGifPutExtensionBlock(gif, 3, loop) == GIF_OK && EGifPutExtensionTrailer(gif) == GIF_OK;
    std::vector<GifByteType> line(static_cast<std::size_t>(w));
    for (std::size_t k = 0; ok && k < frames.size(); ++k) {
      const int d = k + 1 == frames.size() ? delay_cs * 6 : delay_cs;  // linger on the last frame
      const unsigned char gce[4] = {0, static_cast<unsigned char>(d & 0xff),
                                    static_cast<unsigned char>(d >> 8), 0};
      ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, gce) == GIF_OK &&
           EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_OK;
      for (int y = 0; ok && y < h; ++y) {
        for (int x = 0; x < w; ++x)
          line[static_cast<std::size_t>(x)] =
              palette_index(&frames[k].data[(static_cast<std::size_t>(y) * w + x) * 3]);
        ok = EGifPutLine(gif, line.data(), w) == GIF_OK;
      }
    }
    GifFreeMapObject(map);
    if (EGifCloseFile(gif, &err) != GIF_OK || !ok) throw Error(path, "giflib failed to write");
  });
}

}  // namespace gridnbv
