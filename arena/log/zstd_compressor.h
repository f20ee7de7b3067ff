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
  // Level 3 is zstd's default: about 6 to 10 times smaller for match logs at some 200 MB/s.
  explicit ZstdCompressor(int level = 3);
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
