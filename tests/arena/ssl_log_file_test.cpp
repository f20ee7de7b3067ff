// The SSL log file (arena/ssl/ssl_log_file.h): the header and big-endian records as the league's
// tools write them, plain and gzip, read back; a file cut short or of another kind is an error
// that names the file.
#include "arena/ssl/ssl_log_file.h"

#include <gtest/gtest.h>

#include "temp_dir.h"

namespace arena::ssl {
namespace {

using testing::contains;
using testing::TempDir;

void write_two(const std::filesystem::path& path) {
  SslLogWriter writer(path);
  writer.write(1'000'000'000, MessageType::kVision2014, std::string("\x0a\x02\x08\x01", 4));
  writer.write(0x0102030405060708, MessageType::kRefbox2013, "");
  writer.close();
  EXPECT_EQ(writer.records(), 2);
}

TEST(SslLogFileTest, HeaderAndRecordsAreBigEndian) {
  TempDir dir;
  write_two(dir.path() / "a.log");
  const std::string bytes = testing::read_file(dir.path() / "a.log");
  ASSERT_EQ(bytes.size(), 16u + 16 + 4 + 16);
  EXPECT_EQ(bytes.substr(0, 12), "SSL_LOG_FILE");
  EXPECT_EQ(bytes.substr(12, 4), std::string("\0\0\0\1", 4));
  // 1e9 ns = 0x3B9ACA00, type 4, size 4.
  EXPECT_EQ(bytes.substr(16, 16), std::string("\0\0\0\0\x3b\x9a\xca\x00\0\0\0\4\0\0\0\4", 16));
  EXPECT_EQ(bytes.substr(36, 8), "\x01\x02\x03\x04\x05\x06\x07\x08");
}

TEST(SslLogFileTest, ReadsBackPlainAndGzip) {
  TempDir dir;
  for (const char* name : {"a.log", "a.log.gz"}) {
    write_two(dir.path() / name);
    SslLogReader reader(dir.path() / name);
    const auto first = reader.next();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->receive_time_ns, 1'000'000'000);
    EXPECT_EQ(first->type, 4);
    EXPECT_EQ(first->message, std::string("\x0a\x02\x08\x01", 4));
    const auto second = reader.next();
    ASSERT_TRUE(second);
    EXPECT_EQ(second->receive_time_ns, 0x0102030405060708);
    EXPECT_EQ(second->type, 3);
    EXPECT_TRUE(second->message.empty());
    EXPECT_FALSE(reader.next());
  }
  // The gzip file is gzip: it starts with the magic bytes 1f 8b.
  EXPECT_EQ(testing::read_file(dir.path() / "a.log.gz").substr(0, 2), "\x1f\x8b");
}

TEST(SslLogFileTest, ARecordCutShortIsAnErrorNamingItsOffset) {
  TempDir dir;
  write_two(dir.path() / "a.log");
  const std::string bytes = testing::read_file(dir.path() / "a.log");
  const auto cut = dir.write("cut.log", bytes.substr(0, 16 + 16 + 2));
  SslLogReader reader(cut);
  try {
    reader.next();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_PRED2(contains, e.what(), "cut.log: record at byte 16: cut short");
  }
}

TEST(SslLogFileTest, AnotherFileIsNotAnSslLog) {
  TempDir dir;
  const auto other = dir.write("log.jsonl", "{\"type\":\"header\"}\n");
  try {
    SslLogReader reader(other);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_PRED2(contains, e.what(), "log.jsonl: not an SSL log file");
  }
}

}  // namespace
}  // namespace arena::ssl
