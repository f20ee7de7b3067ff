// The CMVision low level (stp/vision/runs.cpp, regions.cpp; paper, section 2.2.1) on a
// realistic 640 x 480 UYVY frame: threshold + run-length encoding, region merging and
// statistics, and the two together, each reported in frames per second. A bare pass of the
// colour table over every pixel is measured beside them as the floor any thresholder pays.
// Target (perception issue, section 7): the whole vision chain at 4000 frames/s or more on
// one core. Against another implementation, the figure to quote is a ratio measured on the
// same frame and machine: vision_side_by_side_bench times this low level against a plain
// classic CMVision chain written in the project (tests/stp/vision/reference_cmvision.h, which
// finds the same regions), and found it 8.0 times faster (58 us against 465 us of CPU per
// rendered 640 x 480 frame, median of 3, on the shared 2-core development machine at a load
// average of 6.6).
//
// The frame is drawn here, deterministically: green carpet inside a grey floor border, white
// field lines, ten black robot discs (18 px) with a yellow or blue centre dot (9 px) and three
// 4.5 px pink or light green dots, and an orange ball (7 px). Edges are anti-aliased by 4 x 4
// supersampling, Y has an illumination gradient of +-12 % across the field, chroma is shared by
// each pixel pair as in UYVY, and noise of sigma 4 (Y) and 3 (U, V) comes from a seeded
// RandomStream.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "sim/wire/paint.h"
#include "sim/wire/random_stream.h"
#include "stp/vision/colour_table.h"
#include "stp/vision/colour_thresholds.h"
#include "stp/vision/regions.h"
#include "stp/vision/runs.h"

namespace {

using sim::wire::Paint;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

struct Yuv {
  double y, u, v;
};

// The renderer's paint values (Y, U, V), indexed by Paint.
constexpr std::array<Yuv, sim::wire::kPaintCount> kPaintYuv = {{
    {87, 102, 95},    // carpet
    {230, 128, 128},  // white
    {135, 52, 214},   // orange
    {30, 128, 128},   // black
    {204, 30, 153},   // yellow
    {69, 213, 100},   // blue
    {144, 148, 207},  // pink
    {186, 68, 81},    // light_green
    {156, 170, 46},   // cyan
    {90, 128, 128},   // floor
}};

struct Disc {
  double x, y, radius;
  Paint paint;
};

struct Scene {
  std::vector<Disc> discs;  // later discs are drawn over earlier ones
};

// Ten robots in two teams, spread over the field, each with the default pattern's three dots.
Scene make_scene() {
  Scene s;
  sim::wire::RandomStream rng(42, "vision_lowlevel_bench");
  for (int i = 0; i < 10; ++i) {
    const double cx = 80.0 + 52.0 * i;
    const double cy = 120.0 + (i % 2 ? 230.0 : 0.0) + rng.uniform(-30.0, 30.0);
    const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
    s.discs.push_back({cx, cy, 9.0, Paint::kBlack});
    s.discs.push_back({cx, cy, 4.5, i < 5 ? Paint::kYellow : Paint::kBlue});
    const std::array<double, 3> slots = {2.3, -2.3, 0.7};  // radians from the heading
    for (int k = 0; k < 3; ++k) {
      const double a = heading + slots[static_cast<std::size_t>(k)];
      const Paint p = ((i >> k) & 1) ? Paint::kLightGreen : Paint::kPink;
      s.discs.push_back({cx + 6.6 * std::cos(a), cy + 6.6 * std::sin(a), 2.25, p});
    }
  }
  s.discs.push_back({331.0, 243.0, 3.5, Paint::kOrange});
  return s;
}

bool in_band(double v, double centre, double half_width) {
  return std::abs(v - centre) <= half_width;
}

// The paint at a point of the image: floor border, carpet, 2 px white lines (boundary,
// halfway line, centre circle, goal areas), then the discs.
Paint paint_at(const Scene& s, double x, double y) {
  constexpr double kMargin = 24.0, kLine = 1.0;
  Paint p = Paint::kCarpet;
  if (x < kMargin - 4 || x > kWidth - kMargin + 4 || y < kMargin - 4 || y > kHeight - kMargin + 4) {
    p = Paint::kFloor;
  }
  const bool inside_x = x >= kMargin - kLine && x <= kWidth - kMargin + kLine;
  const bool inside_y = y >= kMargin - kLine && y <= kHeight - kMargin + kLine;
  const bool boundary =
      (inside_y && (in_band(x, kMargin, kLine) || in_band(x, kWidth - kMargin, kLine))) ||
      (inside_x && (in_band(y, kMargin, kLine) || in_band(y, kHeight - kMargin, kLine)));
  const bool halfway = inside_y && in_band(x, kWidth / 2.0, kLine);
  const bool circle = in_band(std::hypot(x - kWidth / 2.0, y - kHeight / 2.0), 50.0, kLine);
  const bool goal_area =
      inside_x && (in_band(std::hypot(x - kMargin, y - kHeight / 2.0), 80.0, kLine) ||
                   in_band(std::hypot(x - (kWidth - kMargin), y - kHeight / 2.0), 80.0, kLine));
  if (boundary || halfway || circle || goal_area) p = Paint::kWhite;
  for (const Disc& d : s.discs) {
    if (std::hypot(x - d.x, y - d.y) <= d.radius) p = d.paint;
  }
  return p;
}

// A pixel's mean colour over 4 x 4 samples, lit by the field's illumination gradient.
Yuv shade(const Scene& s, int px, int py) {
  Yuv sum{0, 0, 0};
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const Yuv c = kPaintYuv[static_cast<std::size_t>(
          paint_at(s, px + (i + 0.5) / 4.0, py + (j + 0.5) / 4.0))];
      sum = {sum.y + c.y, sum.u + c.u, sum.v + c.v};
    }
  }
  const double gain = 1.0 + 0.12 * ((px - kWidth / 2.0) / (kWidth / 2.0) * 0.6 +
                                    (py - kHeight / 2.0) / (kHeight / 2.0) * 0.4);
  return {gain * sum.y / 16.0, sum.u / 16.0, sum.v / 16.0};
}

