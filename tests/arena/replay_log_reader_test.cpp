// The replay page's data (replay_log_reader.h, replay_page.h) from hand-written logs: a frame
// line becomes one value per frame column and one per item in the item columns, in mm and mrad,
// with texts in the string table; chunks hand on every N frames; a version-1 log reads without
// beliefs; bad lines fail naming the file, line and key; the page embeds it all with no "</" in
// its data.
#include "arena/report/replay_log_reader.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "arena/io/perception_config.h"
#include "arena/log/match_log.h"
#include "arena/report/replay_page.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::TempDir;

std::string header_line(int version = kLogVersion) {
  Json header = Json::object();
  header["type"] = "header";
  header["format"] = kLogFormat;
  header["version"] = version;
  header["seed"] = 3;
  header["scenario"] = "tiny";
  header["teams"] =
      Json{{"yellow", Json{{"goalie", 0}, {"tactics", Json::object()}, {"playbook", "cmdragons"}}},
           {"blue", "idle"}};
  header["config"] = to_json(sim::WorldConfig{}, PerceptionConfig{});
  return header.dump() + "\n";
}

constexpr std::string_view kActing =
    R"({"type":"frame","tick":8,"t":0.033333,"ball":{"x":-0.2,"y":0.1,"vx":0.0,"vy":0.0},)"
    R"("robots":[{"team":"yellow","id":1,"x":0.0015,"y":-0.25,"theta":1.5707963},)"
    R"({"team":"blue","id":3,"x":1,"y":-0.4,"theta":-3.14159}],)"
    R"("referee":"s","phase":"running","score":{"yellow":1,"blue":0},)"
    R"("events":[{"tick":7,"t":0.03,"kind":"goal","team":"yellow","detail":"yellow </script> scores"}],)"
    R"("teams":{"yellow":{"belief":{"ball":{"x":-0.21,"y":0.1,"vx":0,"vy":0,"seen":true},)"
    R"("own":[{"id":1,"x":0.001,"y":-0.251,"theta":1.57}],"opponents":[{"track":0,"x":0.99,"y":-0.41}]},)"
    R"("vision":{},"robots":[{"id":1,"tactic":"shoot A","skill":"drive_to_goal","aim":[1.4,0.0],)"
    R"("path":[[0.0,-0.25],[-0.2,0.1]]}],)"
    R"("plays":{"running":{"play":"o_shoot","step":0,"roles":[1]},)"
    R"("started":[{"play":"o_shoot","entry":2}],"weights":[1.0,0.75,1.25]}},)"
    R"("blue":{"belief":{"ball":null,"own":[],"opponents":[]},"vision":{}}}})"
    "\n";
constexpr std::string_view kPlain =
    R"({"type":"frame","tick":16,"t":0.066667,"ball":{"x":0,"y":0},"robots":[],)"
    R"("referee":null,"phase":"stopped","score":{"yellow":1,"blue":0}})"
    "\n";

struct Read {
  LogHeader header;
  std::vector<ReplayColumns> chunks;
  ReplayStrings strings;
  std::size_t frames = 0;
};

Read read(const std::filesystem::path& log, std::size_t chunk = 100) {
  Read r;
  ReplayLogHandlers handlers;
  handlers.header = [&](const LogHeader& h) { r.header = h; };
  handlers.chunk = [&](const ReplayColumns& c) { r.chunks.push_back(c); };
  r.frames = read_replay_log(log, chunk, r.strings, handlers);
  return r;
}

