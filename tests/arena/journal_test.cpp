// The tournament journal (arena/batch/journal.h): canonical lines, torn tails
// ignored and cut off on resume, malformed and duplicate lines named, spec checks, merge of
// shards byte for byte, in-order appending of out-of-order results, and a real SIGKILL test.
#include "arena/batch/journal.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/arena/temp_dir.h"

namespace arena {
namespace {

using testing::contains;
using testing::read_file;
using testing::TempDir;
namespace fs = std::filesystem;

JournalHeader make_header(std::string digest = "abc123", Json fields = Json::object()) {
  JournalHeader header;
  header.spec_digest = std::move(digest);
  header.fields = std::move(fields);
  return header;
}

// A match result as a tournament would record it.
Json match_entry(std::int64_t index) {
  Json entry = Json::object();
  entry["key"] = "cmdragons|wall|yellow|seed=" + std::to_string(index);
  entry["index"] = index;
  entry["goals"] = Json{{"yellow", index % 3}, {"blue", 1}};
  return entry;
}

std::size_t file_count(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// Writes a journal with the given entries through a writer that is closed on return.
void write_journal(const fs::path& path, const JournalHeader& header,
                   const std::vector<std::int64_t>& indices) {
  Result<JournalWriter> opened = JournalWriter::open(path, header);
  ASSERT_TRUE(opened.ok()) << opened.error().what();
  for (std::int64_t i : indices) {
    const Result<int> line = opened.value().append(match_entry(i));
    ASSERT_TRUE(line.ok()) << line.error().what();
  }
}

const std::string kHeaderLine =
    R"({"format":"stp-arena-journal","version":1,"spec_digest":"abc123"})"
    "\n";

TEST(JournalTest, RoundTripWritesCanonicalLinesAndReadsThemBack) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  EXPECT_EQ(path.filename(), "results.jsonl");
  {
    Json fields = Json::object();
    fields["rounds"] = 2;
    fields["name"] = "cup";
    Result<JournalWriter> opened = JournalWriter::open(path, make_header("abc123", fields));
    ASSERT_TRUE(opened.ok()) << opened.error().what();
    JournalWriter& writer = opened.value();
    // Keys given out of order at every depth; the line has them sorted.
    Json entry = Json::object();
    entry["z"] = 1;
    entry["key"] = "b";
    entry["index"] = 3;
    entry["a"] = Json::object();
    entry["a"]["y"] = 2;
    entry["a"]["b"] = Json::array({1, Json{{"d", 1}, {"c", 2}}});
    const Result<int> first = writer.append(entry);
    ASSERT_TRUE(first.ok()) << first.error().what();
    EXPECT_EQ(first.value(), 2);
    const Result<int> second = writer.append(Json{{"key", "a"}, {"index", 1}});
    ASSERT_TRUE(second.ok()) << second.error().what();
    EXPECT_EQ(second.value(), 3);
  }
  const std::string expected =
      R"({"format":"stp-arena-journal","version":1,"spec_digest":"abc123","name":"cup","rounds":2})"
      "\n"
      R"({"a":{"b":[1,{"c":2,"d":1}],"y":2},"index":3,"key":"b","z":1})"
      "\n"
      R"({"index":1,"key":"a"})"
      "\n";
  EXPECT_EQ(read_file(path), expected);

  const Result<Journal> read = read_journal(path);
  ASSERT_TRUE(read.ok()) << read.error().what();
  const Journal& journal = read.value();
  EXPECT_EQ(journal.header.spec_digest, "abc123");
  EXPECT_EQ(journal.header.fields, (Json{{"name", "cup"}, {"rounds", 2}}));
  ASSERT_EQ(journal.entries.size(), 2u);
  EXPECT_EQ(journal.entries[0].line, 2);
  EXPECT_EQ(journal.entries[0].index, 3);
  EXPECT_EQ(journal.entries[0].key, "b");
  EXPECT_EQ(journal.entries[0].value["a"]["b"][1]["c"], 2);
  EXPECT_EQ(journal.entries[1].line, 3);
  EXPECT_EQ(journal.entries[1].index, 1);
  EXPECT_EQ(journal.entries[1].key, "a");
  EXPECT_FALSE(journal.torn());
  EXPECT_EQ(journal.complete_bytes, expected.size());
}

TEST(JournalWriterTest, ReopeningListsRecordedMatchesAndAppendsAfterThem) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  write_journal(path, make_header(), {0, 1});
  Result<JournalWriter> opened = JournalWriter::open(path, make_header());
  ASSERT_TRUE(opened.ok()) << opened.error().what();
  JournalWriter& writer = opened.value();
  EXPECT_TRUE(writer.contains("cmdragons|wall|yellow|seed=0"));
  EXPECT_TRUE(writer.contains("cmdragons|wall|yellow|seed=1"));
  EXPECT_FALSE(writer.contains("cmdragons|wall|yellow|seed=2"));
  EXPECT_EQ(writer.indices(), (std::set<std::int64_t>{0, 1}));
  EXPECT_EQ(writer.truncated_bytes(), 0u);
  const Result<int> line = writer.append(match_entry(2));
  ASSERT_TRUE(line.ok()) << line.error().what();
  EXPECT_EQ(line.value(), 4);  // header, two resumed entries, this one

