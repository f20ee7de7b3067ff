// The overhead camera renderer; see camera.h.
#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/camera_raster.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sim {

namespace {

constexpr int kSupersample = 4;          // background samples per pixel side
constexpr double kWallFaceShade = 0.75;  // luminance of a vertical wall face relative to a top

// The local affine map between a horizontal plane near `centre` and the image. Over the 30-40
// pixels of a robot the distortion is nearly linear, so one map per object replaces a
// per-pixel undistortion.
struct LocalMap {
  wire::PixelPoint centre_px;
  double inv[2][2];  // d(plane) / d(pixel)
  double fwd[2][2];  // d(pixel) / d(plane)
  double metres_per_px;
  wire::Vec2 to_plane(double du, double dv) const {
    return {inv[0][0] * du + inv[0][1] * dv, inv[1][0] * du + inv[1][1] * dv};
  }
  wire::Vec2 to_pixel(wire::Vec2 d) const {  // a plane offset to an image point
    return {centre_px.u + fwd[0][0] * d.x + fwd[0][1] * d.y,
            centre_px.v + fwd[1][0] * d.x + fwd[1][1] * d.y};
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
  LocalMap map{*p,
               {{d / det, -b / det}, {-cc / det, a / det}},
               {{a, b}, {cc, d}},
               std::sqrt(1.0 / std::abs(det))};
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

// Rounds to the nearest byte value (no libm call).
std::uint8_t saturate(double x) {
  return static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0) + 0.5);
}

}  // namespace

Camera::Camera(const CameraConfig& config, const wire::FieldGeometry& field,
               const RobotConfig& robot, const BallConfig& ball, wire::TeamColour team,
               wire::RandomStream stream)
    : config_(config),
      field_(field),
      robot_(robot),
      ball_(ball),
      model_(config.models[wire::index(team)]),
      stream_(stream) {
  if (const auto centre = local_map(model_, {0.0, 0.0}, robot.height_m)) {
    nominal_metres_per_px_ = centre->metres_per_px;
  }
  build_gain();
  build_background();
  noise_ = NoiseTile(static_cast<std::size_t>(model_.width_px) * 2, config_.noise_y_sigma,
                     config_.noise_uv_sigma, stream_);
  stream_.next_u64();  // the per-frame draws must not repeat the tile's
}

// Vignetting of a wide lens plus a light from one side: the gain falls quadratically toward
// the corners and slopes gently across the image. It is a sum of a column term and a row term,
// kept as two short tables: the object passes read the gain of scattered rows, and a table per
// pixel (1.2 MB) would be out of the caches at every frame of a match.
void Camera::build_gain() {
  const int w = model_.width_px, h = model_.height_px;
  const double r2max = (w * w + h * h) / 4.0;
  const double g = config_.illumination_gradient;
  gain_col_.resize(static_cast<size_t>(w));
  for (int u = 0; u < w; ++u) {
    const double du = u + 0.5 - w / 2.0;
    gain_col_[static_cast<size_t>(u)] =
        static_cast<float>(1.0 - g * du * du / r2max + 0.25 * g * du / (w / 2.0));
  }
  gain_row_.resize(static_cast<size_t>(h));
  for (int v = 0; v < h; ++v) {
    const double dv = v + 0.5 - h / 2.0;
    gain_row_[static_cast<size_t>(v)] = static_cast<float>(-g * dv * dv / r2max);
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
      q[1] = saturate(colour[i].y * gain(u, v));
      q[2] = saturate((colour[i].v + colour[i + 1].v) / 2.0);
      q[3] = saturate(colour[i + 1].y * gain(u + 1, v));
    }
  }
}

