// Drawing the vision overlay; see overlay.h.
#include "arena/report/overlay.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

namespace arena {

namespace {

// The digits 0-9, five rows of three bits each (bit 2 is the left column).
constexpr std::array<std::array<unsigned char, 5>, 10> kDigits = {{
    {7, 5, 5, 5, 7},
    {2, 6, 2, 2, 7},
    {7, 1, 7, 4, 7},
    {7, 1, 7, 1, 7},
    {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7},
    {7, 1, 1, 1, 1},
    {7, 5, 7, 5, 7},
    {7, 5, 7, 1, 7},
}};

void put(RgbImage& image, int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = &image.rgb[(static_cast<size_t>(y) * image.width + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void fill(RgbImage& image, int x0, int y0, int w, int h, Rgb c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) put(image, x, y, c);
}

int px(double v) {
  return static_cast<int>(std::floor(v));
}

void draw_own(RgbImage& image, const sim::wire::RobotDetection& robot,
              const stp::vision::ImageGeometry& geometry, const OverlayStyle& style) {
  const auto centre = geometry.to_image(robot.pos_m, style.robot_top_height_m);
  if (!centre) return;
  const int cx = px(centre->u), cy = px(centre->v);
  draw_cross(image, cx, cy, style.cross_half_px, style.own);
  if (robot.theta_rad) {
    const sim::wire::Vec2 tip{robot.pos_m.x + style.heading_length_m * std::cos(*robot.theta_rad),
                              robot.pos_m.y + style.heading_length_m * std::sin(*robot.theta_rad)};
    if (const auto t = geometry.to_image(tip, style.robot_top_height_m)) {
      draw_line(image, cx, cy, px(t->u), px(t->v), style.own);
    }
  }
  if (robot.id) {
    draw_number(image, cx + style.cross_half_px + 2, cy + style.cross_half_px + 2, *robot.id,
                style.digit_scale, style.own, style.label_background);
  }
}

}  // namespace

void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  // Bresenham's line algorithm, all octants.
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    put(image, x0, y0, colour);
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void draw_box(RgbImage& image, int x_min, int y_min, int x_max, int y_max, Rgb colour) {
  draw_line(image, x_min, y_min, x_max, y_min, colour);
  draw_line(image, x_min, y_max, x_max, y_max, colour);
  draw_line(image, x_min, y_min, x_min, y_max, colour);
  draw_line(image, x_max, y_min, x_max, y_max, colour);
}

void draw_circle(RgbImage& image, double cx, double cy, double radius, Rgb colour) {
  const int steps = std::max(16, static_cast<int>(std::ceil(2 * std::numbers::pi * radius * 2)));
  for (int i = 0; i < steps; ++i) {
    const double a = 2 * std::numbers::pi * i / steps;
    put(image, px(cx + radius * std::cos(a)), px(cy + radius * std::sin(a)), colour);
  }
}

void draw_cross(RgbImage& image, int cx, int cy, int half, Rgb colour) {
  draw_line(image, cx - half, cy, cx + half, cy, colour);
  draw_line(image, cx, cy - half, cx, cy + half, colour);
}

void draw_number(RgbImage& image, int x, int y, int number, int scale, Rgb colour, Rgb background) {
  const std::string digits = std::to_string(number < 0 ? 0 : number);
  const int advance = 4 * scale;  // three columns and one of spacing
  fill(image, x - scale, y - scale, static_cast<int>(digits.size()) * advance + scale, 7 * scale,
       background);
  for (std::size_t k = 0; k < digits.size(); ++k) {
    const auto& rows = kDigits[static_cast<std::size_t>(digits[k] - '0')];
    const int left = x + static_cast<int>(k) * advance;
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col) {
        if (rows[row] & (4 >> col))
          fill(image, left + col * scale, y + row * scale, scale, scale, colour);
      }
  }
}

void draw_vision_overlay(RgbImage& image, std::span<const stp::vision::Region> regions,
                         const std::array<Rgb, sim::wire::kPaintCount>& paint_colours,
                         const sim::wire::DetectionFrame& detections,
                         const stp::vision::ImageGeometry& geometry, const OverlayStyle& style) {
  for (const stp::vision::Region& r : regions) {
    draw_box(image, r.x_min_px - 1, r.y_min_px - 1, r.x_max_px + 1, r.y_max_px + 1,
             paint_colours[static_cast<std::size_t>(r.paint)]);
  }
  for (const sim::wire::BallDetection& b : detections.balls) {
    const auto p = geometry.to_image(b.pos_m, style.ball_height_m);
    if (!p) continue;
    const double radius_px =
        style.ball_radius_m / geometry.metres_per_px(b.pos_m, style.ball_height_m);
    draw_circle(image, p->u, p->v, radius_px + style.ball_circle_margin_px, style.ball);
  }
  for (const sim::wire::RobotDetection& r : detections.own) draw_own(image, r, geometry, style);
  for (const sim::wire::RobotDetection& r : detections.opponents) {
    if (const auto p = geometry.to_image(r.pos_m, style.robot_top_height_m)) {
      draw_cross(image, px(p->u), px(p->v), style.cross_half_px, style.opponent);
    }
  }
}

}  // namespace arena
