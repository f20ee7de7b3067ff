// Matches branched from a logged moment; see branch.h.
#include "arena/batch/branch.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <sstream>
#include <thread>

#include "arena/io/team_config_json.h"
#include "arena/run/match.h"
#include "stp/team_probe.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

std::string colour_name(TeamColour t) {
  return std::string(sim::wire::to_string(t));
}

// The logged team of a colour, from the header's value: "none", "idle", or a team config in
// canonical form, which rebuilds a team of pinned tactics; a playbook team must be given.
BranchTeam logged_team(const LoggedMoment& m, TeamColour colour, const std::filesystem::path& log) {
  const std::size_t i = sim::wire::index(colour);
  const Json& value = m.header.setups[i];
  BranchTeam team;
  team.name = m.header.teams[i];
  if (value.is_string() && value.get<std::string>() == "idle") {
    team.setup.kind = TeamSetup::Kind::kIdle;
  } else if (value.is_object()) {
    if (value.contains("playbook")) {
      throw InputError(log.string() + ":1: key 'teams." + colour_name(colour) +
                       "': the team plays the playbook '" + team.name +
                       "', which the log names but does not hold: give its team config with --" +
                       colour_name(colour) + " TEAM.json");
    }
    JsonReader reader(value, log.string() + ":1: teams." + colour_name(colour));
    team.setup.kind = TeamSetup::Kind::kStp;
    team.setup.config = read_team_config(reader, m.header.config, colour);
  }
  return team;
}

BranchTeam file_team(const LoggedMoment& m, TeamColour colour, const std::filesystem::path& path) {
  const MatchConfig config{m.header.config, m.header.perception};
  Result<MatchTeam> loaded = load_match_team(path, config, colour);
  if (!loaded.ok()) throw loaded.error();
  return BranchTeam{loaded.value().name, loaded.value().setup, std::nullopt, ""};
}

// The logged playbook's name for a colour, if the team had one.
std::optional<std::string> logged_playbook(const LoggedMoment& m, std::size_t i) {
  const Json& value = m.header.setups[i];
  if (!value.is_object() || !value.contains("playbook") || !value["playbook"].is_string())
    return std::nullopt;
  return value["playbook"].get<std::string>();
}

// How the team starts: warm from the log when it perceives and the log has its frames; its play
// and the rule's history kept only with the logged playbook.
void decide_start(BranchTeam& team, const LoggedMoment& m, TeamColour colour) {
  const std::size_t i = sim::wire::index(colour);
  team.warm.reset();
  if (!team.setup.has_team()) {
    team.start = "no team";
    return;
  }
  stp::WarmStart warm = m.teams[i].warm;
  const auto& playbook = team.setup.config.playbook;
  const std::optional<std::string> logged = logged_playbook(m, i);
  bool same = playbook && logged && playbook->name == *logged &&
              m.teams[i].weights.size() == playbook->entries.size();
  for (std::size_t e = 0; same && e < m.teams[i].entry_names.size(); ++e) {
    const std::string& seen = m.teams[i].entry_names[e];
    same = seen.empty() || (e < playbook->entries.size() && playbook->entries[e].play.name == seen);
  }
  std::string plays;
  if (!team.setup.acts() || !playbook) {
    warm.play.reset();
    warm.credits.clear();
  } else if (!same) {
    warm.play.reset();
    warm.credits.clear();
    plays = "; a fresh play selection (not the logged playbook)";
  } else if (m.teams[i].running_play) {
    plays = "; the play " + *m.teams[i].running_play + " resumed at step " +
            std::to_string(warm.play->step) + ", the rule's weights as logged";
  } else {
    plays = "; no play was running, the rule's weights as logged";
  }
  team.start = warm.frames.empty() ? "cold (the log holds no detections of this team)"
                                   : "warm from the last " + std::to_string(warm.frames.size()) +
                                         " frames of its detections";
  team.start += plays;
  team.warm = std::move(warm);
}

EndPossession possession_at(const sim::WorldTruth& truth) {
  constexpr double kNearM = 0.2;     // GameQualityConfig::possession_distance_m
  constexpr double kMarginM = 0.09;  // GameQualityConfig::possession_margin_m
  std::array<double, 2> nearest{1e9, 1e9};
  for (const sim::RobotTruth& r : truth.robots) {
    double& d = nearest[sim::wire::index(r.team)];
    d = std::min(d, (r.pos_m - truth.ball.pos_m).norm());
  }
  const double y = nearest[sim::wire::index(TeamColour::kYellow)];
  const double b = nearest[sim::wire::index(TeamColour::kBlue)];
  if (y > kNearM && b > kNearM) return EndPossession::kLoose;
  if (y <= kNearM && b >= y + kMarginM) return EndPossession::kYellow;
  if (b <= kNearM && y >= b + kMarginM) return EndPossession::kBlue;
  return EndPossession::kContested;
}

