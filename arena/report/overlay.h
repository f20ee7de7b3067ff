// What a team's vision made of a frame, drawn on the camera image for a person to check
// (`arena frame --overlay`): the bounding box of every colour region in its
// paint's colour, a circle around each ball detection, and for each own robot a cross at its
// centre, a line along its heading and its id in a tiny 3 x 5 pixel digit font; opponents get
// a plain cross. Detections are field positions; they are put back into the image through the
// team's own (calibrated) camera model at the height the vision used, so a mark off its blob
// shows a vision or calibration error.
#pragma once

#include <array>
#include <span>

#include "arena/io/png_writer.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/paint.h"
#include "stp/vision/image_geometry.h"
#include "stp/vision/regions.h"

namespace arena {

struct OverlayStyle {
  Rgb ball{255, 0, 255};      // magenta circles
  Rgb own{255, 255, 255};     // white crosses, heading lines and ids
  Rgb opponent{255, 40, 40};  // red crosses
  Rgb label_background{0, 0, 0};
  int digit_scale = 2;                 // each font pixel is drawn this many pixels wide
  double ball_height_m = 0.0215;       // the ball's centre
  double robot_top_height_m = 0.15;    // robot tops, where the markers are
  double heading_length_m = 0.12;      // from the robot's centre
  double ball_circle_margin_px = 3.0;  // beyond the ball's imaged radius
  double ball_radius_m = 0.0215;
  int cross_half_px = 6;
};

// Drawing primitives, clipped to the image.
void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour);
void draw_box(RgbImage& image, int x_min, int y_min, int x_max, int y_max, Rgb colour);
void draw_circle(RgbImage& image, double cx, double cy, double radius, Rgb colour);
void draw_cross(RgbImage& image, int cx, int cy, int half, Rgb colour);
// A non-negative number in the 3 x 5 font, top-left corner at (x, y), on a filled background.
void draw_number(RgbImage& image, int x, int y, int number, int scale, Rgb colour, Rgb background);

// The regions (each box one pixel outside the region) and the detections.
void draw_vision_overlay(RgbImage& image, std::span<const stp::vision::Region> regions,
                         const std::array<Rgb, sim::wire::kPaintCount>& paint_colours,
                         const sim::wire::DetectionFrame& detections,
                         const stp::vision::ImageGeometry& geometry, const OverlayStyle& style);

}  // namespace arena
