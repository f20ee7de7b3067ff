// Camera calibration from an empty-field frame; see calibration.h for the method.
#include "stp/vision/calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace stp::vision {

namespace {

using sim::wire::CameraModel;
using sim::wire::Mat3;
using sim::wire::PixelPoint;
using sim::wire::Vec2;
using sim::wire::Vec3;

// ---------------------------------------------------------------------------------------------
// Profiles: the luminance along one search line, modelled as piecewise-constant tones between
// edges, each pixel the mean over its unit interval of the edge responses.

constexpr int kMaxEdges = 4;
constexpr int kMaxProfileParams = kMaxEdges + kToneCount;
// The edge response is a ramp as wide as the edge's slant across the line, never narrower than
// a quarter pixel: a sharper model makes the misfit kinked at pixel borders, with two minima.
constexpr double kMinBlurPx = 0.25;
constexpr double kFitPadPx = 4.0;  // plateau pixels beyond the outer edges in a profile fit
constexpr double kNccPadPx = 3.0;  // the same for the correlation search
constexpr double kMinEdgeGapPx = 0.5;
constexpr double kMaxEdgeMovePx = 1.5;     // from the correlation's position to the fitted one
constexpr double kMinSigmaPx = 0.01;       // floor of an edge's standard deviation
constexpr double kEdgeTolerancePx = 1e-3;  // a profile fit stops when no edge moves more
constexpr int kProfileIterations = 20;

// The response of an edge at 0: 0 before, 1 after, a linear ramp of width `blur` between.
double ramp(double x, double blur) {
  const double h = blur / 2;
  if (x <= -h) return 0.0;
  if (x >= h) return 1.0;
  return (x + h) / blur;
}

// The integral of ramp() from minus infinity to x.
double ramp_integral(double x, double blur) {
  const double h = blur / 2;
  if (x <= -h) return 0.0;
  if (x >= h) return x;
  return (x + h) * (x + h) / (2 * blur);
}

// The fraction of pixel [k, k + 1) past an edge at e, and its derivative in e.
double beyond(double k, double e, double blur) {
  return ramp_integral(k + 1 - e, blur) - ramp_integral(k - e, blur);
}
double beyond_de(double k, double e, double blur) {
  return ramp(k - e, blur) - ramp(k + 1 - e, blur);
}

struct ProfileShape {
  int edge_count = 0;
  std::array<double, kMaxEdges> edges{};  // ascending, pixel coordinates along the line
  std::array<double, kMaxEdges> blur{};
  std::array<int, kMaxEdges + 1>
      level{};  // index of each segment's level; segment s precedes edge s
  int level_count = 0;
  int param_count() const { return edge_count + level_count; }
};

// The model value of pixel k for levels L.
double profile_value(const ProfileShape& p, const double* levels, double k) {
  double y = levels[p.level[0]];
  for (int s = 0; s < p.edge_count; ++s)
    y += (levels[p.level[s + 1]] - levels[p.level[s]]) * beyond(k, p.edges[s], p.blur[s]);
  return y;
}

// Pixels first_px, first_px + 1, ... of one search line.
struct Profile {
  int first_px = 0;
  std::vector<double> values;
};

struct ProfileFit {
  std::array<double, kMaxEdges> edges{};
  Eigen::Matrix4d edge_covariance = Eigen::Matrix4d::Zero();
  std::array<double, kToneCount> levels{};
  double rms = 0.0;
};

using ProfileMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxProfileParams, kMaxProfileParams>;
using ProfileVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxProfileParams, 1>;

// The model value of pixel k and its derivatives in (edges, levels), written to `row`.
double profile_row(const ProfileShape& p, const double* levels, double k, double* row) {
  double* dl = row + p.edge_count;
  for (int l = 0; l < p.level_count; ++l) dl[l] = 0.0;
  dl[p.level[0]] = 1.0;
  double y = levels[p.level[0]];
  for (int s = 0; s < p.edge_count; ++s) {
    const double step = levels[p.level[s + 1]] - levels[p.level[s]];
    const double b = beyond(k, p.edges[s], p.blur[s]);
    y += step * b;
    row[s] = step * beyond_de(k, p.edges[s], p.blur[s]);
    dl[p.level[s + 1]] += b;
    dl[p.level[s]] -= b;
  }
  return y;
}

double profile_cost(const ProfileShape& p, const double* levels, const Profile& prof, int from,
                    int to) {
  double c = 0.0;
  for (int i = from; i < to; ++i) {
    const double r = prof.values[i] - profile_value(p, levels, prof.first_px + i);
    c += r * r;
  }
  return c;
}

// The levels that fit best with the edges where they are (linear least squares).
bool fit_levels(const ProfileShape& p, const Profile& prof, int from, int to, double* levels) {
  ProfileMatrix a = ProfileMatrix::Zero(p.level_count, p.level_count);
  ProfileVector b = ProfileVector::Zero(p.level_count);
  double row[kMaxProfileParams];
  for (int i = from; i < to; ++i) {
    profile_row(p, levels, prof.first_px + i, row);
    const double* dl = row + p.edge_count;
    for (int l = 0; l < p.level_count; ++l) {
      b(l) += dl[l] * prof.values[i];
      for (int m = 0; m < p.level_count; ++m) a(l, m) += dl[l] * dl[m];
    }
  }
  a.diagonal().array() += 1e-9;
  const ProfileVector x = a.ldlt().solve(b);
  if (!x.allFinite()) return false;
  for (int l = 0; l < p.level_count; ++l) levels[l] = x(l);
  return true;
}

bool edges_ordered(const ProfileShape& p, double lo, double hi) {
  if (p.edges[0] < lo || p.edges[p.edge_count - 1] > hi) return false;
  for (int s = 1; s < p.edge_count; ++s)
    if (p.edges[s] - p.edges[s - 1] < kMinEdgeGapPx) return false;
  return true;
}

// The Gauss-Newton matrix and gradient of a profile fit over pixels [from, to).
void profile_normal_equations(const ProfileShape& p, const double* levels, const Profile& prof,
                              int from, int to, ProfileMatrix& h, ProfileVector& g) {
  const int np = p.param_count();
  double hh[kMaxProfileParams][kMaxProfileParams] = {};
  double gg[kMaxProfileParams] = {};
  double row[kMaxProfileParams];
  for (int i = from; i < to; ++i) {
    const double r = prof.values[i] - profile_row(p, levels, prof.first_px + i, row);
    for (int a = 0; a < np; ++a) {
      gg[a] += row[a] * r;
      for (int b = a; b < np; ++b) hh[a][b] += row[a] * row[b];
    }
  }
  h.resize(np, np);
  g.resize(np);
  for (int a = 0; a < np; ++a) {
    g(a) = gg[a];
    for (int b = a; b < np; ++b) h(a, b) = h(b, a) = hh[a][b];
  }
}

// Edges and levels by Gauss-Newton with Levenberg damping over pixels [from, to) of `prof`,
// starting at `shape`; the edge covariance from the misfit. Nothing when the fit fails.
std::optional<ProfileFit> fit_profile(ProfileShape shape, const Profile& prof, int from, int to) {
  const int n = to - from, m = shape.edge_count, np = shape.param_count();
  if (n <= np + 2) return std::nullopt;
  std::array<double, kToneCount> levels{};
  if (!fit_levels(shape, prof, from, to, levels.data())) return std::nullopt;
  const double lo = prof.first_px + from, hi = prof.first_px + to;
  double cost = profile_cost(shape, levels.data(), prof, from, to);
  double lambda = 1e-3;
  ProfileMatrix h;
  ProfileVector g;
  for (int it = 0; it < kProfileIterations; ++it) {
    profile_normal_equations(shape, levels.data(), prof, from, to, h, g);
    bool accepted = false;
    double largest_edge_step = 0.0;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      ProfileMatrix damped = h;
      damped.diagonal().array() *= 1.0 + lambda;
      damped.diagonal().array() += 1e-9;
      const Eigen::LLT<ProfileMatrix> llt(damped);
      if (llt.info() != Eigen::Success) break;
      const ProfileVector step = llt.solve(g);
      ProfileShape cand = shape;
      std::array<double, kToneCount> cand_levels = levels;
      for (int s = 0; s < m; ++s) cand.edges[s] += step(s);
      for (int l = 0; l < shape.level_count; ++l) cand_levels[l] += step(m + l);
      const double c = step.allFinite() && edges_ordered(cand, lo, hi)
                           ? profile_cost(cand, cand_levels.data(), prof, from, to)
                           : std::numeric_limits<double>::infinity();
      if (c <= cost) {
        accepted = true;
        shape = cand;
        levels = cand_levels;
        cost = c;
        lambda = std::max(lambda / 4, 1e-9);
        for (int s = 0; s < m; ++s)
          largest_edge_step = std::max(largest_edge_step, std::abs(step(s)));
      } else {
        lambda *= 8;
      }
    }
    if (!accepted || largest_edge_step < kEdgeTolerancePx) break;
  }
  // The covariance of the estimate: the inverse of the Gauss-Newton matrix times the misfit
  // variance per pixel.
  profile_normal_equations(shape, levels.data(), prof, from, to, h, g);
  const Eigen::LDLT<ProfileMatrix> ldlt(h);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return std::nullopt;
  const ProfileMatrix cov = ldlt.solve(ProfileMatrix::Identity(np, np)) * (cost / (n - np));
  ProfileFit fit;
  for (int s = 0; s < m; ++s) {
    fit.edges[s] = shape.edges[s];
    for (int t = 0; t < m; ++t) fit.edge_covariance(s, t) = cov(s, t);
  }
  fit.levels = levels;
  fit.rms = std::sqrt(cost / n);
  if (!fit.edge_covariance.allFinite()) return std::nullopt;
  return fit;
}

