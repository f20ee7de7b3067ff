// The bounds on the numbers a user gives (arena/io/bounds.h): every out-of-range duration,
// latency, rate and count names its key or flag and the allowed range; nothing overflows into a
// match of 0 ticks, and a rejected value is printed exactly.
#include "arena/io/bounds.h"

#include <gtest/gtest.h>

#include <string>

#include "arena/io/config_json.h"
#include "arena/run/match.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;

std::string problem_of(const std::string& json) {
  sim::WorldConfig config;
  const Json parsed = Json::parse(json);
  try {
    JsonReader reader(parsed, "in.json", "config");
    from_json(reader, config);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BoundsTest, RangesSayWhatIsAllowed) {
  EXPECT_EQ(bounds::to_string(bounds::duration_s(240)), "[1/240 s (one tick), 86400]");
  EXPECT_EQ(bounds::to_string(bounds::positive_duration_s()), "(0, 86400]");
  EXPECT_EQ(bounds::to_string(bounds::latency_s()), "[0, 60]");
  EXPECT_EQ(bounds::to_string(bounds::rate()), "[0, 1]");
  EXPECT_FALSE(bounds::out_of_range(86400.0, bounds::positive_duration_s()));
  EXPECT_EQ(bounds::out_of_range(86400.0000001, bounds::positive_duration_s()),
            "must be in (0, 86400], got 86400.0000001");
  EXPECT_EQ(bounds::check("--jobs", -1, bounds::count(0, 8)), "--jobs: must be in [0, 8], got -1");
  EXPECT_TRUE(bounds::out_of_range(std::numeric_limits<double>::infinity(), bounds::rate()));
  EXPECT_TRUE(bounds::out_of_range(std::numeric_limits<double>::quiet_NaN(), bounds::rate()));
}

TEST(BoundsTest, TheLargestDurationAtTheHighestRateIsAnExactTickCount) {
  const sim::wire::TickRate rate{bounds::kMaxPhysicsHz};
  const std::int64_t ticks = rate.ticks(bounds::kMaxDurationS);
  EXPECT_EQ(ticks, 8'640'000'000);
  EXPECT_EQ(rate.seconds(ticks), bounds::kMaxDurationS);
  EXPECT_LT(ticks, std::int64_t{1} << 53);
}

TEST(BoundsTest, HugeDurationsAndLatenciesNameTheKeyAndTheRange) {
  EXPECT_EQ(problem_of(R"({"referee": {"half_duration_s": 1e300}})"),
            "in.json: key 'config.referee.half_duration_s': must be in [1/240 s (one tick), "
            "86400], got 1e+300");
  EXPECT_EQ(problem_of(R"({"referee": {"half_duration_s": 1e17}})"),
            "in.json: key 'config.referee.half_duration_s': must be in [1/240 s (one tick), "
            "86400], got 1e+17");
  EXPECT_EQ(problem_of(R"({"radio": {"latency_s": 1e308}})"),
            "in.json: key 'config.radio.latency_s': must be in [0, 60], got 1e+308");
  EXPECT_EQ(problem_of(R"({"referee": {"latency_s": 1e308}})"),
            "in.json: key 'config.referee.latency_s': must be in [0, 60], got 1e+308");
  EXPECT_EQ(problem_of(R"({"camera": {"latency_s": 61}})"),
            "in.json: key 'config.camera.latency_s': must be in [0, 60], got 61");
  EXPECT_EQ(problem_of(R"({"referee": {"half_time_break_s": 86400.0000001}})"),
            "in.json: key 'config.referee.half_time_break_s': must be in [0, 86400], got "
            "86400.0000001");
}

TEST(BoundsTest, AHalfShorterThanOneTickIsRefused) {
  EXPECT_EQ(problem_of(R"({"referee": {"half_duration_s": 0.004}})"),
            "in.json: key 'config.referee.half_duration_s': must be in [1/240 s (one tick), "
            "86400], got 0.004");
  EXPECT_EQ(problem_of(R"({"physics": {"physics_hz": 100}, "camera": {"frame_hz": 20},
                           "referee": {"half_duration_s": 0.01}})"),
            "");
  const Result<MatchConfig> tiny = with_half_duration(MatchConfig{}, 1.0 / 480);
  ASSERT_FALSE(tiny.ok());
  EXPECT_PRED2(contains, tiny.error().what(), "--half-s: must be in [1/240 s (one tick), 86400]");
  EXPECT_FALSE(with_half_duration(MatchConfig{}, 1e300).ok());
  EXPECT_TRUE(with_half_duration(MatchConfig{}, 1.0 / 240).ok());
}

TEST(BoundsTest, PhysicalConstantsHaveUpperBounds) {
  EXPECT_EQ(problem_of(R"({"robot": {"max_speed_mps": 1e300}})"),
            "in.json: key 'config.robot.max_speed_mps': must be in (0, 100], got 1e+300");
  EXPECT_EQ(problem_of(R"({"robot": {"mass_kg": 0}})"),
            "in.json: key 'config.robot.mass_kg': must be in (0, 1000], got 0");
  EXPECT_EQ(problem_of(R"({"ball": {"friction": 101}})"),
            "in.json: key 'config.ball.friction': must be in [0, 100], got 101");
  EXPECT_EQ(problem_of(R"({"field": {"length_m": 1e9}})"),
            "in.json: key 'config.field.length_m': must be in (0, 100], got 1e+09");
  EXPECT_EQ(problem_of(R"({"camera": {"noise_y_sigma": 300}})"),
            "in.json: key 'config.camera.noise_y_sigma': must be in [0, 255], got 300");
  EXPECT_EQ(problem_of(R"({"camera": {"models": {"blue": {"rz_rad": 90}}}})"),
            "in.json: key 'config.camera.models.blue.rz_rad': must be in [-10, 10], got 90");
  // Each bound is far beyond a real Small-Size value: the defaults sit well inside them.
  EXPECT_EQ(problem_of(R"({"robot": {"max_speed_mps": 100, "max_accel_mps2": 10000,
                           "kick_speed_max_mps": 100, "mass_kg": 1000}})"),
            "");
}

}  // namespace
}  // namespace arena
