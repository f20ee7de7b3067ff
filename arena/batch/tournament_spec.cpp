// Reading a tournament spec and listing its matches (tournament_spec.h).
#include "arena/batch/tournament_spec.h"

#include <charconv>
#include <map>
#include <set>

#include "arena/io/bounds.h"
#include "arena/io/config_json.h"
#include "arena/io/perception_config.h"
#include "arena/io/sha256.h"
#include "arena/io/team_config_json.h"
#include "stp/plays/language/play_parser.h"

namespace arena {

namespace {

std::vector<SpecTeam> read_teams(JsonReader& root, const std::filesystem::path& base,
                                 const MatchConfig& match) {
  root.require("teams");
  const Json& teams = root.raw("teams");
  if (!teams.is_array() || teams.size() < 2)
    root.fail("teams",
              "expected a list of at least two team config paths, got " + describe_json(teams));
  std::vector<SpecTeam> out;
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < teams.size(); ++i) {
    const std::string key = "teams[" + std::to_string(i) + "]";
    if (!teams[i].is_string())
      root.fail(key, "expected a team config path, got " + describe_json(teams[i]));
    SpecTeam t;
    t.path = base / teams[i].get<std::string>();
    t.name = t.path.stem().string();
    if (const auto it = seen.find(t.name); it != seen.end())
      root.fail(key, "team name '" + t.name + "' (the file's stem) is already teams[" +
                         std::to_string(it->second) + "]; names must differ");
    seen[t.name] = i;
    for (const sim::wire::TeamColour c : sim::wire::kBothTeams) {
      Result<MatchTeam> loaded = load_match_team(t.path, match, c);
      if (!loaded.ok()) root.fail(key, loaded.error().what());
      (c == sim::wire::TeamColour::kYellow ? t.as_yellow : t.as_blue) = loaded.value();
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::size_t team_index(JsonReader& root, const std::string& key, const Json& name,
                       const std::vector<SpecTeam>& teams) {
  if (name.is_string()) {
    for (std::size_t i = 0; i < teams.size(); ++i)
      if (teams[i].name == name.get<std::string>()) return i;
  }
  std::string names;
  for (const SpecTeam& t : teams) names += (names.empty() ? "" : ", ") + t.name;
  root.fail(key, "expected the name of a team (" + names + "), got " + describe_json(name));
}

std::vector<std::pair<std::size_t, std::size_t>> read_pairings(JsonReader& root,
                                                               const std::vector<SpecTeam>& teams) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  root.require("pairings");
  const Json& p = root.raw("pairings");
  if (p.is_string() && p.get<std::string>() == "round_robin") {
    for (std::size_t a = 0; a < teams.size(); ++a)
      for (std::size_t b = a + 1; b < teams.size(); ++b) out.emplace_back(a, b);
    return out;
  }
  if (!p.is_array() || p.empty())
    root.fail("pairings",
              "expected \"round_robin\" or a list of [team, team] pairs, got " + describe_json(p));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string key = "pairings[" + std::to_string(i) + "]";
    if (!p[i].is_array() || p[i].size() != 2)
      root.fail(key, "expected a pair [team, team], got " + describe_json(p[i]));
    const std::size_t a = team_index(root, key + "[0]", p[i][0], teams);
    const std::size_t b = team_index(root, key + "[1]", p[i][1], teams);
    if (a == b) root.fail(key, "a team cannot play itself (" + teams[a].name + ")");
    for (const auto& [x, y] : out) {
      if ((x == a && y == b) || (x == b && y == a))
        root.fail(key, "the pairing " + teams[a].name + " - " + teams[b].name +
                           " is listed twice (each pairing plays both colour assignments)");
    }
    out.emplace_back(a, b);
  }
  return out;
}

std::uint64_t seed_value(JsonReader& root, const std::string& key, const Json& v) {
  if (!v.is_number_unsigned())
    root.fail(key, "expected a seed, an integer from 0 to 2^64-1, got " + describe_json(v));
  return v.get<std::uint64_t>();
}

std::vector<std::uint64_t> read_seeds(JsonReader& root) {
  root.require("seeds");
  const Json& s = root.raw("seeds");
  std::vector<std::uint64_t> out;
  if (s.is_object()) {
    JsonReader range = root.object("seeds");
    range.require("from");
    range.require("to");
    const std::uint64_t from = seed_value(range, "from", range.raw("from"));
    const std::uint64_t to = seed_value(range, "to", range.raw("to"));
    range.finish();
    if (to < from) root.fail("seeds", "'to' must be at least 'from'");
    if (to - from >= bounds::kMaxSeeds) {
      root.fail("seeds", "'to' - 'from' + 1 must be at most " + std::to_string(bounds::kMaxSeeds) +
                             " seeds");
    }
    for (std::uint64_t k = from;; ++k) {
      out.push_back(k);
      if (k == to) break;
    }
    return out;
  }
  if (!s.is_array() || s.empty())
    root.fail("seeds",
              "expected a list of seeds or {\"from\": A, \"to\": B}, got " + describe_json(s));
  if (s.size() > bounds::kMaxSeeds) {
    root.fail("seeds", "lists " + std::to_string(s.size()) + " seeds; at most " +
                           std::to_string(bounds::kMaxSeeds) + " are allowed");
  }
  std::map<std::uint64_t, std::size_t> seen;  // seed -> its first position: n log n, not n^2
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::string key = "seeds[" + std::to_string(i) + "]";
    const std::uint64_t seed = seed_value(root, key, s[i]);
    if (const auto [at, fresh] = seen.emplace(seed, i); !fresh) {
      root.fail(key, "seed " + std::to_string(seed) + " is listed twice (also seeds[" +
                         std::to_string(at->second) + "])");
    }
    out.push_back(seed);
  }
  return out;
}

MatchConfig read_match(JsonReader& root, Json& as_written) {
  MatchConfig config;
  as_written = Json::object();
  if (!root.has("match")) return config;
  as_written = root.raw("match");
  JsonReader match = root.object("match");
  double half_s = config.world.referee.half_duration_s;
  match.read("half_s", half_s);
  read_perception(match, config.perception);
  from_json(match, config.world);  // validates, and rejects keys nobody read
  Result<MatchConfig> halved = with_half_duration(config, half_s);
  if (!halved.ok()) {
    const std::string why = halved.error().what();
    match.fail("half_s",
               why.substr(why.find(": ") + 2));  // without with_half_duration's "--half-s: "
  }
  return halved.value();
}

Json team_json(const SpecTeam& t) {
  Json j = Json::object();
  j["name"] = t.name;
  j["config"] = to_json(t.as_yellow.setup.config);
  if (const auto& book = t.as_yellow.setup.config.playbook) {
    Json plays = Json::array();
    for (const stp::plays::PlaybookEntry& e : book->entries)
      plays.push_back({{"weight", e.weight}, {"play", stp::plays::to_text(e.play)}});
    j["plays"] = std::move(plays);
  }
  return j;
}

TournamentSpec read_spec(JsonReader& root, const std::filesystem::path& base) {
  TournamentSpec spec;
  root.read("name", spec.name);
  spec.match = read_match(root, spec.match_json);
  spec.teams = read_teams(root, base, spec.match);
  spec.pairings = read_pairings(root, spec.teams);
  spec.seeds = read_seeds(root);
  root.finish();
  seal(spec);
  return spec;
}

std::optional<std::uint64_t> parse_u64(std::string_view t) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

}  // namespace