Json proportion_json(const Proportion& p) {
  Json j = Json::object();
  j["count"] = p.count;
  j["n"] = p.n;
  j["share"] = p.n > 0 ? static_cast<double>(p.count) / static_cast<double>(p.n) : 0.0;
  j["ci95"] = p.ci95 ? Json::array({p.ci95->low, p.ci95->high}) : Json(nullptr);
  return j;
}

Json run_json(const BranchRun& r) {
  Json j = Json::object();
  j["seed"] = r.seed;
  j["goals"] = {{"yellow", r.goals.yellow}, {"blue", r.goals.blue}};
  j["possession_end"] = to_string(r.possession);
  Json plays = Json::object();
  for (TeamColour t : sim::wire::kBothTeams) plays[colour_name(t)] = r.plays[sim::wire::index(t)];
  j["plays"] = std::move(plays);
  j["log_digest"] = r.log_digest;
  return j;
}

Json outcomes_json(const std::vector<BranchRun>& runs) {
  const BranchOutcomes o = outcomes_of(runs);
  Json j = Json::object();
  Json scored = Json::object();
  for (TeamColour t : sim::wire::kBothTeams)
    scored[colour_name(t)] = proportion_json(o.scored[sim::wire::index(t)]);
  j["scored"] = std::move(scored);
  Json possession = Json::object();
  for (int p = 0; p < 4; ++p)
    possession[to_string(static_cast<EndPossession>(p))] = proportion_json(o.possession[p]);
  j["possession_end"] = std::move(possession);
  Json plays = Json::object();
  for (TeamColour t : sim::wire::kBothTeams) {
    Json list = Json::array();
    for (const auto& [name, p] : o.plays[sim::wire::index(t)]) {
      Json row = proportion_json(p);
      row["play"] = name;
      list.push_back(std::move(row));
    }
    plays[colour_name(t)] = std::move(list);
  }
  j["plays"] = std::move(plays);
  return j;
}

Json mcnemar_json(const McNemar& m) {
  return {{"test", "exact McNemar (sign test on the discordant seeds)"},
          {"a_only", m.a_only},
          {"b_only", m.b_only},
          {"n", m.n},
          {"p", m.p}};
}

std::string share_text(const Proportion& p) {
  char buf[96];
  if (p.ci95) {
    std::snprintf(buf, sizeof buf, "%lld/%lld (%.0f%%, 95%% CI %.0f-%.0f%%)",
                  static_cast<long long>(p.count), static_cast<long long>(p.n),
                  100.0 * static_cast<double>(p.count) / static_cast<double>(p.n),
                  100.0 * p.ci95->low, 100.0 * p.ci95->high);
  } else {
    std::snprintf(buf, sizeof buf, "%lld/%lld", static_cast<long long>(p.count),
                  static_cast<long long>(p.n));
  }
  return buf;
}

void outcomes_text(std::ostringstream& out, const std::vector<BranchRun>& runs,
                   const std::string& indent) {
  const BranchOutcomes o = outcomes_of(runs);
  for (TeamColour t : sim::wire::kBothTeams)
    out << indent << colour_name(t) << " scored: " << share_text(o.scored[sim::wire::index(t)])
        << "\n";
  out << indent << "ball at the end:";
  for (int p = 0; p < 4; ++p)
    out << " " << to_string(static_cast<EndPossession>(p)) << " " << share_text(o.possession[p])
        << (p < 3 ? ";" : "\n");
  for (TeamColour t : sim::wire::kBothTeams) {
    const auto& plays = o.plays[sim::wire::index(t)];
    if (plays.empty()) continue;
    out << indent << colour_name(t) << " plays:";
    for (const auto& [name, p] : plays) out << " " << name << " " << p.count << "/" << p.n;
    out << "\n";
  }
}

McNemar mcnemar(const std::vector<bool>& a, const std::vector<bool>& b) {
  McNemar m;
  m.n = static_cast<std::int64_t>(std::min(a.size(), b.size()));
  for (std::int64_t i = 0; i < m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a[k] && !b[k]) ++m.a_only;
    if (b[k] && !a[k]) ++m.b_only;
  }
  m.p = sign_test_p_value(m.b_only, m.a_only);
  return m;
}