  const Result<Journal> read = read_journal(path);
  ASSERT_TRUE(read.ok()) << read.error().what();
  ASSERT_EQ(read.value().entries.size(), 3u);
  EXPECT_EQ(read.value().entries[2].index, 2);
}

TEST(JournalWriterTest, RefusesARecordedKeyOrIndexAndBadEntriesWithoutWriting) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  Result<JournalWriter> opened = JournalWriter::open(path, make_header());
  ASSERT_TRUE(opened.ok()) << opened.error().what();
  JournalWriter& writer = opened.value();
  ASSERT_TRUE(writer.append(match_entry(0)).ok());
  const std::string before = read_file(path);

  Json same_key = match_entry(0);
  same_key["index"] = 9;
  const Result<int> key = writer.append(same_key);
  ASSERT_FALSE(key.ok());
  EXPECT_PRED2(contains, key.error().what(), "key 'cmdragons|wall|yellow|seed=0'");
  Json same_index = match_entry(0);
  same_index["key"] = "other";
  const Result<int> index = writer.append(same_index);
  ASSERT_FALSE(index.ok());
  EXPECT_PRED2(contains, index.error().what(), "index 0 is already recorded");
  const Result<int> no_key = writer.append(Json{{"index", 4}});
  ASSERT_FALSE(no_key.ok());
  EXPECT_PRED2(contains, no_key.error().what(), "key 'key': missing");
  const Result<int> negative = writer.append(Json{{"index", -1}, {"key", "x"}});
  ASSERT_FALSE(negative.ok());
  EXPECT_PRED2(contains, negative.error().what(), "expected an integer >= 0");
  const Result<int> fraction = writer.append(Json{{"index", 1.5}, {"key", "x"}});
  ASSERT_FALSE(fraction.ok());
  const Result<int> bad_utf8 = writer.append(Json{{"index", 5}, {"key", "\xff"}});
  ASSERT_FALSE(bad_utf8.ok());
  EXPECT_PRED2(contains, bad_utf8.error().what(), "cannot write a journal line");
  EXPECT_EQ(read_file(path), before);
  // The refusals recorded nothing: index 1 and a new key still go in.
  const Result<int> next = writer.append(match_entry(1));
  ASSERT_TRUE(next.ok()) << next.error().what();
  EXPECT_EQ(next.value(), 3);
}

