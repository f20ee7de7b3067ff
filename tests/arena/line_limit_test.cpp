// The line length limit of logs and journals (arena/io/line_limit.h): read_line reads what
// std::getline reads, a line of the limit passes and a longer one is an error naming the file,
// the line and the limit after reading no more than a chunk past the limit (an endless line
// ends); every reader of logs (render, view, export-ssl, coverage) and the journal reader refuse
// such a line with exit code 2, plain or zstd-compressed.
#include "arena/io/line_limit.h"

#include <gtest/gtest.h>

#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "arena/batch/journal.h"
#include "arena/io/json_reader.h"
#include "arena/log/log_sink.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using testing::contains;
using testing::Outcome;
using testing::quoted;
using testing::run_arena;
using testing::TempDir;

std::vector<std::string> lines_of(const std::string& text, std::size_t limit) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line;
       read_line(in, line, "T", static_cast<std::int64_t>(lines.size()) + 1, limit);) {
    lines.push_back(line);
  }
  EXPECT_FALSE(in.bad());
  return lines;
}

std::vector<std::string> getlines_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// An endless line: 'x' for ever, counting what was read.
class EndlessLine : public std::streambuf {
 public:
  std::size_t taken() const { return taken_; }

 protected:
  int_type underflow() override {
    buffer_.assign(4096, 'x');
    taken_ += buffer_.size();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
    return traits_type::to_int_type('x');
  }

 private:
  std::string buffer_;
  std::size_t taken_ = 0;
};

TEST(LineLimitTest, ReadsWhatGetlineReadsAroundTheChunkSize) {
  // Lines on both sides of one and two 16 KiB chunks, empty lines, a last line without '\n'.
  std::string text;
  for (const std::size_t n : {0, 1, 16382, 16383, 16384, 16385, 0, 32766, 32767, 32768, 5}) {
    text += std::string(n, static_cast<char>('a' + n % 26)) + "\n";
  }
  EXPECT_EQ(lines_of(text, kMaxLineBytes), getlines_of(text));
  EXPECT_EQ(lines_of(text + "tail", kMaxLineBytes), getlines_of(text + "tail"));
  EXPECT_EQ(lines_of(std::string(40000, 'q'), kMaxLineBytes), getlines_of(std::string(40000, 'q')));
  EXPECT_TRUE(lines_of("", kMaxLineBytes).empty());
  EXPECT_EQ(lines_of("\n", kMaxLineBytes), std::vector<std::string>{""});
}

TEST(LineLimitTest, ALineOfTheLimitPassesAndALongerOneNamesFileLineAndLimit) {
  const std::size_t limit = 40000;
  EXPECT_EQ(lines_of("a\n" + std::string(limit, 'b') + "\nc", limit).size(), 3u);
  try {
    lines_of("a\n" + std::string(limit + 1, 'b') + "\nc", limit);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "T:2: the line is longer than the limit of 40000 bytes");
  }
  EXPECT_EQ(line_too_long(), "the line is longer than the limit of 1048576 bytes (1 MiB)");
}

TEST(LineLimitTest, AnEndlessLineEndsAfterTheLimitAndOneChunk) {
  EndlessLine endless;
  std::istream in(&endless);
  std::string line;
  EXPECT_THROW(read_line(in, line, "endless", 1), InputError);
  EXPECT_LE(endless.taken(), kMaxLineBytes + (1 << 14) + 4096);
  EXPECT_LE(line.size(), kMaxLineBytes + (1 << 14));
}

TEST(LineLimitTest, TheJournalReaderRefusesALongLineAndALongTornTail) {
  const std::string header = R"({"format":"stp-arena-journal","version":1,"spec_digest":"d"})"
                             "\n";
  const std::string longer(kMaxLineBytes + 1, 'x');
  const Result<Journal> line = parse_journal(header + longer + "\n", "J");
  ASSERT_FALSE(line.ok());
  EXPECT_EQ(std::string(line.error().what()), "J:2: " + line_too_long());
  const Result<Journal> torn = parse_journal(header + longer, "J");
  ASSERT_FALSE(torn.ok());
  EXPECT_EQ(std::string(torn.error().what()), "J:2: " + line_too_long());
}

// A real log (a short scenario's) with one line of the limit plus one byte after its frame
// lines, plain and compressed: every reader of logs exits 2 naming the file, the line and the
// limit.
TEST(LineLimitTest, EveryLogReaderRefusesALongLineInBothForms) {
  const TempDir dir;
  const Outcome made = run_arena(
      "scenario " +
      quoted(std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios/straight_kick.json") +
      " --out " + quoted(dir.path() / "run"));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const std::string text = testing::read_file(dir.path() / "run" / "log.jsonl");
  const std::size_t lines = getlines_of(text).size();
  const std::string bad = text + std::string(kMaxLineBytes + 1, '{') + "\n";
  const std::filesystem::path plain = dir.write("long.jsonl", bad);
  const std::filesystem::path zst = dir.path() / "long.jsonl.zst";
  {
    FileLogSink sink(zst, LogCompression::kZstd);
    sink.write(bad);
    ASSERT_TRUE(sink.close());
  }
  const std::filesystem::path playbook =
      std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/cmdragons/cmdragons.playbook";
  for (const std::filesystem::path& log : {plain, zst}) {
    const std::string why = log.string() + ":" + std::to_string(lines + 1) + ": " + line_too_long();
    for (const std::string& command :
         {"render " + quoted(log) + " --frame 1000000",
          "view " + quoted(log) + " --out " + quoted(dir.path() / "v.html"),
          "export-ssl " + quoted(log) + " --source truth --out " + quoted(dir.path() / "x.log"),
          "coverage " + quoted(playbook) + " --logs " + quoted(log) + " --out " +
              quoted(dir.path() / "c")}) {
      const Outcome o = run_arena(command);
      EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.output;
      EXPECT_PRED2(contains, o.output, "arena: error: " + why) << command;
    }
  }
  // A long header line is refused as such too, before anything else is said of it.
  const std::filesystem::path header =
      dir.write("header.jsonl", std::string(kMaxLineBytes + 1, ' '));
  const Outcome o = run_arena("render " + quoted(header) + " --frame 0");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_PRED2(contains, o.output, "arena: error: " + header.string() + ":1: " + line_too_long());
}

}  // namespace
}  // namespace arena
