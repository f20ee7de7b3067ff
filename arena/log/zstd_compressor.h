// A streaming zstd compressor over libzstd, for compressed match logs (log_compression.h):
// bytes go in as they are written and come out as one zstd frame with its content checksum,
// so a reader detects a corrupt log as well as a truncated one.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace arena {

class ZstdCompressor {
 public:
  // Level 7, measured on the log of a 2 x 60 s pixel match (26.8 MB): 4.55 MB, against 5.33 MB
  // at zstd's default level 3 and 4.34 MB at level 9, for 0.38 s of CPU against 0.16 s and
  // 0.57 s (the match itself takes about 5 s): the 5 MB for under a tenth of the match.
  explicit ZstdCompressor(int level = 7);
  ~ZstdCompressor();
  ZstdCompressor(const ZstdCompressor&) = delete;
  ZstdCompressor& operator=(const ZstdCompressor&) = delete;

  // Appends the compressed form of `bytes` to `out` (possibly nothing yet: zstd keeps a window).
  void compress(std::string_view bytes, std::string& out);
  // Appends the end of the frame to `out`; compress() must not be called afterwards.
  void finish(std::string& out);

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace arena