TEST(JournalTest, TornTailOfEveryLengthIsIgnoredAndCutOffOnReopen) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  write_journal(path, make_header(), {0, 1});
  const std::string full = read_file(path);
  const std::size_t last_begin = full.rfind('\n', full.size() - 2) + 1;
  const std::size_t last_size = full.size() - last_begin;  // with its '\n'
  ASSERT_GT(last_size, 10u);

  // Every strict prefix of the last line, down to its first byte; at last_size - 1 the line is
  // valid JSON without its '\n', which is still torn (the write did not finish).
  for (std::size_t kept = 1; kept < last_size; ++kept) {
    SCOPED_TRACE("kept " + std::to_string(kept) + " bytes of the last line");
    dir.write("results.jsonl", full.substr(0, last_begin + kept));
    const Result<Journal> read = read_journal(path);
    ASSERT_TRUE(read.ok()) << read.error().what();
    ASSERT_EQ(read.value().entries.size(), 1u);
    EXPECT_EQ(read.value().torn_bytes, kept);
    EXPECT_EQ(read.value().complete_bytes, last_begin);

    Result<JournalWriter> opened = JournalWriter::open(path, make_header());
    ASSERT_TRUE(opened.ok()) << opened.error().what();
    EXPECT_EQ(opened.value().truncated_bytes(), kept);
    EXPECT_EQ(fs::file_size(path), last_begin);
    EXPECT_FALSE(opened.value().contains(match_entry(1)["key"].get<std::string>()));
    const Result<int> line = opened.value().append(match_entry(1));
    ASSERT_TRUE(line.ok()) << line.error().what();
    EXPECT_EQ(read_file(path), full);
  }

  // Lines that end in '\n' but are not JSON, at the very end, are torn too.
  for (const std::string& tail :
       {std::string("\n"), std::string(R"({"index":1,"ke)") + "\n", std::string(4, '\0') + "\n"}) {
    dir.write("results.jsonl", full.substr(0, last_begin) + tail);
    const Result<Journal> read = read_journal(path);
    ASSERT_TRUE(read.ok()) << read.error().what();
    EXPECT_EQ(read.value().entries.size(), 1u);
    EXPECT_EQ(read.value().torn_bytes, tail.size());
  }
}

TEST(JournalTest, MalformedLineBeforeTheEndNamesFileLineAndColumn) {
  TempDir dir;
  const std::string good1 = R"({"index":0,"key":"a"})";
  const std::string good3 = R"({"index":2,"key":"c"})";
  // Column 21 is the 'o' of oops, where the syntax breaks.
  const fs::path path =
      dir.write("results.jsonl",
                kHeaderLine + good1 + "\n" + R"({"index": 1, "key": oops})" + "\n" + good3 + "\n");
  const Result<Journal> read = read_journal(path);
  ASSERT_FALSE(read.ok());
  EXPECT_PRED2(contains, read.error().what(), path.string() + ":3:21: ");

  // Valid JSON that is not an entry is malformed wherever it is, the last line included.
  const fs::path no_key =
      dir.write("b.jsonl", kHeaderLine + good1 + "\n" + R"({"index":1})" + "\n");
  const Result<Journal> missing = read_journal(no_key);
  ASSERT_FALSE(missing.ok());
  EXPECT_PRED2(contains, missing.error().what(), no_key.string() + ":3: key 'key': missing");

  const fs::path not_journal = dir.write("c.jsonl", R"({"format":"stp-arena-log"})"
                                                    "\n");
  const Result<Journal> other = read_journal(not_journal);
  ASSERT_FALSE(other.ok());
  EXPECT_PRED2(contains, other.error().what(), not_journal.string() + ":1: not a journal");

  const fs::path empty = dir.write("d.jsonl", "");
  EXPECT_FALSE(read_journal(empty).ok());
}

