// The overhead camera renderer; see camera.h.
#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sim {

namespace {

constexpr int kSupersample = 4;          // background samples per pixel side
constexpr double kWallFaceShade = 0.75;  // luminance of a vertical wall face relative to a top
constexpr int kNoisePadBytes = 1 << 16;  // room for the random offset of the noise tile

// The local affine map between a horizontal plane near `centre` and the image: pixel offsets
// to plane offsets. Over the 30-40 pixels of a robot the distortion is nearly linear, so one
// map per object replaces a per-pixel undistortion.
struct LocalMap {
  wire::PixelPoint centre_px;
  double inv[2][2];  // d(plane) / d(pixel)
  double metres_per_px;
  wire::Vec2 to_plane(double du, double dv) const {
    return {inv[0][0] * du + inv[0][1] * dv, inv[1][0] * du + inv[1][1] * dv};
  }
};

std::optional<LocalMap> local_map(const wire::CameraModel& m, wire::Vec2 c, double z) {
  constexpr double h = 0.001;
  const auto p = m.project({c.x, c.y, z});
  const auto px = m.project({c.x + h, c.y, z});
  const auto py = m.project({c.x, c.y + h, z});
  if (!p || !px || !py) return std::nullopt;
  const double a = (px->u - p->u) / h, b = (py->u - p->u) / h;
  const double cc = (px->v - p->v) / h, d = (py->v - p->v) / h;
  const double det = a * d - b * cc;
  if (std::abs(det) < 1e-9) return std::nullopt;
  LocalMap map{*p, {{d / det, -b / det}, {-cc / det, a / det}}, std::sqrt(1.0 / std::abs(det))};
  return map;
}

// Coverage of a pixel by a shape whose signed distance (metres, negative inside) is `sd`.
double coverage(double sd, double metres_per_px) {
  return std::clamp(0.5 - sd / metres_per_px, 0.0, 1.0);
}

double segment_distance(wire::Vec2 p, wire::Vec2 a, wire::Vec2 b) {
  const wire::Vec2 ab = b - a;
  const double len2 = ab.squared_norm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

// Rounds to the nearest byte value (no libm call: this runs for every object pixel).
std::uint8_t saturate(double x) {
  return static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0) + 0.5);
}

// The columns of row `v` (pixel centres) within `r` of the segment a-b: a capsule is convex,
// so the span is an interval; it is the union of the spans of discs along the segment, which
// a few discs approximate from outside when they are padded by the gap between them.
std::pair<int, int> capsule_span(wire::Vec2 a, wire::Vec2 b, double r, double v, int width) {
  constexpr int kDiscs = 5;
  const double step = (b - a).norm() / (kDiscs - 1);
  const double rr = r + step;
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < kDiscs; ++k) {
    const wire::Vec2 c = a + (b - a) * (static_cast<double>(k) / (kDiscs - 1));
    const double dy = v - c.y;
    if (std::abs(dy) > rr) continue;
    const double half = std::sqrt(rr * rr - dy * dy);
    lo = std::min(lo, c.x - half);
    hi = std::max(hi, c.x + half);
  }
  if (lo > hi) return {0, -1};
  return {std::max(0, static_cast<int>(std::floor(lo - 0.5))),
          std::min(width - 1, static_cast<int>(std::ceil(hi - 0.5)))};
}

}  // namespace

Camera::Camera(const CameraConfig& config, const wire::FieldGeometry& field,
               const RobotConfig& robot, const BallConfig& ball, wire::TeamColour team,
               wire::RandomStream stream)
    : config_(config),
      field_(field),
      robot_(robot),
      ball_(ball),
      team_(team),
      model_(config.models[wire::index(team)]),
      stream_(stream) {
  if (const auto centre = local_map(model_, {0.0, 0.0}, robot.height_m)) {
    nominal_metres_per_px_ = centre->metres_per_px;
  }
  build_gain();
  build_background();
  build_noise();
}