// Runs `seeds` of `plan` on `jobs` threads, each result in its seed's place.
std::vector<BranchRun> run_seeds(const BranchPlan& plan, const std::vector<std::uint64_t>& seeds,
                                 int jobs, const std::optional<std::filesystem::path>& logs,
                                 const std::string& prefix) {
  std::vector<BranchRun> runs(seeds.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      if (logs) {
        FileLogSink sink(*logs / (prefix + "seed-" + std::to_string(seeds[i]) + ".jsonl"));
        runs[i] = run_branch_seed(plan, seeds[i], sink);
        sink.close();
      } else {
        NullLogSink sink;
        runs[i] = run_branch_seed(plan, seeds[i], sink);
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(seeds.size())));
  for (int t = 1; t < n; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  return runs;
}

}  // namespace

const char* to_string(EndPossession p) {
  switch (p) {
    case EndPossession::kYellow:
      return "yellow";
    case EndPossession::kBlue:
      return "blue";
    case EndPossession::kContested:
      return "contested";
    case EndPossession::kLoose:
      return "loose";
  }
  return "loose";
}

RunStart BranchPlan::start() const {
  RunStart s;
  s.world = moment.world;
  for (TeamColour t : sim::wire::kBothTeams)
    s.teams[sim::wire::index(t)] = teams[sim::wire::index(t)].warm;
  return s;
}

Result<BranchPlan> plan_branch(const std::filesystem::path& log, std::int64_t frame,
                               const std::array<std::optional<std::filesystem::path>, 2>& teams,
                               double for_s) {
  Result<LoggedMoment> moment = read_logged_moment(log, frame);
  if (!moment.ok()) return moment.error();
  try {
    BranchPlan plan;
    plan.moment = std::move(moment.value());
    const LoggedMoment& m = plan.moment;
    for (TeamColour t : sim::wire::kBothTeams) {
      const std::size_t i = sim::wire::index(t);
      plan.teams[i] = teams[i] ? file_team(m, t, *teams[i]) : logged_team(m, t, log);
      decide_start(plan.teams[i], m, t);
    }
    Scenario& s = plan.scenario;
    s.name = "branch";
    s.description = "branched from frame " + std::to_string(frame) + " of a match log";
    s.duration_s = for_s;
    s.config = m.header.config;
    s.perception = m.header.perception;
    s.teams.yellow = plan.teams[0].setup;
    s.teams.blue = plan.teams[1].setup;
    return plan;
  } catch (const InputError& e) {
    return e;
  }
}

Result<BranchPlan> with_team(BranchPlan plan, TeamColour colour,
                             const std::filesystem::path& path) {
  try {
    const std::size_t i = sim::wire::index(colour);
    plan.teams[i] = file_team(plan.moment, colour, path);
    decide_start(plan.teams[i], plan.moment, colour);
    (colour == TeamColour::kYellow ? plan.scenario.teams.yellow : plan.scenario.teams.blue) =
        plan.teams[i].setup;
    return plan;
  } catch (const InputError& e) {
    return e;
  }
}

BranchRun run_branch_seed(const BranchPlan& plan, std::uint64_t seed, LogSink& sink) {
  const RunStart start = plan.start();
  ScenarioRun run(plan.scenario, seed, sink, &start);
  while (true) {
    run.handle_tick();
    if (run.at_end()) break;
    run.step();
  }
  BranchRun r;
  r.seed = seed;
  const sim::Score& before = plan.moment.world.referee.score;
  const sim::Score& after = run.world().referee().score();
  r.goals = {after.yellow - before.yellow, after.blue - before.blue};
  r.possession = possession_at(run.world().truth());
  for (TeamColour t : sim::wire::kBothTeams) {
    const PerceivingTeam* team = run.team(t);
    if (team == nullptr) continue;
    if (const stp::plays::PlayEngine* engine = stp::TeamProbe(team->team()).plays()) {
      for (const stp::plays::PlayRecord& p : engine->history())
        r.plays[sim::wire::index(t)].push_back(p.name);
    }
  }
  r.log_digest = run.finish().log_digest;
  return r;
}

Proportion proportion(std::int64_t count, std::int64_t n) {
  return {count, n, wilson_interval(count, n, 0.95)};
}