TEST(JournalTest, DuplicateKeyOrIndexNamesBothLines) {
  TempDir dir;
  const fs::path keys = dir.write("results.jsonl", kHeaderLine + R"({"index":0,"key":"a"})" + "\n" +
                                                       R"({"index":1,"key":"b"})" + "\n" +
                                                       R"({"index":2,"key":"a"})" + "\n");
  const Result<Journal> read = read_journal(keys);
  ASSERT_FALSE(read.ok());
  EXPECT_PRED2(contains, read.error().what(),
               keys.string() + ":4: key 'a' is already recorded on line 2");

  const fs::path indices = dir.write("b.jsonl", kHeaderLine + R"({"index":0,"key":"a"})" + "\n" +
                                                    R"({"index":0,"key":"b"})" + "\n");
  const Result<Journal> twice = read_journal(indices);
  ASSERT_FALSE(twice.ok());
  EXPECT_PRED2(contains, twice.error().what(),
               indices.string() + ":3: index 0 is already recorded on line 2");
}

TEST(JournalWriterTest, RefusesAnotherSpecOrShardOnReopen) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  write_journal(path, make_header("aaa", Json{{"shard", "1/3"}}), {0});
  const std::string before = read_file(path);

  const Result<JournalWriter> spec =
      JournalWriter::open(path, make_header("bbb", Json{{"shard", "1/3"}}));
  ASSERT_FALSE(spec.ok());
  EXPECT_PRED2(contains, spec.error().what(), "spec_digest aaa, not bbb");
  const Result<JournalWriter> shard =
      JournalWriter::open(path, make_header("aaa", Json{{"shard", "2/3"}}));
  ASSERT_FALSE(shard.ok());
  EXPECT_PRED2(contains, shard.error().what(), "shard \"1/3\", not \"2/3\"");
  EXPECT_EQ(read_file(path), before);

  const Result<JournalWriter> reserved =
      JournalWriter::open(dir.path() / "other.jsonl", make_header("aaa", {{"version", 2}}));
  ASSERT_FALSE(reserved.ok());
  EXPECT_PRED2(contains, reserved.error().what(), "'version' is reserved");
}

TEST(JournalWriterTest, SecondWriterIsLockedOutUntilTheFirstCloses) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  {
    const Result<JournalWriter> first = JournalWriter::open(path, make_header());
    ASSERT_TRUE(first.ok()) << first.error().what();
    const Result<JournalWriter> second = JournalWriter::open(path, make_header());
    ASSERT_FALSE(second.ok());
    EXPECT_PRED2(contains, second.error().what(), "another run is writing this journal");
  }
  EXPECT_TRUE(JournalWriter::open(path, make_header()).ok());
}

TEST(JournalMergeTest, ThreeShardsMergeIntoTheSingleJournalByteForByte) {
  TempDir dir;
  const fs::path single = dir.path() / "single.jsonl";
  write_journal(single, make_header("abc123", Json{{"name", "cup"}}), {0, 1, 2, 3, 4, 5, 6, 7});
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(dir.path() / ("shard" + std::to_string(k) + ".jsonl"));
    std::vector<std::int64_t> mine;  // shard k plays i % 3 == k - 1, here finished backwards
    for (std::int64_t i = 7; i >= 0; --i) {
      if (i % 3 == k - 1) mine.push_back(i);
    }
    const std::string shard = std::to_string(k) + "/3";
    write_journal(shards.back(), make_header("abc123", Json{{"shard", shard}, {"name", "cup"}}),
                  mine);
  }
  const fs::path output = dir.path() / "merged.jsonl";
  const Result<Journal> merged = merge_journals(shards, output);
  ASSERT_TRUE(merged.ok()) << merged.error().what();
  EXPECT_EQ(read_file(output), read_file(single));
  ASSERT_EQ(merged.value().entries.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(merged.value().entries[i].index, static_cast<std::int64_t>(i));
    EXPECT_EQ(merged.value().entries[i].line, static_cast<int>(i) + 2);
  }
  EXPECT_EQ(merged.value().header.fields, (Json{{"name", "cup"}}));
  EXPECT_EQ(file_count(dir.path()), 5u);  // single, three shards, merged: no temporary left
}

