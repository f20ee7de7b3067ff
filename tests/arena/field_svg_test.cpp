// `arena render` from a hand-written log: the frame line is read back (log_frame.h) into a field
// picture and drawn (field_svg.h) with one circle per robot at the hand-computed place, a
// polyline for the acting robot's path, its aim and target, and its tactic and skill as a label;
// a frame out of range, a bad line, a missing key and a missing file fail with their messages.
#include "arena/report/field_svg.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "arena/io/perception_config.h"
#include "arena/log/match_log.h"
#include "arena/report/log_frame.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::TempDir;
using sim::wire::TeamColour;

std::string header_line(int version = kLogVersion) {
  Json header = Json::object();
  header["type"] = "header";
  header["format"] = kLogFormat;
  header["version"] = version;
  header["seed"] = 3;
  header["scenario"] = "tiny";
  header["teams"] =
      Json{{"yellow", Json{{"goalie", 0}, {"tactics", Json::object()}}}, {"blue", "none"}};
  header["config"] = to_json(sim::WorldConfig{}, PerceptionConfig{});
  return header.dump() + "\n";
}

// Three robots; yellow/1 acts: it shoots, navigating along a path, aiming at the goal.
constexpr std::string_view kFrame0 =
    R"({"type":"frame","tick":0,"t":0.0,"ball":{"x":-0.2,"y":0.1,"vx":0.0,"vy":0.0},)"
    R"("robots":[{"team":"yellow","id":0,"x":-1.3,"y":0.0,"theta":0.0,"vx":0,"vy":0,"omega":0},)"
    R"({"team":"yellow","id":1,"x":0.0,"y":0.0,"theta":1.5707963,"vx":0,"vy":0,"omega":0},)"
    R"({"team":"blue","id":0,"x":1.0,"y":-0.4,"theta":3.14159,"vx":0,"vy":0,"omega":0}],)"
    R"("referee":null,"phase":"running","score":{"yellow":1,"blue":0},)"
    R"("teams":{"yellow":{"belief":{},"vision":{},"robots":[)"
    R"({"id":1,"tactic":"shoot A","machine":"move_ball","skill":"drive_to_goal",)"
    R"("status":"in_progress","aim":[1.4,0.0],"target":[-0.3,0.1],"note":"aim goal",)"
    R"("path":[[0.0,0.0],[-0.2,0.2],[-0.3,0.1]],"plan":"planned",)"
    R"("packet":{"vx":0.5,"vy":0.0,"omega":0.0,"kick":0.0,"dribble":true}}]}}})"
    "\n";
constexpr std::string_view kFrame1 =
    R"({"type":"frame","tick":8,"t":0.033333,"ball":{"x":0,"y":0,"vx":0,"vy":0},"robots":[],)"
    R"("referee":null,"phase":"running","score":{"yellow":0,"blue":0}})"
    "\n";

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string error_of(const Result<FieldPicture>& r) {
  return r.ok() ? "" : r.error().what();
}

TEST(LogFrameTest, ReadsTheFrameLineIntoAPicture) {
  const TempDir dir;
  const auto log =
      dir.write("log.jsonl", header_line() + std::string(kFrame0) + std::string(kFrame1));
  const Result<FieldPicture> p = read_log_frame(log, 0);
  ASSERT_TRUE(p.ok()) << error_of(p);
  const FieldPicture& picture = p.value();
  EXPECT_EQ(picture.field, sim::wire::FieldGeometry{});
  EXPECT_EQ(picture.robot_radius_m, sim::RobotConfig{}.radius_m);
  EXPECT_EQ(picture.caption,
            "tiny (seed 3) frame 0: tick 0, t = 0.000 s, running, yellow 1 : 0 blue");
  EXPECT_EQ(picture.ball_m, (sim::wire::Vec2{-0.2, 0.1}));
  ASSERT_EQ(picture.robots.size(), 3u);
  EXPECT_EQ(picture.robots[2].team, TeamColour::kBlue);
  EXPECT_EQ(picture.robots[2].pos_m, (sim::wire::Vec2{1.0, -0.4}));
  ASSERT_EQ(picture.plans.size(), 1u);
  const PicturePlan& plan = picture.plans[0];
  EXPECT_EQ(plan.team, TeamColour::kYellow);
  EXPECT_EQ(plan.id, 1);
  EXPECT_EQ(plan.tactic, "shoot A");
  EXPECT_EQ(plan.skill, "drive_to_goal");
  EXPECT_EQ(plan.aim_m, (sim::wire::Vec2{1.4, 0.0}));
  EXPECT_EQ(plan.target_m, (sim::wire::Vec2{-0.3, 0.1}));
  ASSERT_EQ(plan.path_m.size(), 3u);
  EXPECT_EQ(plan.path_m[1], (sim::wire::Vec2{-0.2, 0.2}));

  const Result<FieldPicture> second = read_log_frame(log, 1);
  ASSERT_TRUE(second.ok()) << error_of(second);
  EXPECT_TRUE(second.value().robots.empty());
  EXPECT_TRUE(second.value().plans.empty());
}

