// The world's one delay type (sim/delay_line.h) and its three users: the radio, the RefBox link
// and the camera link each deliver exactly their latency in ticks after sending, in order.
#include "sim/delay_line.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/camera_link.h"
#include "sim/world.h"

namespace sim {
namespace {

TEST(DelayLineTest, ArrivesExactlyTheDelayLaterInSendingOrder) {
  DelayLine<std::string> line(3);
  line.send("a", wire::Time{10});
  line.send("b", wire::Time{10});
  line.send("c", wire::Time{11});
  for (int t = 10; t < 13; ++t) EXPECT_FALSE(line.take_arrived(wire::Time{t})) << t;
  EXPECT_EQ(line.take_all_arrived(wire::Time{13}), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(line.size(), 1u);
  EXPECT_EQ(line.take_arrived(wire::Time{14}), "c");
  EXPECT_FALSE(line.take_arrived(wire::Time{100}));
}

TEST(DelayLineTest, ZeroDelayArrivesInTheSameTick) {
  DelayLine<int> line(0);
  line.send(7, wire::Time{5});
  EXPECT_EQ(line.take_arrived(wire::Time{5}), 7);
}

TEST(DelayLineTest, ALateReaderGetsEverythingDueInOrder) {
  DelayLine<int> line(2);
  for (int i = 0; i < 5; ++i) line.send(i, wire::Time{i});
  EXPECT_EQ(line.take_all_arrived(wire::Time{4}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(line.take_all_arrived(wire::Time{50}), (std::vector<int>{3, 4}));
}

TEST(DelayLineTest, TheRefBoxLinkDelaysCommandsByTheRefereeLatency) {
  WorldConfig config;
  config.referee.latency_s = 0.1;  // 24 ticks at 240 Hz
  World world(config, 1);
  const std::int64_t latency = world.rate().ticks(config.referee.latency_s);
  world.inject_referee(wire::RefereeCommand::kStop);
  for (std::int64_t t = 0; t < latency - 1; ++t) EXPECT_TRUE(world.step().referee.empty()) << t;
  EXPECT_EQ(world.step().referee, std::vector<wire::RefereeCommand>{wire::RefereeCommand::kStop});
}

TEST(DelayLineTest, TheCameraLinkDeliversEachTakenFrameOneVisionLatencyLater) {
  WorldConfig config;
  config.camera.drop_rate = 0.0;
  World world(config, 3);
  world.attach_camera(wire::TeamColour::kBlue, CameraOutput::kDetections, DetectionNoise{});
  CameraLink& camera = *world.camera(wire::TeamColour::kBlue);
  EXPECT_EQ(world.camera(wire::TeamColour::kYellow), nullptr);
  const std::int64_t latency = world.rate().ticks(config.camera.latency_s);
  ASSERT_GT(latency, 0);
  EXPECT_FALSE(camera.setup_frame(wire::Time{0}));  // no image to calibrate from
  const WorldTruth truth = world.truth();
  ASSERT_TRUE(camera.capture(truth, 0));
  EXPECT_FALSE(camera.take_arrived(truth.now + (latency - 1)));
  const std::optional<CameraDelivery> d = camera.take_arrived(truth.now + latency);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->detections.capture_time, truth.now);
  EXPECT_EQ(d->truth.now, truth.now);
  EXPECT_FALSE(camera.take_arrived(truth.now + latency));
}

TEST(DelayLineTest, ThePixelCameraHandsItsSetupFrameOverMarkedAndPlayFramesUnmarked) {
  WorldConfig config;
  config.camera.drop_rate = 0.0;
  World world(config, 3);
  world.attach_camera(wire::TeamColour::kYellow, CameraOutput::kPixels, DetectionNoise{});
  CameraLink& camera = *world.camera(wire::TeamColour::kYellow);
  std::optional<wire::CameraFrame> setup = camera.setup_frame(wire::Time{0});
  ASSERT_TRUE(setup);
  EXPECT_TRUE(setup->setup);
  EXPECT_EQ(setup->uyvy.size(), static_cast<std::size_t>(setup->width_px * setup->height_px * 2));
  // The setup frame's buffer goes back to the pool; the frame of play that reuses it is unmarked.
  camera.recycle(std::move(*setup));
  ASSERT_TRUE(camera.capture(world.truth(), 0));
  const std::optional<CameraDelivery> d = camera.take_arrived(wire::Time{camera.latency_ticks()});
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->frame.setup);
  EXPECT_EQ(d->frame.sequence, 0);
}

}  // namespace
}  // namespace sim