Result<SpecTeam> load_spec_team(std::string name, const std::filesystem::path& path,
                                const MatchConfig& match) {
  SpecTeam t;
  t.name = std::move(name);
  t.path = path;
  for (const sim::wire::TeamColour c : sim::wire::kBothTeams) {
    Result<MatchTeam> loaded = load_match_team(path, match, c);
    if (!loaded.ok()) return loaded.error();
    loaded.value().name = t.name;
    (c == sim::wire::TeamColour::kYellow ? t.as_yellow : t.as_blue) = loaded.value();
  }
  return t;
}

std::vector<std::uint64_t> read_spec_seeds(JsonReader& root) {
  return read_seeds(root);
}

MatchConfig read_spec_match(JsonReader& root, Json& as_written) {
  return read_match(root, as_written);
}

void seal(TournamentSpec& spec) {
  spec.digest = sha256_hex(canonical_json(spec).dump());
}

Result<std::vector<std::uint64_t>> parse_seed_list(std::string_view text) {
  const InputError bad("--seeds: expected a seed (7), a range (1-20) or a list (1,2,9), got '" +
                       std::string(text) + "'");
  std::vector<std::uint64_t> out;
  if (const std::size_t dash = text.find('-'); dash != std::string_view::npos) {
    const auto from = parse_u64(text.substr(0, dash));
    const auto to = parse_u64(text.substr(dash + 1));
    if (!from || !to || *to < *from) return bad;
    if (*to - *from >= bounds::kMaxSeeds) {
      return InputError("--seeds: a range of at most " + std::to_string(bounds::kMaxSeeds) +
                        " seeds, got '" + std::string(text) + "'");
    }
    for (std::uint64_t k = *from;; ++k) {
      out.push_back(k);
      if (k == *to) break;
    }
    return out;
  }
  std::set<std::uint64_t> seen;  // n log n, not n^2
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const auto seed = parse_u64(text.substr(start, comma - start));
    if (!seed) return bad;
    if (!seen.insert(*seed).second) {
      return InputError("--seeds: seed " + std::to_string(*seed) + " is listed twice");
    }
    if (seen.size() > bounds::kMaxSeeds) {
      return InputError("--seeds: at most " + std::to_string(bounds::kMaxSeeds) + " seeds");
    }
    out.push_back(*seed);
    start = comma + 1;
  }
  return out;
}

