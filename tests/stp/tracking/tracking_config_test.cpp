// The tracker's config checks (stp/tracking/tracking_config.cpp): the defaults pass and a bad
// field is named.
#include "stp/tracking/tracking_config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tracking {
namespace {

TEST(TrackingConfigTest, DefaultsAreValid) {
  EXPECT_EQ(TrackerConfig{}.validate(), std::nullopt);
}

TEST(TrackingConfigTest, BadFieldsAreNamed) {
  TrackerConfig c;
  c.ball.gate_chi2 = 0.0;
  EXPECT_EQ(c.validate(), "ball.gate_chi2 must be > 0");
  c = {};
  c.own.commanded_accel_noise_m2ps3 = -1.0;
  EXPECT_EQ(c.validate(), "own.commanded_accel_noise_m2ps3 must be >= 0");
  c = {};
  c.opponents.position_std_m = std::nan("");
  EXPECT_EQ(c.validate(), "opponents.position_std_m must be > 0");
  c = {};
  c.ball.roll_ratio = 1.5;
  EXPECT_EQ(c.validate(), "ball.roll_ratio must be < 1");
  c = {};
  c.opponents.confirm_frames = 0;
  EXPECT_EQ(c.validate(), "opponents.confirm_frames must be >= 1");
}

}  // namespace
}  // namespace stp::tracking