TEST(JournalMergeTest, RefusesAnIncompleteShardSetUnlessPartial) {
  TempDir dir;
  const auto shard = [&](int k, int n) {
    std::string name = std::to_string(k);  // "1/2" (GCC 12 warns falsely on "s" + string)
    name += '/';
    name += std::to_string(n);
    const fs::path path = dir.path() / (std::to_string(k) + "_of_" + std::to_string(n));
    std::vector<std::int64_t> mine;
    for (std::int64_t i = 0; i < 6; ++i) {
      if (i % n == k - 1) mine.push_back(i);
    }
    write_journal(path, make_header("abc123", Json{{"shard", name}}), mine);
    return path;
  };
  const fs::path one_of_two = shard(1, 2);
  const fs::path two_of_three = shard(2, 3);
  const fs::path output = dir.path() / "merged.jsonl";

  const std::vector<fs::path> alone{one_of_two};
  const Result<Journal> refused = merge_journals(alone, output);
  ASSERT_FALSE(refused.ok());
  EXPECT_PRED2(contains, refused.error().what(), "shards 2/2 are missing");
  EXPECT_PRED2(contains, refused.error().what(), "--partial");
  EXPECT_FALSE(fs::exists(output));

  const std::vector<fs::path> mixed{one_of_two, two_of_three};
  const Result<Journal> other_n = merge_journals(mixed, output);
  ASSERT_FALSE(other_n.ok());
  EXPECT_PRED2(
      contains, other_n.error().what(),
      two_of_three.string() + ": is shard 2/3, but " + one_of_two.string() + " is a shard of 2");

  const std::vector<fs::path> twice{one_of_two, one_of_two};
  EXPECT_FALSE(merge_journals(twice, output).ok());

  const Result<Journal> partial = merge_journals(alone, output, /*partial=*/true);
  ASSERT_TRUE(partial.ok()) << partial.error().what();
  EXPECT_EQ(partial.value().entries.size(), 3u);
}

TEST(JournalMergeTest, RefusesAKeyInTwoShardsAndLeavesNoOutput) {
  TempDir dir;
  const fs::path a = dir.path() / "a.jsonl";
  const fs::path b = dir.path() / "b.jsonl";
  write_journal(a, make_header(), {0, 1});
  {
    Result<JournalWriter> opened = JournalWriter::open(b, make_header());
    ASSERT_TRUE(opened.ok());
    ASSERT_TRUE(opened.value().append(match_entry(2)).ok());
    Json again = match_entry(1);
    again["index"] = 3;  // the same match under another index
    ASSERT_TRUE(opened.value().append(again).ok());
  }
  const fs::path output = dir.path() / "merged.jsonl";
  const std::vector<fs::path> inputs{a, b};
  const Result<Journal> merged = merge_journals(inputs, output, /*partial=*/true);
  ASSERT_FALSE(merged.ok());
  EXPECT_PRED2(contains, merged.error().what(),
               "key 'cmdragons|wall|yellow|seed=1' is in both " + a.string() + " (line 3) and " +
                   b.string() + " (line 3)");
  EXPECT_FALSE(fs::exists(output));
  EXPECT_EQ(file_count(dir.path()), 2u);
}

TEST(JournalMergeTest, RefusesAnotherSpecOrHeaderAndNamesTheFile) {
  TempDir dir;
  const fs::path a = dir.path() / "a.jsonl";
  const fs::path b = dir.path() / "b.jsonl";
  const fs::path c = dir.path() / "c.jsonl";
  write_journal(a, make_header("abc123", Json{{"name", "cup"}, {"shard", "1/2"}}), {0});
  write_journal(b, make_header("fff000", Json{{"name", "cup"}, {"shard", "2/2"}}), {1});
  write_journal(c, make_header("abc123", Json{{"name", "league"}, {"shard", "2/2"}}), {1});
  const fs::path output = dir.path() / "merged.jsonl";

  const std::vector<fs::path> specs{a, b};
  const Result<Journal> spec = merge_journals(specs, output);
  ASSERT_FALSE(spec.ok());
  EXPECT_PRED2(contains, spec.error().what(),
               b.string() + ": spec_digest fff000 differs from abc123 in " + a.string());
  const std::vector<fs::path> names{a, c};
  const Result<Journal> name = merge_journals(names, output);
  ASSERT_FALSE(name.ok());
  EXPECT_PRED2(contains, name.error().what(), c.string() + ": header field 'name' differs");
  EXPECT_FALSE(fs::exists(output));
  EXPECT_EQ(file_count(dir.path()), 3u);
}