// ---------------------------------------------------------------------------------------------
// Sites: one search line per image row or column that crosses a feature.

struct Site {
  int feature = 0;
  bool along_row = true;  // the line is image row `line` (else column `line`)
  int line = 0;
  std::array<double, kMaxEdges> position{};  // predicted crossings, in the feature's edge order
  std::array<double, kMaxEdges> blur{};
};

struct Posed {
  CameraModel model;
  Mat3 rot;
  Mat3 to_world;
  explicit Posed(const CameraModel& m)
      : model(m), rot(m.rotation()), to_world(m.rotation().transposed()) {}
  std::optional<PixelPoint> project(Vec3 p) const { return model.project(p, rot); }
};

// Where the image of `curve` near parameter s crosses the search line, and its slant.
bool crossing(const Posed& cam, const FieldCurve& curve, double s, bool along_row, int line,
              double& position, double& blur) {
  const Vec3 p = curve.point(s);
  const auto a = cam.project(p);
  const auto b = cam.project(p + curve.tangent(s) * 1e-3);
  if (!a || !b) return false;
  const double du = b->u - a->u, dv = b->v - a->v;
  const double centre = line + 0.5;
  if (along_row) {
    if (std::abs(dv) < 1e-9) return false;
    position = a->u + (centre - a->v) * du / dv;
    blur = std::abs(du / dv);
  } else {
    if (std::abs(du) < 1e-9) return false;
    position = a->v + (centre - a->u) * dv / du;
    blur = std::abs(dv / du);
  }
  // A slant beyond 50 degrees belongs to the other axis; far outside the image (or not finite)
  // means the curve is not seen on this line.
  return blur <= 1.2 && std::abs(position) < 1e5;
}

