// The known 3-D geometry of the empty field that camera calibration fits (paper, section
// 2.2.1: "a parametric camera model learned during game setup"; stp/vision/calibration.h).
//
// Everything calibration measures is an edge that a search line in the image crosses, and every
// such edge lies on an axis-parallel straight line or on the centre circle, at a known height:
// - painted lines on the carpet (z = 0): the centre line, the centre circle, the defense-area
//   lines and the goal lines across the goal mouths; each is measured by its centre, the mean of
//   its two sides (carpet -> white -> carpet);
// - the walls, crossed from the field outwards: the boundary line's inner side (carpet -> white,
//   z = 0), the foot of the wall's inner face (white line -> shaded face, z = 0), the inner edge
//   of the wall top (face -> white top, z = wall height) and its outer edge (top -> grey floor,
//   z = wall height). The two edges at the wall height are what make the camera height
//   observable: over a planar scene seen from nearly straight above only focal / height is.
//
// A feature is one such structure: its edges in the order a search line meets them going
// outwards, the surfaces (tones) between them, and the stretches where nothing else is near
// (away from corners, line junctions and the goal boxes, whose walls are left out: they are
// short and their height is not the same in every field description).
#pragma once

#include <string>
#include <vector>

#include "sim/wire/camera_model.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/vec2.h"

namespace stp::vision {

// What an edge measurement is, for per-kind statistics of the reprojection error.
enum class EdgeKind {
  kPaintedLine,   // the centre of a painted line on the carpet (z = 0)
  kBoundaryLine,  // the inner side of the boundary line along a wall (z = 0)
  kFaceBottom,    // where the wall's inner face meets the carpet (z = 0)
  kTopInner,      // the inner edge of the wall top (z = wall height)
  kTopOuter,      // the outer edge of the wall top, against the floor (z = wall height)
};
inline constexpr int kEdgeKindCount = 5;
const char* edge_kind_name(EdgeKind kind);

// The surfaces a search line crosses.
enum class Tone { kCarpet, kWhite, kFace, kFloor };
inline constexpr int kToneCount = 4;

// An axis-parallel straight line or a circle about the field centre, at height z_m.
struct FieldCurve {
  enum class Shape {
    kConstX,  // the line x = value_m, running along y; parameter s = y
    kConstY,  // the line y = value_m, running along x; parameter s = x
    kCircle,  // the circle of radius value_m about the centre; parameter s = angle from +x
  };
  Shape shape = Shape::kConstX;
  double value_m = 0.0;
  double z_m = 0.0;
  int side = 1;  // straight lines: outward is +x (+y) for +1 and -x (-y) for -1; circles: +1

  sim::wire::Vec3 point(double s) const;
  sim::wire::Vec3 tangent(double s) const;  // unit, in the direction of increasing s
  sim::wire::Vec3 outward(double s) const;  // unit, horizontal, perpendicular to the tangent
  // The parameter of the curve point nearest to p (seen from above).
  double parameter_of(sim::wire::Vec2 p) const;

  bool operator==(const FieldCurve&) const = default;
};

// One measured position: the mean of edges first_edge..last_edge of a feature's fitted profile,
// which lies on `curve` (a painted line's centre is the mean of its two sides).
struct FeatureMeasurement {
  EdgeKind kind = EdgeKind::kPaintedLine;
  FieldCurve curve;
  int first_edge = 0;
  int last_edge = 0;
};

struct ParameterSpan {
  double from = 0.0, to = 0.0;
};

struct FieldFeature {
  std::string name;
  bool is_wall = false;
  std::vector<FieldCurve> edges;  // in the order a search line meets them going outwards
  std::vector<Tone> tones;        // edges.size() + 1 surfaces, the first one innermost
  std::vector<FeatureMeasurement> measurements;
  std::vector<ParameterSpan> spans;  // usable parameter ranges, each from < to
  double step = 0.002;               // sampling step of the parameter (metres or radians)
};

// Every feature of the field, walls first, in a fixed order.
std::vector<FieldFeature> field_features(const sim::wire::FieldGeometry& field);

}  // namespace stp::vision
