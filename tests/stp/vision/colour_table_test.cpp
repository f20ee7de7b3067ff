// The colour lookup table (stp/vision/colour_table.cpp) and the default thresholds
// (stp/vision/colour_thresholds.cpp): the renderer's paints classify to their classes, the
// background to none, noisy and unevenly lit paints are still classified correctly, edge blends
// never make a false colour, and the quantised table reproduces the boxes exactly.
#include "stp/vision/colour_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/wire/random_stream.h"
#include "stp/vision/colour_thresholds.h"

namespace stp::vision {
namespace {

using sim::wire::Paint;

struct PaintValue {
  Paint paint;
  double y, u, v;
};

// The renderer's paint values (sim/camera_config.h, default_paints()).
const std::vector<PaintValue> kPaints = {
    {Paint::kCarpet, 87, 102, 95},  {Paint::kWhite, 230, 128, 128},
    {Paint::kOrange, 135, 52, 214}, {Paint::kBlack, 30, 128, 128},
    {Paint::kYellow, 204, 30, 153}, {Paint::kBlue, 69, 213, 100},
    {Paint::kPink, 144, 148, 207},  {Paint::kLightGreen, 186, 68, 81},
    {Paint::kCyan, 156, 170, 46},   {Paint::kFloor, 90, 128, 128},
};

bool is_background(Paint p) {
  return p == Paint::kCarpet || p == Paint::kBlack || p == Paint::kFloor;
}
ColourClass expected_class(Paint p) {
  return is_background(p) ? kNoColour : colour_class(p);
}

std::uint8_t level(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::round(x), 0.0, 255.0));
}

ColourClass classify(const ColourTable& t, double y, double u, double v) {
  return t.classify(level(y), level(u), level(v));
}

TEST(ColourTableTest, ClassIdsArePaintsPlusOneAndZeroIsNoColour) {
  EXPECT_EQ(colour_class(Paint::kCarpet), 1);
  EXPECT_EQ(paint_of(colour_class(Paint::kCyan)), Paint::kCyan);
  EXPECT_EQ(paint_of(kNoColour), std::nullopt);
  EXPECT_EQ(paint_of(kColourClassCount), std::nullopt);
}

TEST(ColourTableTest, AnEmptyTableMapsEverythingToNoColour) {
  const ColourTable t;
  for (const PaintValue& p : kPaints) EXPECT_EQ(classify(t, p.y, p.u, p.v), kNoColour);
}

TEST(ColourTableTest, DefaultPaintValuesClassifyToTheirClassesAndBackgroundToNone) {
  const ColourTable t(default_colour_thresholds());
  for (const PaintValue& p : kPaints) {
    EXPECT_EQ(classify(t, p.y, p.u, p.v), expected_class(p.paint)) << to_string(p.paint);
  }
}

// The renderer's disturbances: Gaussian noise (sigma 4 on Y, 3 on U and V), an illumination
// gain of up to +-12 % on Y and a per-frame brightness jitter of a few levels.
TEST(ColourTableTest, NoisyUnevenlyLitPaintsClassifyCorrectlyInAtLeast999Of1000) {
  const ColourTable t(default_colour_thresholds());
  sim::wire::RandomStream rng(2004, "colour_table_test");
  constexpr int kSamples = 200000;
  for (const PaintValue& p : kPaints) {
    int correct = 0;
    for (int i = 0; i < kSamples; ++i) {
      const double gain = rng.uniform(0.88, 1.12);
      const double jitter = rng.uniform(-5.0, 5.0);
      const double y = p.y * gain + jitter + rng.normal(0.0, 4.0);
      const double u = p.u + rng.normal(0.0, 3.0);
      const double v = p.v + rng.normal(0.0, 3.0);
      correct += classify(t, y, u, v) == expected_class(p.paint);
    }
    EXPECT_GE(correct, kSamples * 0.999) << to_string(p.paint);
  }
}

// The renderer shades the ball: its Y falls to 0.72 of the paint at the rim.
TEST(ColourTableTest, TheShadedBallIsOrangeToItsRim) {
  const ColourTable t(default_colour_thresholds());
  sim::wire::RandomStream rng(2004, "colour_table_test/ball");
  constexpr int kSamples = 200000;
  int correct = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double shade = rng.uniform(0.72, 1.0);
    const double gain = rng.uniform(0.88, 1.12);
    const double y = 135 * shade * gain + rng.uniform(-5.0, 5.0) + rng.normal(0.0, 4.0);
    correct += classify(t, y, 52 + rng.normal(0.0, 3.0), 214 + rng.normal(0.0, 3.0)) ==
               colour_class(Paint::kOrange);
  }
  EXPECT_GE(correct, kSamples * 0.999);
}