std::vector<Site> make_sites(const std::vector<FieldFeature>& features, const Posed& cam,
                             bool walls_only) {
  std::vector<Site> sites;
  const int w = cam.model.width_px, h = cam.model.height_px;
  for (size_t fi = 0; fi < features.size(); ++fi) {
    const FieldFeature& f = features[fi];
    if ((walls_only && !f.is_wall) || f.edges.empty() || f.edges.size() > kMaxEdges) continue;
    for (const ParameterSpan& span : f.spans) {
      const int n = std::max(1, static_cast<int>(std::ceil((span.to - span.from) / f.step)));
      bool have_last = false, last_row = false;
      int last_line = 0;
      for (int i = 0; i <= n; ++i) {
        const double s = span.from + (span.to - span.from) * i / n;
        const FieldCurve& ref = f.edges.front();
        const auto a = cam.project(ref.point(s));
        const auto b = cam.project(ref.point(s) + ref.tangent(s) * 1e-3);
        if (!a || !b || std::abs(a->u) > 1e5 || std::abs(a->v) > 1e5) continue;
        const bool along_row = std::abs(b->v - a->v) >= std::abs(b->u - a->u);
        const int line = static_cast<int>(std::floor(along_row ? a->v : a->u));
        if (have_last && along_row == last_row && line == last_line) continue;
        have_last = true, last_row = along_row, last_line = line;
        if (line < 0 || line >= (along_row ? h : w)) continue;
        Site site{static_cast<int>(fi), along_row, line, {}, {}};
        bool ok = true;
        for (size_t e = 0; e < f.edges.size() && ok; ++e)
          ok = crossing(cam, f.edges[e], s, along_row, line, site.position[e], site.blur[e]);
        if (ok) sites.push_back(site);
      }
    }
  }
  return sites;
}

// ---------------------------------------------------------------------------------------------
// Extraction: the measured edge points of one site.

struct Sample {
  EdgeKind kind = EdgeKind::kPaintedLine;
  FieldCurve curve;
  PixelPoint point;  // on the search line
  bool along_row = true;
  double sigma_px = 0.0;  // standard deviation along the search line
};

struct LumaImage {
  int width = 0, height = 0;
  const std::uint8_t* uyvy = nullptr;
  double at(int u, int v) const { return uyvy[(static_cast<size_t>(v) * width + u) * 2 + 1]; }
};

// The template of the correlation search: dark ground, bright white, shaded faces in between.
double template_level(Tone t) {
  switch (t) {
    case Tone::kWhite:
      return 1.0;
    case Tone::kFace:
      return 0.6;
    case Tone::kCarpet:
    case Tone::kFloor:
      return 0.0;
  }
  return 0.0;
}

struct SearchLine {
  ProfileShape shape;                       // predicted, ascending
  std::array<Tone, kMaxEdges + 1> tones{};  // of the segments, ascending
  bool reversed = false;                    // ascending order is the feature's reversed
  int length_px = 0;                        // pixels of the image along the line
};

std::optional<SearchLine> search_line(const FieldFeature& f, const Site& site,
                                      const LumaImage& img) {
  SearchLine sl;
  const int m = static_cast<int>(f.edges.size());
  sl.reversed = site.position[m - 1] < site.position[0];
  sl.shape.edge_count = m;
  std::array<Tone, kToneCount> seen{};
  for (int j = 0; j <= m; ++j) {
    const Tone t = f.tones[sl.reversed ? m - j : j];
    sl.tones[j] = t;
    int l = 0;
    while (l < sl.shape.level_count && seen[l] != t) ++l;
    if (l == sl.shape.level_count) seen[sl.shape.level_count++] = t;
    sl.shape.level[j] = l;
  }
  for (int j = 0; j < m; ++j) {
    const int e = sl.reversed ? m - 1 - j : j;
    sl.shape.edges[j] = site.position[e];
    sl.shape.blur[j] = std::max(kMinBlurPx, site.blur[e]);
  }
  if (!edges_ordered(sl.shape, -1e9, 1e9)) return std::nullopt;
  sl.length_px = site.along_row ? img.width : img.height;
  return sl;
}

