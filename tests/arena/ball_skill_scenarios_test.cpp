// The skills for the hard ball situations in closed loop (paper, section 4.2 and Table 11):
// a ball at a wall and in a corner contested by an acting opponent (the same stack), a ball held
// on an opponent's dribbler (scripted radio commands)
// taken by `steal` and contested by `charge_ball`, and a scrum (the ball between our front and
// an opponent's). Each layout varies with the seed (where along the wall, which corner, from
// where the robots come), runs 5 simulated seconds on the detections path, and succeeds when
// the ball is freed before the referee's 3 s stuck rule fires: its centre 0.15 m clear of the
// walls (its edge beyond the referee's 0.1 m margin), or away from the opponent (and, for
// `steal`, at our robot) within 4.5 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

constexpr double kHalfLength = 1.4;
constexpr double kHalfWidth = 1.15;
constexpr double kBallRadius = 0.0215;
constexpr double kPi = std::numbers::pi;
// The balls at a wall start still there, so the referee's stuck timer runs from t = 0: a ball
// freed by this time was never still for 3 s; later it might roll back against the wall.
constexpr double kDeadlineS = 4.5;

enum class Case { kWall, kCorner, kSteal, kCharge, kScrum };

Json robot(const char* team, double x, double y, double theta) {
  return Json{{"team", team}, {"id", 1}, {"x", x}, {"y", y}, {"theta", theta}};
}

Json command(double t, Json packet) {
  return Json{{"t", t}, {"robot", "blue/1"}, {"command", std::move(packet)}};
}

const Json kBlueShoots = Json{{"goalie", nullptr}, {"tactics", {{"1", "shoot A"}}}};

// The layout of case `c` for seed k in 1..10 (world frame; yellow attacks +x).
Json layout(Case c, int k) {
  const double sgn = k % 2 == 1 ? 1.0 : -1.0;
  const double wall_y = sgn * (kHalfWidth - kBallRadius - 0.0005);
  Json robots = Json::array();
  Json events = Json::array({Json{{"t", 0.0}, {"referee", "s"}}});
  Json blue = "none";
  std::string tactic = "shoot A";
  double bx = 0, by = 0;
  switch (c) {
    case Case::kWall:  // the ball on a side wall; an opponent goes for it too
      bx = -1.0 + 0.18 * k;
      by = wall_y;
      robots = {robot("yellow", bx - 0.45, sgn * 0.5, 0),
                robot("blue", bx + 0.45, sgn * 0.65, kPi)};
      blue = kBlueShoots;
      break;
    case Case::kCorner: {  // each corner in turn; an opponent comes from another angle
      const double cx = (k / 2) % 2 == 0 ? 1.0 : -1.0;
      bx = cx * (kHalfLength - kBallRadius - 0.0005);
      by = wall_y;
      const double a = (20.0 + 3.0 * k) * kPi / 180;
      const double b = std::min(a + 40.0 * kPi / 180, 75.0 * kPi / 180);
      robots = {robot("yellow", bx - cx * 0.6 * std::cos(a), by - sgn * 0.6 * std::sin(a), 0),
                robot("blue", bx - cx * 0.5 * std::cos(b), by - sgn * 0.5 * std::sin(b), 0)};
      blue = kBlueShoots;
      break;
    }
    case Case::kSteal:
    case Case::kCharge: {  // the opponent drives onto the ball, then holds it and turns away
      const double th = 40.0 * k * kPi / 180;
      const double ox = 0.2 + 0.03 * k, oy = 0.15 * sgn;
      bx = ox + 0.18 * std::cos(th);
      by = oy + 0.18 * std::sin(th);
      robots = {robot("blue", ox, oy, th), robot("yellow", ox - 0.7, oy - 0.3 * sgn, 0)};
      events.push_back(command(0.0, {{"vx", 0.3}, {"dribble", true}}));
      events.push_back(command(0.5, {{"vy", 0.15 * sgn}, {"omega", 0.3 * sgn}, {"dribble", true}}));
      tactic = c == Case::kSteal ? "steal" : "charge_ball";
      break;
    }
    case Case::kScrum:  // the opponent's front pushes the ball into ours
      bx = -0.3 + 0.06 * k;
      by = 0.4 * sgn;
      robots = {robot("blue", bx + 0.13, by, kPi), robot("yellow", bx - 0.4, by + 0.03 * sgn, 0)};
      events.push_back(command(0.0, {{"vx", 0.1}, {"dribble", true}}));
      break;
  }
  return Json{
      {"name", "hard_case"},
      {"duration_s", 5.0},
      {"config", {{"perception", "detections"}}},
      {"ball", {{"x", bx}, {"y", by}}},
      {"robots", robots},
      {"teams", {{"yellow", {{"goalie", nullptr}, {"tactics", {{"1", tactic}}}}}, {"blue", blue}}},
      {"events", events}};
}