std::string error_of(const std::filesystem::path& log) {
  try {
    read(log);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayLogReaderTest, AFrameLineBecomesIntegerColumns) {
  const TempDir dir;
  const auto log =
      dir.write("log.jsonl", header_line() + std::string(kActing) + std::string(kPlain));
  const Read r = read(log);
  EXPECT_EQ(r.header.scenario, "tiny");
  EXPECT_EQ(r.header.teams[0], "cmdragons");
  EXPECT_EQ(r.header.teams[1], "idle");
  ASSERT_EQ(r.frames, 2u);
  ASSERT_EQ(r.chunks.size(), 1u);
  const ReplayColumns& c = r.chunks[0];
  const auto& s = r.strings.texts();
  EXPECT_EQ(c.tick, (ReplayColumn{8, 16}));
  EXPECT_EQ(s[c.phase[0]], "running");
  EXPECT_EQ(s[c.referee[0]], "s");
  EXPECT_EQ(c.referee[1], -1) << "null referee";
  EXPECT_EQ(c.score_yellow, (ReplayColumn{1, 1}));
  EXPECT_EQ(c.ball_x, (ReplayColumn{-200, 0}));
  EXPECT_EQ(c.robot_n, (ReplayColumn{2, 0}));
  EXPECT_EQ(c.robot_key, (ReplayColumn{1, 16 + 3}));
  EXPECT_EQ(c.robot_x, (ReplayColumn{2, 1000})) << "1.5 mm rounds to 2";
  EXPECT_EQ(c.robot_theta, (ReplayColumn{1571, -3142}));
  EXPECT_EQ(c.event_n, (ReplayColumn{1, 0}));
  EXPECT_EQ(s[c.event_kind[0]], "goal");
  EXPECT_EQ(c.event_team, (ReplayColumn{0}));
  const TeamReplayColumns& y = c.teams[0];
  EXPECT_EQ(y.ball_n, (ReplayColumn{1, 0}));
  EXPECT_EQ(y.ball_x, (ReplayColumn{-210}));
  EXPECT_EQ(y.ball_seen, (ReplayColumn{1}));
  EXPECT_EQ(y.own_id, (ReplayColumn{1}));
  EXPECT_EQ(y.opp_x, (ReplayColumn{990}));
  EXPECT_EQ(y.plan_n, (ReplayColumn{1, 0}));
  EXPECT_EQ(s[y.plan_tactic[0]], "shoot A");
  EXPECT_EQ(s[y.plan_skill[0]], "drive_to_goal");
  EXPECT_EQ(y.plan_flags, (ReplayColumn{kPlanAim})) << "an aim, no target";
  EXPECT_EQ(y.plan_aim_x, (ReplayColumn{1400}));
  EXPECT_EQ(y.plan_target_x, (ReplayColumn{0}));
  EXPECT_EQ(y.plan_path_n, (ReplayColumn{2}));
  EXPECT_EQ(y.path_x, (ReplayColumn{0, -200}));
  EXPECT_EQ(y.path_y, (ReplayColumn{-250, 100}));
  EXPECT_EQ(s[y.play[0]], "o_shoot");
  EXPECT_EQ(y.play[1], -1);
  EXPECT_EQ(y.weight_n, (ReplayColumn{3, 0}));
  EXPECT_EQ(y.weight, (ReplayColumn{1000, 750, 1250}));
  EXPECT_EQ(y.started_entry, (ReplayColumn{2}));
  const TeamReplayColumns& b = c.teams[1];
  EXPECT_EQ(b.ball_n, (ReplayColumn{0, 0})) << "a null belief ball";
  EXPECT_EQ(b.plan_n, (ReplayColumn{0, 0})) << "an idle team has no robot reports";
}

TEST(ReplayLogReaderTest, ChunksHandOnEveryNFramesAndAVersionOneLogReads) {
  const TempDir dir;
  std::string text = header_line(1);
  for (int i = 0; i < 5; ++i) text += std::string(kPlain);
  const Read r = read(dir.write("log.jsonl", text), 2);
  ASSERT_EQ(r.chunks.size(), 3u);
  EXPECT_EQ(r.chunks[0].frames(), 2u);
  EXPECT_EQ(r.chunks[2].frames(), 1u);
  EXPECT_EQ(r.chunks[2].teams[0].ball_n, (ReplayColumn{0}));
  EXPECT_EQ(r.strings.texts().size(), 1u) << "\"stopped\" once, however many frames";
}

TEST(ReplayLogReaderTest, BadLinesNameTheFileLineAndKey) {
  const TempDir dir;
  const std::string h = header_line();
  const auto missing =
      dir.write("a.jsonl", h + std::string(kPlain) +
                               R"({"type":"frame","tick":1,"ball":{"y":0},"robots":[]})" + "\n");
  EXPECT_EQ(error_of(missing),
            missing.string() + ":3: key 'ball.x': missing (this key is required)");
  const auto colour = dir.write(
      "b.jsonl",
      h + R"({"type":"frame","tick":1,"ball":{"x":0,"y":0},"robots":[{"team":"red","id":0,"x":0,"y":0}]})" +
          "\n");
  EXPECT_EQ(error_of(colour),
            colour.string() + ":2: key 'robots[0].team': expected \"yellow\" or \"blue\"");
  const auto syntax = dir.write("c.jsonl", h + "{\"type\":\"frame\",\n");
  EXPECT_PRED2(contains, error_of(syntax), syntax.string() + ":2: not JSON");
  const auto header = dir.write("d.jsonl", std::string(kPlain));
  EXPECT_PRED2(contains, error_of(header), ":1: top level: not a match log header");
  const auto empty = dir.write("e.jsonl", h);
  EXPECT_EQ(error_of(empty), empty.string() + ": no frame lines");
  EXPECT_PRED2(contains, error_of(dir.path() / "absent.jsonl"), "absent.jsonl: cannot open file");
}

TEST(ReplayPageTest, ThePageEmbedsHeaderChunksStringsAndScript) {
  const TempDir dir;
  const auto log =
      dir.write("log.jsonl", header_line() + std::string(kActing) + std::string(kPlain));
  std::ostringstream out;
  EXPECT_EQ(write_replay_page(log, out), 2u);
  const std::string page = out.str();
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_PRED2(contains, page, "<script type=\"application/json\" id=\"replay-header\">");
  EXPECT_PRED2(contains, page, "\"length_mm\":2800");
  EXPECT_PRED2(contains, page, "class=\"replay-chunk\">{\"frames\":2,\"tick\":[8,8]");
  EXPECT_PRED2(contains, page, "yellow <\\/script> scores") << "no \"</\" inside a script element";
  EXPECT_PRED2(contains, page, "const ReplayLabels") << "the embedded script";
  EXPECT_EQ(page.find("http://"), std::string::npos) << "nothing from the network";
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(ReplayPageTest, ThePageGoesBesideTheLog) {
  EXPECT_EQ(replay_page_path("runs/m/log.jsonl"), std::filesystem::path("runs/m/view.html"));
  EXPECT_EQ(replay_page_path("t/logs/3-a-vs-b-seed1.jsonl"),
            std::filesystem::path("t/logs/3-a-vs-b-seed1.html"));
}

}  // namespace
}  // namespace arena