namespace {

// An object's colour over one pixel, premultiplied by its coverage `a` (0: leaves the pixel).
struct Ink {
  float y = 0, u = 0, v = 0, a = 0;
};

Ink ink(const Yuv& c, double a) {
  const auto fa = static_cast<float>(a);
  return {static_cast<float>(c.y) * fa, static_cast<float>(c.u) * fa, static_cast<float>(c.v) * fa,
          fa};
}
Ink ink(const Ink& opaque, double a) {  // an opaque ink at coverage a
  const auto fa = static_cast<float>(a);
  return {opaque.y * fa, opaque.u * fa, opaque.v * fa, fa};
}

// One image row as the object passes draw on it. Copied into locals so that the compiler knows
// a pixel store cannot change them (a store through a byte pointer may alias anything).
struct Row {
  std::uint8_t* pixels;      // UYVY bytes of the row
  const std::int8_t* noise;  // the frame's noise for those bytes
  const float* gain_col;     // illumination gain: the column term (Camera::build_gain)
  float gain_row;            // and this row's term
  float jitter;              // the frame's brightness offset on Y
};

// Blends the two pixels of one UYVY pair (u0 even) over the frame: out = frame (1 - a) +
// (object gain + noise + jitter) a per Y byte, and the pair's mean coverage and colour on the
// shared U and V bytes. The frame already holds background + noise, so a covered pixel keeps
// one sample of noise whatever its coverage. With SSE2 the four bytes are one float vector
// (lanes U, Y0, V, Y1), rounded and saturated by the packs; the fallback does the same
// arithmetic in the same order, byte by byte.
[[gnu::always_inline]] inline void blend_pair(const Row& row, int u0, const Ink& i0,
                                              const Ink& i1) {
  if (i0.a <= 0 && i1.a <= 0) return;
  std::uint8_t* q = row.pixels + 2 * u0;
  const std::int8_t* n = row.noise + 2 * u0;
  const float* g = row.gain_col + u0;
#if defined(__SSE2__)
  static_assert(sizeof(Ink) == 4 * sizeof(float));
  const __m128 s0 = _mm_loadu_ps(&i0.y), s1 = _mm_loadu_ps(&i1.y);  // Y U V A
  const __m128 mean = _mm_mul_ps(_mm_add_ps(s0, s1), _mm_set1_ps(0.5f));
  const __m128 chroma = _mm_castsi128_ps(_mm_set_epi32(0, -1, 0, -1));  // lanes U and V
  auto pick = [&](__m128 on_chroma, __m128 on_luma) {
    return _mm_or_ps(_mm_and_ps(chroma, on_chroma), _mm_andnot_ps(chroma, on_luma));
  };
  const __m128 alpha = pick(_mm_shuffle_ps(mean, mean, _MM_SHUFFLE(3, 3, 3, 3)),
                            _mm_shuffle_ps(s0, s1, _MM_SHUFFLE(3, 3, 3, 3)));
  std::int64_t gains;
  std::memcpy(&gains, g, 8);
  const __m128 gain = _mm_unpacklo_ps(
      _mm_setzero_ps(),
      _mm_add_ps(_mm_castsi128_ps(_mm_cvtsi64_si128(gains)), _mm_set1_ps(row.gain_row)));
  const __m128 colour =
      _mm_add_ps(_mm_and_ps(chroma, _mm_shuffle_ps(mean, mean, _MM_SHUFFLE(2, 2, 1, 1))),
                 _mm_mul_ps(_mm_shuffle_ps(s0, s1, _MM_SHUFFLE(0, 0, 0, 0)), gain));
  std::int32_t bytes;
  std::memcpy(&bytes, n, 4);
  __m128i wide = _mm_cvtsi32_si128(bytes);
  wide = _mm_srai_epi16(_mm_unpacklo_epi8(wide, wide), 8);  // signed bytes to 16 bits
  wide = _mm_srai_epi32(_mm_unpacklo_epi16(wide, wide), 16);
  const __m128 noise =
      _mm_add_ps(_mm_cvtepi32_ps(wide), _mm_andnot_ps(chroma, _mm_set1_ps(row.jitter)));
  std::memcpy(&bytes, q, 4);
  const __m128i zero = _mm_setzero_si128();
  const __m128 old =
      _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(bytes), zero), zero));
  __m128 out = _mm_sub_ps(old, _mm_mul_ps(old, alpha));
  out = _mm_add_ps(out, colour);
  out = _mm_add_ps(out, _mm_mul_ps(alpha, noise));
  // Rounded half up by truncation, so the bytes do not depend on the MXCSR rounding mode.
  __m128i r = _mm_cvttps_epi32(_mm_add_ps(out, _mm_set1_ps(0.5f)));
  r = _mm_packs_epi32(r, r);
  r = _mm_packus_epi16(r, r);
  bytes = _mm_cvtsi128_si32(r);
  std::memcpy(q, &bytes, 4);