Json canonical_json(const TournamentSpec& spec) {
  Json j = Json::object();
  Json teams = Json::array();
  for (const SpecTeam& t : spec.teams) teams.push_back(team_json(t));
  j["teams"] = std::move(teams);
  Json pairings = Json::array();
  for (const auto& [a, b] : spec.pairings)
    pairings.push_back({spec.teams[a].name, spec.teams[b].name});
  j["pairings"] = std::move(pairings);
  j["seeds"] = spec.seeds;
  j["match"] = to_json(spec.match.world, spec.match.perception);
  if (spec.journal_records) j["journal_records"] = true;
  return j;
}

Result<TournamentSpec> parse_tournament_spec(std::string_view text, std::string_view file,
                                             const std::filesystem::path& base) {
  try {
    const Json json = parse_json_text(text, file);
    JsonReader root(json, std::string(file));
    return read_spec(root, base);
  } catch (const InputError& e) {
    return e;
  }
}

Result<TournamentSpec> load_tournament_spec(const std::filesystem::path& path) {
  try {
    const Json json = parse_json_file(path);
    JsonReader root(json, path.string());
    return read_spec(root, path.parent_path());
  } catch (const InputError& e) {
    return e;
  }
}

std::vector<MatchJob> match_jobs(const TournamentSpec& spec) {
  std::vector<MatchJob> jobs;
  std::int64_t index = 0;
  for (std::size_t p = 0; p < spec.pairings.size(); ++p) {
    const auto [a, b] = spec.pairings[p];
    for (std::uint64_t seed : spec.seeds) {
      for (const auto& [y, bl] : {std::pair{a, b}, std::pair{b, a}}) {
        MatchJob job;
        job.index = index++;
        job.pairing = p;
        job.yellow = y;
        job.blue = bl;
        job.seed = seed;
        job.key = spec.teams[y].name + "|" + spec.teams[bl].name + "|seed=" + std::to_string(seed);
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

Result<Shard> parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  Shard s;
  auto number = [](std::string_view t, int& out) {
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
  };
  if (slash == std::string_view::npos || !number(text.substr(0, slash), s.k) ||
      !number(text.substr(slash + 1), s.n) || s.n < 1 || s.k < 1 || s.k > s.n) {
    return InputError("--shard: expected K/N with 1 <= K <= N (e.g. 2/3), got '" +
                      std::string(text) + "'");
  }
  return s;
}

std::string to_string(const Shard& s) {
  return std::to_string(s.k) + "/" + std::to_string(s.n);
}

std::vector<MatchJob> shard_jobs(const std::vector<MatchJob>& jobs, const Shard& shard) {
  std::vector<MatchJob> out;
  for (const MatchJob& j : jobs)
    if (j.index % shard.n == shard.k - 1) out.push_back(j);
  return out;
}

}  // namespace arena
