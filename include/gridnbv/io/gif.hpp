#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

// An animated GIF (giflib) written frame by frame, so that a long mission's animation is never
// held whole: equally sized frames, `delay_cs` hundredths of a second each (the last lingers six
// times as long), a fixed 256-colour palette (a 6x6x6 cube and 40 greys), looping. The file
// appears at `path` only when finish() returns (written beside it, then renamed); a writer
// destroyed unfinished leaves nothing. Files are created 0666 less the umask, as any output.
class GifWriter {
 public:
  GifWriter(std::string path, int width, int height, int delay_cs = 50);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void add(const ImageRgb& frame);  // throws Error(path) for a frame of another size
  void finish();                    // throws Error(path) without a frame, or when giflib fails

 private:
  void put(int delay_cs);

  std::string path_, tmp_;
  int w_, h_, delay_cs_;
  void* gif_ = nullptr;                // GifFileType
  std::vector<std::uint8_t> pending_;  // the last frame, palette indices, until the next comes
  int frames_ = 0;
  bool ok_ = true;
};

// All frames at once, through GifWriter.
void write_gif(const std::string& path, const std::vector<ImageRgb>& frames, int delay_cs = 50);

}  // namespace gridnbv
