// The `arena` executable: success writes the outputs and exits 0; every class of bad input
// prints "arena: error: ..." naming the file and the key or line:column and exits 2; --help
// exits 0; usage errors exit 2. Runs the real binary (STP_ARENA_BINARY).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "arena/io/json_reader.h"
#include "arena/io/sha256.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::TempDir;

using arena::testing::Outcome;
using arena::testing::quoted;
using arena::testing::run_arena;

constexpr std::string_view kGood = R"({"name": "cli_good", "description": "a rolling ball",
  "duration_s": 0.5, "ball": {"vx": 1}})";

TEST(CliTest, ScenarioRunWritesOutputsAndExitsZero) {
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const auto out = dir.path() / "out";
  const Outcome o = run_arena("scenario " + quoted(file) + " --seed 9 --out " + quoted(out));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_PRED2(contains, o.output, "cli_good");
  EXPECT_PRED2(contains, o.output, "seed 9");
  const Json summary = Json::parse(arena::testing::read_file(out / "summary.json"));
  const std::string digest = sha256_hex(arena::testing::read_file(out / "log.jsonl"));
  EXPECT_EQ(summary.at("log_digest"), digest);
  EXPECT_PRED2(contains, o.output, digest);
  EXPECT_EQ(summary.at("seed"), 9);
}