#else
  const float a = 0.5f * (i0.a + i1.a);
  const float alpha[4] = {a, i0.a, a, i1.a};
  const float colour[4] = {0.5f * (i0.u + i1.u), i0.y * (g[0] + row.gain_row), 0.5f * (i0.v + i1.v),
                           i1.y * (g[1] + row.gain_row)};
  const float noise[4] = {static_cast<float>(n[0]), n[1] + row.jitter, static_cast<float>(n[2]),
                          n[3] + row.jitter};
  for (int k = 0; k < 4; ++k) {
    const float old = q[k];
    const float out = ((old - old * alpha[k]) + colour[k]) + alpha[k] * noise[k];
    q[k] = static_cast<std::uint8_t>(std::clamp(out, 0.0f, 255.0f) + 0.5f);
  }
#endif
}

// Rows [lo, hi] of the image that an object spanning [top, bottom] (pixel rows) can touch.
std::pair<int, int> rows(double top, double bottom, int height) {
  return {std::max(0, static_cast<int>(std::floor(top - 0.5))),
          std::min(height - 1, static_cast<int>(std::ceil(bottom - 0.5)))};
}

}  // namespace

// What the object passes draw into: the frame, already holding background and noise, and
// what an object pixel needs to look like the camera saw it (gain, the same noise, jitter).
struct Camera::Canvas {
  std::uint8_t* pixels;   // UYVY bytes
  const float* gain_col;  // illumination gain, column and row terms (build_gain)
  const float* gain_row;
  const NoiseTile* noise;  // this frame's noise: the tile's rows from noise_offset
  std::size_t noise_offset;
  float jitter;  // this frame's brightness offset on Y
  int width, height;
  Row row(int v) const {
    const std::size_t px = static_cast<std::size_t>(v) * width;
    return {pixels + 2 * px, noise->row(noise_offset, v), gain_col, gain_row[v], jitter};
  }
};

void Camera::move_to(const wire::CameraModel& model) {
  model_ = model;
  build_background();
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
  noise_offset_ = noise_.draw_offset(stream_);
  jitter_ = static_cast<int>(std::lround(stream_.normal() * config_.brightness_jitter_sigma));
  const std::size_t row_bytes = static_cast<std::size_t>(model_.width_px) * 2;
  for (int v = 0; v < model_.height_px; ++v) {
    const std::size_t at = static_cast<std::size_t>(v) * row_bytes;
    add_noise(background_.data() + at, noise_.row(noise_offset_, v), row_bytes, jitter_,
              frame.uyvy.data() + at);
  }
}

void Camera::render(const WorldTruth& truth, wire::CameraFrame& frame) {
  render_empty_field(truth.now, frame);
  const Canvas canvas{frame.uyvy.data(), gain_col_.data(), gain_row_.data(),
                      &noise_,           noise_offset_,    static_cast<float>(jitter_),
                      model_.width_px,   model_.height_px};
  draw_ball(truth, canvas);
  // Layers from the carpet up: housings, then every robot's side, then every top. Tops are the
  // highest surfaces, so no robot's side may be painted over another robot's top.
  for (const RobotTruth& r : truth.robots) draw_housing(r, canvas);
  for (const RobotTruth& r : truth.robots) draw_side(r, sprite(r.team, r.id), canvas);
  for (const RobotTruth& r : truth.robots) draw_top(r, sprite(r.team, r.id), canvas);
}

