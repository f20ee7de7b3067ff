// Drawing the field picture as SVG; see field_svg.h.
#include "arena/report/field_svg.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "arena/io/html_escape.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

constexpr double kCaptionPx = 28.0;  // the band above the field that holds the caption
constexpr double kMarginM = 0.06;    // beyond the walls and goals
constexpr double kCrossHalfM = 0.04;
constexpr double kLabelGapPx = 4.0;  // from the robot's edge
constexpr double kLabelFontPx = 13.0;
constexpr double kLabelCharPx = 7.2;  // sans-serif at 13 px averages less; textLength makes it so
constexpr double kLabelHeightPx = 17.0;
constexpr double kLabelPadPx = 2.0;  // inside the box, left and right

// Fig. 5 draws debug output in dark lines; each team's are a dark shade of its colour.
const char* team_fill(TeamColour t) {
  return t == TeamColour::kYellow ? "#f5d90a" : "#2f6fde";
}
const char* team_ink(TeamColour t) {
  return t == TeamColour::kYellow ? "#5c4a00" : "#0a1f5c";
}
const char* team_name(TeamColour t) {
  return t == TeamColour::kYellow ? "yellow" : "blue";
}

std::string num(double v) {
  char buffer[32];
  const double rounded = std::round(v * 10.0) / 10.0;
  std::snprintf(buffer, sizeof buffer, "%.1f", rounded == 0.0 ? 0.0 : rounded);  // no "-0.0"
  return buffer;
}

// World metres to picture pixels: +x right, +y up, the field centred below the caption.
class Canvas {
 public:
  explicit Canvas(const sim::wire::FieldGeometry& f)
      : extent_x_m_(f.half_length() + f.goal_depth_m + f.goal_wall_thickness_m + kMarginM),
        extent_y_m_(f.half_width() + f.wall_thickness_m + kMarginM) {}

  double width_px() const { return 2 * extent_x_m_ * kSvgPixelsPerMetre; }
  double height_px() const { return kCaptionPx + 2 * extent_y_m_ * kSvgPixelsPerMetre; }
  std::string x(double x_m) const { return num((x_m + extent_x_m_) * kSvgPixelsPerMetre); }
  std::string y(double y_m) const {
    return num(kCaptionPx + (extent_y_m_ - y_m) * kSvgPixelsPerMetre);
  }
  std::string len(double m) const { return num(m * kSvgPixelsPerMetre); }
  double px_x(double x_m) const { return (x_m + extent_x_m_) * kSvgPixelsPerMetre; }
  double px_y(double y_m) const { return kCaptionPx + (extent_y_m_ - y_m) * kSvgPixelsPerMetre; }
  std::string point(Vec2 p) const { return x(p.x) + "," + y(p.y); }
  // A rectangle from its corner of least x and greatest y (the top left in the picture).
  std::string rect(double x_min, double y_max, double w_m, double h_m) const {
    return "x=\"" + x(x_min) + "\" y=\"" + y(y_max) + "\" width=\"" + len(w_m) + "\" height=\"" +
           len(h_m) + "\"";
  }
  std::string line(Vec2 a, Vec2 b) const {
    return "x1=\"" + x(a.x) + "\" y1=\"" + y(a.y) + "\" x2=\"" + x(b.x) + "\" y2=\"" + y(b.y) +
           "\"";
  }
  std::string circle(Vec2 c, double r_m) const {
    return "cx=\"" + x(c.x) + "\" cy=\"" + y(c.y) + "\" r=\"" + len(r_m) + "\"";
  }

 private:
  double extent_x_m_;
  double extent_y_m_;
};

