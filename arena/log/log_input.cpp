// Reading a log plain or compressed; see log_input.h.
#include "arena/log/log_input.h"

#include <zstd.h>

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"

namespace arena {

namespace {

// The first four bytes of every zstd frame (RFC 8878, section 3.1.1), little-endian 0xFD2FB528.
constexpr std::array<unsigned char, 4> kZstdMagic{0x28, 0xB5, 0x2F, 0xFD};

// A read-only stream buffer of the decompressed bytes of a zstd file.
class ZstdInputBuffer : public std::streambuf {
 public:
  explicit ZstdInputBuffer(const std::filesystem::path& path)
      : path_(path.string()),
        file_(path, std::ios::binary),
        dctx_(ZSTD_createDCtx()),
        in_(ZSTD_DStreamInSize()),
        out_(ZSTD_DStreamOutSize()) {}
  ~ZstdInputBuffer() override { ZSTD_freeDCtx(dctx_); }
  ZstdInputBuffer(const ZstdInputBuffer&) = delete;
  ZstdInputBuffer& operator=(const ZstdInputBuffer&) = delete;

  bool is_open() const { return file_.is_open() && dctx_ != nullptr; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    while (true) {
      if (in_pos_ == in_size_ && !refill()) {
        // The file ended: fine between frames, truncation inside one.
        if (frame_open_) fail("the compressed log is truncated (its zstd frame is cut short)");
        return traits_type::eof();
      }
      ZSTD_inBuffer in{in_.data(), in_size_, in_pos_};
      ZSTD_outBuffer out{out_.data(), out_.size(), 0};
      const std::size_t hint = ZSTD_decompressStream(dctx_, &out, &in);
      if (ZSTD_isError(hint))
        fail(std::string("the compressed log is corrupt (zstd: ") + ZSTD_getErrorName(hint) + ")");
      in_pos_ = in.pos;
      frame_open_ = hint != 0;
      if (out.pos > 0) {
        setg(out_.data(), out_.data(), out_.data() + out.pos);
        return traits_type::to_int_type(*gptr());
      }
    }
  }

 private:
  bool refill() {
    file_.read(in_.data(), static_cast<std::streamsize>(in_.size()));
    in_size_ = static_cast<std::size_t>(file_.gcount());
    in_pos_ = 0;
    if (file_.bad()) fail("cannot read the file");
    return in_size_ > 0;
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

  std::string path_;
  std::ifstream file_;
  ZSTD_DCtx* dctx_;
  std::vector<char> in_;
  std::vector<char> out_;
  std::size_t in_size_ = 0;
  std::size_t in_pos_ = 0;
  bool frame_open_ = false;
};

}  // namespace

bool is_zstd_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 4> head{};
  if (!file.read(head.data(), head.size())) return false;
  for (std::size_t i = 0; i < head.size(); ++i)
    if (static_cast<unsigned char>(head[i]) != kZstdMagic[i]) return false;
  return true;
}

LogInput::LogInput(const std::filesystem::path& path)
    : std::istream(nullptr), compressed_(is_zstd_file(path)) {
  bool open = false;
  if (compressed_) {
    auto zstd = std::make_unique<ZstdInputBuffer>(path);
    open = zstd->is_open();
    buffer_ = std::move(zstd);
  } else {
    auto file = std::make_unique<std::filebuf>();
    open = file->open(path, std::ios::in | std::ios::binary) != nullptr;
    buffer_ = std::move(file);
  }
  rdbuf(buffer_.get());
  if (!open) setstate(std::ios::failbit);
  // The zstd buffer's InputError must reach the caller, not only set badbit: std::istream
  // rethrows what its buffer threw when badbit is in exceptions().
  if (compressed_) exceptions(std::ios::badbit);
}

LogInput::~LogInput() = default;

LogInput::LogInput(LogInput&& other) noexcept
    : std::istream(std::move(other)),
      buffer_(std::move(other.buffer_)),
      compressed_(other.compressed_) {
  set_rdbuf(buffer_.get());  // keeps the moved state, which rdbuf() would clear
}

}  // namespace arena
