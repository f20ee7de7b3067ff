// Colour thresholds and their defaults; see colour_thresholds.h.
#include "stp/vision/colour_thresholds.h"

#include <cmath>
#include <string_view>

namespace stp::vision {
namespace {

using sim::wire::Paint;

std::optional<std::string> check_range(std::string_view channel, int lo, int hi) {
  if (lo <= hi) return std::nullopt;
  return "box " + std::string(channel) + "_min " + std::to_string(lo) + " > " +
         std::string(channel) + "_max " + std::to_string(hi);
}

std::optional<std::string> check_radius(std::string_view channel, double r) {
  if (std::isfinite(r) && r > 0.0) return std::nullopt;
  return "ellipsoid " + std::string(channel) + "_radius must be finite and > 0";
}

std::optional<std::string> check_threshold(const ColourThreshold& t) {
  if (t.shape == ThresholdShape::kBox) {
    if (auto e = check_range("y", t.box.y_min, t.box.y_max)) return e;
    if (auto e = check_range("u", t.box.u_min, t.box.u_max)) return e;
    return check_range("v", t.box.v_min, t.box.v_max);
  }
  if (t.shape != ThresholdShape::kEllipsoid) return "unknown shape";
  const YuvEllipsoid& e = t.ellipsoid;
  if (!std::isfinite(e.y) || !std::isfinite(e.u) || !std::isfinite(e.v)) {
    return "ellipsoid centre must be finite";
  }
  if (auto m = check_radius("y", e.y_radius)) return m;
  if (auto m = check_radius("u", e.u_radius)) return m;
  return check_radius("v", e.v_radius);
}

ColourThreshold box(Paint paint, YuvBox b) {
  return {.paint = paint, .shape = ThresholdShape::kBox, .box = b, .ellipsoid = {}};
}

}  // namespace

std::optional<std::string> ColourThresholds::validate() const {
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const int paint = static_cast<int>(classes[i].paint);
    const std::string where = "classes[" + std::to_string(i) + "]";
    if (paint < 0 || paint >= sim::wire::kPaintCount) {
      return where + ": paint " + std::to_string(paint) + " is not a paint";
    }
    if (auto e = check_threshold(classes[i])) {
      return where + " (" + std::string(to_string(classes[i].paint)) + "): " + *e;
    }
  }
  return std::nullopt;
}

// The renderer paints (Y, U, V) and then disturbs each pixel: Y is scaled by an illumination
// gradient of up to +-12 % and shifted by a per-frame jitter of a few levels (we allow 5),
// and Gaussian noise of sigma 4 (Y) and 3 (U, V) is added. So a paint's mean Y ranges over
// [0.88 Y - 5, 1.12 Y + 5] and its chroma stays put; the ball is also shaded, its Y falling
// to 0.72 of the paint at the rim. Each box below holds that Y range with at least 6 sigma to
// spare, and U and V within at least 7 sigma (23 levels) of the paint; the colours that share
// chroma (white, black, floor at U = V = 128) are told apart by Y alone. Bounds sit on the
// table's cell edges (Y multiples of 16, U and V multiples of 4) so that the quantised table
// is exactly these boxes.
//
//   paint        (Y, U, V)       mean Y range   box Y      box U      box V      Y / UV margin
//   white        (230,128,128)   197 .. 255     144..255   104..159   104..159   53 / 24
//   orange       (135, 52,214)    85 .. 156      48..223    24..83    184..255   37 / 28
//   yellow       (204, 30,153)   175 .. 234     128..255     0..59    124..183   47 / 29
//   blue         ( 69,213,100)    56 .. 82       16..127   184..255    72..131   40 / 28
//   pink         (144,148,207)   122 .. 166      96..223   120..179   176..255   26 / 28
//   light_green  (186, 68, 81)   159 .. 213     128..255    44..91     52..111   31 / 23
//   cyan         (156,170, 46)   132 .. 180      96..223   140..199     0..71    36 / 25
//
// Background: the carpet (87,102,95) reaches no box's chroma but white's, and only in its V
// tail (white starts at V 104, 3 sigma up), where white needs Y >= 144, 10 sigma above the
// carpet's brightest mean Y (102); light green ends at U 91, 11 levels below the carpet's U,
// and needs Y >= 128. Black (30,128,128) and floor (90,128,128) sit in white's chroma but 105
// and 38 levels below its Y bound at their brightest. Orange and yellow, which the ball and
// the team markers make the most costly pair to confuse, differ by 31 in V; pink and orange
// by 96 in U; white and yellow by 98 in U.
//
// Edges. In UYVY two pixels share one chroma, so a white line pixel whose pair partner is
// carpet has chroma (115, 111): white's chroma box is wide enough to keep it white, and thin
// lines are not broken up by the subsampling. The price: a bright light-green edge pixel
// whose partner is black gets a greyish chroma (near U 100, V 105) and can read as a lone
// white pixel beside the marker; the high level does not look for white near robots.
// Anti-aliased edges blend a marker with the black robot top or the carpet: every such blend
// leaves the marker's box before it can enter another one (blends of yellow keep V >= 128,
// outside light green's box; blue with black keeps V >= 100, outside cyan's; pink with black
// keeps U >= 128, outside orange's), so an edge shrinks a blob by a pixel at most and never
// paints a false colour.
ColourThresholds default_colour_thresholds() {
  ColourThresholds t;
  t.classes = {
      box(Paint::kOrange,
          {.y_min = 48, .y_max = 223, .u_min = 24, .u_max = 83, .v_min = 184, .v_max = 255}),
      box(Paint::kYellow,
          {.y_min = 128, .y_max = 255, .u_min = 0, .u_max = 59, .v_min = 124, .v_max = 183}),
      box(Paint::kBlue,
          {.y_min = 16, .y_max = 127, .u_min = 184, .u_max = 255, .v_min = 72, .v_max = 131}),
      box(Paint::kPink,
          {.y_min = 96, .y_max = 223, .u_min = 120, .u_max = 179, .v_min = 176, .v_max = 255}),
      box(Paint::kLightGreen,
          {.y_min = 128, .y_max = 255, .u_min = 44, .u_max = 91, .v_min = 52, .v_max = 111}),
      box(Paint::kCyan,
          {.y_min = 96, .y_max = 223, .u_min = 140, .u_max = 199, .v_min = 0, .v_max = 71}),
      box(Paint::kWhite,
          {.y_min = 144, .y_max = 255, .u_min = 104, .u_max = 159, .v_min = 104, .v_max = 159}),
  };
  t.background_hints = {{.y = 87, .u = 102, .v = 95},    // carpet
                        {.y = 90, .u = 128, .v = 128},   // floor
                        {.y = 30, .u = 128, .v = 128}};  // black
  return t;
}

}  // namespace stp::vision
