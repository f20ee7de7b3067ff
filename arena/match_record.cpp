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

Json plays_json(const TeamPlaySummary& p) {
  std::array<int, 4> results{};
  for (const stp::plays::PlayRecord& r : p.history)
    if (r.result) ++results[static_cast<std::size_t>(*r.result)];
  Json counts = Json::object();
  for (std::size_t i = 0; i < results.size(); ++i)
    counts[stp::plays::to_string(static_cast<stp::plays::PlayResult>(i))] = results[i];
  Json usage = Json::array();
  for (const stp::plays::PlayUsage& u : p.end) {
    usage.push_back(
        {{"play", u.name}, {"weight", round_for_log(u.weight)}, {"selections", u.selections}});
  }
  return {{"rule", p.rule},
          {"plays", p.history.size()},
          {"results", std::move(counts)},
          {"usage", std::move(usage)}};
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
    plays[std::string(sim::wire::to_string(p.team))] = plays_json(p);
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
