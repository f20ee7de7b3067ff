// Colour calibration as data (paper, section 2.2.1: "the colors are identified based on prior
// calibration to produce a threshold mapping from pixel values to symbolic color"): for each
// colour class a team looks for, a region of YUV space, either an axis-aligned box (CMVision's
// thresholds, Bruce, Balch and Veloso 2000) or an ellipsoid (centre and radii). The colour
// table (colour_table.h) is built from these and is what the pixels are looked up in.
//
// The class id of a threshold is its Paint. Paints that no threshold names (by default carpet,
// black and floor) are background: the table maps them to "no colour" and the run encoder
// stores no runs for them, which is what makes the low level fast on a mostly green image.
//
// The defaults are built around the paint values the renderer uses and the disturbances it
// adds; see default_colour_thresholds() for the margins of every class.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/wire/paint.h"

namespace stp::vision {

// Inclusive bounds per channel, in 8-bit YUV levels.
struct YuvBox {
  std::uint8_t y_min = 0, y_max = 255;
  std::uint8_t u_min = 0, u_max = 255;
  std::uint8_t v_min = 0, v_max = 255;

  bool contains(double y, double u, double v) const {
    return y_min <= y && y <= y_max && u_min <= u && u <= u_max && v_min <= v && v <= v_max;
  }
  bool operator==(const YuvBox&) const = default;
};

// The points with sum(((c - centre) / radius)^2) <= 1; radii in YUV levels, each > 0.
struct YuvEllipsoid {
  double y = 128.0, u = 128.0, v = 128.0;
  double y_radius = 16.0, u_radius = 16.0, v_radius = 16.0;

  bool contains(double py, double pu, double pv) const {
    const double dy = (py - y) / y_radius;
    const double du = (pu - u) / u_radius;
    const double dv = (pv - v) / v_radius;
    return dy * dy + du * du + dv * dv <= 1.0;
  }
  bool operator==(const YuvEllipsoid&) const = default;
};

// One YUV value, 8-bit levels.
struct YuvValue {
  std::uint8_t y = 0, u = 128, v = 128;
  bool operator==(const YuvValue&) const = default;
};

enum class ThresholdShape : unsigned char { kBox, kEllipsoid };

// One region of YUV space and the colour class it stands for. Several thresholds may name the
// same paint (their union is the class); where thresholds of different paints overlap, the
// first one in ColourThresholds::classes wins.
struct ColourThreshold {
  sim::wire::Paint paint = sim::wire::Paint::kOrange;
  ThresholdShape shape = ThresholdShape::kBox;
  YuvBox box;              // used when shape == kBox
  YuvEllipsoid ellipsoid;  // used when shape == kEllipsoid

  bool contains(double y, double u, double v) const {
    return shape == ThresholdShape::kBox ? box.contains(y, u, v) : ellipsoid.contains(y, u, v);
  }
  bool operator==(const ColourThreshold&) const = default;
};

struct ColourThresholds {
  std::vector<ColourThreshold> classes;
  // Values known to be background (carpet, floor, robot tops). They change no classification:
  // the table grows boxes of pure background around them, and the run encoder passes over
  // pixels inside those boxes eight at a time. A missing or wrong hint only costs speed.
  std::vector<YuvValue> background_hints;

  // Names the first bad entry ("classes[2] (pink): box y_min 200 > y_max 100"), or nullopt.
  std::optional<std::string> validate() const;
  bool operator==(const ColourThresholds&) const = default;
};

// Boxes for orange, yellow, blue, pink, light green, cyan and white, pairwise disjoint and
// aligned to the colour table's cells (Y in steps of 16, U and V in steps of 4); the renderer's
// carpet, floor and black as background hints.
ColourThresholds default_colour_thresholds();

}  // namespace stp::vision