// Vignetting of a wide lens plus a light from one side: the gain falls quadratically toward
// the corners and slopes gently across the image.
void Camera::build_gain() {
  const int w = model_.width_px, h = model_.height_px;
  gain_.resize(static_cast<size_t>(w) * h);
  const double r2max = (w * w + h * h) / 4.0;
  const double g = config_.illumination_gradient;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double du = u + 0.5 - w / 2.0, dv = v + 0.5 - h / 2.0;
      gain_[static_cast<size_t>(v) * w + u] =
          static_cast<float>(1.0 - g * (du * du + dv * dv) / r2max + 0.25 * g * du / (w / 2.0));
    }
  }
}

// What the camera sees along the ray through image point (u, v) when nothing moves.
Camera::Surface Camera::static_paint(double u, double v, const wire::Mat3& to_world) const {
  const auto top = model_.unproject({u, v}, field_.wall_height_m, to_world);
  const auto ground = model_.unproject({u, v}, 0.0, to_world);
  if (!top || !ground) return Surface::kFloor;
  const double hl = field_.half_length(), hw = field_.half_width();
  const double gw = field_.goal_width_m / 2, gd = field_.goal_depth_m;
  auto in_play_area = [&](wire::Vec2 p) {
    return (std::abs(p.x) <= hl && std::abs(p.y) <= hw) ||
           (std::abs(p.x) <= hl + gd && std::abs(p.y) <= gw);
  };
  // The wall footprints, as in sim/physics.cpp: side walls between the corners, end walls
  // beside the goal mouths, and each goal's side and back walls.
  auto in_walls = [&](wire::Vec2 p) {
    const double t = field_.wall_thickness_m, gt = field_.goal_wall_thickness_m;
    const double ax = std::abs(p.x), ay = std::abs(p.y);
    const bool side = ay >= hw && ay <= hw + t && ax <= hl + t;
    const bool end = ax >= hl && ax <= hl + t && ay >= gw && ay <= hw;
    const bool goal_side = ax >= hl && ax <= hl + gd + gt && ay >= gw && ay <= gw + gt;
    const bool goal_back = ax >= hl + gd && ax <= hl + gd + gt && ay <= gw + gt;
    return side || end || goal_side || goal_back;
  };
  if (in_walls(*top)) return Surface::kWallTop;
  if (in_play_area(*top) && !in_play_area(*ground)) return Surface::kWallFace;  // inner face
  if (!in_play_area(*ground)) return Surface::kFloor;
  const wire::Vec2 p = *ground;
  const double lw = field_.line_width_m / 2;
  const double ax = std::abs(p.x), ay = std::abs(p.y);
  const bool boundary =
      (std::abs(ax - (hl - lw)) <= lw && ay <= hw) || (std::abs(ay - (hw - lw)) <= lw && ax <= hl);
  const bool centre_line = std::abs(p.x) <= lw;
  const bool circle = std::abs(p.norm() - field_.centre_circle_radius_m) <= lw;
  const double dd = field_.defense_area_depth_m, dw = field_.defense_area_width_m / 2;
  const bool defense = (std::abs(ax - (hl - dd)) <= lw && ay <= dw + lw) ||
                       (std::abs(ay - dw) <= lw && ax >= hl - dd - lw && ax <= hl);
  if (ax <= hl && (boundary || centre_line || circle || defense)) return Surface::kLine;
  return Surface::kCarpet;
}

// Vertical wall faces are lit from above at a grazing angle and look darker than the tops.
Yuv Camera::surface_colour(Surface s) const {
  auto paint = [&](wire::Paint p) { return config_.paints[static_cast<int>(p)]; };
  switch (s) {
    case Surface::kCarpet:
      return paint(wire::Paint::kCarpet);
    case Surface::kLine:
    case Surface::kWallTop:
      return paint(wire::Paint::kWhite);
    case Surface::kWallFace: {
      Yuv c = paint(wire::Paint::kWhite);
      c.y = static_cast<int>(c.y * kWallFaceShade + 0.5);
      return c;
    }
    case Surface::kFloor:
      return paint(wire::Paint::kFloor);
  }
  return paint(wire::Paint::kFloor);
}

