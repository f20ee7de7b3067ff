// The shipped opponent styles (playbooks/opponents/) do what their plays claim,
// judged from the ground truth of short scenarios on the detections path: the style's team (blue,
// defending the +x goal, the full stack) against an idle yellow team whose robots stand scattered
// as in open play and hold the ball (a robot just behind it, or yellow's goalie with the ball in
// its defense area, where blue's field robots may not go and the defense must keep its shape
// around a ball it cannot win). Each style runs on ten seeds (the seed moves the robots, puts
// the ball on one wing or the other, and drives the noise); a seed counts when the claim holds
// on most frames in which the style's defensive play has run for a while. An idle opponent is
// no test of how well a style defends (the style measurement plays whole matches, `arena regret`
// in the README); these tests pin what each style is. The thresholds are a seed below the
// rates measured now.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

struct Spot {
  double x = 0, y = 0;
};

// Where everything is in one frame line (world frame).
struct Frame {
  double t = 0;
  Spot ball;
  std::vector<Spot> yellow_field;  // ids 1-4 as present
  std::vector<Spot> blue_field;
  std::vector<int> blue_roles;  // robot ids by role priority of blue's running play
  std::string blue_play;        // blue's running play, empty when none
};

// Field robots scattered over the field, none overlapping another nor in a defense area; the
// goalies near their goals. The ball is held by yellow (idle): by yellow robot 1 a little behind
// it, or, when `their_goalie_holds`, by yellow's goalie, the ball inside yellow's defense area
// where no blue field robot may go, so that the defense has to hold its shape around a ball it
// cannot win.
std::vector<std::pair<std::string, Spot>> scattered(std::mt19937& rng, Spot ball,
                                                    bool their_goalie_holds) {
  std::uniform_real_distribution<double> x(-1.0, 1.0), y(-1.0, 1.0), jitter(-0.2, 0.2);
  std::vector<std::pair<std::string, Spot>> out;
  const double jitter_y = jitter(rng);
  out.push_back(
      {"yellow/0", their_goalie_holds ? Spot{ball.x - 0.12, ball.y} : Spot{-1.25, jitter_y}});
  out.push_back({"blue/0", {1.25, jitter(rng)}});
  if (!their_goalie_holds) out.push_back({"yellow/1", {ball.x - 0.15, ball.y}});
  for (const char* team : {"yellow", "blue"}) {
    const int first = std::string(team) == "yellow" && !their_goalie_holds ? 2 : 1;
    for (int id = first; id <= 4; ++id) {
      for (;;) {
        const Spot s{x(rng), y(rng)};
        bool clear = std::hypot(s.x - ball.x, s.y - ball.y) > 0.3;
        for (const auto& [name, o] : out) clear = clear && std::hypot(s.x - o.x, s.y - o.y) > 0.3;
        if (!clear) continue;
        out.push_back({std::string(team) + "/" + std::to_string(id), s});
        break;
      }
    }
  }
  return out;
}

std::string scenario_text(const std::vector<std::pair<std::string, Spot>>& robots, Spot ball,
                          const std::string& blue_team, double duration_s) {
  std::ostringstream j;
  j << R"({"name": "style", "duration_s": )" << duration_s
    << R"(, "config": {"perception": "detections"}, "ball": {"x": )" << ball.x << R"(, "y": )"
    << ball.y << R"(}, "robots": [)";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& [name, s] = robots[i];
    const std::string team = name.substr(0, name.find('/'));
    const int id = std::stoi(name.substr(name.find('/') + 1));
    j << (i ? ", " : "") << R"({"team": ")" << team << R"(", "id": )" << id << R"(, "x": )" << s.x
      << R"(, "y": )" << s.y << R"(, "theta": )" << (team == "yellow" ? 0.0 : 3.14159) << "}";
  }
  j << R"(], "teams": {"yellow": "idle", "blue": )"
    << R"("../playbooks/teams/)" << blue_team << R"("}, "events": []})";
  return j.str();
}

