// Camera calibration from one frame of the empty field (paper, section 2.2.1: "the world
// position of each object is then determined via a parametric camera model learned during game
// setup"). The model is sim::wire::CameraModel: a pinhole with one radial distortion
// coefficient; the principal point is taken as known (the image centre) and the estimate is
// of the other eight parameters: optical centre x, y, z, the tilts rx, ry, rz, focal length
// and k1.
//
// Method (a model-based edge fit in the spirit of Tsai 1987, "A versatile camera calibration
// technique", and of the field-line calibration of ssl-vision, Zickler et al. 2009, with
// out-of-plane edges added):
// 1. Sites. Every known edge of the field (stp/vision/field_features.h) is projected with the
//    current model; each image row or column that crosses a feature (whichever is closer to the
//    feature's normal) is one search line, and it crosses all of that feature's edges: one for
//    each side of a painted line, four across a wall (boundary line, foot of the inner face,
//    inner and outer edge of the top).
// 2. Profiles. Along the search line the luminance is modelled as piecewise constant between
//    the edges (carpet, white, shaded face, floor), seen through the pixel's box and smeared
//    by the edge's slant across the row: each pixel is the exact mean of the surfaces over it.
//    The best shift of the predicted pattern is found first by normalised cross-correlation
//    within a search window (coarse to fine over the rounds: 60, 6, then 2 pixels); then every
//    edge position and every tone's level are fitted to the pixels by Gauss-Newton with
//    Levenberg damping (the partial-area idea of Trujillo-Pino et al. 2013, "Accurate subpixel
//    edge location based on partial area effect"). This needs no threshold, is unbiased on
//    average over sub-pixel phases, and gives each edge its own standard deviation from the
//    fit's covariance. A profile that does not look like the prediction (poor correlation,
//    wrong contrast, edges out of order or spaced unlike the prediction, large misfit) gives
//    no sample.
// 3. Fit. The camera parameters minimise the sum of Huber losses (k = 1.345, with a robust
//    scale from the median absolute residual; Huber 1964) of the image distances between each
//    measured edge point and the projection of its known 3-D curve, each scaled by its own
//    standard deviation: Levenberg-Marquardt (Marquardt 1963) on the normal equations (Eigen),
//    derivatives by central differences of the model's own projection. The nearest curve point is
//    found by back-projecting the measured point onto the curve's plane; to first order the
//    distance does not depend on where along the curve that point is, so it is held fixed per
//    iteration.
// 4. Rounds. The first round uses only the walls (their bright band is unique within the wide
//    coarse window, so a rough initial guess cannot lock onto the wrong line), later rounds
//    use every feature with narrower windows, re-extracting all sites with the improved model,
//    until a round moves no projected field point by more than round_change_px.
//
// Why the wall tops matter: from nearly straight above, a planar scene fixes only focal /
// height; the camera height shows only in how much larger the ring of wall-top edges (0.1 m
// up) looks than the ring of edges on the carpet. At 3.5 m that ratio moves an end wall's top
// edges by only about 0.02 pixels per centimetre of height, so the height is only as good as
// the edges are free of bias at that level (the per-kind mean residual shows it): on the
// simulator's frames it comes out within about 6 mm, the other parameters far better. What
// perception needs, positions on the field at the heights of the ball and the robot tops, is
// insensitive to that error (see plane_disagreement): 10 mm of height moves a point at robot-top
// height near a corner by about 0.2 mm.
//
// Capture range of the initial guess: the wall band must fall within the coarse window, i.e.
// the guess's image of the walls within about 60 pixels of the truth; tried on the simulator:
// position within 0.3 m, tilts within 6 degrees, turn about the optical axis within 15 degrees,
// focal length within 14 %, height within 0.3 m (at 3.5 m), k1 from 0. The field looks the
// same after a half turn, so the guess also decides which goal is +x: a guess turned by about
// 180 degrees finds the mirrored camera, which explains the image just as well.
//
// Deterministic (no randomness, fixed orders) and never throws: failure is a status with a
// message, e.g. for a frame that is not an empty field seen from above.
#pragma once