// The ball as a shaded disc, smeared along its path during the exposure: a pixel on the path
// is covered for the fraction of the exposure the ball spends over it. The capture time is the
// middle of the exposure, so the smear is centred on the ball's position at that time and a
// moving ball's centroid is not biased backwards along its path.
void Camera::draw_ball(const WorldTruth& truth, const Canvas& canvas) const {
  const double r = ball_.radius_m;
  const wire::Vec2 half_smear = truth.ball.vel_mps * (config_.exposure_s / 2);
  const wire::Vec2 start = truth.ball.pos_m - half_smear;
  const wire::Vec2 end = truth.ball.pos_m + half_smear;
  const auto map = local_map(model_, truth.ball.pos_m, r);
  if (!map) return;
  const double mpp = map->metres_per_px;
  const double smear = (end - start).norm();
  const double dwell = std::min(1.0, 2 * r / std::max(2 * r, smear));
  const Yuv orange = config_.paints[static_cast<int>(wire::Paint::kOrange)];
  // Coverage is zero from half a pixel outside the smeared disc: that capsule, in pixels, with
  // a pixel's margin for the distortion's departure from the local map.
  const wire::Vec2 a = map->to_pixel(-half_smear), b = map->to_pixel(half_smear);
  const double reach_px = (r + 0.5 * mpp) / mpp + 1.0;
  const auto [v_lo, v_hi] =
      rows(std::min(a.y, b.y) - reach_px, std::max(a.y, b.y) + reach_px, canvas.height);
  for (int v = v_lo; v <= v_hi; ++v) {
    const Row row = canvas.row(v);
    const PairColumns cols = pair_columns(capsule_span(a, b, reach_px, v + 0.5), canvas.width);
    for (int u = cols.lo; u <= cols.hi; u += 2) {
      Ink px[2];
      for (int k = 0; k < 2; ++k) {
        const wire::Vec2 p = truth.ball.pos_m + map->to_plane(u + k + 0.5 - map->centre_px.u,
                                                              v + 0.5 - map->centre_px.v);
        const double d = segment_distance(p, start, end);
        const double alpha = dwell * coverage(d - r, mpp);
        if (alpha <= 0) continue;
        const double shade = 0.72 + 0.28 * std::sqrt(std::max(0.0, 1 - (d * d) / (r * r)));
        px[k] = {static_cast<float>(orange.y * shade * alpha), static_cast<float>(orange.u * alpha),
                 static_cast<float>(orange.v * alpha), static_cast<float>(alpha)};
      }
      blend_pair(row, u, px[0], px[1]);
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
// anti-aliased over the nominal pixel footprint, which is what a box filter of one pixel applied
// to the sharp top would give.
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

// Bilinear sample of a premultiplied sprite at texel coordinates (fx, fy) in 16.16 fixed point;
// nothing outside. The weights are 8-bit fixed point (1/256 of a 3 mm texel is far below a
// pixel) and sum to exactly 256, so the four products of a channel fit 16 bits; SSE2 does the
// four channels at once and the fallback does the same integer arithmetic.
[[gnu::always_inline]] inline Ink sample(const std::uint8_t* texels, int size, int fx, int fy) {
  const int ix = fx >> 16, iy = fy >> 16;
  const auto limit = static_cast<unsigned>(size - 1);
  if (static_cast<unsigned>(ix) >= limit || static_cast<unsigned>(iy) >= limit) return {};
  const int ax = (fx >> 8) & 255, ay = (fy >> 8) & 255;
  const int w00 = ((256 - ax) * (256 - ay)) >> 8, w10 = (ax * (256 - ay)) >> 8;
  const int w01 = ((256 - ax) * ay) >> 8, w11 = 256 - w00 - w10 - w01;
  const std::uint8_t* p00 = texels + (static_cast<size_t>(iy) * size + ix) * 4;
  const std::uint8_t* p01 = p00 + static_cast<size_t>(size) * 4;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  auto load = [&](const std::uint8_t* p) {  // two texels side by side -> 8 x u16
    std::int64_t bits;
    std::memcpy(&bits, p, 8);
    return _mm_unpacklo_epi8(_mm_cvtsi64_si128(bits), zero);
  };
  // The four weights in one register, each doubled, then spread over a texel's four channels.
  const auto packed = static_cast<std::int64_t>(
      static_cast<std::uint64_t>(w00) | static_cast<std::uint64_t>(w10) << 16 |
      static_cast<std::uint64_t>(w01) << 32 | static_cast<std::uint64_t>(w11) << 48);
  const __m128i twice = _mm_unpacklo_epi16(_mm_cvtsi64_si128(packed), _mm_cvtsi64_si128(packed));
  const __m128i top = _mm_mullo_epi16(load(p00), _mm_shuffle_epi32(twice, _MM_SHUFFLE(1, 1, 0, 0)));
  const __m128i bottom =
      _mm_mullo_epi16(load(p01), _mm_shuffle_epi32(twice, _MM_SHUFFLE(3, 3, 2, 2)));
  __m128i s = _mm_adds_epu16(top, bottom);
  s = _mm_adds_epu16(s, _mm_srli_si128(s, 8));
  const __m128 scale =
      _mm_set_ps(1.0f / (256.0f * 255.0f), 1.0f / 256.0f, 1.0f / 256.0f, 1.0f / 256.0f);
  Ink out;
  _mm_storeu_ps(&out.y, _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(s, zero)), scale));
  return out;
#else
  int sum[4];
  for (int c = 0; c < 4; ++c) {
    sum[c] = p00[c] * w00 + p00[4 + c] * w10 + p01[c] * w01 + p01[4 + c] * w11;
  }
  constexpr float kColour = 1.0f / 256.0f, kAlpha = 1.0f / (256.0f * 255.0f);
  return {sum[0] * kColour, sum[1] * kColour, sum[2] * kColour, sum[3] * kAlpha};
#endif
}

}  // namespace

