// One team's overhead camera (paper, section 2.2.1): renders a 640 x 480 UYVY frame of the
// ground truth as the camera would see it, through the team's pinhole-with-distortion model.
//
// What is drawn: the green carpet with its white lines, the walls (tops and inner faces) and
// goal boxes, the grey floor beyond; the orange ball, shaded and smeared over the exposure
// when it moves; each robot as a black cylinder (top at its true height, sides visible off
// axis) with its team's centre marker and identification markers, and its dribbler housing.
// Robots are drawn over the ball, so a ball under a robot's edge or on a dribbler is hidden,
// as it was from a real overhead camera.
//
// Realism, all from the team's own camera random stream: per-pixel sensor noise, a fixed
// illumination fall-off toward the corners, a per-frame brightness jitter, and dropped frames.
// Speed: the static scene is rendered once (4x4 supersampled) into a cached
// background; each frame is that background plus noise read from a precomputed Gaussian tile at
// a random offset (sim/camera_noise.h: one saturating pass, no per-pixel draw), and then only
// the moving objects are drawn, each over the row spans it can touch (sim/camera_raster.h),
// with analytic anti-aliasing at their edges and the distortion taken as locally affine over
// an object (one projection per object, none per pixel).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/ball.h"
#include "sim/camera_config.h"
#include "sim/camera_noise.h"
#include "sim/robot.h"
#include "sim/truth.h"
#include "sim/wire/camera_frame.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/random_stream.h"

namespace sim {

struct CameraStats {
  std::int64_t captured = 0;
  std::int64_t dropped = 0;
};

class Camera {
 public:
  Camera(const CameraConfig& config, const wire::FieldGeometry& field, const RobotConfig& robot,
         const BallConfig& ball, wire::TeamColour team, wire::RandomStream stream);

  const wire::CameraModel& model() const { return model_; }
  const CameraStats& stats() const { return stats_; }

  // The camera knocked to a new pose (a camera bump fault): the static scene is drawn again.
  void move_to(const wire::CameraModel& model);
  // A frame captured now, or nothing when this frame is dropped. `frame` is reused.
  bool capture(const WorldTruth& truth, std::int64_t sequence, wire::CameraFrame& frame);
  // Renders without the drop decision (for tools that must show a given instant).
  void render(const WorldTruth& truth, wire::CameraFrame& frame);
  // The field with nothing on it (robots off, the ball in the referee's hand), with the camera's
  // noise: what a team sees at game setup, when it calibrates its camera.
  void render_empty_field(wire::Time now, wire::CameraFrame& frame);
  // The clean static scene (no noise), e.g. for calibration tests.
  const std::vector<std::uint8_t>& background() const { return background_; }

 private:
  // A robot's top as seen from straight above, in its own frame, pre-filtered to the pixel
  // footprint so that sampling it at a pixel centre gives that pixel's coverage.
  struct Sprite {
    int size = 0;            // texels per side
    double texel_m = 0.003;  // half a pixel footprint: the sprite is already filtered
    double half_extent_m = 0;
    std::vector<std::uint8_t> texels;  // premultiplied (alpha Y, alpha U, alpha V, 255 alpha)
  };
  struct Canvas;  // one frame's pixels, gain, noise window and jitter (camera.cpp)
  const Sprite& sprite(wire::TeamColour team, int id);
  Sprite build_sprite(wire::TeamColour team, int id) const;
  void build_background();
  void build_gain();
  float gain(int u, int v) const {
    return gain_col_[static_cast<std::size_t>(u)] + gain_row_[static_cast<std::size_t>(v)];
  }
  enum class Surface { kCarpet, kLine, kWallTop, kWallFace, kFloor };
  Surface static_paint(double u, double v, const wire::Mat3& to_world) const;
  Yuv surface_colour(Surface s) const;
  Yuv supersampled(int u, int v, const wire::Mat3& to_world) const;
  // The object passes, each over the rows and columns its shape can touch.
  void draw_ball(const WorldTruth& truth, const Canvas& canvas) const;
  void draw_housing(const RobotTruth& robot, const Canvas& canvas) const;
  void draw_side(const RobotTruth& robot, const Sprite& sp, const Canvas& canvas) const;
  void draw_top(const RobotTruth& robot, const Sprite& sp, const Canvas& canvas) const;

  CameraConfig config_;
  wire::FieldGeometry field_;
  RobotConfig robot_;
  BallConfig ball_;
  wire::CameraModel model_;
  wire::RandomStream stream_;
  std::vector<std::uint8_t> background_;  // clean UYVY of the static scene
  std::vector<float> gain_col_;           // illumination gain: column terms (build_gain)
  std::vector<float> gain_row_;           // and row terms
  NoiseTile noise_;
  std::vector<std::optional<Sprite>> sprites_;  // by team and id, built on first use
  double nominal_metres_per_px_ = 0.006;
  std::size_t noise_offset_ = 0;  // this frame's window into the noise tile
  int jitter_ = 0;                // this frame's brightness offset on Y
  CameraStats stats_;
};

}  // namespace sim
