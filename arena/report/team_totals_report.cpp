// Per-team totals over a journal's matches (team_totals_report.h).
#include "arena/report/team_totals_report.h"

#include <algorithm>
#include <map>
#include <optional>

#include "stp/plays/play.h"
#include "stp/skills/cause.h"
#include "stp/skills/skill.h"

namespace arena {

namespace {

// The enum value a journal names (the names to_string() gives); nothing for an unknown name.
std::optional<stp::skills::Skill> skill_named(const std::string& name) {
  for (std::size_t i = 0; i < stp::skills::kSkillCount; ++i) {
    const auto skill = static_cast<stp::skills::Skill>(i);
    if (name == stp::skills::to_string(skill)) return skill;
  }
  return std::nullopt;
}

std::optional<stp::skills::Cause> cause_named(const std::string& name) {
  for (std::size_t i = 0; i < stp::skills::kCauseCount; ++i) {
    const auto cause = static_cast<stp::skills::Cause>(i);
    if (name == stp::skills::to_string(cause)) return cause;
  }
  return std::nullopt;
}

// A team's side of a line: "yellow", "blue", or both for a mirror match.
std::vector<std::string> sides_of(const Json& e, const std::string& team) {
  std::vector<std::string> sides;
  for (const char* colour : {"yellow", "blue"})
    if (e.contains(colour) && e.at(colour).is_string() && e.at(colour).get<std::string>() == team)
      sides.emplace_back(colour);
  return sides;
}

// e[key][side], when it is there.
const Json* part(const Json& e, const char* key, const std::string& side) {
  if (!e.contains(key) || !e.at(key).is_object() || !e.at(key).contains(side)) return nullptr;
  return &e.at(key).at(side);
}

double number_or(const Json& j, const char* key, double fallback) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : fallback;
}

void add_plays(const Json& plays, TeamTotals& t, std::map<std::string, int>& weight_counts) {
  if (t.rule.empty() && plays.contains("rule") && plays.at("rule").is_string())
    t.rule = plays.at("rule").get<std::string>();
  if (plays.contains("results") && plays.at("results").is_object()) {
    for (std::size_t i = 0; i < t.results.size(); ++i) {
      const char* word = stp::plays::to_string(static_cast<stp::plays::PlayResult>(i));
      t.results[i] += static_cast<int>(number_or(plays.at("results"), word, 0.0));
    }
  }
  if (!plays.contains("usage") || !plays.at("usage").is_array()) return;
  for (const Json& u : plays.at("usage")) {
    if (!u.contains("play") || !u.at("play").is_string()) continue;
    const std::string name = u.at("play").get<std::string>();
    PlayTotal* row = nullptr;
    for (PlayTotal& p : t.plays)
      if (p.play == name) row = &p;
    if (row == nullptr) {
      t.plays.push_back({name, 0, 0.0, 0.0});
      row = &t.plays.back();
    }
    row->selections += static_cast<int>(number_or(u, "selections", 0.0));
    row->mean_weight += number_or(u, "weight", 0.0);  // a sum until the end
    ++weight_counts[name];
  }
}

}  // namespace

std::vector<TransitionTotal> transition_totals(const stp::skills::TransitionStats& stats) {
  std::vector<TransitionTotal> rows;
  for (const stp::skills::TransitionRow& r : stats.rows()) {
    rows.push_back({stp::skills::to_string(r.skill), stp::skills::to_string(r.cause),
                    stp::skills::to_string(r.to), r.count, r.percent, r.first_of_skill});
  }
  return rows;
}

std::vector<TransitionTotal> sum_transitions(const std::vector<const Json*>& tables) {
  stp::skills::TransitionStats sum;
  for (const Json* table : tables) {
    if (table == nullptr || !table->is_array()) continue;
    for (const Json& row : *table) {
      if (!row.is_array() || row.size() != 4 || !row[0].is_string() || !row[1].is_string() ||
          !row[2].is_string() || !row[3].is_number_integer())
        continue;
      const auto skill = skill_named(row[0].get<std::string>());
      const auto cause = cause_named(row[1].get<std::string>());
      const auto to = skill_named(row[2].get<std::string>());
      if (skill && cause && to) sum.add(*skill, *cause, *to, row[3].get<std::int64_t>());
    }
  }
  return transition_totals(sum);
}

std::vector<TeamTotals> team_totals(const std::vector<Json>& entries,
                                    const std::vector<std::string>& teams) {
  std::vector<TeamTotals> out;
  for (const std::string& team : teams) {
    TeamTotals t;
    t.team = team;
    std::vector<const Json*> transitions;
    std::map<std::string, int> weight_counts;
    PerceptionMean perception;
    for (const Json& e : entries) {
      if (!e.is_object() || e.contains("error")) continue;
      const std::vector<std::string> sides = sides_of(e, team);
      if (sides.empty()) continue;
      ++t.matches;
      for (const std::string& side : sides) {
        if (const Json* tr = part(e, "transitions", side)) transitions.push_back(tr);
        if (const Json* p = part(e, "plays", side)) add_plays(*p, t, weight_counts);
        if (const Json* p = part(e, "perception", side); p != nullptr && p->is_object()) {
          ++perception.matches;
          perception.ball_mm += number_or(*p, "ball_mm", 0.0);
          perception.ball_seen_fraction += number_or(*p, "ball_seen_fraction", 0.0);
          perception.own_mm += number_or(*p, "own_mm", 0.0);
          perception.opponents_mm += number_or(*p, "opponents_mm", 0.0);
        }
      }
    }
    t.transitions = sum_transitions(transitions);
    if (perception.matches > 0) {
      const double n = perception.matches;
      perception.ball_mm /= n;
      perception.ball_seen_fraction /= n;
      perception.own_mm /= n;
      perception.opponents_mm /= n;
      t.perception = perception;
    }
    int selections = 0;
    for (const PlayTotal& p : t.plays) selections += p.selections;
    for (PlayTotal& p : t.plays) {
      p.mean_weight /= std::max(1, weight_counts[p.play]);
      p.selection_percent = selections > 0 ? 100.0 * p.selections / selections : 0.0;
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace arena