// The dribbler housing, a black box over the front, seen at its bottom and top planes: the box
// is only 35 mm tall, so even at the field's corners the two faces overlap (their parallax is
// about 2.5 pixels against a 46 mm x 100 mm face) and their union is its silhouette.
void Camera::draw_housing(const RobotTruth& robot, const Canvas& canvas) const {
  const double f = robot_.front_distance_m, len = robot_.housing_length_m;
  const double half = robot_.front_half_width_m();
  const Yuv black = config_.paints[static_cast<int>(wire::Paint::kBlack)];
  const wire::Vec2 centre = robot.pos_m + wire::Vec2{f + len / 2, 0.0}.rotated(robot.theta_rad);
  struct Level {
    wire::Vec2 centre_px;
    double m[2][2];  // pixel offsets to the housing's frame
    double metres_per_px;
    wire::Vec2 corners[4];  // where its coverage ends, one pixel out, in the image
  };
  Level levels[2];
  const double c = std::cos(robot.theta_rad), s = std::sin(robot.theta_rad);
  double v_min = 1e9, v_max = -1e9;
  for (int k = 0; k < 2; ++k) {
    const double z = robot_.housing_bottom_m + (robot_.housing_top_m - robot_.housing_bottom_m) * k;
    const auto map = local_map(model_, centre, z);
    if (!map) return;
    Level& l = levels[k];
    l.centre_px = {map->centre_px.u, map->centre_px.v};
    l.m[0][0] = c * map->inv[0][0] + s * map->inv[1][0];
    l.m[0][1] = c * map->inv[0][1] + s * map->inv[1][1];
    l.m[1][0] = -s * map->inv[0][0] + c * map->inv[1][0];
    l.m[1][1] = -s * map->inv[0][1] + c * map->inv[1][1];
    l.metres_per_px = map->metres_per_px;
    const double ex = len / 2 + map->metres_per_px, ey = half + map->metres_per_px;
    const wire::Vec2 box[4] = {{ex, ey}, {-ex, ey}, {-ex, -ey}, {ex, -ey}};
    for (int i = 0; i < 4; ++i) {
      l.corners[i] = map->to_pixel(box[i].rotated(robot.theta_rad));
      v_min = std::min(v_min, l.corners[i].y);
      v_max = std::max(v_max, l.corners[i].y);
    }
  }
  const auto [v_lo, v_hi] = rows(v_min, v_max, canvas.height);
  for (int v = v_lo; v <= v_hi; ++v) {
    const Row row = canvas.row(v);
    const double y = v + 0.5;
    const PairColumns cols = pair_columns(
        convex_span(levels[0].corners, 4, y).hull(convex_span(levels[1].corners, 4, y)),
        canvas.width);
    for (int u = cols.lo; u <= cols.hi; u += 2) {
      Ink px[2];
      for (int k = 0; k < 2; ++k) {
        double alpha = 0.0;
        for (const Level& l : levels) {
          const double du = u + k + 0.5 - l.centre_px.x, dv = y - l.centre_px.y;
          const double x = l.m[0][0] * du + l.m[0][1] * dv, yy = l.m[1][0] * du + l.m[1][1] * dv;
          const double sd = std::max(std::abs(x) - len / 2, std::abs(yy) - half);
          alpha = std::max(alpha, coverage(sd, l.metres_per_px));
        }
        px[k] = ink(black, alpha);
      }
      blend_pair(row, u, px[0], px[1]);
    }
  }
}