Profile read_profile(const LumaImage& img, const Site& site, int from, int to) {
  Profile p;
  p.first_px = from;
  p.values.resize(std::max(0, to - from));
  for (int k = from; k < to; ++k)
    p.values[k - from] = site.along_row ? img.at(k, site.line) : img.at(site.line, k);
  return p;
}

// The shift of the predicted pattern within [lo, hi] (half-pixel steps) that correlates best
// with the pixels, and that correlation. The template is drawn once for each half-pixel phase;
// a whole-pixel shift only moves it along the profile.
std::pair<double, double> best_shift(const SearchLine& sl, const Profile& prof, double lo,
                                     double hi) {
  std::array<double, kToneCount> tl{};
  for (int j = 0; j <= sl.shape.edge_count; ++j)
    tl[sl.shape.level[j]] = template_level(sl.tones[j]);
  const ProfileShape& sh = sl.shape;
  const int t_from = static_cast<int>(std::floor(sh.edges[0] - kNccPadPx));
  const int t_to = static_cast<int>(std::ceil(sh.edges[sh.edge_count - 1] + kNccPadPx)) + 1;
  const int n = t_to - t_from;
  std::array<std::vector<double>, 2> tmpl;
  std::array<double, 2> t_sum{}, t_var{};
  for (int phase = 0; phase < 2; ++phase) {
    ProfileShape shifted = sh;
    for (int s = 0; s < sh.edge_count; ++s) shifted.edges[s] += 0.5 * phase;
    tmpl[phase].resize(n);
    double sb = 0, sbb = 0;
    for (int i = 0; i < n; ++i) {
      const double b = profile_value(shifted, tl.data(), t_from + i);
      tmpl[phase][i] = b;
      sb += b, sbb += b * b;
    }
    t_sum[phase] = sb;
    t_var[phase] = sbb - sb * sb / n;
  }
  double best = -2.0, best_shift = 0.0;
  const int steps = static_cast<int>(std::floor(std::max(-lo, hi) * 2));
  // Shifts 0, +0.5, -0.5, +1, ...: on a tie the smallest shift wins.
  for (int i = 0; i <= 2 * steps; ++i) {
    const int half_steps = (i % 2 == 1 ? 1 : -1) * ((i + 1) / 2);
    const double d = 0.5 * half_steps;
    if (d < lo || d > hi) continue;
    const int phase = half_steps & 1;
    const int whole = (half_steps - phase) / 2;
    const int from = t_from + whole - prof.first_px;
    if (from < 0 || from + n > static_cast<int>(prof.values.size())) continue;
    const std::vector<double>& t = tmpl[phase];
    double sa = 0, saa = 0, sab = 0;
    for (int k = 0; k < n; ++k) {
      const double a = prof.values[from + k];
      sa += a, saa += a * a, sab += a * t[k];
    }
    const double va = saa - sa * sa / n;
    if (va <= 1e-9 || t_var[phase] <= 1e-9) continue;
    const double ncc = (sab - sa * t_sum[phase] / n) / std::sqrt(va * t_var[phase]);
    if (ncc > best) best = ncc, best_shift = d;
  }
  return {best_shift, best};
}

struct ExtractionSettings {
  double window_px = 40.0;
  double spacing_tolerance_px = 2.5;
};

// The fitted profile must look like the prediction: the right contrasts and spacings.
bool plausible(const SearchLine& sl, const ProfileShape& start, const ProfileFit& fit,
               const ExtractionSettings& es, const CalibrationConfig& config) {
  if (fit.rms > config.max_profile_rms) return false;
  for (int s = 0; s < sl.shape.edge_count; ++s) {
    if (std::abs(fit.edges[s] - start.edges[s]) > kMaxEdgeMovePx) return false;
    const double expected = template_level(sl.tones[s + 1]) - template_level(sl.tones[s]);
    const double contrast = fit.levels[sl.shape.level[s + 1]] - fit.levels[sl.shape.level[s]];
    if ((expected > 0 ? contrast : -contrast) < config.min_edge_contrast) return false;
    if (s > 0) {
      const double predicted = sl.shape.edges[s] - sl.shape.edges[s - 1];
      if (std::abs(fit.edges[s] - fit.edges[s - 1] - predicted) > es.spacing_tolerance_px)
        return false;
    }
    if (!(fit.edge_covariance(s, s) >= 0) || fit.edge_covariance(s, s) > 0.25) return false;
  }
  return true;
}