// The mean colour of a pixel over kSupersample^2 rays (Y without the illumination gain).
Yuv Camera::supersampled(int u, int v, const wire::Mat3& to_world) const {
  double y = 0, cu = 0, cv = 0;
  for (int sy = 0; sy < kSupersample; ++sy) {
    for (int sx = 0; sx < kSupersample; ++sx) {
      const Yuv c = surface_colour(
          static_paint(u + (sx + 0.5) / kSupersample, v + (sy + 0.5) / kSupersample, to_world));
      y += c.y, cu += c.u, cv += c.v;
    }
  }
  const double n = kSupersample * kSupersample;
  return {static_cast<int>(y / n + 0.5), static_cast<int>(cu / n + 0.5),
          static_cast<int>(cv / n + 0.5)};
}

// The static scene, anti-aliased: every pixel's paint at its centre, then supersampling only
// where a neighbour has another paint (edges of lines and walls), which is where coverage is
// partial. Lines are wider than a pixel, so every line covers some pixel centre and its edges
// are found.
void Camera::build_background() {
  const int w = model_.width_px, h = model_.height_px;
  const wire::Mat3 to_world = model_.rotation().transposed();
  std::vector<Surface> centre(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u)
      centre[static_cast<size_t>(v) * w + u] = static_paint(u + 0.5, v + 0.5, to_world);
  }
  auto at = [&](int u, int v) {
    return centre[static_cast<size_t>(std::clamp(v, 0, h - 1)) * w + std::clamp(u, 0, w - 1)];
  };
  std::vector<Yuv> colour(centre.size());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Surface p = at(u, v);
      bool edge = false;
      for (int dv = -1; dv <= 1 && !edge; ++dv)
        for (int du = -1; du <= 1 && !edge; ++du) edge = at(u + du, v + dv) != p;
      colour[static_cast<size_t>(v) * w + u] =
          edge ? supersampled(u, v, to_world) : surface_colour(p);
    }
  }
  background_.assign(static_cast<size_t>(w) * h * 2, 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; u += 2) {
      const size_t i = static_cast<size_t>(v) * w + u;
      std::uint8_t* q = &background_[i * 2];
      q[0] = saturate((colour[i].u + colour[i + 1].u) / 2.0);
      q[1] = saturate(colour[i].y * gain_[i]);
      q[2] = saturate((colour[i].v + colour[i + 1].v) / 2.0);
      q[3] = saturate(colour[i + 1].y * gain_[i + 1]);
    }
  }
}

// A Gaussian tile a little longer than a frame, with the Y and chroma sigmas on the right
// bytes of UYVY; each frame reads it from a random offset that keeps the byte roles. It is kept
// as positive and negative parts so that the per-frame pass is two saturating byte operations.
void Camera::build_noise() {
  const size_t bytes = background_.size() + kNoisePadBytes;
  noise_pos_.resize(bytes);
  noise_neg_.resize(bytes);
  wire::RandomStream tile = stream_;  // the tile is fixed per camera; its own copy of the stream
  for (size_t i = 0; i < bytes; ++i) {
    const double sigma = (i % 2 == 1) ? config_.noise_y_sigma : config_.noise_uv_sigma;
    const long n = std::clamp(std::lround(tile.normal() * sigma), -100L, 100L);
    noise_pos_[i] = static_cast<std::uint8_t>(std::max(0L, n));
    noise_neg_[i] = static_cast<std::uint8_t>(std::max(0L, -n));
  }
  stream_.next_u64();  // the per-frame draws must not repeat the tile's
}

int Camera::noise_at(size_t i) const {
  return noise_pos_[noise_offset_ + i] - noise_neg_[noise_offset_ + i];
}