// The black side of a robot's cylinder wherever the camera ray passes through the body below
// the top (visible off the camera's axis): in the image, the top disc swept to the bottom disc.
// Where the top pass will paint the top fully opaque, whatever the side left there is replaced,
// so the side pass skips it: that is the sprite's disc and flat front, each pulled in by the
// edge filter's half width, one texel of bilinear reach and half a footprint of margin.
void Camera::draw_side(const RobotTruth& robot, const Sprite& sp, const Canvas& canvas) const {
  const auto top = local_map(model_, robot.pos_m, robot_.height_m);
  const auto bottom = local_map(model_, robot.pos_m, 0.0);
  if (!top || !bottom) return;
  const wire::Vec2 top_px{top->centre_px.u, top->centre_px.v};
  const wire::Vec2 bottom_px{bottom->centre_px.u, bottom->centre_px.v};
  const wire::Vec2 axis = bottom_px - top_px;
  if (axis.norm() <= 0.25) return;  // on the camera's axis the top hides the side
  const Ink opaque = ink(config_.paints[static_cast<int>(wire::Paint::kBlack)], 1.0);
  const double radius_px = robot_.radius_m / top->metres_per_px;
  // Coverage is clamp(0.5 - (distance to the axis segment - radius)) in pixels: full inside
  // `inner`, none beyond `outer`; only the band between needs the square root.
  const double inner = std::max(0.0, radius_px - 0.5), outer = radius_px + 0.5;
  const double inner2 = inner * inner, outer2 = outer * outer;
  const wire::Vec2 axis_per_len2 = axis / axis.squared_norm();
  // The opaque top in pixel offsets d from its centre: |M d| <= R - m and (M d).x <= f - m, with
  // M the pixel offsets to the robot frame on the top plane (as in draw_top).
  const double margin = nominal_metres_per_px_ + sp.texel_m;
  const double ro = robot_.radius_m - margin, fo = robot_.front_distance_m - margin;
  const double c = std::cos(robot.theta_rad), s = std::sin(robot.theta_rad);
  const double m00 = c * top->inv[0][0] + s * top->inv[1][0];
  const double m01 = c * top->inv[0][1] + s * top->inv[1][1];
  const double m10 = -s * top->inv[0][0] + c * top->inv[1][0];
  const double m11 = -s * top->inv[0][1] + c * top->inv[1][1];
  const double r2 = ro > 0 ? ro * ro : 0.0;
  const auto [v_lo, v_hi] = rows(std::min(top_px.y, bottom_px.y) - outer,
                                 std::max(top_px.y, bottom_px.y) + outer, canvas.height);
  for (int v = v_lo; v <= v_hi; ++v) {
    const Row row = canvas.row(v);
    const double y = v + 0.5, dv = y - top_px.y;
    const PairColumns cols = pair_columns(capsule_span(top_px, bottom_px, outer, y), canvas.width);
    // The pairs whose two pixel centres are both inside the opaque top are skipped.
    int skip_lo = 1, skip_hi = 0;
    if (r2 > 0) {
      const RowSpan hidden =
          ellipse_span(top_px, (m00 * m00 + m10 * m10) / r2, (m00 * m01 + m10 * m11) / r2,
                       (m01 * m01 + m11 * m11) / r2, y)
              .meet(half_plane_span(m00, -m00 * top_px.x + m01 * dv - fo));
      if (!hidden.empty()) {
        skip_lo = static_cast<int>(std::floor(hidden.lo - 0.5)) + 1;  // u + 0.5 > lo
        skip_lo += skip_lo & 1;
        skip_hi = static_cast<int>(std::ceil(hidden.hi - 1.5)) - 1;  // u + 1.5 < hi
        skip_hi -= skip_hi & 1;
      }
    }
    for (int u = cols.lo; u <= cols.hi; u += 2) {
      if (u >= skip_lo && u <= skip_hi) {
        u = skip_hi;
        continue;
      }
      Ink px[2];
      for (int k = 0; k < 2; ++k) {
        const wire::Vec2 w{u + k + 0.5 - top_px.x, dv};
        const double t = std::clamp(w.dot(axis_per_len2), 0.0, 1.0);
        const double d2 = (w - axis * t).squared_norm();
        if (d2 >= outer2) continue;
        px[k] = d2 <= inner2 ? opaque : ink(opaque, std::clamp(outer - std::sqrt(d2), 0.0, 1.0));
      }
      blend_pair(row, u, px[0], px[1]);
    }
  }
}