void draw_field(std::ostream& out, const Canvas& c, const sim::wire::FieldGeometry& f) {
  const double hl = f.half_length(), hw = f.half_width();
  const double wall = f.wall_thickness_m;
  out << "<rect class=\"walls\" "
      << c.rect(-hl - wall, hw + wall, f.length_m + 2 * wall, f.width_m + 2 * wall)
      << " fill=\"#3a3a3a\"/>\n";
  out << "<rect class=\"carpet\" " << c.rect(-hl, hw, f.length_m, f.width_m)
      << " fill=\"#2e7d32\"/>\n";
  for (const int sign : {-1, 1}) {  // goal boxes behind each goal line
    const double back = f.goal_depth_m + f.goal_wall_thickness_m;
    const double x_min = sign < 0 ? -hl - back : hl;
    out << "<rect class=\"goal\" "
        << c.rect(x_min, f.goal_width_m / 2 + f.goal_wall_thickness_m, back,
                  f.goal_width_m + 2 * f.goal_wall_thickness_m)
        << " fill=\"#3a3a3a\"/>\n";
    const double inner_min = sign < 0 ? -hl - f.goal_depth_m : hl;
    out << "<rect class=\"goal-inside\" "
        << c.rect(inner_min, f.goal_width_m / 2, f.goal_depth_m, f.goal_width_m)
        << " fill=\"#bdbdbd\"/>\n";
  }
  const double lw = f.line_width_m;
  out << "<g class=\"lines\" stroke=\"#ffffff\" stroke-width=\"" << c.len(lw)
      << "\" fill=\"none\">\n";
  out << "<rect " << c.rect(-hl + lw / 2, hw - lw / 2, f.length_m - lw, f.width_m - lw) << "/>\n";
  out << "<line " << c.line({0, hw}, {0, -hw}) << "/>\n";
  out << "<circle " << c.circle({0, 0}, f.centre_circle_radius_m) << "/>\n";
  for (const int sign : {-1, 1}) {
    const double x_min = sign < 0 ? -hl : hl - f.defense_area_depth_m;
    out << "<rect class=\"defense-area\" "
        << c.rect(x_min, f.defense_area_width_m / 2, f.defense_area_depth_m, f.defense_area_width_m)
        << "/>\n";
  }
  out << "</g>\n";
  for (const int sign : {-1, 1}) {
    out << "<circle class=\"penalty-mark\" " << c.circle(f.penalty_mark(sign), 1.5 * lw)
        << " fill=\"#ffffff\"/>\n";
  }
}

void draw_robot(std::ostream& out, const Canvas& c, const PictureRobot& r, double radius_m) {
  // The heading mark runs from half the radius to the kicker, leaving the centre to the id.
  const Vec2 heading{std::cos(r.theta_rad), std::sin(r.theta_rad)};
  const Vec2 front = r.pos_m + heading * radius_m;
  const Vec2 inner = r.pos_m + heading * (0.5 * radius_m);
  out << "<g class=\"robot " << team_name(r.team) << "\">";
  out << "<circle class=\"robot\" " << c.circle(r.pos_m, radius_m) << " fill=\""
      << team_fill(r.team) << "\" stroke=\"#000000\" stroke-width=\"1.5\"/>";
  out << "<line class=\"heading\" " << c.line(inner, front)
      << " stroke=\"#000000\" stroke-width=\"3\"/>";
  out << "<text x=\"" << c.x(r.pos_m.x) << "\" y=\"" << c.y(r.pos_m.y)
      << "\" dy=\"0.35em\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">" << r.id
      << "</text></g>\n";
}

