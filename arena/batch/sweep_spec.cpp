// Reading a sweep spec; see sweep_spec.h.
#include "arena/batch/sweep_spec.h"

#include <cstdio>
#include <cstdlib>

#include "arena/batch/tournament_spec.h"
#include "arena/io/bounds.h"
#include "arena/io/team_parameters.h"

namespace arena {

namespace {

constexpr int kMaxSteps = kMaxSweepCandidates;

std::vector<std::filesystem::path> read_opponents(JsonReader& root,
                                                  const std::filesystem::path& base) {
  root.require("opponents");
  const Json& list = root.raw("opponents");
  if (!list.is_array() || list.empty())
    root.fail("opponents",
              "expected a list of opponent team config paths, got " + describe_json(list));
  std::vector<std::filesystem::path> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string())
      root.fail("opponents[" + std::to_string(i) + "]",
                "expected a team config path, got " + describe_json(list[i]));
    out.push_back(base / list[i].get<std::string>());
  }
  return out;
}

SweepDesign read_design(JsonReader& root) {
  SweepDesign d;
  if (!root.has("design")) return d;
  JsonReader design = root.object("design");
  std::string kind = "grid";
  design.read("kind", kind);
  const std::optional<DesignKind> k = design_kind_from(kind);
  if (!k) design.fail("kind", "expected grid, random or latin_hypercube, got \"" + kind + "\"");
  d.kind = *k;
  if (d.kind != DesignKind::kGrid) {
    design.require("samples");
    design.read("samples", d.samples);
    if (const auto bad = bounds::out_of_range(d.samples, bounds::count(1, kMaxSweepCandidates)))
      design.fail("samples", *bad);
    design.read("seed", d.seed);
  }
  design.finish();
  return d;
}

// The i-th of `steps` evenly spaced values, to 12 significant digits: 0.5, not
// 0.49999999999999994, in the candidates' files.
double step_value(double from, double to, int i, int steps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", from + (to - from) * i / (steps - 1));
  return std::strtod(text, nullptr);
}

void check_value(JsonReader& axis, std::string_view key, double v, const TeamParameter& p) {
  if (const auto bad = bounds::out_of_range(v, p.range))
    axis.fail(key, *bad + " (the range of " + std::string(p.key) + ")");
}

SweepAxis read_axis(JsonReader& params, const TeamParameter& p, DesignKind kind) {
  SweepAxis a;
  a.key = p.key;
  JsonReader axis = params.object(p.key);
  const bool listed = axis.has("values");
  if (listed && kind != DesignKind::kGrid)
    axis.fail("values", "a " + std::string(to_string(kind)) +
                            " design draws from a range: give \"from\" and \"to\"");
  if (listed) {
    const Json& values = axis.raw("values");
    if (!values.is_array() || values.empty())
      axis.fail("values", "expected a list of numbers, got " + describe_json(values));
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string key = "values[" + std::to_string(i) + "]";
      if (!values[i].is_number())
        axis.fail(key, "expected a number, got " + describe_json(values[i]));
      check_value(axis, key, values[i].get<double>(), p);
      a.values.push_back(values[i].get<double>());
    }
    axis.finish();
    return a;
  }
  axis.require("from");
  axis.require("to");
  axis.read("from", a.from);
  axis.read("to", a.to);
  check_value(axis, "from", a.from, p);
  check_value(axis, "to", a.to, p);
  if (!(a.from < a.to)) axis.fail("to", "must be above 'from' (" + format_number(a.from) + ")");
  if (kind == DesignKind::kGrid) {
    int steps = 0;
    axis.require("steps");
    axis.read("steps", steps);
    if (const auto bad = bounds::out_of_range(steps, bounds::count(2, kMaxSteps)))
      axis.fail("steps", *bad);
    for (int i = 0; i < steps; ++i)
      a.values.push_back(i + 1 == steps ? a.to : step_value(a.from, a.to, i, steps));
  }
  axis.finish();
  return a;
}

std::vector<SweepAxis> read_axes(JsonReader& root, DesignKind kind) {
  root.require("parameters");
  JsonReader params = root.object("parameters");
  const Json& object = root.raw("parameters");
  std::vector<SweepAxis> axes;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const TeamParameter* p = find_team_parameter(it.key());
    if (p == nullptr)
      params.fail(it.key(), "not a team parameter (docs/team-config.md lists them)");
    axes.push_back(read_axis(params, *p, kind));
  }
  if (axes.empty()) root.fail("parameters", "name at least one parameter to sweep");
  params.finish();
  return axes;
}

void check_size(JsonReader& root, const SweepSpec& s) {
  double n = s.design.kind == DesignKind::kGrid ? 1.0 : s.design.samples;
  if (s.design.kind == DesignKind::kGrid)
    for (const SweepAxis& a : s.axes) n *= static_cast<double>(a.values.size());
  if (n > kMaxSweepCandidates)
    root.fail("parameters", "the grid has " + format_number(n) + " candidates; at most " +
                                std::to_string(kMaxSweepCandidates) + " are allowed");
}

SweepSpec read_sweep(JsonReader& root, const Json& json, const std::filesystem::path& base) {
  SweepSpec s;
  s.written = json;
  s.file = root.file();
  root.read("name", s.name);
  std::string team;
  root.read_required("team", team);
  s.team = base / team;
  s.opponents = read_opponents(root, base);
  s.seeds = read_spec_seeds(root);
  s.match = read_spec_match(root, s.match_json);
  s.design = read_design(root);
  s.axes = read_axes(root, s.design.kind);
  root.finish();
  check_size(root, s);
  return s;
}

}  // namespace

Result<SweepSpec> parse_sweep_spec(std::string_view text, std::string_view file,
                                   const std::filesystem::path& base) {
  try {
    const Json json = parse_json_text(text, file);
    JsonReader root(json, std::string(file));
    return read_sweep(root, json, base);
  } catch (const InputError& e) {
    return e;
  }
}

Result<SweepSpec> load_sweep_spec(const std::filesystem::path& path) {
  try {
    const Json json = parse_json_file(path);
    JsonReader root(json, path.string());
    SweepSpec spec = read_sweep(root, json, path.parent_path());
    if (spec.name.empty()) spec.name = path.stem().string();
    return spec;
  } catch (const InputError& e) {
    return e;
  }
}

}  // namespace arena