// out = bg + noise (+ jitter on Y), saturated, as two saturating byte operations per byte:
// 16 bytes at a time with SSE2 where the machine has it (every x86-64 does), the same
// arithmetic byte by byte elsewhere, so the image is identical either way.
void Camera::add_noise(wire::CameraFrame& frame) {
  const size_t n = background_.size();
  const std::uint8_t* bg = background_.data();
  const std::uint8_t* pos = noise_pos_.data() + noise_offset_;
  const std::uint8_t* neg = noise_neg_.data() + noise_offset_;
  std::uint8_t* out = frame.uyvy.data();
  const auto jp = static_cast<std::uint8_t>(std::clamp(jitter_, 0, 255));
  const auto jn = static_cast<std::uint8_t>(std::clamp(-jitter_, 0, 255));
  size_t i = 0;
#if defined(__SSE2__)
  const __m128i add = _mm_set1_epi32(static_cast<int>(jp) << 8 | static_cast<int>(jp) << 24);
  const __m128i sub = _mm_set1_epi32(static_cast<int>(jn) << 8 | static_cast<int>(jn) << 24);
  for (; i + 16 <= n; i += 16) {
    const auto* b = reinterpret_cast<const __m128i*>(bg + i);
    const auto* p = reinterpret_cast<const __m128i*>(pos + i);
    const auto* m = reinterpret_cast<const __m128i*>(neg + i);
    __m128i x = _mm_adds_epu8(_mm_loadu_si128(b), _mm_loadu_si128(p));
    x = _mm_subs_epu8(_mm_adds_epu8(x, add), _mm_adds_epu8(_mm_loadu_si128(m), sub));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), x);
  }
#endif
  for (; i < n; ++i) {
    const bool luma = (i & 1) != 0;
    const unsigned up = std::min(255u, std::min(255u, unsigned{bg[i]} + pos[i]) + (luma ? jp : 0));
    const unsigned down = std::min(255u, unsigned{neg[i]} + (luma ? jn : 0));
    out[i] = static_cast<std::uint8_t>(up > down ? up - down : 0u);
  }
}

bool Camera::capture(const WorldTruth& truth, std::int64_t sequence, wire::CameraFrame& frame) {
  const bool dropped = stream_.bernoulli(config_.drop_rate);
  frame.sequence = sequence;
  if (dropped) {
    ++stats_.dropped;
    return false;
  }
  ++stats_.captured;
  render(truth, frame);
  return true;
}

void Camera::render_empty_field(wire::Time now, wire::CameraFrame& frame) {
  frame.capture_time = now;
  frame.width_px = model_.width_px;
  frame.height_px = model_.height_px;
  frame.uyvy.resize(background_.size());
  noise_offset_ = static_cast<int>(4 * stream_.below(kNoisePadBytes / 4));
  jitter_ = static_cast<int>(std::lround(stream_.normal() * config_.brightness_jitter_sigma));
  add_noise(frame);
}

void Camera::render(const WorldTruth& truth, wire::CameraFrame& frame) {
  render_empty_field(truth.now, frame);
  draw_ball(truth, frame);
  // Layers from the carpet up: housings, then every robot's side, then every top. Tops are the
  // highest surfaces, so no robot's side may be painted over another robot's top.
  for (const RobotTruth& r : truth.robots) draw_housing(r, frame);
  for (const RobotTruth& r : truth.robots) draw_robot(r, RobotLayer::kSide, frame);
  for (const RobotTruth& r : truth.robots) draw_robot(r, RobotLayer::kTop, frame);
}

inline void Camera::blend_pair(wire::CameraFrame& frame, int u0, int row, const Cover& c0,
                               const Cover& c1) {
  if (c0.alpha <= 0 && c1.alpha <= 0) return;
  const size_t i = (static_cast<size_t>(row) * model_.width_px + u0) * 2;
  std::uint8_t* q = frame.uyvy.data() + i;
  auto noise = [&](int k) { return noise_at(i + k); };
  const size_t gi = static_cast<size_t>(row) * model_.width_px + u0;
  auto blend_y = [&](std::uint8_t& out, const Cover& c, int k) {
    const double object = c.y * gain_[gi + k] + noise(1 + 2 * k) + jitter_;
    out = saturate(out * (1 - c.alpha) + object * c.alpha);
  };
  blend_y(q[1], c0, 0);
  blend_y(q[3], c1, 1);
  const double a = (c0.alpha + c1.alpha) / 2;
  if (a <= 0) return;
  const double obj_u = (c0.u * c0.alpha + c1.u * c1.alpha) / (2 * a) + noise(0);
  const double obj_v = (c0.v * c0.alpha + c1.v * c1.alpha) / (2 * a) + noise(2);
  q[0] = saturate(q[0] * (1 - a) + obj_u * a);
  q[2] = saturate(q[2] * (1 - a) + obj_v * a);
}