TEST(FieldSvgTest, DrawsRobotsBallAndTheActingRobotsPathAimTargetAndLabel) {
  const TempDir dir;
  const auto log = dir.write("log.jsonl", header_line() + std::string(kFrame0));
  const Result<FieldPicture> p = read_log_frame(log, 0);
  ASSERT_TRUE(p.ok()) << error_of(p);
  const std::string svg = field_svg(p.value());
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // 2.8 m + 2 * (0.18 + 0.02 + 0.06) m wide and 2.3 + 2 * (0.05 + 0.06) m high at 250 px/m,
  // under a 28 px caption.
  EXPECT_PRED2(contains, svg, "width=\"830.0\" height=\"658.0\"");
  EXPECT_EQ(count(svg, "<circle class=\"robot\""), 3u);
  // yellow/1 at the centre spot: (1.66 m, 28 px + 1.26 m) at 250 px/m, radius 90 mm.
  EXPECT_PRED2(contains, svg, "<circle class=\"robot\" cx=\"415.0\" cy=\"343.0\" r=\"22.5\"");
  // Its heading points up (+y): the mark runs from half a radius to one radius above the centre.
  EXPECT_PRED2(contains, svg, "x1=\"415.0\" y1=\"331.8\" x2=\"415.0\" y2=\"320.5\"");
  EXPECT_EQ(count(svg, "<circle class=\"ball\""), 1u);
  EXPECT_EQ(count(svg, "<polyline class=\"path\""), 1u);
  EXPECT_PRED2(contains, svg, "points=\"415.0,343.0 365.0,293.0 340.0,318.0\"");
  // The aim: from the ball (-0.2, 0.1) to the goal centre (1.4, 0).
  EXPECT_PRED2(contains, svg,
               "<line class=\"aim\" x1=\"365.0\" y1=\"318.0\" x2=\"765.0\" y2=\"343.0\"");
  EXPECT_EQ(count(svg, "<path class=\"target\""), 1u);
  EXPECT_PRED2(contains, svg, ">shoot A / drive_to_goal</text>");
  EXPECT_PRED2(contains, svg, "<title>tiny (seed 3) frame 0: tick 0");
  EXPECT_EQ(count(svg, "class=\"defense-area\""), 2u);
  EXPECT_EQ(count(svg, "<rect class=\"goal\""), 2u);
}

TEST(FieldSvgTest, EscapesTextAndDrawsPlansOfAbsentRobotsWithoutALabel) {
  FieldPicture p;
  p.caption = "a <b> & \"c\"";
  p.plans.push_back({TeamColour::kBlue, 4, "x<y", "s&t", std::nullopt, sim::wire::Vec2{0, 0}, {}});
  const std::string svg = field_svg(p);
  EXPECT_PRED2(contains, svg, "<title>a &lt;b&gt; &amp; &quot;c&quot;</title>");
  EXPECT_EQ(count(svg, "<path class=\"target\""), 1u);
  EXPECT_EQ(count(svg, "class=\"label\""), 0u) << "robot blue/4 is not on the field";
  EXPECT_EQ(count(svg, "class=\"aim\""), 0u);
  EXPECT_EQ(count(svg, "<circle class=\"ball\""), 0u);
}

