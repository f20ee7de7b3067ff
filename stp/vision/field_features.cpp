// The field's calibration features; see field_features.h.
#include "stp/vision/field_features.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::vision {

namespace {

using sim::wire::Vec2;
using sim::wire::Vec3;
using Shape = FieldCurve::Shape;

// How far the samples keep from places where a search line would cross two structures.
constexpr double kJunctionMarginM = 0.03;  // a line meeting another line or a wall
constexpr double kCornerMarginM = 0.08;    // a wall meeting the next wall and its face
constexpr double kGoalMarginM = 0.05;      // a wall meeting a goal's side wall

// The parts of [from, to] outside every hole (holes as (centre, half width)).
std::vector<ParameterSpan> spans_without(double from, double to,
                                         std::vector<std::pair<double, double>> holes) {
  std::sort(holes.begin(), holes.end());
  std::vector<ParameterSpan> out;
  double start = from;
  for (const auto& [centre, half] : holes) {
    const double lo = centre - half, hi = centre + half;
    if (hi <= start || lo >= to) continue;
    if (lo > start) out.push_back({start, lo});
    start = std::max(start, hi);
  }
  if (start < to) out.push_back({start, to});
  return out;
}

FieldCurve line(Shape shape, double value_m, double z_m, int side) {
  return {shape, value_m, z_m, side};
}

// A painted line of width w whose centre is on `centre`: two edges, carpet-white-carpet.
FieldFeature painted_line(std::string name, FieldCurve centre, double width_m,
                          std::vector<ParameterSpan> spans, double step) {
  FieldFeature f;
  f.name = std::move(name);
  const double half = width_m / 2 * centre.side;
  FieldCurve inner = centre, outer = centre;
  inner.value_m -= half;
  outer.value_m += half;
  f.edges = {inner, outer};
  f.tones = {Tone::kCarpet, Tone::kWhite, Tone::kCarpet};
  f.measurements = {{EdgeKind::kPaintedLine, centre, 0, 1}};
  f.spans = std::move(spans);
  f.step = step;
  return f;
}

// A wall whose inner face is at coordinate sign * inner_m (x for end walls, y for side walls),
// with the boundary line painted along its foot.
FieldFeature wall(std::string name, Shape shape, int sign, double inner_m,
                  const sim::wire::FieldGeometry& g, std::vector<ParameterSpan> spans) {
  FieldFeature f;
  f.name = std::move(name);
  f.is_wall = true;
  const double h = g.wall_height_m;
  f.edges = {line(shape, sign * (inner_m - g.line_width_m), 0.0, sign),
             line(shape, sign * inner_m, 0.0, sign), line(shape, sign * inner_m, h, sign),
             line(shape, sign * (inner_m + g.wall_thickness_m), h, sign)};
  f.tones = {Tone::kCarpet, Tone::kWhite, Tone::kFace, Tone::kWhite, Tone::kFloor};
  const EdgeKind kinds[] = {EdgeKind::kBoundaryLine, EdgeKind::kFaceBottom, EdgeKind::kTopInner,
                            EdgeKind::kTopOuter};
  for (int i = 0; i < 4; ++i) f.measurements.push_back({kinds[i], f.edges[i], i, i});
  f.spans = std::move(spans);
  f.step = 0.002;
  return f;
}

void add_walls(const sim::wire::FieldGeometry& g, std::vector<FieldFeature>& out) {
  const double hl = g.half_length(), hw = g.half_width(), dw = g.defense_area_width_m / 2;
  const double beside_goal = g.goal_width_m / 2 + g.goal_wall_thickness_m + kGoalMarginM;
  for (int sx : {1, -1}) {
    // The end wall on both sides of the goal mouth, away from the defense-area side lines.
    const double j = kJunctionMarginM;
    auto end_spans = spans_without(beside_goal, hw - kCornerMarginM, {{dw, j}});
    auto lower = spans_without(-(hw - kCornerMarginM), -beside_goal, {{-dw, j}});
    end_spans.insert(end_spans.begin(), lower.begin(), lower.end());
    out.push_back(wall(sx > 0 ? "end wall +x" : "end wall -x", Shape::kConstX, sx, hl, g,
                       std::move(end_spans)));
  }
  for (int sy : {1, -1}) {
    // Side walls between the corners, away from the centre line.
    auto side_spans =
        spans_without(-(hl - kCornerMarginM), hl - kCornerMarginM, {{0.0, kJunctionMarginM}});
    out.push_back(wall(sy > 0 ? "side wall +y" : "side wall -y", Shape::kConstY, sy, hw, g,
                       std::move(side_spans)));
  }
}

void add_painted_lines(const sim::wire::FieldGeometry& g, std::vector<FieldFeature>& out) {
  const double hl = g.half_length(), hw = g.half_width(), w = g.line_width_m;
  const double r = g.centre_circle_radius_m, j = kJunctionMarginM;
  const double dd = g.defense_area_depth_m, dw = g.defense_area_width_m / 2;
  const double gw = g.goal_width_m / 2;
  out.push_back(painted_line("centre line", line(Shape::kConstX, 0.0, 0.0, 1), w,
                             spans_without(-hw + j, hw - j, {{-r, j}, {r, j}}), 0.002));
  // The circle, away from where it crosses the centre line (angles +-pi/2).
  const double gap = std::asin(std::min(1.0, j / r));
  const double pi = std::numbers::pi;
  out.push_back(painted_line("centre circle", line(Shape::kCircle, r, 0.0, 1), w,
                             {{-pi / 2 + gap, pi / 2 - gap}, {pi / 2 + gap, 3 * pi / 2 - gap}},
                             0.002 / r));
  for (int sx : {1, -1}) {
    const double x_front = sx * (hl - dd);
    out.push_back(painted_line("defense front", line(Shape::kConstX, x_front, 0.0, sx), w,
                               {{-dw + j, dw - j}}, 0.002));
    for (int sy : {1, -1}) {
      const double lo = hl - dd + j, hi = hl - j;
      const ParameterSpan span = sx > 0 ? ParameterSpan{lo, hi} : ParameterSpan{-hi, -lo};
      out.push_back(
          painted_line("defense side", line(Shape::kConstY, sy * dw, 0.0, sy), w, {span}, 0.002));
    }
    // The boundary line across the goal mouth, with the goal's carpet behind it.
    out.push_back(painted_line("goal line", line(Shape::kConstX, sx * (hl - w / 2), 0.0, sx), w,
                               {{-gw + j, gw - j}}, 0.002));
  }
}

}  // namespace