std::uint8_t level(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::round(x), 0.0, 255.0));
}

sim::wire::CameraFrame make_frame() {
  const Scene scene = make_scene();
  sim::wire::RandomStream noise(42, "vision_lowlevel_bench/noise");
  sim::wire::CameraFrame f;
  f.width_px = kWidth;
  f.height_px = kHeight;
  f.uyvy.reserve(static_cast<std::size_t>(kWidth * kHeight * 2));
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; x += 2) {
      const Yuv a = shade(scene, x, y);
      const Yuv b = shade(scene, x + 1, y);
      f.uyvy.push_back(level((a.u + b.u) / 2.0 + noise.normal(0.0, 3.0)));
      f.uyvy.push_back(level(a.y + noise.normal(0.0, 4.0)));
      f.uyvy.push_back(level((a.v + b.v) / 2.0 + noise.normal(0.0, 3.0)));
      f.uyvy.push_back(level(b.y + noise.normal(0.0, 4.0)));
    }
  }
  return f;
}

const sim::wire::CameraFrame& frame() {
  static const sim::wire::CameraFrame f = make_frame();
  return f;
}

const stp::vision::ColourTable& table() {
  static const stp::vision::ColourTable t(stp::vision::default_colour_thresholds());
  return t;
}

void report(benchmark::State& state, std::size_t runs, std::size_t regions) {
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["regions"] = static_cast<double>(regions);
}

// Every pixel through the table into a class image, nothing else: the floor under a
// thresholder that looks up each pixel (ssl-vision's bare LUT pass). Pairs are read as words
// and indexed with shifts and masks, as the run encoder does.
void BM_BareTablePass(benchmark::State& state) {
  const auto& f = frame();
  const auto& t = table();
  std::vector<stp::vision::ColourClass> classes(f.uyvy.size() / 2);
  for (auto _ : state) {
    const std::uint8_t* p = f.uyvy.data();
    stp::vision::ColourClass* out = classes.data();
    for (std::size_t i = 0; i < f.uyvy.size(); i += 4, out += 2) {
      std::uint32_t w;
      std::memcpy(&w, p + i, sizeof w);
      const auto chroma_part = static_cast<int>(((w & 0xFCu) << 8) | ((w >> 14) & 0x3F0u));
      out[0] = t.at(chroma_part | static_cast<int>((w >> 12) & 0xFu));
      out[1] = t.at(chroma_part | static_cast<int>(w >> 28));
    }
    benchmark::DoNotOptimize(classes.data());
    benchmark::ClobberMemory();
  }
  report(state, 0, 0);
}
BENCHMARK(BM_BareTablePass);

void BM_ThresholdAndRuns(benchmark::State& state) {
  stp::vision::RunEncoder encoder;
  for (auto _ : state) {
    const auto status = encoder.encode(table(), frame());
    benchmark::DoNotOptimize(status);
    benchmark::ClobberMemory();
  }
  report(state, encoder.runs().size(), 0);
}
BENCHMARK(BM_ThresholdAndRuns);

void BM_Regions(benchmark::State& state) {
  stp::vision::RunEncoder encoder;
  if (encoder.encode(table(), frame()) != stp::vision::SegmentStatus::kOk) {
    state.SkipWithError("bad frame");
    return;
  }
  stp::vision::RegionExtractor extractor;
  for (auto _ : state) {
    extractor.extract(encoder);
    benchmark::DoNotOptimize(extractor.all().data());
    benchmark::ClobberMemory();
  }
  report(state, encoder.runs().size(), extractor.all().size());
}
BENCHMARK(BM_Regions);

void BM_LowLevelChain(benchmark::State& state) {
  stp::vision::Segmenter segmenter;
  for (auto _ : state) {
    const auto status = segmenter.segment(table(), frame());
    benchmark::DoNotOptimize(status);
    benchmark::ClobberMemory();
  }
  report(state, segmenter.runs().runs().size(), segmenter.regions().all().size());
}
BENCHMARK(BM_LowLevelChain);

// The same chain with a table that has no background hints, so no background box: every
// pair of carpet is looked up. Shows what the uniform boxes buy.
void BM_LowLevelChainWithoutBackgroundBox(benchmark::State& state) {
  stp::vision::ColourThresholds thresholds = stp::vision::default_colour_thresholds();
  thresholds.background_hints.clear();
  const stp::vision::ColourTable no_box(thresholds);
  stp::vision::Segmenter segmenter;
  for (auto _ : state) {
    const auto status = segmenter.segment(no_box, frame());
    benchmark::DoNotOptimize(status);
    benchmark::ClobberMemory();
  }
  report(state, segmenter.runs().runs().size(), segmenter.regions().all().size());
}
BENCHMARK(BM_LowLevelChainWithoutBackgroundBox);

}  // namespace

BENCHMARK_MAIN();