TEST(ColourTableTest, PaintsAtTheExtremesOfLightingStayInTheirClass) {
  const ColourTable t(default_colour_thresholds());
  for (const PaintValue& p : kPaints) {
    for (double gain : {0.88, 1.12}) {
      for (double jitter : {-5.0, 5.0}) {
        // Three sigma of noise in the worst direction of each channel at once.
        for (double dy : {-12.0, 12.0}) {
          for (double du : {-9.0, 9.0}) {
            for (double dv : {-9.0, 9.0}) {
              EXPECT_EQ(classify(t, p.y * gain + jitter + dy, p.u + du, p.v + dv),
                        expected_class(p.paint))
                  << to_string(p.paint) << " gain " << gain << " dy " << dy << " du " << du
                  << " dv " << dv;
            }
          }
        }
      }
    }
  }
}

// Anti-aliased edges blend a marker with what surrounds it; a blend may lose the marker's
// colour but must never take a third one.
TEST(ColourTableTest, EdgeBlendsNeverClassifyAsAThirdColour) {
  const ColourTable t(default_colour_thresholds());
  const auto value = [](Paint p) {
    return *std::find_if(kPaints.begin(), kPaints.end(),
                         [p](const PaintValue& v) { return v.paint == p; });
  };
  const std::vector<std::pair<Paint, Paint>> neighbours = {
      {Paint::kYellow, Paint::kBlack}, {Paint::kBlue, Paint::kBlack},
      {Paint::kPink, Paint::kBlack},   {Paint::kLightGreen, Paint::kBlack},
      {Paint::kCyan, Paint::kBlack},   {Paint::kOrange, Paint::kCarpet},
      {Paint::kOrange, Paint::kWhite}, {Paint::kOrange, Paint::kBlack},
      {Paint::kWhite, Paint::kCarpet}, {Paint::kBlack, Paint::kCarpet},
      {Paint::kBlack, Paint::kWhite},  {Paint::kWhite, Paint::kFloor},
  };
  for (const auto& [a, b] : neighbours) {
    const PaintValue pa = value(a), pb = value(b);
    for (int k = 0; k <= 100; ++k) {
      const double w = k / 100.0;
      for (double gain : {0.88, 1.0, 1.12}) {
        const ColourClass c = classify(t, gain * (w * pa.y + (1 - w) * pb.y),
                                       w * pa.u + (1 - w) * pb.u, w * pa.v + (1 - w) * pb.v);
        EXPECT_TRUE(c == kNoColour || c == expected_class(a) || c == expected_class(b))
            << to_string(a) << "/" << to_string(b) << " at " << w << " gives class " << int(c);
      }
    }
  }
}

TEST(ColourTableTest, TheQuantisedTableIsExactlyTheDefaultBoxes) {
  const ColourThresholds thresholds = default_colour_thresholds();
  const ColourTable t(thresholds);
  for (int y = 0; y < 256; ++y) {
    for (int u = 0; u < 256; ++u) {
      for (int v = 0; v < 256; ++v) {
        ColourClass want = kNoColour;
        for (const ColourThreshold& th : thresholds.classes) {
          if (th.contains(y, u, v)) {
            want = colour_class(th.paint);
            break;
          }
        }
        const auto got = t.classify(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(u),
                                    static_cast<std::uint8_t>(v));
        if (got != want) {
          FAIL() << "y " << y << " u " << u << " v " << v << ": " << int(got)
                 << " != " << int(want);
        }
      }
    }
  }
}

TEST(ColourTableTest, TheChromaSummarySaysWhetherAnyYGivesAColour) {
  const ColourTable t(default_colour_thresholds());
  EXPECT_FALSE(t.chroma_has_colour(ColourTable::chroma_index(102, 95)));  // carpet
  EXPECT_TRUE(t.chroma_has_colour(ColourTable::chroma_index(128, 128)));  // white, if bright
  EXPECT_TRUE(t.chroma_has_colour(ColourTable::chroma_index(52, 214)));   // orange
}

// Every value inside a uniform box of a class has that class, for every class.
TEST(ColourTableTest, UniformBoxesHoldOnlyTheirClass) {
  const ColourTable t(default_colour_thresholds());
  for (int c = 0; c < kColourClassCount; ++c) {
    for (const YuvBox& b : t.uniform_boxes(static_cast<ColourClass>(c))) {
      for (int y = b.y_min; y <= b.y_max; ++y) {
        for (int u = b.u_min; u <= b.u_max; ++u) {
          for (int v = b.v_min; v <= b.v_max; ++v) {
            ASSERT_EQ(t.classify(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(u),
                                 static_cast<std::uint8_t>(v)),
                      c);
          }
        }
      }
    }
  }
}