const char* edge_kind_name(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::kPaintedLine:
      return "painted line";
    case EdgeKind::kBoundaryLine:
      return "boundary line";
    case EdgeKind::kFaceBottom:
      return "wall face bottom";
    case EdgeKind::kTopInner:
      return "wall top inner";
    case EdgeKind::kTopOuter:
      return "wall top outer";
  }
  return "unknown";
}

Vec3 FieldCurve::point(double s) const {
  switch (shape) {
    case Shape::kConstX:
      return {value_m, s, z_m};
    case Shape::kConstY:
      return {s, value_m, z_m};
    case Shape::kCircle:
      return {value_m * std::cos(s), value_m * std::sin(s), z_m};
  }
  return {};
}

Vec3 FieldCurve::tangent(double s) const {
  switch (shape) {
    case Shape::kConstX:
      return {0.0, 1.0, 0.0};
    case Shape::kConstY:
      return {1.0, 0.0, 0.0};
    case Shape::kCircle:
      return {-std::sin(s), std::cos(s), 0.0};
  }
  return {};
}

Vec3 FieldCurve::outward(double s) const {
  switch (shape) {
    case Shape::kConstX:
      return {static_cast<double>(side), 0.0, 0.0};
    case Shape::kConstY:
      return {0.0, static_cast<double>(side), 0.0};
    case Shape::kCircle:
      return {std::cos(s), std::sin(s), 0.0};
  }
  return {};
}

double FieldCurve::parameter_of(Vec2 p) const {
  switch (shape) {
    case Shape::kConstX:
      return p.y;
    case Shape::kConstY:
      return p.x;
    case Shape::kCircle:
      return std::atan2(p.y, p.x);
  }
  return 0.0;
}

std::vector<FieldFeature> field_features(const sim::wire::FieldGeometry& field) {
  std::vector<FieldFeature> out;
  add_walls(field, out);
  add_painted_lines(field, out);
  return out;
}

}  // namespace stp::vision