TEST(CliTest, HelpExitsZero) {
  EXPECT_EQ(run_arena("--help").exit_code, 0);
  const Outcome o = run_arena("scenario --help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_PRED2(contains, o.output, "--seed");
  EXPECT_PRED2(contains, o.output, "--out");
}

TEST(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run_arena("").exit_code, 2);
  EXPECT_EQ(run_arena("scenario").exit_code, 2);
  EXPECT_EQ(run_arena("scenario x.json --bogus").exit_code, 2);
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const Outcome o = run_arena("scenario " + quoted(file) + " --seed -1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_PRED2(contains, o.output, "arena: error: --seed");
}

// One malformed file per class of bad input, and the message it must produce.
struct BadInput {
  const char* name;
  const char* text;
  const char* message;  // after "arena: error: FILE"
};

constexpr BadInput kBadInputs[] = {
    {"syntax", "{\n  \"name\": \"x\",\n  \"duration_s\": 1\n  \"ball\": {}\n}",
     ":4:8: syntax error"},
    {"truncated", "{\"name\": \"x\", \"dura", ":1:20: syntax error"},
    {"unknown_key", R"({"name": "x", "duration_s": 1, "config": {"radio": {"los_rate": 0.1}}})",
     ": key 'config.radio.los_rate': unknown key"},
    {"wrong_type", R"({"name": "x", "duration_s": "1"})", ": key 'duration_s': expected a number"},
    {"invalid_value", R"({"name": "x", "duration_s": 1, "config": {"radio": {"loss_rate": -0.1}}})",
     ": key 'config.radio.loss_rate': must be in [0, 1], got -0.1"},
    {"missing_key", R"({"duration_s": 1})", ": key 'name': missing"},
    {"bad_robot",
     R"({"name": "x", "duration_s": 1, "robots": [{"team": "red", "id": 0, "x": 0, "y": 0}]})",
     ": key 'robots[0].team': expected \"yellow\" or \"blue\""},
    {"bad_event", R"({"name": "x", "duration_s": 1, "events": [{"t": 0.5, "referee": "SS"}]})",
     ": key 'events[0].referee': expected one RefBox character"},
    {"not_an_object", "[]", ": top level: expected an object"},
    {"binary", "\x01\x02\xff", ":1:1: syntax error"},
};

TEST(CliTest, EveryBadInputClassExitsTwoNamingFileAndKey) {
  const TempDir dir;
  for (const BadInput& bad : kBadInputs) {
    const auto file = dir.write(std::string(bad.name) + ".json", bad.text);
    const Outcome o =
        run_arena("scenario " + quoted(file) + " --out " + quoted(dir.path() / "out"));
    EXPECT_EQ(o.exit_code, 2) << bad.name << ": " << o.output;
    EXPECT_PRED2(contains, o.output, "arena: error: " + file.string() + bad.message) << bad.name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << "nothing is written for bad input";
}

TEST(CliTest, MissingFileExitsTwo) {
  const TempDir dir;
  const auto file = dir.path() / "absent.json";
  const Outcome o = run_arena("scenario " + quoted(file));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_PRED2(contains, o.output, "arena: error: " + file.string() + ": cannot open file");
}

TEST(CliTest, UnwritableOutputFolderExitsTwo) {
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const auto blocker = dir.write("blocker", "a file where a folder should be");
  const Outcome o = run_arena("scenario " + quoted(file) + " --out " + quoted(blocker / "out"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_PRED2(contains, o.output, "arena: error: " + (blocker / "out").string());
}

TEST(CliTest, ABadTeamConfigExitsTwoNamingItsFileKeyAndColumn) {
  const TempDir dir;
  const auto team = dir.write("team.json", R"({"tactics": {"2": "defend_line {0 0} {0 0} 100"}})");
  const auto file =
      dir.write("s.json", R"({"name": "x", "duration_s": 1, "teams": {"yellow": "team.json"}})");
  const Outcome o = run_arena("scenario " + quoted(file) + " --out " + quoted(dir.path() / "out"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_PRED2(contains, o.output, "arena: error: " + team.string() + ": key 'tactics.2': column ");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(CliTest, RenderWritesAnSvgOfAFrameOrPrintsIt) {
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const auto out = dir.path() / "out";
  ASSERT_EQ(run_arena("scenario " + quoted(file) + " --out " + quoted(out)).exit_code, 0);
  const auto svg = dir.path() / "frame.svg";
  const Outcome o =
      run_arena("render " + quoted(out / "log.jsonl") + " --frame 3 --out " + quoted(svg));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string text = arena::testing::read_file(svg);
  EXPECT_EQ(text.rfind("<svg ", 0), 0u);
  EXPECT_PRED2(contains, text, "cli_good (seed 1) frame 3: tick 24");
  const Outcome printed = run_arena("render " + quoted(out / "log.jsonl") + " --frame 3");
  EXPECT_EQ(printed.exit_code, 0);
  EXPECT_EQ(printed.output, text) << "without --out the SVG goes to stdout";
}

TEST(CliTest, RenderBadInputExitsTwo) {
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const auto out = dir.path() / "out";
  ASSERT_EQ(run_arena("scenario " + quoted(file) + " --out " + quoted(out)).exit_code, 0);
  const auto log = out / "log.jsonl";
  // 0.5 s at 30 Hz: frame lines 0 to 15.
  const Outcome range = run_arena("render " + quoted(log) + " --frame 16");
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_PRED2(contains, range.output,
               "arena: error: " + log.string() +
                   ": --frame 16 is out of range: the log has 16 frame lines, 0 to 15");
  const Outcome missing = run_arena("render " + quoted(dir.path() / "absent.jsonl") + " --frame 0");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_PRED2(contains, missing.output, "absent.jsonl: cannot open file");
  EXPECT_EQ(run_arena("render " + quoted(log)).exit_code, 2) << "--frame is required";
  EXPECT_EQ(run_arena("render " + quoted(log) + " --frame x").exit_code, 2);
  const Outcome unwritable = run_arena("render " + quoted(log) + " --frame 0 --out " +
                                       quoted(dir.path() / "no" / "such" / "dir.svg"));
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_PRED2(contains, unwritable.output, "arena: error: --out: ");
}

TEST(CliTest, ViewWritesTheReplayPageBesideTheLogOrWhereAsked) {
  const TempDir dir;
  const auto file = dir.write("good.json", kGood);
  const auto out = dir.path() / "out";
  ASSERT_EQ(run_arena("scenario " + quoted(file) + " --out " + quoted(out)).exit_code, 0);
  std::filesystem::remove(out / "view.html");
  const Outcome beside = run_arena("view " + quoted(out / "log.jsonl"));
  EXPECT_EQ(beside.exit_code, 0) << beside.output;
  EXPECT_PRED2(contains, beside.output, "(16 frames)");
  const std::string page = arena::testing::read_file(out / "view.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  const auto there = dir.path() / "page.html";
  EXPECT_EQ(run_arena("view " + quoted(out / "log.jsonl") + " --out " + quoted(there)).exit_code,
            0);
  EXPECT_EQ(arena::testing::read_file(there), page) << "the same log gives the same page";
}

TEST(CliTest, ViewBadInputExitsTwoAndLeavesNoPage) {
  const TempDir dir;
  const auto log = dir.write("log.jsonl", "{\"type\": \"frame\"}\n");
  const Outcome o = run_arena("view " + quoted(log));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_PRED2(contains, o.output,
               "arena: error: " + log.string() + ":1: top level: not a match log header");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "view.html"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "view.html.part"));
  const Outcome missing = run_arena("view " + quoted(dir.path() / "absent.jsonl"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_PRED2(contains, missing.output, "absent.jsonl: cannot open file");
}

}  // namespace
}  // namespace arena