// The ball as a shaded disc, smeared along its path during the exposure: a pixel on the path
// is covered for the fraction of the exposure the ball spends over it. The capture time is the
// middle of the exposure, so the smear is centred on the ball's position at that time and a
// moving ball's centroid is not biased backwards along its path.
void Camera::draw_ball(const WorldTruth& truth, wire::CameraFrame& frame) {
  const double r = ball_.radius_m;
  const wire::Vec2 half_smear = truth.ball.vel_mps * (config_.exposure_s / 2);
  const wire::Vec2 start = truth.ball.pos_m - half_smear;
  const wire::Vec2 end = truth.ball.pos_m + half_smear;
  const auto map = local_map(model_, truth.ball.pos_m, r);
  if (!map) return;
  const double smear = (end - start).norm();
  const double dwell = std::min(1.0, 2 * r / std::max(2 * r, smear));
  const double reach_px = (r + smear) / map->metres_per_px + 2;
  const Yuv orange = config_.paints[static_cast<int>(wire::Paint::kOrange)];
  const int u_lo = std::max(0, static_cast<int>(map->centre_px.u - reach_px) & ~1);
  const int u_hi = std::min(model_.width_px - 1, static_cast<int>(map->centre_px.u + reach_px));
  const int v_lo = std::max(0, static_cast<int>(map->centre_px.v - reach_px));
  const int v_hi = std::min(model_.height_px - 1, static_cast<int>(map->centre_px.v + reach_px));
  for (int v = v_lo; v <= v_hi; ++v) {
    for (int u = u_lo; u <= u_hi; u += 2) {
      Cover c[2];
      for (int k = 0; k < 2; ++k) {
        const wire::Vec2 p = truth.ball.pos_m + map->to_plane(u + k + 0.5 - map->centre_px.u,
                                                              v + 0.5 - map->centre_px.v);
        const double d = segment_distance(p, start, end);
        const double shade = 0.72 + 0.28 * std::sqrt(std::max(0.0, 1 - (d * d) / (r * r)));
        c[k] = {orange.y * shade, static_cast<double>(orange.u), static_cast<double>(orange.v),
                dwell * coverage(d - r, map->metres_per_px)};
      }
      blend_pair(frame, u, v, c[0], c[1]);
    }
  }
}

const Camera::Sprite& Camera::sprite(wire::TeamColour team, int id) {
  const size_t per_team = config_.patterns[0].robots.size() + config_.patterns[1].robots.size();
  if (sprites_.empty()) sprites_.resize(2 * std::max<size_t>(per_team, 1));
  const size_t n_ids = std::max<size_t>(1, config_.patterns[wire::index(team)].robots.size());
  const size_t slot = wire::index(team) * (sprites_.size() / 2) +
                      std::min(static_cast<size_t>(std::max(id, 0)), n_ids - 1);
  if (!sprites_[slot]) sprites_[slot] = build_sprite(team, id);
  return *sprites_[slot];
}

