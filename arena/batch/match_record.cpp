// Journal lines of tournament matches (match_record.h).
#include "arena/batch/match_record.h"

#include <array>

#include "arena/batch/regret.h"
#include "arena/io/number_format.h"

namespace arena {

namespace {

Json base_entry(const TournamentSpec& spec, const MatchJob& job) {
  Json j = Json::object();
  j["index"] = job.index;
  j["key"] = job.key;
  const auto [a, b] = spec.pairings[job.pairing];
  j["pairing"] = spec.teams[a].name + "-vs-" + spec.teams[b].name;
  j["yellow"] = spec.teams[job.yellow].name;
  j["blue"] = spec.teams[job.blue].name;
  j["seed"] = job.seed;
  return j;
}

Json usage_rows(const std::vector<stp::plays::PlayUsage>& usage) {
  Json rows = Json::array();
  for (const stp::plays::PlayUsage& u : usage) {
    rows.push_back(
        {{"play", u.name}, {"weight", round_for_log(u.weight)}, {"selections", u.selections}});
  }
  return rows;
}

// Each play the team ran and the result its weight was updated with (the late one when a
// referee outcome was credited to it afterwards), its end time, selection probability, the
// entries that were applicable when it was selected and the results its weight was updated
// with in order (the contextual regret and its null replays, regret.h), with the weight of the play
// and of every playbook entry after the record's updates (the rule replayed, regret.h); breaks are
// left out.
Json records_json(const TeamPlaySummary& p, const stp::TeamConfig& config) {
  const std::vector<std::vector<double>> weights =
      config.playbook
          ? weights_after_each_record(config.plays.adaptation, *config.playbook, p.history)
          : std::vector<std::vector<double>>{};
  Json rows = Json::array();
  for (std::size_t i = 0; i < p.history.size(); ++i) {
    const stp::plays::PlayRecord& r = p.history[i];
    if (!r.result || r.cause == stp::plays::PlayEndCause::kBreak) continue;
    const stp::plays::PlayResult result = r.late_result ? *r.late_result : *r.result;
    Json row = {{"entry", r.play},
                {"play", r.name},
                {"result", stp::plays::to_string(result)},
                {"credited", r.credited || r.late_result.has_value()},
                {"t", round_for_log(r.start_s)},
                {"end_t", round_for_log(r.end_s.value_or(r.start_s))},
                {"p", round_for_log(r.probability)},
                {"applicable", r.applicable}};
    // The results the rule was updated with, in the engine's order (regret.h's null replays).
    Json updates = Json::array();
    if (r.credited) updates.push_back(stp::plays::to_string(*r.result));
    if (r.late_result) updates.push_back(stp::plays::to_string(*r.late_result));
    row["updates"] = std::move(updates);
    if (i < weights.size() && r.play < weights[i].size()) {
      Json all = Json::array();
      for (double w : weights[i]) all.push_back(round_for_log(w));
      row["weight"] = round_for_log(weights[i][r.play]);
      row["weights"] = std::move(all);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// Table 11 of the team summed over its robots, compact: [skill, cause, transition, count] rows in
// Table 11's order, so that a tournament report can sum them over matches.
Json transitions_json(const TeamSkillSummary& t) {
  stp::skills::TransitionStats team;
  for (const stp::RobotSkillStats& r : t.robots) team.merge(r.transitions);
  Json rows = Json::array();
  for (const stp::skills::TransitionRow& r : team.rows()) {
    rows.push_back(Json::array({stp::skills::to_string(r.skill), stp::skills::to_string(r.cause),
                                stp::skills::to_string(r.to), r.count}));
  }
  return rows;
}

Json plays_json(const TeamPlaySummary& p, const stp::TeamConfig& config, bool records) {
  std::array<int, 4> results{};
  for (const stp::plays::PlayRecord& r : p.history)
    if (r.result) ++results[static_cast<std::size_t>(*r.result)];
  Json counts = Json::object();
  for (std::size_t i = 0; i < results.size(); ++i)
    counts[stp::plays::to_string(static_cast<stp::plays::PlayResult>(i))] = results[i];
  Json j = {{"rule", p.rule},
            {"plays", p.history.size()},
            {"results", std::move(counts)},
            {"usage", usage_rows(p.end)}};
  if (records) {
    j["records"] = records_json(p, config);
    j["usage_half_time"] = p.half_time ? usage_rows(*p.half_time) : Json(nullptr);
  }
  return j;
}

Json perception_json(const PerceptionReport& r) {
  return {{"ball_mm", round_for_log(r.ball_seen_m.rms() * 1000)},
          {"ball_median_mm", round_for_log(r.ball_seen_m.percentile(0.5) * 1000)},
          {"ball_seen_fraction", round_for_log(r.ball_seen_fraction())},
          {"own_mm", round_for_log(r.own_position_m.rms() * 1000)},
          {"opponents_mm", round_for_log(r.opponent_position_m.rms() * 1000)}};
}

}  // namespace

Json match_entry(const TournamentSpec& spec, const MatchJob& job, const MatchSummary& s) {
  Json j = base_entry(spec, job);
  j["score"] = {{"yellow", s.score.yellow}, {"blue", s.score.blue}};
  j["outcome"] = s.score.yellow > s.score.blue   ? "yellow"
                 : s.score.blue > s.score.yellow ? "blue"
                                                 : "draw";
  j["sim_s"] = round_for_log(s.rate.seconds(s.ticks));
  Json plays = Json::object();
  for (const TeamPlaySummary& p : s.plays) {
    const bool yellow = p.team == sim::wire::TeamColour::kYellow;
    const stp::TeamConfig& config = yellow ? spec.teams[job.yellow].as_yellow.setup.config
                                           : spec.teams[job.blue].as_blue.setup.config;
    plays[std::string(sim::wire::to_string(p.team))] = plays_json(p, config, spec.journal_records);
  }
  j["plays"] = std::move(plays);
  Json transitions = Json::object();
  for (const TeamSkillSummary& t : s.skills)
    transitions[std::string(sim::wire::to_string(t.team))] = transitions_json(t);
  j["transitions"] = std::move(transitions);
  Json perception = Json::object();
  for (const PerceptionReport& r : s.perception)
    perception[std::string(sim::wire::to_string(r.team))] = perception_json(r);
  j["perception"] = std::move(perception);
  j["quality"] = to_json(s.quality);
  j["log_digest"] = s.log_digest;
  j["wall"] = {{"wall_time_s", round_for_log(s.wall_time_s)},
               {"speed_factor", round_for_log(s.speed_factor())}};
  return j;
}

Json failed_match_entry(const TournamentSpec& spec, const MatchJob& job, const std::string& error) {
  Json j = base_entry(spec, job);
  j["error"] = error;
  return j;
}

std::optional<std::string> identity_mismatch(const TournamentSpec& spec, const MatchJob& job,
                                             const Json& entry) {
  const Json expected = base_entry(spec, job);  // a local: items() of a temporary would dangle
  for (const auto& [key, value] : expected.items()) {
    if (!entry.contains(key) || entry.at(key) != value) return key;
  }
  return std::nullopt;
}

std::optional<MatchOutcome> outcome_of(const Json& e) {
  if (e.contains("error") || !e.contains("score")) return std::nullopt;
  MatchOutcome o;
  o.yellow = e.at("yellow").get<std::string>();
  o.blue = e.at("blue").get<std::string>();
  o.yellow_goals = e.at("score").at("yellow").get<int>();
  o.blue_goals = e.at("score").at("blue").get<int>();
  o.seed = e.at("seed").get<std::uint64_t>();
  return o;
}

}  // namespace arena