// What makes the run encoder fast on a real field: one background box holds the carpet, the
// floor and the robot tops with room for noise, and white's box holds the walls and lines.
TEST(ColourTableTest, DefaultUniformBoxesCoverTheBackgroundAndEveryColour) {
  const ColourTable t(default_colour_thresholds());
  const auto background = t.uniform_boxes(kNoColour);
  ASSERT_EQ(background.size(), 1u);
  for (const PaintValue& p : kPaints) {
    if (!is_background(p.paint)) continue;
    for (double gain : {0.88, 1.12}) {
      EXPECT_TRUE(background[0].contains(p.y * gain, p.u - 9, p.v - 9)) << to_string(p.paint);
      EXPECT_TRUE(background[0].contains(p.y * gain, p.u + 9, p.v + 9)) << to_string(p.paint);
    }
  }
  for (const PaintValue& p : kPaints) {
    if (is_background(p.paint)) continue;
    const auto boxes = t.uniform_boxes(colour_class(p.paint));
    ASSERT_EQ(boxes.size(), 1u) << to_string(p.paint);
    EXPECT_TRUE(boxes[0].contains(p.y, p.u, p.v)) << to_string(p.paint);
  }
  // An empty table is one background box over all of YUV.
  const ColourTable empty;
  ASSERT_EQ(empty.uniform_boxes(kNoColour).size(), 1u);
  EXPECT_EQ(empty.uniform_boxes(kNoColour)[0], YuvBox{});
}

TEST(ColourTableTest, AnEllipsoidClassifiesNearItsCentreOnly) {
  ColourThresholds th;
  th.classes = {
      {.paint = Paint::kOrange,
       .shape = ThresholdShape::kEllipsoid,
       .box = {},
       .ellipsoid = {.y = 135, .u = 52, .v = 214, .y_radius = 48, .u_radius = 20, .v_radius = 20}}};
  const ColourTable t(th);
  EXPECT_EQ(t.classify(135, 52, 214), colour_class(Paint::kOrange));
  EXPECT_EQ(t.classify(135, 62, 204), colour_class(Paint::kOrange));
  EXPECT_EQ(t.classify(135, 80, 214), kNoColour);
  EXPECT_EQ(t.classify(200, 52, 214), kNoColour);
}

TEST(ColourTableTest, WhereThresholdsOverlapTheFirstWins) {
  ColourThresholds th;
  th.classes = {{.paint = Paint::kPink,
                 .shape = ThresholdShape::kBox,
                 .box = {.y_min = 0, .y_max = 127},
                 .ellipsoid = {}},
                {.paint = Paint::kCyan, .shape = ThresholdShape::kBox, .box = {}, .ellipsoid = {}}};
  const ColourTable t(th);
  EXPECT_EQ(t.classify(100, 10, 10), colour_class(Paint::kPink));
  EXPECT_EQ(t.classify(200, 10, 10), colour_class(Paint::kCyan));
}

TEST(ColourThresholdsTest, DefaultsAreValidAndPairwiseDisjoint) {
  const ColourThresholds th = default_colour_thresholds();
  EXPECT_EQ(th.validate(), std::nullopt);
  const auto overlap = [](int a_lo, int a_hi, int b_lo, int b_hi) {
    return a_lo <= b_hi && b_lo <= a_hi;
  };
  for (std::size_t i = 0; i < th.classes.size(); ++i) {
    for (std::size_t j = i + 1; j < th.classes.size(); ++j) {
      const YuvBox& a = th.classes[i].box;
      const YuvBox& b = th.classes[j].box;
      EXPECT_FALSE(overlap(a.y_min, a.y_max, b.y_min, b.y_max) &&
                   overlap(a.u_min, a.u_max, b.u_min, b.u_max) &&
                   overlap(a.v_min, a.v_max, b.v_min, b.v_max))
          << to_string(th.classes[i].paint) << " and " << to_string(th.classes[j].paint);
    }
  }
}

TEST(ColourThresholdsTest, ValidateNamesTheBadEntry) {
  ColourThresholds th = default_colour_thresholds();
  th.classes[3].box.y_min = 200;
  th.classes[3].box.y_max = 100;
  EXPECT_EQ(th.validate(), "classes[3] (pink): box y_min 200 > y_max 100");
  th = default_colour_thresholds();
  th.classes[0].shape = ThresholdShape::kEllipsoid;
  th.classes[0].ellipsoid.u_radius = 0.0;
  EXPECT_EQ(th.validate(), "classes[0] (orange): ellipsoid u_radius must be finite and > 0");
}

}  // namespace
}  // namespace stp::vision
