// Rendering what a team's camera saw, with the vision overlay; see team_view.h.
#include "arena/report/team_view.h"

#include <optional>
#include <string>

#include "arena/report/overlay.h"
#include "arena/run/perceiving_team.h"
#include "arena/run/scenario_run.h"
#include "sim/camera.h"
#include "stp/vision/calibration.h"
#include "stp/vision/vision.h"

namespace arena {

namespace {

std::array<Rgb, sim::wire::kPaintCount> paint_colours(const sim::CameraConfig& camera) {
  std::array<Rgb, sim::wire::kPaintCount> colours{};
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const sim::Yuv& p = camera.paints[i];
    colours[i] = yuv_to_rgb(p.y, p.u, p.v);
  }
  return colours;
}

// The team's calibrated model, or one calibrated now from an empty-field frame of `camera`.
sim::wire::CameraModel calibrated_model(const Scenario& s, sim::wire::TeamColour team,
                                        PerceivingTeam* perceiving, sim::Camera& camera,
                                        sim::wire::Time now) {
  if (perceiving != nullptr && perceiving->team().report().calibration) {
    return perceiving->team().report().calibration->model;
  }
  const stp::TeamConfig config = idle_team_config(s.config, team);
  const sim::wire::CameraModel guess =
      stp::vision::initial_guess(config.camera_guess.height_m, config.camera_guess.focal_px);
  sim::wire::CameraFrame empty;
  camera.render_empty_field(now, empty);
  return stp::vision::calibrate_camera(empty, s.config.field, guess, config.calibration).model;
}

void overlay_vision(const Scenario& s, sim::wire::TeamColour team,
                    const sim::wire::CameraModel& model, const sim::wire::CameraFrame& frame,
                    RgbImage& image) {
  const stp::TeamConfig config = idle_team_config(s.config, team);
  stp::vision::Vision vision(config.vision, team, model);
  const sim::wire::DetectionFrame detections = vision.process(frame);
  OverlayStyle style;
  style.ball_height_m = config.vision.ball.radius_m;
  style.ball_radius_m = s.config.ball.radius_m;
  style.robot_top_height_m = config.vision.robots.top_height_m;
  draw_vision_overlay(image, vision.segmenter().regions().all(), paint_colours(s.config.camera),
                      detections, vision.geometry(), style);
}

}  // namespace

Result<RgbImage> render_team_view(const Scenario& s, std::uint64_t seed,
                                  const TeamViewRequest& request) {
  if (!(request.t_s >= 0 && request.t_s <= s.duration_s)) {
    return InputError("--t: must be in [0, duration_s = " + format_number(s.duration_s) +
                      "] of scenario " + s.name + ", got " + format_number(request.t_s));
  }
  NullLogSink sink;
  ScenarioRun run(s, seed, sink);
  const std::int64_t target = run.world().rate().ticks(request.t_s);
  while (true) {
    run.handle_tick();
    if (run.world().now().tick >= target) break;
    run.step();
  }
  PerceivingTeam* perceiving = run.team(request.team);
  std::optional<sim::Camera> own_camera;
  sim::Camera* camera = nullptr;
  if (sim::CameraLink* link = run.camera(request.team)) camera = link->camera();
  if (camera == nullptr) {
    const std::string stream = std::string(sim::wire::to_string(request.team)) + "/camera";
    own_camera.emplace(s.config.camera, s.config.field, s.config.robot, s.config.ball, request.team,
                       sim::wire::RandomStream(seed, stream));
    camera = &*own_camera;
  }
  const sim::wire::Time now = run.world().now();
  std::optional<sim::wire::CameraModel> model;
  if (request.overlay) model = calibrated_model(s, request.team, perceiving, *camera, now);
  sim::wire::CameraFrame frame;
  camera->render(run.world().truth(), frame);
  RgbImage image = to_rgb(frame);
  if (model) overlay_vision(s, request.team, *model, frame, image);
  return image;
}

}  // namespace arena