// The top: a disc cut by the flat front, the centre marker and the id markers; every edge
// anti-aliased over the nominal pixel footprint, which is what a box filter of one pixel applied to
// the sharp top would give.
Camera::Sprite Camera::build_sprite(wire::TeamColour team, int id) const {
  const wire::PatternSet& pattern = config_.patterns[wire::index(team)];
  const Yuv black = config_.paints[static_cast<int>(wire::Paint::kBlack)];
  const Yuv team_paint = config_.paints[static_cast<int>(
      team == wire::TeamColour::kYellow ? wire::Paint::kYellow : wire::Paint::kBlue)];
  const double R = robot_.radius_m, f = robot_.front_distance_m;
  const double footprint = nominal_metres_per_px_;
  Sprite sp;
  sp.half_extent_m = R + footprint;
  sp.size = static_cast<int>(std::ceil(2 * sp.half_extent_m / sp.texel_m)) + 1;
  sp.texels.assign(static_cast<size_t>(sp.size) * sp.size * 4, 0);
  const std::vector<wire::Paint> no_paints;
  const auto& paints =
      pattern.robots.empty()
          ? no_paints
          : pattern.robots[std::min<size_t>(std::max(id, 0), pattern.robots.size() - 1)];
  for (int j = 0; j < sp.size; ++j) {
    for (int i = 0; i < sp.size; ++i) {
      const wire::Vec2 t{-sp.half_extent_m + i * sp.texel_m, -sp.half_extent_m + j * sp.texel_m};
      const double alpha = coverage(std::max(t.norm() - R, t.x - f), footprint);
      if (alpha <= 0) continue;
      double y = black.y, u = black.u, v = black.v;
      auto paint_over = [&](const Yuv& p, double a) {
        y += (p.y - y) * a;
        u += (p.u - u) * a;
        v += (p.v - v) * a;
      };
      paint_over(team_paint, coverage(t.norm() - pattern.centre_radius_m, footprint));
      for (size_t s = 0; s < pattern.slots.size() && s < paints.size(); ++s) {
        const wire::MarkerSlot& m = pattern.slots[s];
        const double a = coverage((t - m.offset_m).norm() - m.radius_m, footprint);
        if (a > 0) paint_over(config_.paints[static_cast<int>(paints[s])], a);
      }
      std::uint8_t* q = &sp.texels[(static_cast<size_t>(j) * sp.size + i) * 4];
      q[0] = saturate(alpha * y);
      q[1] = saturate(alpha * u);
      q[2] = saturate(alpha * v);
      q[3] = saturate(alpha * 255.0);
    }
  }
  return sp;
}

namespace {

// Bilinear sample of a premultiplied sprite at local point t (metres), alpha in 0..1; zero
// outside. The weights are 8-bit fixed point (1/256 of a 3 mm texel is far below a pixel) and
// sum to exactly 256, so the four products of a channel fit 16 bits; SSE2 does the four
// channels at once and the fallback does the same integer arithmetic.
[[gnu::always_inline]] inline void sample(const std::vector<std::uint8_t>& texels, int size,
                                          double texel_m, double half_extent_m, wire::Vec2 t,
                                          float out[4]) {
  const double fx = (t.x + half_extent_m) / texel_m, fy = (t.y + half_extent_m) / texel_m;
  out[0] = out[1] = out[2] = out[3] = 0.0f;
  if (fx < 0 || fy < 0 || fx >= size - 1 || fy >= size - 1) return;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const int ax = static_cast<int>((fx - ix) * 256.0), ay = static_cast<int>((fy - iy) * 256.0);
  const int w00 = ((256 - ax) * (256 - ay)) >> 8, w10 = (ax * (256 - ay)) >> 8;
  const int w01 = ((256 - ax) * ay) >> 8, w11 = 256 - w00 - w10 - w01;
  const std::uint8_t* p00 = &texels[(static_cast<size_t>(iy) * size + ix) * 4];
  const std::uint8_t* p01 = p00 + static_cast<size_t>(size) * 4;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  auto load = [&](const std::uint8_t* p) {  // two texels side by side -> 8 x u16
    std::int64_t bits;
    std::memcpy(&bits, p, 8);
    return _mm_unpacklo_epi8(_mm_cvtsi64_si128(bits), zero);
  };
  const __m128i top =
      _mm_mullo_epi16(load(p00), _mm_set_epi16(w10, w10, w10, w10, w00, w00, w00, w00));
  const __m128i bottom =
      _mm_mullo_epi16(load(p01), _mm_set_epi16(w11, w11, w11, w11, w01, w01, w01, w01));
  __m128i sum = _mm_adds_epu16(top, bottom);
  sum = _mm_adds_epu16(sum, _mm_srli_si128(sum, 8));
  alignas(16) std::uint16_t lanes[8];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), sum);
  for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(lanes[c] >> 8);