TEST(OrderedAppenderTest, WritesInIndexOrderWhateverTheArrivalOrder) {
  TempDir dir;
  const std::vector<std::int64_t> expected{7, 0, 3, 5, 2};  // appended as 0, 2, 3, 5, 7
  const fs::path reference = dir.path() / "reference.jsonl";
  write_journal(reference, make_header(), {0, 2, 3, 5, 7});

  struct Arrival {
    std::vector<std::int64_t> order;
    std::vector<std::size_t> appended;  // lines written by each offer
    std::vector<std::size_t> held;      // held after each offer
  };
  const std::vector<Arrival> arrivals{
      {{0, 2, 3, 5, 7}, {1, 1, 1, 1, 1}, {0, 0, 0, 0, 0}},
      {{7, 5, 3, 2, 0}, {0, 0, 0, 0, 5}, {1, 2, 3, 4, 0}},
      {{2, 0, 5, 3, 7}, {0, 2, 0, 2, 1}, {1, 0, 1, 0, 0}},
      {{3, 7, 0, 2, 5}, {0, 0, 1, 2, 2}, {1, 2, 2, 1, 0}},
  };
  for (std::size_t a = 0; a < arrivals.size(); ++a) {
    SCOPED_TRACE("arrival order " + std::to_string(a));
    const fs::path path = dir.path() / ("run" + std::to_string(a) + ".jsonl");
    Result<JournalWriter> opened = JournalWriter::open(path, make_header());
    ASSERT_TRUE(opened.ok()) << opened.error().what();
    OrderedAppender appender(opened.value(), expected);
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_FALSE(appender.finished());
      const Result<std::size_t> offered = appender.offer(match_entry(arrivals[a].order[i]));
      ASSERT_TRUE(offered.ok()) << offered.error().what();
      EXPECT_EQ(offered.value(), arrivals[a].appended[i]) << "offer " << i;
      EXPECT_EQ(appender.held(), arrivals[a].held[i]) << "offer " << i;
    }
    EXPECT_TRUE(appender.finished());
    EXPECT_EQ(read_file(path), read_file(reference));
  }
}

TEST(OrderedAppenderTest, RefusesUnexpectedAndRepeatedIndicesAndSkipsRecordedOnes) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  write_journal(path, make_header(), {0});  // a resumed run: match 0 is recorded
  Result<JournalWriter> opened = JournalWriter::open(path, make_header());
  ASSERT_TRUE(opened.ok()) << opened.error().what();
  OrderedAppender appender(opened.value(), {0, 1, 2, 3});

  const Result<std::size_t> unexpected = appender.offer(match_entry(5));
  ASSERT_FALSE(unexpected.ok());
  EXPECT_PRED2(contains, unexpected.error().what(), "index 5 is not expected");
  const Result<std::size_t> recorded = appender.offer(match_entry(0));
  ASSERT_FALSE(recorded.ok());
  EXPECT_PRED2(contains, recorded.error().what(), "index 0 is not expected");

  ASSERT_TRUE(appender.offer(match_entry(2)).ok());
  const Result<std::size_t> held_twice = appender.offer(match_entry(2));
  ASSERT_FALSE(held_twice.ok());
  EXPECT_PRED2(contains, held_twice.error().what(), "index 2 was offered twice");
  const Result<std::size_t> first = appender.offer(match_entry(1));  // 1 is next after 0
  ASSERT_TRUE(first.ok()) << first.error().what();
  EXPECT_EQ(first.value(), 2u);
  const Result<std::size_t> written_twice = appender.offer(match_entry(1));
  ASSERT_FALSE(written_twice.ok());
  EXPECT_PRED2(contains, written_twice.error().what(), "index 1 was offered twice");
  EXPECT_FALSE(appender.finished());
  EXPECT_EQ(opened.value().indices(), (std::set<std::int64_t>{0, 1, 2}));
}