// The samples of one site, or none if its pixels do not show the feature.
void extract_site(const LumaImage& img, const FieldFeature& f, const Site& site,
                  const ExtractionSettings& es, const CalibrationConfig& config,
                  std::vector<Sample>& out) {
  const auto sl = search_line(f, site, img);
  if (!sl) return;
  const int m = sl->shape.edge_count;
  const double first = sl->shape.edges[0], last = sl->shape.edges[m - 1];
  const double lo = std::max(-es.window_px, kFitPadPx - first);
  const double hi = std::min(es.window_px, sl->length_px - kFitPadPx - last);
  if (lo > hi) return;
  // Clamped: lo and hi keep the pads inside the image only up to rounding.
  const Profile prof =
      read_profile(img, site, std::max(0, static_cast<int>(std::floor(first + lo - kFitPadPx))),
                   std::min(sl->length_px, static_cast<int>(std::ceil(last + hi + kFitPadPx))));
  const auto [shift, ncc] = best_shift(*sl, prof, lo, hi);
  if (ncc < config.min_correlation) return;
  ProfileShape start = sl->shape;
  for (int s = 0; s < m; ++s) start.edges[s] += shift;
  const int from = static_cast<int>(std::floor(start.edges[0] - kFitPadPx)) - prof.first_px;
  const int to = static_cast<int>(std::ceil(start.edges[m - 1] + kFitPadPx)) - prof.first_px;
  if (from < 0 || to > static_cast<int>(prof.values.size())) return;
  const auto fit = fit_profile(start, prof, from, to);
  if (!fit || !plausible(*sl, start, *fit, es, config)) return;
  for (const FeatureMeasurement& fm : f.measurements) {
    double pos = 0.0, var = 0.0;
    const int count = fm.last_edge - fm.first_edge + 1;
    for (int i = fm.first_edge; i <= fm.last_edge; ++i) {
      const int a = sl->reversed ? m - 1 - i : i;
      pos += fit->edges[a] / count;
      for (int j = fm.first_edge; j <= fm.last_edge; ++j)
        var += fit->edge_covariance(a, sl->reversed ? m - 1 - j : j) / (count * count);
    }
    const double centre = site.line + 0.5;
    Sample smp;
    smp.kind = fm.kind;
    smp.curve = fm.curve;
    smp.point = site.along_row ? PixelPoint{pos, centre} : PixelPoint{centre, pos};
    smp.along_row = site.along_row;
    smp.sigma_px = std::max(kMinSigmaPx, std::sqrt(std::max(0.0, var)));
    out.push_back(smp);
  }
}

struct Extraction {
  std::vector<Sample> samples;
  int wall_sites = 0;
};

Extraction extract(const LumaImage& img, const std::vector<FieldFeature>& features,
                   const std::vector<Site>& sites, const ExtractionSettings& es,
                   const CalibrationConfig& config) {
  Extraction ex;
  for (const Site& site : sites) {
    const size_t before = ex.samples.size();
    extract_site(img, features[site.feature], site, es, config, ex.samples);
    if (ex.samples.size() > before && features[site.feature].is_wall) ++ex.wall_sites;
  }
  return ex;
}

// ---------------------------------------------------------------------------------------------
// The camera fit: Levenberg-Marquardt on the Huber loss of the normalised image distances.

constexpr int kParamCount = 8;  // x, y, z, rx, ry, rz, focal, k1
using Params = Eigen::Matrix<double, kParamCount, 1>;
using Hessian = Eigen::Matrix<double, kParamCount, kParamCount>;
// Central-difference steps: each moves a projected point by about 0.01 pixel.
constexpr std::array<double, kParamCount> kDiffStep = {1e-4, 1e-4, 1e-4, 1e-5,
                                                       1e-5, 1e-5, 1e-2, 1e-4};
constexpr double kInlierSigmas = 3.0;
// A round ends when a step changes the distances by less than this (weighted RMS, pixels).
constexpr double kStepTolerancePx = 1e-4;

Params to_params(const CameraModel& m) {
  Params p;
  p << m.position_m.x, m.position_m.y, m.position_m.z, m.rx_rad, m.ry_rad, m.rz_rad, m.focal_px,
      m.k1;
  return p;
}

CameraModel from_params(CameraModel m, const Params& p) {
  m.position_m = {p(0), p(1), p(2)};
  m.rx_rad = p(3), m.ry_rad = p(4), m.rz_rad = p(5);
  m.focal_px = p(6), m.k1 = p(7);
  return m;
}

// A sample's signed image distance to its curve's projection (positive outwards), its standard
// deviation along that normal, and what the derivatives need: the curve point and the normal.
struct Linearised {
  double r = 0.0;
  double sigma = 1.0;
  Vec3 curve_point;
  double nu = 0.0, nv = 0.0;
};