double wall_distance(double x, double y) {
  double dx = kHalfLength - std::abs(x);
  if (std::abs(y) < 0.35) dx += 0.18;  // the goal mouth
  return std::min(dx, kHalfWidth - std::abs(y));
}

struct Outcome {
  bool freed = false;
  std::optional<double> stuck_t;  // the referee's stuck-ball stop, if any
};

// Whether the ball was freed by kDeadlineS and before any stuck-ball stop.
Outcome run_case(Case c, int k) {
  const Result<Scenario> s = parse_scenario(layout(c, k).dump(), "hard_case.json");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  Outcome out;
  if (!s.ok()) return out;
  StringLogSink sink;
  run_scenario(s.value(), static_cast<std::uint64_t>(k), sink);
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    const Json f = Json::parse(line);
    if (f.at("type") != "frame") continue;
    const double t = f.at("t").get<double>();
    if (f.contains("events"))
      for (const Json& e : f.at("events"))
        if (e.at("detail").get<std::string>().find("stuck") != std::string::npos) out.stuck_t = t;
    if (out.stuck_t || t > kDeadlineS) break;
    const double x = f.at("ball").at("x").get<double>(), y = f.at("ball").at("y").get<double>();
    double blue = 9, yellow = 9;
    for (const Json& r : f.at("robots")) {
      const double d = std::hypot(r.at("x").get<double>() - x, r.at("y").get<double>() - y);
      (r.at("team") == "blue" ? blue : yellow) = d;
    }
    switch (c) {
      case Case::kWall:
      case Case::kCorner:
        out.freed = wall_distance(x, y) >= 0.15;
        break;
      case Case::kSteal:
        out.freed = blue > 0.25 && yellow <= 0.13;
        break;
      case Case::kCharge:
      case Case::kScrum:
        out.freed = blue > 0.25;
        break;
    }
    if (out.freed) break;
  }
  return out;
}

int successes(Case c, std::string& failures) {
  int n = 0;
  for (int k = 1; k <= 10; ++k) {
    const Outcome o = run_case(c, k);
    if (o.freed) {
      ++n;
    } else {
      failures += " seed " + std::to_string(k) +
                  (o.stuck_t ? " (stuck at " + std::to_string(*o.stuck_t) + " s)" : "");
    }
  }
  return n;
}

// The opponents run the same skills: each contest is between equals, and a ball the opponent
// frees counts too. The thresholds are the rates measured when these tests were written (issue
// 12; before the pinned-ball skills: wall 8, corner 10, steal 3, charge 5, scrum 10 of 10), so
// that a change that loses a hard case shows; the steal from a dribbler is far from solved.
TEST(BallSkillScenariosTest, ABallAtTheWallContestedByAnOpponentIsFreed) {
  std::string failures;
  EXPECT_GE(successes(Case::kWall, failures), 7) << failures;
}

TEST(BallSkillScenariosTest, ABallInACornerContestedByAnOpponentIsFreed) {
  std::string failures;
  EXPECT_GE(successes(Case::kCorner, failures), 6) << failures;
}

TEST(BallSkillScenariosTest, StealTakesTheBallFromAnOpponentsDribbler) {
  std::string failures;
  EXPECT_GE(successes(Case::kSteal, failures), 2) << failures;
}

TEST(BallSkillScenariosTest, ChargeBallFreesABallAnOpponentHolds) {
  std::string failures;
  EXPECT_GE(successes(Case::kCharge, failures), 4) << failures;
}

TEST(BallSkillScenariosTest, AScrumIsBrokenBeforeTheRefereeStopsIt) {
  std::string failures;
  EXPECT_GE(successes(Case::kScrum, failures), 9) << failures;
}

}  // namespace
}  // namespace arena
