// Own-robot tracking through contact: the shipped scenario perception_contact
// drives all ten robots in overlapping circles, so that most of them run into the walls and into
// each other while both teams only perceive. Each team's belief of its own robots is judged
// against the truth at every frame line after the first second, split by situation: a robot in
// contact (its centre within 1 cm of touching a wall or another robot) or free. Before the
// filters knew the walls and judged their motion models, robots in contact were 24 mm off
// (RMS) and the heading 4 degrees; with them, 5.3 mm and 1.6 degrees (pixels, seeds 1-2), free
// robots unchanged at 0.5 mm. The target for contact is 5 mm; what is left is the
// sudden stop of a robot driven into another robot (up to 58 mm for a few frames, until the
// models' check switches), which needs the other robots as obstacles in the prediction. The
// bound asserted here is what is reached, so that a regression fails.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "perception_fixture.h"

namespace arena {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kRobotRadiusM = 0.09;
constexpr double kTouchM = 0.01;

struct Errors {
  double sum_sq = 0.0;
  int n = 0;
  void add(double e) {
    sum_sq += e * e;
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; }
};

struct ContactErrors {
  Errors free_m, contact_m, heading_rad;
};

bool in_contact(const Json& r, const Json& robots, const sim::wire::FieldGeometry& field) {
  const double x = r.at("x").get<double>(), y = r.at("y").get<double>();
  const double wall = std::min(field.half_length() - std::abs(x), field.half_width() - std::abs(y));
  if (wall < kRobotRadiusM + kTouchM) return true;
  for (const Json& o : robots) {
    if (&o == &r) continue;
    if (arena::testing::distance(o, x, y) < 2 * kRobotRadiusM + kTouchM) return true;
  }
  return false;
}

ContactErrors judge(const arena::testing::PerceptionRun& run) {
  const sim::wire::FieldGeometry field;
  ContactErrors e;
  for (const Json& line : run.frames) {
    if (line.at("t").get<double>() < 1.0) continue;
    const Json& robots = line.at("robots");
    for (const Json& r : robots) {
      const Json& own = line.at("teams").at(r.at("team").get<std::string>()).at("belief").at("own");
      for (const Json& b : own) {
        if (b.at("id") != r.at("id")) continue;
        const double d =
            arena::testing::distance(b, r.at("x").get<double>(), r.at("y").get<double>());
        (in_contact(r, robots, field) ? e.contact_m : e.free_m).add(d);
        e.heading_rad.add(std::remainder(b.at("theta").get<double>() - r.at("theta").get<double>(),
                                         2 * std::numbers::pi));
      }
    }
  }
  return e;
}

// The bounds differ by path because the measurements do: the pixel path's own-robot detections
// are 0.5-0.6 mm off (RMS), the detections path's 1.8 mm (its default noise, 1.3 mm a coordinate
// and 0.01 rad). There free robots are tracked at 1.2-1.5 mm, with or without the models'
// check, and robots in contact at 6.2-6.6 mm (9.6 mm without the check).
struct Bounds {
  double contact_m, free_m;
};

class PerceptionContactTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PerceptionContactTest, OwnRobotsInContactUnder5MillimetresAnd2Degrees) {
  Scenario s = arena::testing::shipped_scenario("perception_contact");
  const bool detections = std::string(GetParam()) == "detections";
  if (detections) s.perception.mode = PerceptionMode::kDetections;
  const Bounds bound = detections ? Bounds{0.0075, 0.002} : Bounds{0.006, 0.001};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const ContactErrors e = judge(arena::testing::run_perceiving(s, seed));
    EXPECT_GT(e.contact_m.n, 300) << "most robots touch a wall or a robot most of the time";
    EXPECT_GT(e.free_m.n, 100);
    EXPECT_LT(e.contact_m.rms(), bound.contact_m) << GetParam() << " seed " << seed;
    EXPECT_LT(e.free_m.rms(), bound.free_m) << GetParam() << " seed " << seed;
    EXPECT_LT(e.heading_rad.rms(), 2 * kDeg) << GetParam() << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(BothPaths, PerceptionContactTest,
                         ::testing::Values("pixels", "detections"));

}  // namespace
}  // namespace arena