std::optional<Linearised> linearise(const Sample& s, const Posed& cam) {
  const auto q = cam.model.unproject(s.point, s.curve.z_m, cam.to_world);
  if (!q) return std::nullopt;
  const double t = s.curve.parameter_of(*q);
  const Vec3 p = s.curve.point(t);
  const auto a = cam.project(p);
  const auto b = cam.project(p + s.curve.tangent(t) * 1e-3);
  const auto c = cam.project(p + s.curve.outward(t) * 1e-3);
  if (!a || !b || !c) return std::nullopt;
  const double tu = b->u - a->u, tv = b->v - a->v, tn = std::hypot(tu, tv);
  if (tn < 1e-12) return std::nullopt;
  Linearised l;
  l.nu = -tv / tn, l.nv = tu / tn;
  if (l.nu * (c->u - a->u) + l.nv * (c->v - a->v) < 0) l.nu = -l.nu, l.nv = -l.nv;
  l.r = l.nu * (s.point.u - a->u) + l.nv * (s.point.v - a->v);
  l.sigma = std::max(kMinSigmaPx, s.sigma_px * std::abs(s.along_row ? l.nu : l.nv));
  l.curve_point = p;
  return l;
}

double huber_rho(double x, double k) {
  const double a = std::abs(x);
  return a <= k ? 0.5 * x * x : k * a - 0.5 * k * k;
}
double huber_weight(double x, double k) {
  const double a = std::abs(x);
  return a <= k ? 1.0 : k / a;
}

// 1.4826 times the median absolute normalised residual: the standard deviation if the
// normalised residuals are Gaussian, unmoved by outliers.
double robust_scale(const std::vector<std::optional<Linearised>>& lin) {
  std::vector<double> a;
  a.reserve(lin.size());
  for (const auto& l : lin)
    if (l) a.push_back(std::abs(l->r / l->sigma));
  if (a.empty()) return 1.0;
  const auto mid = a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2);
  std::nth_element(a.begin(), mid, a.end());
  return std::max(1e-6, 1.4826 * *mid);
}

std::vector<std::optional<Linearised>> linearise_all(const std::vector<Sample>& samples,
                                                     const Posed& cam) {
  std::vector<std::optional<Linearised>> out;
  out.reserve(samples.size());
  for (const Sample& s : samples) out.push_back(linearise(s, cam));
  return out;
}

// The robust cost; a sample whose curve cannot be reached counts as a far outlier.
double robust_cost(const std::vector<std::optional<Linearised>>& lin, double scale, double k) {
  double c = 0.0;
  for (const auto& l : lin) c += l ? huber_rho(l->r / (l->sigma * scale), k) : huber_rho(1e3, k);
  return c;
}

struct Normal {
  Hessian h = Hessian::Zero();
  Params g = Params::Zero();
  double weight_sum = 0.0;
};

// The weighted normal equations at `cam`, with the Jacobian of each distance from the
// projection of its (fixed) curve point along its (fixed) normal.
Normal normal_equations(const std::vector<std::optional<Linearised>>& lin, const Posed& cam,
                        double scale, int active, double k) {
  std::vector<Posed> plus, minus;
  const Params p0 = to_params(cam.model);
  for (int j = 0; j < active; ++j) {
    Params d = Params::Zero();
    d(j) = kDiffStep[j];
    plus.emplace_back(from_params(cam.model, p0 + d));
    minus.emplace_back(from_params(cam.model, p0 - d));
  }
  Normal ne;
  Params jrow = Params::Zero();
  for (const auto& l : lin) {
    if (!l) continue;
    bool ok = true;
    for (int j = 0; j < active && ok; ++j) {
      const auto a = plus[j].project(l->curve_point), b = minus[j].project(l->curve_point);
      ok = a && b;
      if (ok) jrow(j) = -(l->nu * (a->u - b->u) + l->nv * (a->v - b->v)) / (2 * kDiffStep[j]);
    }
    if (!ok) continue;
    const double sd = l->sigma * scale;
    const double w = huber_weight(l->r / sd, k) / (sd * sd);
    ne.h.noalias() += w * jrow * jrow.transpose();
    ne.g.noalias() += w * l->r * jrow;
    ne.weight_sum += w;
  }
  return ne;
}

struct RoundFit {
  CameraModel model;
  int iterations = 0;
  bool converged = false;
  Hessian h = Hessian::Zero();  // normal matrix at the solution, for the covariance
};

RoundFit fit_camera(const std::vector<Sample>& samples, const CameraModel& start, int active,
                    const CalibrationConfig& config) {
  RoundFit out;
  Posed cam(start);
  double lambda = 1e-3;
  for (int it = 0; it < config.max_iterations; ++it) {
    const auto lin = linearise_all(samples, cam);
    const double scale = robust_scale(lin);
    const Normal ne = normal_equations(lin, cam, scale, active, config.huber_k);
    out.h = ne.h;
    const double cost = robust_cost(lin, scale, config.huber_k);
    ++out.iterations;
    bool accepted = false;
    Params step = Params::Zero();
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      Eigen::MatrixXd a = ne.h.topLeftCorner(active, active);
      a.diagonal().array() *= 1.0 + lambda;
      a.diagonal().array() += 1e-12;
      step.setZero();
      step.head(active) = a.ldlt().solve(-ne.g.head(active));
      if (!step.allFinite()) break;
      const Posed cand(from_params(cam.model, to_params(cam.model) + step));
      if (robust_cost(linearise_all(samples, cand), scale, config.huber_k) < cost) {
        accepted = true;
        cam = cand;
        lambda = std::max(lambda / 4, 1e-12);
      } else {
        lambda *= 8;
      }
    }
    // The step's effect: the weighted RMS change of the distances, in pixels.
    const double effect =
        ne.weight_sum > 0 ? std::sqrt(std::max(0.0, step.dot(ne.h * step)) / ne.weight_sum) : 0.0;
    if (!accepted || effect < kStepTolerancePx) {
      out.converged = true;
      break;
    }
  }
  out.model = cam.model;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Rounds, checks and the report.

