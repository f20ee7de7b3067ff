// The match summary as JSON; see match_summary.h and docs/log-format.md.
#include "arena/run/match_summary.h"

#include "arena/io/number_format.h"
#include "arena/log/match_log.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

Json score_json(const sim::Score& score) {
  return Json{{"yellow", score.yellow}, {"blue", score.blue}};
}

Json radio_json(const sim::RadioStats& stats) {
  return Json{{"sent", stats.sent}, {"lost", stats.lost}, {"delivered", stats.delivered}};
}

Json transition_rows_json(const stp::skills::TransitionStats& stats) {
  Json rows = Json::array();
  for (const stp::skills::TransitionRow& r : stats.rows()) {
    rows.push_back({{"skill", stp::skills::to_string(r.skill)},
                    {"cause", stp::skills::to_string(r.cause)},
                    {"transition", stp::skills::to_string(r.to)},
                    {"count", r.count},
                    {"percent", round_for_log(r.percent)}});
  }
  return rows;
}

// Table 11 per robot and summed over the team, with the loops each robot's monitor reported.
Json skills_json(const TeamSkillSummary& t, sim::wire::TickRate rate) {
  stp::skills::TransitionStats team;
  Json robots = Json::array();
  for (const stp::RobotSkillStats& r : t.robots) {
    team.merge(r.transitions);
    Json loops = Json::array();
    for (const stp::skills::LoopReport& l : r.loops) {
      loops.push_back({{"kind", stp::skills::to_string(l.kind)},
                       {"skills", {stp::skills::to_string(l.a), stp::skills::to_string(l.b)}},
                       {"count", l.count},
                       {"first_t", round_for_log(rate.seconds(l.first_detected))},
                       {"last_t", round_for_log(rate.seconds(l.last_detected))}});
    }
    robots.push_back({{"id", r.id},
                      {"transitions", transition_rows_json(r.transitions)},
                      {"loops", std::move(loops)}});
  }
  return {
      {"team", transition_rows_json(team)}, {"table", team.table()}, {"robots", std::move(robots)}};
}

}  // namespace

Json to_json(const MatchSummary& s) {
  Json j = Json::object();
  j["format"] = kSummaryFormat;
  j["version"] = kSummaryVersion;
  j["scenario"] = s.scenario;
  j["description"] = s.description;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["ticks"] = s.ticks;
  j["frames"] = s.frames;
  j["score"] = score_json(s.score);
  j["referee_events"] = Json::array();
  for (const sim::RefereeEvent& e : s.referee_events)
    j["referee_events"].push_back(to_json(e, s.rate));
  j["radio"] = Json{{"yellow", radio_json(s.radio[sim::wire::index(TeamColour::kYellow)])},
                    {"blue", radio_json(s.radio[sim::wire::index(TeamColour::kBlue)])}};
  j["teams"] = to_json(s.teams);
  if (!s.perception.empty()) {
    Json perception = Json::object();
    for (const PerceptionReport& r : s.perception) {
      perception[std::string(sim::wire::to_string(r.team))] = to_json(r);
    }
    j["perception"] = std::move(perception);
  }
  if (!s.skills.empty()) {
    Json skills = Json::object();
    for (const TeamSkillSummary& t : s.skills)
      skills[std::string(sim::wire::to_string(t.team))] = skills_json(t, s.rate);
    j["skills"] = std::move(skills);
  }
  if (!s.plays.empty()) {
    Json plays = Json::object();
    for (const TeamPlaySummary& t : s.plays)
      plays[std::string(sim::wire::to_string(t.team))] = to_json(t);
    j["plays"] = std::move(plays);
  }
  j["quality"] = to_json(s.quality);
  if (!s.expect.empty()) {
    Json expect = Json::array();
    for (const ExpectResult& r : s.expect) expect.push_back(to_json(r));
    j["expect"] = std::move(expect);
  }
  j["log"] = s.log_file;
  j["log_digest"] = s.log_digest;
  j["wall_time_s"] = round_for_log(s.wall_time_s);
  j["speed_factor"] = round_for_log(s.speed_factor());
  j["profile"] = to_json(s.profile);
  return j;
}

double MatchSummary::speed_factor() const {
  return wall_time_s > 0 ? rate.seconds(ticks) / wall_time_s : 0.0;
}

}  // namespace arena