#include <array>
#include <string>

#include "sim/wire/camera_frame.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/field_geometry.h"
#include "stp/vision/field_features.h"

namespace stp::vision {

struct CalibrationConfig {
  double coarse_window_px = 60.0;   // search half-width of the first round (walls only)
  double middle_window_px = 6.0;    // second round, all features
  double fine_window_px = 2.0;      // later rounds
  int max_rounds = 6;               // extraction rounds, at least 3
  int max_iterations = 50;          // Levenberg-Marquardt iterations per round
  bool fit_distortion = true;       // estimate k1 (else keep the guess's)
  double huber_k = 1.345;           // in robust standard deviations: 95 % efficiency
  double min_correlation = 0.8;     // of a search line with its predicted pattern
  double min_edge_contrast = 12.0;  // grey levels across each fitted edge
  double max_profile_rms = 16.0;    // grey levels of a profile's misfit (noise sigma is ~4)
  int min_wall_sites = 100;         // wall cross-sections needed in the first round
  double max_rms_px = 1.5;          // a final reprojection error above this is a failure
  double round_change_px = 0.005;   // converged when a round moves no field point more
};

enum class CalibrationStatus {
  kOk,
  kBadFrame,        // size or buffer inconsistent with the model's image size
  kBadGuess,        // the initial guess is not a camera above this field
  kTooFewFeatures,  // the field's walls and lines were not found
  kPoorFit,         // the fit left the plausible range or its error is too large
  kNoConvergence,   // the rounds did not settle (the model is still the best found)
};
const char* calibration_status_name(CalibrationStatus status);

struct EdgeKindStats {
  int samples = 0;       // inliers of this kind in the final fit
  double rms_px = 0.0;   // RMS image distance to the projected curve
  double mean_px = 0.0;  // mean signed distance, positive outwards: a bias shows here
};

// One standard deviation of each estimated parameter (from the fit's covariance).
struct CameraParameterSigma {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double rx_rad = 0.0, ry_rad = 0.0, rz_rad = 0.0;
  double focal_px = 0.0, k1 = 0.0;
};

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::kBadFrame;
  std::string message;           // what went wrong, or a one-line summary
  sim::wire::CameraModel model;  // the estimate (the initial guess if nothing was fitted)
  double rms_px = 0.0;           // reprojection error of the inliers
  int samples = 0;               // edge samples of the final round
  int inliers = 0;               // of those, within 3 robust standard deviations
  std::array<EdgeKindStats, kEdgeKindCount> per_kind{};  // indexed by EdgeKind
  CameraParameterSigma sigma;
  int rounds = 0;      // extraction rounds run
  int iterations = 0;  // Levenberg-Marquardt iterations, all rounds
  bool converged = false;

  bool ok() const { return status == CalibrationStatus::kOk; }
};

// The guess a team types in at setup: the camera `height_m` above the field centre, looking
// straight down, focal length `focal_px`, no distortion, principal point at the image centre.
sim::wire::CameraModel initial_guess(double height_m = 3.5, double focal_px = 580.0,
                                     int width_px = 640, int height_px = 480);

// Estimates the camera from `frame`, an image of the empty field (a ball tucked into a goal or
// a few objects do no harm), starting from `guess`, whose image size and principal point are
// kept.
CalibrationResult calibrate_camera(const sim::wire::CameraFrame& frame,
                                   const sim::wire::FieldGeometry& field,
                                   const sim::wire::CameraModel& guess,
                                   const CalibrationConfig& config = {});

// How far apart two models put the same pixel on the plane at height z_m: each point of a grid
// (spacing step_m) over the field inside the walls is projected with `reference` and
// back-projected with `other`. This is the position error a calibration gives perception.
struct PlaneDisagreement {
  double max_m = 0.0;
  double rms_m = 0.0;
  int points = 0;
};
PlaneDisagreement plane_disagreement(const sim::wire::CameraModel& reference,
                                     const sim::wire::CameraModel& other,
                                     const sim::wire::FieldGeometry& field, double z_m,
                                     double step_m = 0.05);

}  // namespace stp::vision