const PictureRobot* find_robot(const FieldPicture& p, TeamColour team, int id) {
  for (const PictureRobot& r : p.robots) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

std::string label_text(const PicturePlan& plan) {
  return plan.tactic + (plan.skill.empty() ? "" : " / " + plan.skill);
}

// Draws the plan's path, aim and target, and its label in `box` when it has one.
void draw_plan(std::ostream& out, const Canvas& c, const FieldPicture& picture,
               const PicturePlan& plan, const LabelBox* box) {
  const char* ink = team_ink(plan.team);
  const PictureRobot* robot = find_robot(picture, plan.team, plan.id);
  out << "<g class=\"plan " << team_name(plan.team) << "\" stroke=\"" << ink
      << "\" fill=\"none\" stroke-width=\"2\">\n";
  if (!plan.path_m.empty()) {
    // A one-point path is the way-point alone: drawn from the robot, where it is known.
    std::vector<Vec2> points = plan.path_m;
    if (points.size() == 1 && robot != nullptr) points.insert(points.begin(), robot->pos_m);
    out << "<polyline class=\"path\" points=\"";
    for (std::size_t i = 0; i < points.size(); ++i) out << (i ? " " : "") << c.point(points[i]);
    out << "\"/>\n";
  }
  if (plan.aim_m && picture.ball_m) {
    out << "<line class=\"aim\" " << c.line(*picture.ball_m, *plan.aim_m)
        << " stroke-dasharray=\"8 5\"/>\n";
  }
  if (plan.target_m) {
    const Vec2 t = *plan.target_m;
    const double h = kCrossHalfM;
    out << "<path class=\"target\" d=\"M" << c.point(t + Vec2{-h, -h}) << " L"
        << c.point(t + Vec2{h, h}) << " M" << c.point(t + Vec2{-h, h}) << " L"
        << c.point(t + Vec2{h, -h}) << "\" stroke-width=\"3\"/>\n";
  }
  if (box != nullptr) {
    // The baseline sits where 13 px text fills the box's height without descenders leaving it.
    out << "<text class=\"label\" x=\"" << num(box->x + kLabelPadPx) << "\" y=\""
        << num(box->y + kLabelHeightPx - 4.0) << "\" textLength=\"" << num(box->w - 2 * kLabelPadPx)
        << "\" lengthAdjust=\"spacingAndGlyphs\" font-size=\"" << num(kLabelFontPx)
        << "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\" fill=\"" << ink << "\">"
        << xml_escaped(label_text(plan)) << "</text>\n";
  }
  out << "</g>\n";
}

}  // namespace

LabelBox field_picture_bounds(const FieldPicture& picture) {
  const Canvas c(picture.field);
  return {0.0, kCaptionPx, c.width_px(), c.height_px() - kCaptionPx};
}

std::vector<LabelBox> field_label_boxes(const FieldPicture& picture) {
  const Canvas c(picture.field);
  const double r = picture.robot_radius_m * kSvgPixelsPerMetre;
  std::vector<LabelBox> robots;
  for (const PictureRobot& robot : picture.robots)
    robots.push_back({c.px_x(robot.pos_m.x) - r, c.px_y(robot.pos_m.y) - r, 2 * r, 2 * r});
  std::vector<LabelRequest> requests;
  for (const PicturePlan& plan : picture.plans) {
    const PictureRobot* robot = find_robot(picture, plan.team, plan.id);
    if (robot == nullptr) continue;
    const double w = 2 * kLabelPadPx + kLabelCharPx * static_cast<double>(label_text(plan).size());
    requests.push_back(
        {c.px_x(robot->pos_m.x), c.px_y(robot->pos_m.y), r, w, kLabelHeightPx, kLabelGapPx});
  }
  return place_labels(requests, field_picture_bounds(picture), robots);
}

std::string field_svg(const FieldPicture& picture) {
  const Canvas c(picture.field);
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(c.width_px()) << "\" height=\""
      << num(c.height_px()) << "\" viewBox=\"0 0 " << num(c.width_px()) << " " << num(c.height_px())
      << "\" font-family=\"sans-serif\">\n";
  out << "<title>" << xml_escaped(picture.caption) << "</title>\n";
  out << "<rect class=\"background\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out << "<text class=\"caption\" x=\"8\" y=\"19\" font-size=\"15\">"
      << xml_escaped(picture.caption) << "</text>\n";
  draw_field(out, c, picture.field);
  for (const PictureRobot& r : picture.robots) draw_robot(out, c, r, picture.robot_radius_m);
  if (picture.ball_m) {
    out << "<circle class=\"ball\" " << c.circle(*picture.ball_m, picture.ball_radius_m)
        << " fill=\"#ff8c00\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  }
  const std::vector<LabelBox> boxes = field_label_boxes(picture);
  std::size_t label = 0;
  for (const PicturePlan& plan : picture.plans) {
    const bool labelled = find_robot(picture, plan.team, plan.id) != nullptr;
    draw_plan(out, c, picture, plan, labelled ? &boxes[label++] : nullptr);
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace arena
