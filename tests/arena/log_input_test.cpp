// Compressed match logs (arena/log/log_input.h, log_sink.h, log_compression.h): a zstd log
// written by FileLogSink reads back through LogInput as the very bytes of the plain log; the form
// is told by the file's first bytes; a corrupt or truncated compressed log throws InputError
// naming the file.
#include "arena/log/log_input.h"

#include <gtest/gtest.h>

#include <string>

#include "arena/io/json_reader.h"
#include "arena/log/log_sink.h"
#include "temp_dir.h"

namespace arena {
namespace {

using testing::contains;
using testing::TempDir;

// Lines of some kilobytes, a few megabytes in all: several of the sink's batches and of the
// reader's buffers, and an empty line among them.
std::string some_log() {
  std::string text;
  for (int i = 0; i < 2000; ++i) {
    text += "{\"type\":\"frame\",\"tick\":" + std::to_string(i) + ",\"pad\":\"";
    text += std::string(static_cast<std::size_t>(500 + i % 977), static_cast<char>('a' + i % 26));
    text += "\"}\n";
    if (i == 700) text += "\n";
  }
  return text;
}

std::filesystem::path write_log(const std::filesystem::path& path, const std::string& text,
                                LogCompression compression) {
  FileLogSink sink(path, compression);
  // In pieces, as MatchLog hands them over.
  for (std::size_t at = 0; at < text.size(); at += 3001) sink.write(text.substr(at, 3001));
  EXPECT_TRUE(sink.close());
  return path;
}

std::string read_lines(const std::filesystem::path& path) {
  LogInput in(path);
  EXPECT_TRUE(in) << path;
  std::string all;
  for (std::string line; std::getline(in, line);) all += line + "\n";
  return all;
}

TEST(LogInputTest, AZstdLogReadsBackAsThePlainBytes) {
  const TempDir dir;
  const std::string text = some_log();
  const auto plain = write_log(dir.path() / "log.jsonl", text, LogCompression::kNone);
  const auto zst = write_log(dir.path() / "log.jsonl.zst", text, LogCompression::kZstd);
  EXPECT_EQ(testing::read_file(plain), text);
  EXPECT_FALSE(is_zstd_file(plain));
  EXPECT_TRUE(is_zstd_file(zst));
  EXPECT_LT(std::filesystem::file_size(zst) * 10, text.size()) << "the padding compresses well";
  EXPECT_EQ(read_lines(plain), text);
  EXPECT_EQ(read_lines(zst), text);
  EXPECT_TRUE(LogInput(zst).compressed());
  EXPECT_FALSE(LogInput(plain).compressed());
}

TEST(LogInputTest, TheFormIsToldByTheBytesNotTheName) {
  const TempDir dir;
  const std::string text = "{\"type\":\"header\"}\n{\"type\":\"frame\"}\n";
  const auto named_plain = write_log(dir.path() / "a.jsonl", text, LogCompression::kZstd);
  EXPECT_EQ(read_lines(named_plain), text);
  const auto empty = dir.write("empty.jsonl.zst", "");
  LogInput in(empty);
  std::string line;
  EXPECT_FALSE(std::getline(in, line)) << "an empty file is an empty plain log";
  EXPECT_FALSE(LogInput(dir.path() / "absent.jsonl")) << "cannot open: the stream is failed";
}

TEST(LogInputTest, ATruncatedZstdLogThrowsNamingTheFile) {
  const TempDir dir;
  const std::string text = some_log();
  const auto zst = write_log(dir.path() / "log.jsonl.zst", text, LogCompression::kZstd);
  const std::string bytes = testing::read_file(zst);
  for (const std::size_t keep : {std::size_t{4}, bytes.size() / 2, bytes.size() - 1}) {
    const auto cut = dir.write("cut.jsonl.zst", bytes.substr(0, keep));
    try {
      read_lines(cut);
      ADD_FAILURE() << "no error for a log cut to " << keep << " bytes";
    } catch (const InputError& e) {
      EXPECT_PRED2(contains, e.what(), cut.string() + ": the compressed log is truncated");
    }
  }
}

TEST(LogInputTest, ACorruptZstdLogThrowsNamingTheFile) {
  const TempDir dir;
  const auto zst = write_log(dir.path() / "log.jsonl.zst", some_log(), LogCompression::kZstd);
  std::string bytes = testing::read_file(zst);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  const auto bad = dir.write("bad.jsonl.zst", bytes);
  try {
    read_lines(bad);
    ADD_FAILURE() << "no error for a corrupt log";
  } catch (const InputError& e) {
    EXPECT_PRED2(contains, e.what(), bad.string() + ": the compressed log is corrupt (zstd: ");
  }
}

TEST(LogCompressionTest, NamesAndPaths) {
  EXPECT_EQ(log_compression_from("zstd"), LogCompression::kZstd);
  EXPECT_EQ(log_compression_from("none"), LogCompression::kNone);
  EXPECT_EQ(log_compression_from("gzip"), std::nullopt);
  EXPECT_EQ(log_file_path("d/log.jsonl", LogCompression::kZstd), "d/log.jsonl.zst");
  EXPECT_EQ(log_file_path("d/log.jsonl", LogCompression::kNone), "d/log.jsonl");
  EXPECT_EQ(plain_log_path("d/log.jsonl.zst"), "d/log.jsonl");
  EXPECT_EQ(plain_log_path("d/log.jsonl"), "d/log.jsonl");
  const TempDir dir;
  EXPECT_EQ(find_log_file(dir.path() / "log.jsonl"), std::nullopt);
  dir.write("log.jsonl.zst", "x");
  EXPECT_EQ(find_log_file(dir.path() / "log.jsonl"), dir.path() / "log.jsonl.zst");
  dir.write("log.jsonl", "x");
  EXPECT_EQ(find_log_file(dir.path() / "log.jsonl"), dir.path() / "log.jsonl");
}

}  // namespace
}  // namespace arena