std::vector<Frame> run_frames(const std::string& text, std::uint64_t seed) {
  const std::string file =
      (std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / "style.json").string();
  Result<Scenario> s = parse_scenario(text, file);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  if (!s.ok()) return {};
  StringLogSink sink;
  run_scenario(s.value(), seed, sink);
  std::vector<Frame> frames;
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    const Json j = Json::parse(line);
    if (j.at("type") != "frame") continue;
    Frame f;
    f.t = j.at("t").get<double>();
    f.ball = {j.at("ball").at("x").get<double>(), j.at("ball").at("y").get<double>()};
    for (const Json& r : j.at("robots")) {
      if (r.at("id").get<int>() == 0) continue;
      const Spot p{r.at("x").get<double>(), r.at("y").get<double>()};
      (r.at("team") == "yellow" ? f.yellow_field : f.blue_field).push_back(p);
    }
    const Json& running = j.at("teams").at("blue").at("plays").at("running");
    if (!running.is_null()) {
      f.blue_play = running.at("play").get<std::string>();
      for (const Json& id : running.at("roles"))
        f.blue_roles.push_back(id.is_null() ? -1 : id.get<int>());
    }
    frames.push_back(f);
  }
  return frames;
}

// Blue's field robot by id, from the frame's robot list (ids 1-4 in order).
Spot blue_robot(const Frame& f, int id) {
  return f.blue_field[static_cast<std::size_t>(id - 1)];
}

double distance_to_segment(Spot p, Spot a, Spot b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A seed judges at least this many frames (0.2 s) of the organised defense.
constexpr int kLeastFrames = 6;

struct Style {
  const char* team;         // playbooks/teams/<team>
  const char* play;         // its defensive play
  Spot ball;                // y mirrored on odd seeds
  bool their_goalie_holds;  // the ball in yellow's defense area (scattered)
  // The claim on one frame; frames it does not judge return nullopt.
  std::function<std::optional<bool>(const Frame&)> holds;
};

// Seeds (of ten) on which the claim held on at least `share` of the judged frames: those in
// which the style's play has run for `settle_s` (and at least kLeastFrames of them).
int seeds_holding(const Style& style, double share, double settle_s = 1.0,
                  double duration_s = 4.0) {
  int ok = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Spot ball{style.ball.x, seed % 2 ? style.ball.y : -style.ball.y};
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    const auto robots = scattered(rng, ball, style.their_goalie_holds);
    int judged = 0, held = 0;
    std::string play;
    double play_start_s = 0;
    for (const Frame& f : run_frames(scenario_text(robots, ball, style.team, duration_s), seed)) {
      if (f.blue_play != play) {
        play = f.blue_play;
        play_start_s = f.t;
      }
      if (f.t - play_start_s < settle_s || play != style.play || f.blue_field.size() != 4) continue;
      const std::optional<bool> h = style.holds(f);
      if (!h) continue;
      ++judged;
      held += *h ? 1 : 0;
    }
    const bool pass = judged >= kLeastFrames && held >= share * judged;
    ok += pass ? 1 : 0;
    if (!pass)
      std::cout << style.team << " seed " << seed << ": the claim held on " << held << " of "
                << judged << " frames\n";
  }
  return ok;
}

// Inside the triangle from the ball to blue's goal posts (x = 1.4, y = +-0.35), or within
// `grow_m` of it.
bool in_shot_cone(Spot p, Spot ball, double grow_m) {
  const Spot a{1.4, 0.35}, b{1.4, -0.35};
  const auto side = [](Spot o, Spot u, Spot q) {
    return (u.x - o.x) * (q.y - o.y) - (u.y - o.y) * (q.x - o.x);
  };
  const bool inside = side(ball, a, p) * side(ball, a, b) >= 0 &&
                      side(a, b, p) * side(a, b, ball) >= 0 &&
                      side(b, ball, p) * side(b, ball, a) >= 0;
  return inside || distance_to_segment(p, ball, a) < grow_m ||
         distance_to_segment(p, ball, b) < grow_m;
}

TEST(OpponentStylesTest, TheDeepWallKeepsThreeRobotsBetweenBallAndGoal) {
  // Goal-side of the ball and inside its shooting cone (the triangle from the ball to the posts,
  // grown by a robot's radius): in the way of a shot.
  const Style wall{
      "wall.json", "wall_defense", {0.2, 0.5}, false, [](const Frame& f) -> std::optional<bool> {
        if (f.ball.x < 0.0) return std::nullopt;  // the wall's claim is its own half
        int between = 0;
        for (const Spot& r : f.blue_field)
          if (r.x > f.ball.x && in_shot_cone(r, f.ball, 0.09)) ++between;
        return between >= 3;
      }};
  EXPECT_GE(seeds_holding(wall, 0.75), 8);  // measured 9 of 10
}