// A robot's top: its sprite at the robot's true height, through the local map of that plane
// and the heading, sampled at each pixel centre over the ellipse the sprite's disc maps to.
void Camera::draw_top(const RobotTruth& robot, const Sprite& sp, const Canvas& canvas) const {
  const auto top = local_map(model_, robot.pos_m, robot_.height_m);
  if (!top) return;
  // Pixel offsets to the robot frame on the top plane: the local map, then the heading.
  const double c = std::cos(robot.theta_rad), s = std::sin(robot.theta_rad);
  const double m00 = c * top->inv[0][0] + s * top->inv[1][0];
  const double m01 = c * top->inv[0][1] + s * top->inv[1][1];
  const double m10 = -s * top->inv[0][0] + c * top->inv[1][0];
  const double m11 = -s * top->inv[0][1] + c * top->inv[1][1];
  // The sprite's support is the disc |t| <= half extent; in pixel offsets d it is the ellipse
  // d^T (M^T M) d <= h^2 (the heading drops out of M^T M).
  const double h2 = sp.half_extent_m * sp.half_extent_m;
  const double q00 = (m00 * m00 + m10 * m10) / h2, q01 = (m00 * m01 + m10 * m11) / h2;
  const double q11 = (m01 * m01 + m11 * m11) / h2;
  const wire::Vec2 centre{top->centre_px.u, top->centre_px.v};
  const double reach_v = std::sqrt(q00 / (q00 * q11 - q01 * q01));  // the ellipse's half height
  // Texel coordinates in 16.16 fixed point: (t + half extent) / texel, stepped per pixel.
  const double scale = 65536.0 / sp.texel_m;
  const auto step_x = static_cast<int>(std::lround(m00 * scale));
  const auto step_y = static_cast<int>(std::lround(m10 * scale));
  const std::uint8_t* const texels = sp.texels.data();
  const int size = sp.size;
  const auto [v_lo, v_hi] = rows(centre.y - reach_v, centre.y + reach_v, canvas.height);
  for (int v = v_lo; v <= v_hi; ++v) {
    const Row row = canvas.row(v);
    const double y = v + 0.5;
    const PairColumns cols = pair_columns(ellipse_span(centre, q00, q01, q11, y), canvas.width);
    if (cols.lo > cols.hi) continue;
    const double du = cols.lo + 0.5 - centre.x, dv = y - centre.y;
    auto fx = static_cast<int>(std::floor((m00 * du + m01 * dv + sp.half_extent_m) * scale));
    auto fy = static_cast<int>(std::floor((m10 * du + m11 * dv + sp.half_extent_m) * scale));
    for (int u = cols.lo; u <= cols.hi; u += 2) {
      const Ink i0 = sample(texels, size, fx, fy);
      const Ink i1 = sample(texels, size, fx + step_x, fy + step_y);
      fx += 2 * step_x;
      fy += 2 * step_y;
      blend_pair(row, u, i0, i1);
    }
  }
}

}  // namespace sim
