// Streaming zstd compression; see zstd_compressor.h.
#include "arena/log/zstd_compressor.h"

#include <zstd.h>

#include <stdexcept>

namespace arena {

struct ZstdCompressor::Context {
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ~Context() { ZSTD_freeCCtx(cctx); }
};

namespace {

// Runs the compressor over `bytes` with `mode` until it has taken them all (and, for
// ZSTD_e_end, written the whole end of the frame).
void run(ZSTD_CCtx* cctx, std::string_view bytes, ZSTD_EndDirective mode, std::string& out) {
  ZSTD_inBuffer in{bytes.data(), bytes.size(), 0};
  const std::size_t chunk = ZSTD_CStreamOutSize();
  while (true) {
    const std::size_t start = out.size();
    out.resize(start + chunk);
    ZSTD_outBuffer o{out.data() + start, chunk, 0};
    const std::size_t left = ZSTD_compressStream2(cctx, &o, &in, mode);
    // Only a misuse of the library fails here (memory, parameters): not an input problem.
    if (ZSTD_isError(left)) throw std::runtime_error(ZSTD_getErrorName(left));
    out.resize(start + o.pos);
    const bool done = mode == ZSTD_e_end ? left == 0 : in.pos == in.size;
    if (done) return;
  }
}

}  // namespace

ZstdCompressor::ZstdCompressor(int level) : context_(std::make_unique<Context>()) {
  if (context_->cctx == nullptr) throw std::runtime_error("zstd: cannot create a compressor");
  ZSTD_CCtx_setParameter(context_->cctx, ZSTD_c_compressionLevel, level);
  ZSTD_CCtx_setParameter(context_->cctx, ZSTD_c_checksumFlag, 1);
}

ZstdCompressor::~ZstdCompressor() = default;

void ZstdCompressor::compress(std::string_view bytes, std::string& out) {
  run(context_->cctx, bytes, ZSTD_e_continue, out);
}

void ZstdCompressor::finish(std::string& out) {
  run(context_->cctx, {}, ZSTD_e_end, out);
}

}  // namespace arena