#else
  for (int c = 0; c < 4; ++c) {
    const int v = p00[c] * w00 + p00[4 + c] * w10 + p01[c] * w01 + p01[4 + c] * w11;
    out[c] = static_cast<float>(v >> 8);
  }
#endif
  out[3] *= 1.0f / 255.0f;
}

}  // namespace

// The dribbler housing, a black box over the front, seen at its bottom and top planes: the box
// is only 35 mm tall, so even at the field's corners the two faces overlap (their parallax is
// about 2.5 pixels against a 46 mm x 100 mm face) and their union is its silhouette.
void Camera::draw_housing(const RobotTruth& robot, wire::CameraFrame& frame) {
  const double f = robot_.front_distance_m, len = robot_.housing_length_m;
  const double half = robot_.front_half_width_m();
  const Yuv black = config_.paints[static_cast<int>(wire::Paint::kBlack)];
  const wire::Vec2 centre = robot.pos_m + wire::Vec2{f + len / 2, 0.0}.rotated(robot.theta_rad);
  struct Level {
    LocalMap map;
    double m[2][2];  // pixel offsets to the housing's frame
  };
  std::vector<Level> levels;
  const double c = std::cos(robot.theta_rad), s = std::sin(robot.theta_rad);
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (int k = 0; k < 2; ++k) {
    const double z = robot_.housing_bottom_m + (robot_.housing_top_m - robot_.housing_bottom_m) * k;
    const auto map = local_map(model_, centre, z);
    if (!map) return;
    Level l{*map,
            {{c * map->inv[0][0] + s * map->inv[1][0], c * map->inv[0][1] + s * map->inv[1][1]},
             {-s * map->inv[0][0] + c * map->inv[1][0], -s * map->inv[0][1] + c * map->inv[1][1]}}};
    levels.push_back(l);
    const double reach = std::hypot(len / 2, half) / map->metres_per_px + 2;
    u_min = std::min(u_min, map->centre_px.u - reach),
    u_max = std::max(u_max, map->centre_px.u + reach);
    v_min = std::min(v_min, map->centre_px.v - reach),
    v_max = std::max(v_max, map->centre_px.v + reach);
  }
  const int u_lo = std::max(0, static_cast<int>(u_min) & ~1);
  const int u_hi = std::min(model_.width_px - 1, static_cast<int>(u_max));
  const int v_lo = std::max(0, static_cast<int>(v_min));
  const int v_hi = std::min(model_.height_px - 1, static_cast<int>(v_max));
  for (int v = v_lo; v <= v_hi; ++v) {
    for (int u = u_lo; u <= u_hi; u += 2) {
      Cover px[2];
      for (int k = 0; k < 2; ++k) {
        double alpha = 0.0;
        for (const Level& l : levels) {
          const double du = u + k + 0.5 - l.map.centre_px.u, dv = v + 0.5 - l.map.centre_px.v;
          const double x = l.m[0][0] * du + l.m[0][1] * dv, y = l.m[1][0] * du + l.m[1][1] * dv;
          const double sd = std::max(std::abs(x) - len / 2, std::abs(y) - half);
          alpha = std::max(alpha, coverage(sd, l.map.metres_per_px));
        }
        px[k] = {static_cast<double>(black.y), static_cast<double>(black.u),
                 static_cast<double>(black.v), alpha};
      }
      blend_pair(frame, u, v, px[0], px[1]);
    }
  }
}