// The largest image displacement between two models over field points on the carpet and at
// the wall height.
double projection_change(const CameraModel& a, const CameraModel& b,
                         const sim::wire::FieldGeometry& field) {
  double worst = 0.0;
  for (double z : {0.0, field.wall_height_m}) {
    for (int i = -7; i <= 7; ++i) {
      for (int j = -6; j <= 6; ++j) {
        const Vec3 p{field.half_length() * i / 7, field.half_width() * j / 6, z};
        const auto pa = a.project(p), pb = b.project(p);
        if (!pa || !pb) return std::numeric_limits<double>::infinity();
        worst = std::max(worst, std::hypot(pa->u - pb->u, pa->v - pb->v));
      }
    }
  }
  return worst;
}

// Nothing when the model is plausible for a camera over this field, else why not.
std::optional<std::string> implausible(const CameraModel& m, const CameraModel& guess,
                                       const sim::wire::FieldGeometry& field) {
  const Params p = to_params(m);
  if (!p.allFinite()) return "a parameter is not finite";
  if (m.position_m.z < field.wall_height_m + 0.5 || m.position_m.z > 2 * guess.position_m.z + 1)
    return "the camera height is implausible";
  if (std::abs(m.position_m.x) > field.half_length() ||
      std::abs(m.position_m.y) > field.half_width())
    return "the camera is not above the field";
  if (!(m.focal_px > 1.0) || m.focal_px < 0.5 * guess.focal_px || m.focal_px > 2 * guess.focal_px)
    return "the focal length is implausible";
  if (std::abs(m.rx_rad) > 0.35 || std::abs(m.ry_rad) > 0.35 || std::abs(m.k1) > 1.0)
    return "the tilt or the distortion is implausible";
  return std::nullopt;
}

ExtractionSettings settings_for_round(int round, const CalibrationConfig& config) {
  if (round == 0) return {config.coarse_window_px, 2.5};
  if (round == 1) return {config.middle_window_px, 1.5};
  return {config.fine_window_px, 1.0};
}

void report(const std::vector<Sample>& samples, const Posed& cam, const Hessian& h, int active,
            CalibrationResult& out) {
  const auto lin = linearise_all(samples, cam);
  const double scale = robust_scale(lin);
  std::array<double, kEdgeKindCount> sum2{}, sum{};
  double total2 = 0.0;
  out.samples = static_cast<int>(samples.size());
  out.inliers = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!lin[i] || std::abs(lin[i]->r / (lin[i]->sigma * scale)) > kInlierSigmas) continue;
    const int k = static_cast<int>(samples[i].kind);
    const double r = lin[i]->r;
    ++out.inliers;
    ++out.per_kind[k].samples;
    sum[k] += r, sum2[k] += r * r, total2 += r * r;
  }
  for (int k = 0; k < kEdgeKindCount; ++k) {
    const int n = out.per_kind[k].samples;
    if (n == 0) continue;
    out.per_kind[k].rms_px = std::sqrt(sum2[k] / n);
    out.per_kind[k].mean_px = sum[k] / n;
  }
  out.rms_px = out.inliers > 0 ? std::sqrt(total2 / out.inliers) : 0.0;
  // h already carries the robust scale in its weights: its inverse is the covariance.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(h.topLeftCorner(active, active));
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(active, active);
  if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all())
    cov = ldlt.solve(Eigen::MatrixXd::Identity(active, active));
  auto sd = [&](int j) {
    return j < active && std::isfinite(cov(j, j)) && cov(j, j) > 0 ? std::sqrt(cov(j, j)) : 0.0;
  };
  out.sigma = {sd(0), sd(1), sd(2), sd(3), sd(4), sd(5), sd(6), sd(7)};
}

CalibrationResult failure(CalibrationStatus status, std::string message, const CameraModel& m) {
  CalibrationResult r;
  r.status = status;
  r.message = std::move(message);
  r.model = m;
  return r;
}

std::optional<CalibrationResult> check_inputs(const sim::wire::CameraFrame& frame,
                                              const sim::wire::FieldGeometry& field,
                                              const CameraModel& guess) {
  if (frame.width_px != guess.width_px || frame.height_px != guess.height_px ||
      frame.width_px <= 0 || frame.height_px <= 0 ||
      frame.uyvy.size() != static_cast<size_t>(frame.width_px) * frame.height_px * 2)
    return failure(CalibrationStatus::kBadFrame,
                   "the frame's size does not match the camera model's image size", guess);
  if (auto why = implausible(guess, guess, field))
    return failure(CalibrationStatus::kBadGuess, "initial guess: " + *why, guess);
  return std::nullopt;
}