TEST(OpponentStylesTest, TheZoneShiftsToTheBallsSide) {
  // The three zone holders (roles 2-4, after the ball winner), on average, on the ball's side.
  const Style zone{
      "zone.json", "zone_defense", {0.3, 0.7}, false, [](const Frame& f) -> std::optional<bool> {
        if (std::abs(f.ball.y) < 0.3 || f.blue_roles.size() != 4) return std::nullopt;
        double y = 0;
        for (std::size_t k = 1; k < 4; ++k) {
          if (f.blue_roles[k] < 1) return std::nullopt;
          y += blue_robot(f, f.blue_roles[k]).y / 3;
        }
        return y * f.ball.y > 0 && std::abs(y) > 0.1;
      }};
  EXPECT_GE(seeds_holding(zone, 0.7), 8);  // measured 9 of 10
}

TEST(OpponentStylesTest, ThePressClosesDownTheBallInTheirHalfAndHoldsAHighLine) {
  // Yellow's goalie holds the ball in its defense area: two blue robots come within 0.5 m of the
  // ball (the press closes it down), and once the press has run for half a second its last
  // defender (role 4) stands at least 0.8 m out from its own goal line (x < 0.6) on 80 % of the
  // frames: the high line, with only the goalie behind it.
  int ok = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Spot ball{-1.17, seed % 2 ? 0.3 : -0.3};
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    const auto robots = scattered(rng, ball, true);
    bool closed = false;
    int judged = 0, high = 0;
    std::string play;
    double play_start_s = 0;
    for (const Frame& f : run_frames(scenario_text(robots, ball, "press.json", 4.0), seed)) {
      if (f.blue_play != play) {
        play = f.blue_play;
        play_start_s = f.t;
      }
      if (f.blue_field.size() != 4 || f.ball.x > 0.0) continue;
      int near = 0;
      for (const Spot& r : f.blue_field) near += std::hypot(r.x - f.ball.x, r.y - f.ball.y) < 0.5;
      closed = closed || near >= 2;
      if (play != "press_defense" || f.t - play_start_s < 0.5 || f.blue_roles.size() != 4 ||
          f.blue_roles[3] < 1)
        continue;
      ++judged;
      high += blue_robot(f, f.blue_roles[3]).x < 0.6 ? 1 : 0;
    }
    const bool held = judged >= kLeastFrames && high >= 0.8 * judged;
    if (!closed || !held)
      std::cout << "press seed " << seed << ": closed down " << closed << ", high line on " << high
                << " of " << judged << " frames\n";
    ok += closed && held ? 1 : 0;
  }
  EXPECT_GE(ok, 8);  // measured 9 of 10
}

TEST(OpponentStylesTest, ManToManMarksTheThreeAttackersNearestItsGoal) {
  // Yellow's goalie holds the ball (the ball carrier, taken by the ball winner); the three yellow
  // field robots nearest blue's goal each with a blue field robot within 0.4 m, wherever the
  // scatter put them (the fourth, farthest from blue's goal, is left free).
  const Style man{"man_to_man.json",
                  "man_to_man_defense",
                  {-1.17, 0.3},
                  true,
                  [](const Frame& f) -> std::optional<bool> {
                    std::vector<Spot> attackers = f.yellow_field;
                    std::sort(attackers.begin(), attackers.end(),
                              [](Spot a, Spot b) { return a.x > b.x; });
                    attackers.resize(3);
                    int marked = 0;
                    for (const Spot& y : attackers) {
                      double nearest = 1e9;
                      for (const Spot& b : f.blue_field)
                        nearest = std::min(nearest, std::hypot(b.x - y.x, b.y - y.y));
                      marked += nearest < 0.4 ? 1 : 0;
                    }
                    return marked >= 3;
                  }};
  EXPECT_GE(seeds_holding(man, 0.6), 7);  // measured 8 of 10
}

}  // namespace
}  // namespace arena