// The picture's labels: ten robots crowded at the right edge, each acting with a long tactic
// line; every label box is inside the picture and none overlaps another, and each is drawn at
// its box (its x, and its width as textLength).
TEST(FieldSvgTest, LabelsStayInsideThePictureAndApart) {
  FieldPicture p;
  for (int id = 0; id < 10; ++id) {
    const TeamColour team = id < 5 ? TeamColour::kYellow : TeamColour::kBlue;
    p.robots.push_back({team, id % 5, {1.35, -1.1 + 0.24 * id}, 0.0});
    p.plans.push_back({team,
                       id % 5,
                       "position_for_rebound {R {S 600 400} {S 900 300} 300}",
                       "Position",
                       std::nullopt,
                       std::nullopt,
                       {}});
  }
  const std::vector<LabelBox> boxes = field_label_boxes(p);
  const LabelBox bounds = field_picture_bounds(p);
  ASSERT_EQ(boxes.size(), 10u);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(inside(boxes[i], bounds)) << "label " << i << " at x " << boxes[i].x;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_EQ(overlap_area(boxes[i], boxes[j]), 0.0) << "labels " << j << " and " << i;
  }
  const std::string svg = field_svg(p);
  EXPECT_EQ(count(svg, "<text class=\"label\""), 10u);
  char first[64];
  std::snprintf(first, sizeof first, "<text class=\"label\" x=\"%.1f\"", boxes[0].x + 2.0);
  EXPECT_PRED2(contains, svg, first);
  EXPECT_PRED2(contains, svg, "lengthAdjust=\"spacingAndGlyphs\"");
}

TEST(LogFrameTest, AFrameOutOfRangeNamesKAndTheCount) {
  const TempDir dir;
  const auto log =
      dir.write("log.jsonl", header_line() + std::string(kFrame0) + std::string(kFrame1));
  EXPECT_EQ(error_of(read_log_frame(log, 2)),
            log.string() + ": --frame 2 is out of range: the log has 2 frame lines, 0 to 1");
  EXPECT_EQ(error_of(read_log_frame(log, -1)),
            log.string() + ": --frame -1 is out of range: the log has 2 frame lines, 0 to 1");
  const auto empty = dir.write("header_only.jsonl", header_line());
  EXPECT_EQ(error_of(read_log_frame(empty, 0)),
            empty.string() + ": --frame 0 is out of range: the log has 0 frame lines");
}

TEST(LogFrameTest, BadLinesNameTheFileAndLine) {
  const TempDir dir;
  const auto broken = dir.write(
      "broken.jsonl", header_line() + std::string(kFrame0) + "{\"type\":\"frame\" \"tick\":8}\n");
  // The column is where the parser stopped: the end of the unexpected "tick" (json_reader.h).
  EXPECT_EQ(error_of(read_log_frame(broken, 1)).rfind(broken.string() + ":3:22: syntax error", 0),
            0u)
      << error_of(read_log_frame(broken, 1));
  EXPECT_TRUE(read_log_frame(broken, 0).ok()) << "lines after frame K are not read";

  const auto no_ball =
      dir.write("no_ball.jsonl", header_line() + R"({"type":"frame","tick":0,"robots":[]})"
                                                 "\n");
  EXPECT_EQ(error_of(read_log_frame(no_ball, 0)),
            no_ball.string() + ":2: key 'ball': missing (this key is required)");

  const auto bad_robot =
      dir.write("bad_robot.jsonl",
                header_line() + R"({"type":"frame","ball":{"x":0,"y":0},"robots":[{"team":"red"}]})"
                                "\n");
  EXPECT_EQ(error_of(read_log_frame(bad_robot, 0)),
            bad_robot.string() +
                ":2: key 'robots[0].team': expected \"yellow\" or \"blue\", got "
                "\"red\"");

  const auto not_a_log = dir.write("not_a_log.jsonl", std::string(kFrame0));
  EXPECT_EQ(error_of(read_log_frame(not_a_log, 0)),
            not_a_log.string() +
                ":1: top level: not a match log header (expected \"type\": "
                "\"header\", \"format\": \"stp-arena-log\")");

  const auto future =
      dir.write("future.jsonl", header_line(kLogVersion + 1) + std::string(kFrame0));
  EXPECT_EQ(error_of(read_log_frame(future, 0)),
            future.string() + ":1: key 'version': this arena reads log versions 1 to " +
                std::to_string(kLogVersion) + ", got " + std::to_string(kLogVersion + 1));
}

TEST(LogFrameTest, AMissingFileIsNamed) {
  const TempDir dir;
  const auto absent = dir.path() / "absent.jsonl";
  EXPECT_EQ(error_of(read_log_frame(absent, 0)), absent.string() + ": cannot open file");
}

}  // namespace
}  // namespace arena
