// Journal lines of tournament matches (match_record.h).
#include "arena/match_record.h"

#include <array>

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
// referee outcome was credited to it afterwards); breaks are left out.
Json records_json(const TeamPlaySummary& p) {
  Json rows = Json::array();
  for (const stp::plays::PlayRecord& r : p.history) {
    if (!r.result || r.cause == stp::plays::PlayEndCause::kBreak) continue;
    const stp::plays::PlayResult result = r.late_result ? *r.late_result : *r.result;
    rows.push_back({{"entry", r.play},
                    {"play", r.name},
                    {"result", stp::plays::to_string(result)},
                    {"credited", r.credited || r.late_result.has_value()},
                    {"t", round_for_log(r.start_s)}});
  }
  return rows;
}

Json plays_json(const TeamPlaySummary& p, bool records) {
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
    j["records"] = records_json(p);
    j["usage_half_time"] = p.half_time ? usage_rows(*p.half_time) : Json(nullptr);
  }
  return j;
}

Json perception_json(const PerceptionReport& r) {
  return {{"ball_mm", round_for_log(r.ball_seen_m.rms() * 1000)},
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
  for (const TeamPlaySummary& p : s.plays)
    plays[std::string(sim::wire::to_string(p.team))] = plays_json(p, spec.journal_records);
  j["plays"] = std::move(plays);
  Json perception = Json::object();
  for (const PerceptionReport& r : s.perception)
    perception[std::string(sim::wire::to_string(r.team))] = perception_json(r);
  j["perception"] = std::move(perception);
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