// A robot: its top sprite at its true height, and the black side of the cylinder wherever the
// camera ray passes through the body below the top (visible off the camera's axis).
void Camera::draw_robot(const RobotTruth& robot, RobotLayer layer, wire::CameraFrame& frame) {
  const auto top = local_map(model_, robot.pos_m, robot_.height_m);
  const auto bottom = local_map(model_, robot.pos_m, 0.0);
  if (!top || !bottom) return;
  const Sprite& sp = sprite(robot.team, robot.id);  // built before any pixel is drawn
  const Yuv black = config_.paints[static_cast<int>(wire::Paint::kBlack)];
  // Pixel offsets to the robot frame on the top plane: the local map, then the heading.
  const double c = std::cos(robot.theta_rad), s = std::sin(robot.theta_rad);
  const double m00 = c * top->inv[0][0] + s * top->inv[1][0];
  const double m01 = c * top->inv[0][1] + s * top->inv[1][1];
  const double m10 = -s * top->inv[0][0] + c * top->inv[1][0];
  const double m11 = -s * top->inv[0][1] + c * top->inv[1][1];
  // The side silhouette, in pixels: the top disc swept to the bottom disc.
  const wire::Vec2 top_px{top->centre_px.u, top->centre_px.v};
  const wire::Vec2 bottom_px{bottom->centre_px.u, bottom->centre_px.v};
  const double radius_px = robot_.radius_m / top->metres_per_px;
  const double reach_px = sp.half_extent_m / top->metres_per_px + 1;  // + the edge's blur
  const int u_lo = std::max(0, static_cast<int>(std::min(top_px.x, bottom_px.x) - reach_px) & ~1);
  const int u_hi =
      std::min(model_.width_px - 1, static_cast<int>(std::max(top_px.x, bottom_px.x) + reach_px));
  const int v_lo = std::max(0, static_cast<int>(std::min(top_px.y, bottom_px.y) - reach_px));
  const int v_hi =
      std::min(model_.height_px - 1, static_cast<int>(std::max(top_px.y, bottom_px.y) + reach_px));
  const bool side_visible = (bottom_px - top_px).norm() > 0.25;
  if (layer == RobotLayer::kSide && !side_visible) return;
  // Within this distance of its centre the top is opaque whatever the heading (the flat front
  // is the nearest edge), so the side pass can leave those pixels to the top pass.
  const double opaque_top = std::max(0.0, robot_.front_distance_m / top->metres_per_px - 1.0);
  const double opaque_top_px2 = opaque_top * opaque_top;
  for (int v = v_lo; v <= v_hi; ++v) {
    // A top covers a disc; a side, the top disc swept to the bottom one.
    const wire::Vec2 sweep_end = layer == RobotLayer::kTop ? top_px : bottom_px;
    const auto [span_lo, span_hi] =
        capsule_span(top_px, sweep_end, reach_px, v + 0.5, model_.width_px);
    for (int u = std::max(u_lo, span_lo & ~1); u <= std::min(u_hi, span_hi); u += 2) {
      Cover px[2];
      for (int k = 0; k < 2; ++k) {
        if (layer == RobotLayer::kSide) {
          const wire::Vec2 p{u + k + 0.5, v + 0.5};
          if ((p - top_px).squared_norm() < opaque_top_px2) continue;  // the top will cover it
          const double a = coverage(segment_distance(p, top_px, bottom_px) - radius_px, 1.0);
          px[k] = {static_cast<double>(black.y), static_cast<double>(black.u),
                   static_cast<double>(black.v), a};
          continue;
        }
        const double du = u + k + 0.5 - top_px.x, dv = v + 0.5 - top_px.y;
        float t[4];
        sample(sp.texels, sp.size, sp.texel_m, sp.half_extent_m,
               {m00 * du + m01 * dv, m10 * du + m11 * dv}, t);
        if (t[3] <= 0.0f) continue;
        const double inv = 1.0 / t[3];  // the sprite is premultiplied
        px[k] = {t[0] * inv, t[1] * inv, t[2] * inv, t[3]};
      }
      blend_pair(frame, u, v, px[0], px[1]);
    }
  }
}

}  // namespace sim