BranchOutcomes outcomes_of(const std::vector<BranchRun>& runs) {
  BranchOutcomes o;
  const auto n = static_cast<std::int64_t>(runs.size());
  for (TeamColour t : sim::wire::kBothTeams) {
    const std::size_t i = sim::wire::index(t);
    std::int64_t scored = 0;
    std::map<std::string, std::int64_t> plays;
    for (const BranchRun& r : runs) {
      if (r.goals.of(t) > 0) ++scored;
      std::vector<std::string> names = r.plays[i];
      std::sort(names.begin(), names.end());
      names.erase(std::unique(names.begin(), names.end()), names.end());
      for (const std::string& name : names) ++plays[name];
    }
    o.scored[i] = proportion(scored, n);
    for (const auto& [name, count] : plays) o.plays[i].push_back({name, proportion(count, n)});
  }
  for (int p = 0; p < 4; ++p) {
    const auto count = std::count_if(runs.begin(), runs.end(), [&](const BranchRun& r) {
      return r.possession == static_cast<EndPossession>(p);
    });
    o.possession[p] = proportion(count, n);
  }
  return o;
}

BranchPairedTests paired_tests(const BranchResult& result) {
  BranchPairedTests t;
  if (!result.side) return t;
  const TeamColour side = *result.side;
  const TeamColour other = sim::wire::opponent(side);
  std::vector<bool> for_a, for_b, against_a, against_b;
  std::vector<double> differences;
  for (std::size_t i = 0; i < std::min(result.runs.size(), result.runs_b.size()); ++i) {
    const BranchRun& a = result.runs[i];
    const BranchRun& b = result.runs_b[i];
    for_a.push_back(a.goals.of(side) > 0);
    for_b.push_back(b.goals.of(side) > 0);
    against_a.push_back(a.goals.of(other) > 0);
    against_b.push_back(b.goals.of(other) > 0);
    differences.push_back(static_cast<double>((b.goals.of(side) - b.goals.of(other)) -
                                              (a.goals.of(side) - a.goals.of(other))));
  }
  t.goal_for = mcnemar(for_a, for_b);
  t.goal_against = mcnemar(against_a, against_b);
  t.goal_difference = wilcoxon_signed_rank(differences);
  t.mean_difference = mean(differences).value_or(0.0);
  return t;
}

Result<BranchResult> run_branch(const BranchSpec& spec) {
  const bool paired = spec.a || spec.b;
  if (paired && (!spec.a || !spec.b || !spec.side))
    return InputError("--a, --b and --side go together: give all three");
  // The side A and B play is never the logged team: A stands in for it until it is set.
  std::array<std::optional<std::filesystem::path>, 2> teams = spec.teams;
  if (paired) teams[sim::wire::index(*spec.side)] = *spec.a;
  Result<BranchPlan> plan = plan_branch(spec.log, spec.frame, teams, spec.for_s);
  if (!plan.ok()) return plan.error();
  if (spec.logs) {
    std::error_code ec;
    std::filesystem::create_directories(*spec.logs, ec);
    if (ec) return InputError(spec.logs->string() + ": cannot create the folder: " + ec.message());
  }
  BranchResult result;
  const LoggedMoment& m = plan.value().moment;
  result.log = spec.log.string();
  result.frame = m.frame;
  result.tick = m.world.now.tick;
  result.t_s = sim::wire::TickRate{m.header.config.physics.physics_hz}.seconds(m.world.now);
  result.phase = m.phase;
  result.score = m.world.referee.score;
  result.for_s = spec.for_s;
  if (!paired) {
    for (std::size_t i = 0; i < 2; ++i) {
      result.names[i] = plan.value().teams[i].name;
      result.starts[i] = plan.value().teams[i].start;
    }
    result.runs = run_seeds(plan.value(), spec.seeds, spec.jobs, spec.logs, "");
    return result;
  }
  result.side = spec.side;
  const std::size_t s = sim::wire::index(*spec.side);
  Result<BranchPlan> a = with_team(plan.value(), *spec.side, *spec.a);
  if (!a.ok()) return a.error();
  Result<BranchPlan> b = with_team(plan.value(), *spec.side, *spec.b);
  if (!b.ok()) return b.error();
  for (std::size_t i = 0; i < 2; ++i) {
    result.names[i] = a.value().teams[i].name;
    result.starts[i] = a.value().teams[i].start;
  }
  result.names[s] = "A or B";
  result.starts[s] = "";
  result.a_name = a.value().teams[s].name;
  result.b_name = b.value().teams[s].name;
  result.a_start = a.value().teams[s].start;
  result.b_start = b.value().teams[s].start;
  result.runs = run_seeds(a.value(), spec.seeds, spec.jobs, spec.logs, "a-");
  result.runs_b = run_seeds(b.value(), spec.seeds, spec.jobs, spec.logs, "b-");
  return result;
}