// A large payload makes each write(2) long enough for SIGKILL to land inside some of them.
constexpr std::size_t kPayloadBytes = 256 * 1024;
constexpr std::int64_t kMaxCrashEntries = 64;

Json crash_entry(std::int64_t index) {
  return Json{{"index", index},
              {"key", "crash|" + std::to_string(index)},
              {"payload", std::string(kPayloadBytes, static_cast<char>('a' + index % 26))}};
}

TEST(JournalCrashTest, SigkillDuringAppendsLeavesOnlyCompleteEntriesAndResumes) {
  TempDir dir;
  const fs::path path = journal_path(dir.path());
  // Created up front, so that the kills land in the appends rather than in creating the file.
  write_journal(path, make_header(), {});
  std::int64_t recorded = 0;
  int torn_kills = 0;
  for (const int delay_us : {0, 200, 600, 1500, 3000, 5000}) {
    SCOPED_TRACE("killed " + std::to_string(delay_us) + " us after the first append began");
    const std::uintmax_t size_before = fs::file_size(path);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // The child resumes the journal (cutting off what the last kill tore) and appends until
      // it is killed; _exit skips the test framework's exit handlers.
      Result<JournalWriter> opened = JournalWriter::open(path, make_header());
      if (!opened.ok()) ::_exit(3);
      JournalWriter& writer = opened.value();
      for (auto i = static_cast<std::int64_t>(writer.indices().size()); i < kMaxCrashEntries; ++i) {
        if (!writer.append(crash_entry(i)).ok()) ::_exit(4);
      }
      ::_exit(0);
    }
    // The file grows past its old end once the child's first line is being written.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (fs::file_size(path) <= size_before && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "the child failed with status " << status;

    const Result<Journal> read = read_journal(path);
    ASSERT_TRUE(read.ok()) << read.error().what();
    const std::vector<JournalEntry>& entries = read.value().entries;
    ASSERT_GE(static_cast<std::int64_t>(entries.size()), recorded);  // nothing lost
    for (std::size_t i = 0; i < entries.size(); ++i) {
      ASSERT_EQ(entries[i].index, static_cast<std::int64_t>(i));
      ASSERT_EQ(entries[i].value, crash_entry(entries[i].index)) << "entry " << i;
    }
    recorded = static_cast<std::int64_t>(entries.size());
    if (read.value().torn()) ++torn_kills;
  }
  // How often a kill landed inside a write; not asserted, since it depends on the machine.
  RecordProperty("torn_kills", torn_kills);
  RecordProperty("recorded", static_cast<int>(recorded));

  // The parent resumes after the last kill and appends one more, complete, entry.
  {
    Result<JournalWriter> opened = JournalWriter::open(path, make_header());
    ASSERT_TRUE(opened.ok()) << opened.error().what();
    EXPECT_EQ(static_cast<std::int64_t>(opened.value().indices().size()), recorded);
    ASSERT_LT(recorded, kMaxCrashEntries);
    ASSERT_TRUE(opened.value().append(crash_entry(recorded)).ok());
    ++recorded;
  }
  const Result<Journal> read = read_journal(path);
  ASSERT_TRUE(read.ok()) << read.error().what();
  EXPECT_FALSE(read.value().torn());
  EXPECT_EQ(static_cast<std::int64_t>(read.value().entries.size()), recorded);
  EXPECT_EQ(read.value().entries.back().value, crash_entry(recorded - 1));
}

}  // namespace
}  // namespace arena
