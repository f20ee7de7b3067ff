// The reproduction of the paper's results (reproduction.h).
#include "arena/batch/reproduction.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "arena/io/number_format.h"
#include "stp/skills/transition_stats.h"

namespace arena {

namespace {

std::optional<double> median_of(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

Json optional_json(const std::optional<double>& v) {
  return v ? Json(round_for_log(*v)) : Json(nullptr);
}

}  // namespace

const char* to_string(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::kReproduced:
      return "reproduced";
    case ClaimVerdict::kPartly:
      return "partly";
    case ClaimVerdict::kNot:
      return "not";
  }
  return "not";
}

ClaimRun claim_run(const MatchSummary& summary, const std::string& criterion) {
  ClaimRun run;
  run.seed = summary.seed;
  run.log_digest = summary.log_digest;
  for (const ExpectResult& r : summary.expect) {
    if (r.name != criterion || !r.met) continue;
    run.met = true;
    run.duration_s = r.duration_s();
    run.step_s = r.step_s;
  }
  return run;
}

ClaimResult judge_claim(const FigureClaim& claim, std::string description,
                        std::vector<ClaimRun> runs) {
  ClaimResult r;
  r.claim = claim;
  r.criterion_description = std::move(description);
  r.runs = std::move(runs);
  std::vector<double> times;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    if (!r.runs[i].met) continue;
    ++r.met;
    times.push_back(r.runs[i].duration_s);
    if (!r.shown) r.shown = i;
  }
  const auto n = static_cast<std::int64_t>(r.runs.size());
  r.wilson = wilson_interval(r.met, n);
  r.median_s = median_of(times);
  if (!times.empty()) {
    r.min_s = *std::min_element(times.begin(), times.end());
    r.max_s = *std::max_element(times.begin(), times.end());
  }
  const double rate = n > 0 ? static_cast<double>(r.met) / static_cast<double>(n) : 0.0;
  r.verdict = n > 0 && rate >= claim.target_rate ? ClaimVerdict::kReproduced
              : r.met > 0                        ? ClaimVerdict::kPartly
                                                 : ClaimVerdict::kNot;
  r.verdict_rule = "reproduced when \"" + r.criterion_description + "\" holds in at least " +
                   format_number(claim.target_rate * 100) +
                   " % of the seeds; partly when it holds in some; not when in none";
  return r;
}

Result<std::vector<MatchSummary>> run_seeds(const Scenario& scenario,
                                            const std::vector<std::uint64_t>& seeds, int jobs,
                                            const std::filesystem::path& dir) {
  std::vector<std::optional<MatchSummary>> done(seeds.size());
  std::optional<InputError> error;
  std::mutex error_mutex;
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      const std::filesystem::path out = dir / ("seed-" + std::to_string(seeds[i]));
      Result<MatchSummary> r = run_scenario_to_dir(scenario, seeds[i], out);
      if (r.ok()) {
        done[i] = std::move(r.value());
      } else {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = r.error();
      }
    }
  };
  const int threads = std::clamp(jobs, 1, static_cast<int>(std::max<std::size_t>(1, seeds.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) return *error;
  std::vector<MatchSummary> out;
  for (std::optional<MatchSummary>& s : done) out.push_back(std::move(*s));
  return out;
}

Table11Result table_11(const MatchSummary& match, sim::wire::TeamColour team) {
  Table11Result t;
  stp::skills::TransitionStats stats;
  for (const TeamSkillSummary& s : match.skills) {
    if (s.team != team) continue;
    for (const stp::RobotSkillStats& r : s.robots) {
      stats.merge(r.transitions);
      t.loops += static_cast<int>(r.loops.size());
    }
  }
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, const stp::skills::TransitionRow*> arena_rows;
  const std::vector<stp::skills::TransitionRow> rows = stats.rows();
  for (const stp::skills::TransitionRow& r : rows) {
    arena_rows[{stp::skills::to_string(r.skill), stp::skills::to_string(r.cause),
                stp::skills::to_string(r.to)}] = &r;
  }
  std::map<Key, bool> in_paper;
  for (const PaperTransition& p : paper_table_11()) {
    Table11Row row{p.skill, p.cause, p.transition, p.count, p.percent, 0, 0.0};
    const Key key{p.skill, p.cause, p.transition};
    in_paper[key] = true;
    if (const auto it = arena_rows.find(key); it != arena_rows.end()) {
      row.count = it->second->count;
      row.percent = it->second->percent;
    }
    ++t.paper_rows;
    if (row.count > 0) ++t.paper_rows_seen;
    t.rows.push_back(std::move(row));
  }
  for (const stp::skills::TransitionRow& r : rows) {
    const Key key{stp::skills::to_string(r.skill), stp::skills::to_string(r.cause),
                  stp::skills::to_string(r.to)};
    if (in_paper.count(key) > 0) continue;
    t.rows.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::nullopt,
                      std::nullopt, r.count, r.percent});
  }
  t.verdict = t.paper_rows_seen == t.paper_rows && t.loops == 0 ? ClaimVerdict::kReproduced
              : 2 * t.paper_rows_seen >= t.paper_rows           ? ClaimVerdict::kPartly
                                                                : ClaimVerdict::kNot;
  t.verdict_rule =
      "reproduced when every transition of the paper's table occurs in the match and no loop is "
      "reported; partly when at least half of them occur; else not";
  return t;
}

Json to_json(const ClaimResult& r) {
  Json runs = Json::array();
  for (const ClaimRun& run : r.runs) {
    Json j = {{"seed", run.seed}, {"met", run.met}, {"log_digest", run.log_digest}};
    if (run.met) j["duration_s"] = round_for_log(run.duration_s);
    runs.push_back(std::move(j));
  }
  const double n = static_cast<double>(r.runs.size());
  return {{"claim", r.claim.id},
          {"title", r.claim.title},
          {"paper", {{"statement", r.claim.statement}, {"numbers", r.claim.paper_numbers}}},
          {"scenario", r.claim.scenario},
          {"criterion", {{"name", r.claim.criterion}, {"description", r.criterion_description}}},
          {"target_rate", r.claim.target_rate},
          {"seeds", r.runs.size()},
          {"met", r.met},
          {"rate", n > 0 ? round_for_log(r.met / n) : 0.0},
          {"wilson_95", r.wilson ? Json{round_for_log(r.wilson->low), round_for_log(r.wilson->high)}
                                 : Json(nullptr)},
          {"sequence_s",
           {{"median", optional_json(r.median_s)},
            {"min", optional_json(r.min_s)},
            {"max", optional_json(r.max_s)}}},
          {"verdict", to_string(r.verdict)},
          {"verdict_rule", r.verdict_rule},
          {"shown_seed", r.shown ? Json(r.runs[*r.shown].seed) : Json(nullptr)},
          {"runs", std::move(runs)}};
}

Json to_json(const Table11Result& t) {
  Json rows = Json::array();
  for (const Table11Row& r : t.rows) {
    rows.push_back({{"skill", r.skill},
                    {"cause", r.cause},
                    {"transition", r.transition},
                    {"paper_count", r.paper_count ? Json(*r.paper_count) : Json(nullptr)},
                    {"paper_percent", optional_json(r.paper_percent)},
                    {"count", r.count},
                    {"percent", round_for_log(r.percent)}});
  }
  return {{"rows", std::move(rows)},
          {"paper_rows", t.paper_rows},
          {"paper_rows_seen", t.paper_rows_seen},
          {"loops", t.loops},
          {"verdict", to_string(t.verdict)},
          {"verdict_rule", t.verdict_rule}};
}

}  // namespace arena