Json to_json(const BranchResult& r) {
  Json j = Json::object();
  j["format"] = "stp-arena-branch";
  j["version"] = 1;
  j["log"] = r.log;
  j["frame"] = r.frame;
  j["tick"] = r.tick;
  j["t"] = r.t_s;
  j["phase"] = r.phase;
  j["score"] = {{"yellow", r.score.yellow}, {"blue", r.score.blue}};
  j["for_s"] = r.for_s;
  Json teams = Json::object();
  for (TeamColour t : sim::wire::kBothTeams) {
    const std::size_t i = sim::wire::index(t);
    teams[colour_name(t)] = {{"name", r.names[i]}, {"start", r.starts[i]}};
  }
  j["teams"] = std::move(teams);
  Json seeds = Json::array();
  for (const BranchRun& run : r.runs) seeds.push_back(run.seed);
  j["seeds"] = std::move(seeds);
  if (!r.side) {
    Json runs = Json::array();
    for (const BranchRun& run : r.runs) runs.push_back(run_json(run));
    j["runs"] = std::move(runs);
    j["outcomes"] = outcomes_json(r.runs);
    return j;
  }
  const BranchPairedTests tests = paired_tests(r);
  Json p = Json::object();
  p["side"] = colour_name(*r.side);
  p["a"] = {{"name", r.a_name}, {"start", r.a_start}};
  p["b"] = {{"name", r.b_name}, {"start", r.b_start}};
  Json runs = Json::array();
  for (std::size_t i = 0; i < std::min(r.runs.size(), r.runs_b.size()); ++i)
    runs.push_back(
        {{"seed", r.runs[i].seed}, {"a", run_json(r.runs[i])}, {"b", run_json(r.runs_b[i])}});
  p["runs"] = std::move(runs);
  p["outcomes"] = {{"a", outcomes_json(r.runs)}, {"b", outcomes_json(r.runs_b)}};
  p["goal_for"] = mcnemar_json(tests.goal_for);
  p["goal_against"] = mcnemar_json(tests.goal_against);
  p["goal_difference"] = {{"test", "Wilcoxon signed-rank on (for - against) B - A"},
                          {"mean_difference", tests.mean_difference},
                          {"n", tests.goal_difference.n},
                          {"zeros_dropped", tests.goal_difference.zeros_dropped},
                          {"w_plus", tests.goal_difference.w_plus},
                          {"p", tests.goal_difference.p_value}};
  j["paired"] = std::move(p);
  return j;
}

std::string summary_text(const BranchResult& r) {
  std::ostringstream out;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "branch of %s at frame %lld (tick %lld, t = %.3f s, %s, yellow %d : %d blue): "
                "%zu seeds of %.1f s\n",
                r.log.c_str(), static_cast<long long>(r.frame), static_cast<long long>(r.tick),
                r.t_s, r.phase.c_str(), r.score.yellow, r.score.blue, r.runs.size(), r.for_s);
  out << buf;
  for (TeamColour t : sim::wire::kBothTeams) {
    const std::size_t i = sim::wire::index(t);
    out << "  " << colour_name(t) << ": " << r.names[i];
    if (!r.starts[i].empty()) out << ", " << r.starts[i];
    out << "\n";
  }
  if (!r.side) {
    outcomes_text(out, r.runs, "  ");
    return out.str();
  }
  out << "  A (" << r.a_name << ") on " << colour_name(*r.side) << ": " << r.a_start << "\n";
  outcomes_text(out, r.runs, "    ");
  out << "  B (" << r.b_name << ") on " << colour_name(*r.side) << ": " << r.b_start << "\n";
  outcomes_text(out, r.runs_b, "    ");
  const BranchPairedTests tests = paired_tests(r);
  std::snprintf(buf, sizeof buf,
                "  goal for %s: A only %lld, B only %lld of %lld pairs, exact McNemar p = %.3g\n",
                colour_name(*r.side).c_str(), static_cast<long long>(tests.goal_for.a_only),
                static_cast<long long>(tests.goal_for.b_only),
                static_cast<long long>(tests.goal_for.n), tests.goal_for.p);
  out << buf;
  std::snprintf(
      buf, sizeof buf,
      "  goal against %s: A only %lld, B only %lld of %lld pairs, exact McNemar p = %.3g\n",
      colour_name(*r.side).c_str(), static_cast<long long>(tests.goal_against.a_only),
      static_cast<long long>(tests.goal_against.b_only),
      static_cast<long long>(tests.goal_against.n), tests.goal_against.p);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "  goal difference B - A: mean %+.2f, Wilcoxon signed-rank n = %d, p = %.3g\n",
                tests.mean_difference, tests.goal_difference.n, tests.goal_difference.p_value);
  out << buf;
  return out.str();
}

}  // namespace arena