// The status and message of a calibration that ran all its rounds.
void conclude(const CalibrationConfig& config, int rounds, CalibrationResult& out) {
  if (out.rms_px > config.max_rms_px) {
    out.status = CalibrationStatus::kPoorFit;
    out.message = "reprojection error " + std::to_string(out.rms_px) + " px is above " +
                  std::to_string(config.max_rms_px) + " px";
  } else if (!out.converged) {
    out.status = CalibrationStatus::kNoConvergence;
    out.message = "the rounds did not settle within " + std::to_string(rounds);
  } else {
    out.status = CalibrationStatus::kOk;
    out.message = "calibrated from " + std::to_string(out.inliers) + " edge samples, " +
                  std::to_string(out.rms_px) + " px RMS";
  }
}

}  // namespace

const char* calibration_status_name(CalibrationStatus status) {
  switch (status) {
    case CalibrationStatus::kOk:
      return "ok";
    case CalibrationStatus::kBadFrame:
      return "bad frame";
    case CalibrationStatus::kBadGuess:
      return "bad guess";
    case CalibrationStatus::kTooFewFeatures:
      return "too few features";
    case CalibrationStatus::kPoorFit:
      return "poor fit";
    case CalibrationStatus::kNoConvergence:
      return "no convergence";
  }
  return "unknown";
}

CameraModel initial_guess(double height_m, double focal_px, int width_px, int height_px) {
  CameraModel m;
  m.width_px = width_px;
  m.height_px = height_px;
  m.position_m = {0.0, 0.0, height_m};
  m.rx_rad = m.ry_rad = m.rz_rad = 0.0;
  m.focal_px = focal_px;
  m.cx_px = width_px / 2.0;
  m.cy_px = height_px / 2.0;
  m.k1 = 0.0;
  return m;
}

CalibrationResult calibrate_camera(const sim::wire::CameraFrame& frame,
                                   const sim::wire::FieldGeometry& field, const CameraModel& guess,
                                   const CalibrationConfig& config) {
  if (auto bad = check_inputs(frame, field, guess)) return *bad;
  const LumaImage img{frame.width_px, frame.height_px, frame.uyvy.data()};
  const std::vector<FieldFeature> features = field_features(field);
  const int active = config.fit_distortion ? kParamCount : kParamCount - 1;
  const int rounds = std::max(3, config.max_rounds);

  CalibrationResult out;
  out.model = guess;
  std::vector<Sample> samples;
  Hessian h = Hessian::Zero();
  for (int round = 0; round < rounds; ++round) {
    const std::string name = "round " + std::to_string(round + 1);
    const ExtractionSettings es = settings_for_round(round, config);
    Extraction ex =
        extract(img, features, make_sites(features, Posed(out.model), round == 0), es, config);
    if (ex.wall_sites < config.min_wall_sites) {
      return failure(CalibrationStatus::kTooFewFeatures,
                     "found " + std::to_string(ex.wall_sites) + " wall cross-sections in " + name +
                         " (need " + std::to_string(config.min_wall_sites) +
                         "): is this an empty field seen from above, near the initial guess?",
                     out.model);
    }
    const RoundFit fit = fit_camera(ex.samples, out.model, active, config);
    out.iterations += fit.iterations;
    out.rounds = round + 1;
    if (auto why = implausible(fit.model, guess, field))
      return failure(CalibrationStatus::kPoorFit,
                     "the fit of " + name + " left the plausible range: " + *why, out.model);
    const double change = projection_change(out.model, fit.model, field);
    out.model = fit.model;
    samples = std::move(ex.samples);
    h = fit.h;
    if (round >= 2 && fit.converged && change < config.round_change_px) {
      out.converged = true;
      break;
    }
  }
  report(samples, Posed(out.model), h, active, out);
  conclude(config, rounds, out);
  return out;
}

PlaneDisagreement plane_disagreement(const CameraModel& reference, const CameraModel& other,
                                     const sim::wire::FieldGeometry& field, double z_m,
                                     double step_m) {
  PlaneDisagreement d;
  if (!(step_m > 0.0)) return d;
  const Mat3 rot = reference.rotation(), to_world = other.rotation().transposed();
  const int nx = static_cast<int>(std::floor(field.length_m / step_m));
  const int ny = static_cast<int>(std::floor(field.width_m / step_m));
  double sum2 = 0.0;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const Vec3 p{-field.half_length() + i * step_m, -field.half_width() + j * step_m, z_m};
      const auto px = reference.project(p, rot);
      const auto q = px ? other.unproject(*px, z_m, to_world) : std::nullopt;
      const double e =
          q ? std::hypot(q->x - p.x, q->y - p.y) : std::numeric_limits<double>::infinity();
      d.max_m = std::max(d.max_m, e);
      sum2 += e * e;
      ++d.points;
    }
  }
  d.rms_m = d.points > 0 ? std::sqrt(sum2 / d.points) : 0.0;
  return d;
}

}  // namespace stp::vision
