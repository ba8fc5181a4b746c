#include "gridnbv/io/gif.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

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

GifFileType* as_gif(void* p) { return static_cast<GifFileType*>(p); }

}  // namespace

GifWriter::GifWriter(std::string path, int width, int height, int delay_cs)
    : path_(std::move(path)), w_(width), h_(height), delay_cs_(delay_cs) {
  if (w_ <= 0 || h_ <= 0 || w_ > 65535 || h_ > 65535)
    throw Error(path_, "a GIF frame must be 1 to 65535 pixels a side");
  tmp_ = temp_path_for(path_);
  // giflib's EGifOpenFileName creates 0600; outputs are 0666 less the umask.
  const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw Error(path_, "cannot open for writing");
  int err = 0;
  GifFileType* gif = EGifOpenFileHandle(fd, &err);
  if (!gif) {
    ::close(fd);
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    throw Error(path_, std::string("cannot open: ") + GifErrorString(err));
  }
  gif_ = gif;
  EGifSetGifVersion(gif, true);  // GIF89a: the frame delays and the loop are 89a extensions
  GifColorType colors[256];
  for (int i = 0; i < 216; ++i)
    colors[i] = {static_cast<GifByteType>(i / 36 * 51), static_cast<GifByteType>(i / 6 % 6 * 51),
                 static_cast<GifByteType>(i % 6 * 51)};
  for (int i = 0; i < 40; ++i) {
    const auto v = static_cast<GifByteType>(i * 255 / 39);
    colors[216 + i] = {v, v, v};
  }
  ColorMapObject* map = GifMakeMapObject(256, colors);
  ok_ = EGifPutScreenDesc(gif, w_, h_, 8, 0, map) == GIF_OK;
  GifFreeMapObject(map);
  // Loop forever (NETSCAPE2.0 application extension).
  const unsigned char loop[3] = {1, 0, 0};
  ok_ = ok_ && EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
        EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_OK &&
        EGifPutExtensionBlock(gif, 3, loop) == GIF_OK && EGifPutExtensionTrailer(gif) == GIF_OK;
}

GifWriter::~GifWriter() {
  if (!gif_) return;
  int err = 0;
  EGifCloseFile(as_gif(gif_), &err);
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void GifWriter::put(int delay_cs) {
  GifFileType* gif = as_gif(gif_);
  const unsigned char gce[4] = {0, static_cast<unsigned char>(delay_cs & 0xff),
                                static_cast<unsigned char>(delay_cs >> 8), 0};
  ok_ = ok_ && EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, gce) == GIF_OK &&
        EGifPutImageDesc(gif, 0, 0, w_, h_, false, nullptr) == GIF_OK;
  for (int y = 0; ok_ && y < h_; ++y)
    ok_ = EGifPutLine(gif, &pending_[static_cast<std::size_t>(y) * w_], w_) == GIF_OK;
}

void GifWriter::add(const ImageRgb& f) {
  if (!gif_) throw Error(path_, "the animation is finished");
  if (f.width != w_ || f.height != h_) throw Error(path_, "frames differ in size");
  if (frames_ > 0) put(delay_cs_);
  pending_.resize(static_cast<std::size_t>(w_) * h_);
  for (std::size_t i = 0; i < pending_.size(); ++i) pending_[i] = palette_index(&f.data[i * 3]);
  ++frames_;
}

void GifWriter::finish() {
  if (!gif_) throw Error(path_, "the animation is finished");
  if (frames_ == 0) throw Error(path_, "no frames");
  put(std::min(65535, delay_cs_ * 6));  // linger on the last frame
  int err = 0;
  const bool closed = EGifCloseFile(as_gif(gif_), &err) == GIF_OK;
  gif_ = nullptr;
  if (!closed || !ok_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    throw Error(path_, "giflib failed to write");
  }
  commit_temp_file(tmp_, path_);
}

void write_gif(const std::string& path, const std::vector<ImageRgb>& frames, int delay_cs) {
  if (frames.empty()) throw Error(path, "no frames");
  GifWriter w(path, frames.front().width, frames.front().height, delay_cs);
  for (const auto& f : frames) w.add(f);
  w.finish();
}

}  // namespace gridnbv
