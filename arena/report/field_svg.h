// A top-down picture of the field at one instant as a self-contained SVG (`arena render`),
// in the spirit of the paper's Fig. 5: the carpet, its lines, centre circle, defense
// areas, penalty marks and goals; every robot in its team's colour with its heading and id; the
// ball; and over them each acting robot's debug output in dark lines: its planned path as a
// polyline, its aim point as a dashed line from the ball, its target position as a cross, and a
// label with its tactic and skill. Labels are placed beside their robots so that none leaves the
// picture or covers another (label_placement.h); each is drawn at its box's width (SVG
// textLength), so the box it was placed with is the box it covers.
//
// The picture is drawn from plain values (FieldPicture; log_frame.h fills one from a match log),
// world frame, metres. It is scaled to kSvgPixelsPerMetre with +x to the right and +y up, as the
// field is drawn in the paper; coordinates are written with one decimal (0.4 mm), so the same
// picture always gives the same bytes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arena/report/label_placement.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/vec2.h"

namespace arena {

inline constexpr double kSvgPixelsPerMetre = 250.0;

struct PictureRobot {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  int id = 0;
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

// What an acting robot was doing (a RobotReport as the log keeps it).
struct PicturePlan {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  int id = 0;
  std::string tactic;  // the tactic line
  std::string skill;
  std::optional<sim::wire::Vec2> aim_m;
  std::optional<sim::wire::Vec2> target_m;
  std::vector<sim::wire::Vec2> path_m;
};

struct FieldPicture {
  sim::wire::FieldGeometry field;
  double robot_radius_m = 0.09;
  double ball_radius_m = 0.0215;
  std::string caption;  // one line above the field, and the SVG's title
  std::optional<sim::wire::Vec2> ball_m;
  std::vector<PictureRobot> robots;
  std::vector<PicturePlan> plans;
};

// The SVG document (UTF-8, ending in a newline). Text is escaped; plans of robots that are not
// in `robots` still get their path, aim and target, but no label.
std::string field_svg(const FieldPicture& picture);

// The boxes of the picture's labels in picture pixels, one per plan whose robot is in `robots`,
// in plan order; and the picture's size. field_svg draws the labels in these boxes.
std::vector<LabelBox> field_label_boxes(const FieldPicture& picture);
LabelBox field_picture_bounds(const FieldPicture& picture);

}  // namespace arena
