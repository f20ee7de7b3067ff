// Reading and judging a scenario's expectations (expect.h; format in docs/scenario-format.md).
#include "arena/run/expect.h"

#include <algorithm>
#include <map>

#include "arena/io/bounds.h"
#include "arena/io/number_format.h"
#include "stp/plays/play.h"
#include "stp/skills/skill.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

constexpr const char* kKinds =
    "touch, kick, shot, goal, gap_open, skill, tactic, play_start, play_end, role_switch";
constexpr const char* kGoalKinds = "open_play, restart, deflection, own_goal";

std::string first_word(const std::string& line) {
  return line.substr(0, line.find(' '));
}

std::string skill_names() {
  std::string out;
  for (std::size_t i = 0; i < stp::skills::kSkillCount; ++i) {
    if (i > 0) out += ", ";
    out += stp::skills::to_string(static_cast<stp::skills::Skill>(i));
  }
  return out;
}

bool known_skill(const std::string& name) {
  for (std::size_t i = 0; i < stp::skills::kSkillCount; ++i)
    if (name == stp::skills::to_string(static_cast<stp::skills::Skill>(i))) return true;
  return false;
}

void read_team(JsonReader& r, EventPredicate& p) {
  std::string team;
  r.read_required("team", team);
  if (team == "yellow") {
    p.team = TeamColour::kYellow;
  } else if (team == "blue") {
    p.team = TeamColour::kBlue;
  } else {
    r.fail("team", "expected \"yellow\" or \"blue\", got \"" + team + "\"");
  }
}

// "robot": an id in [0, robots_per_team) or "same" (the previous step's robot; not in a
// forbid entry nor in the first step).
void read_robot(JsonReader& r, EventPredicate& p, bool may_be_same, int robots) {
  if (!r.has("robot")) return;
  const Json& value = r.raw("robot");
  if (value.is_string() && value.get<std::string>() == "same" && may_be_same) {
    p.same_robot = true;
    return;
  }
  const std::string allowed =
      "an id in [0, " + std::to_string(robots) + ")" + (may_be_same ? " or \"same\"" : "");
  if (!value.is_number_integer())
    r.fail("robot", "expected " + allowed + ", got " + describe_json(value));
  const auto id = value.get<std::int64_t>();
  if (id < 0 || id >= robots)
    r.fail("robot", "expected " + allowed + ", got " + std::to_string(id));
  p.robot = static_cast<int>(id);
}

void read_name(JsonReader& r, std::string_view key, EventPredicate& p) {
  r.read(key, p.name);
}

EventPredicate read_predicate(JsonReader& r, bool may_be_same, int robots) {
  EventPredicate p;
  std::string kind;
  r.read_required("event", kind);
  const std::optional<RunEventKind> k = run_event_kind(kind);
  if (!k) r.fail("event", std::string("expected one of ") + kKinds + ", got \"" + kind + "\"");
  p.kind = *k;
  read_team(r, p);
  switch (p.kind) {
    case RunEventKind::kTouch:
      read_robot(r, p, may_be_same, robots);
      break;
    case RunEventKind::kKick:
    case RunEventKind::kTactic:
      read_robot(r, p, may_be_same, robots);
      read_name(r, "tactic", p);
      break;
    case RunEventKind::kShot: {
      read_robot(r, p, may_be_same, robots);
      if (r.has("on_target")) {
        bool on = false;
        r.read("on_target", on);
        p.on_target = on;
      }
      break;
    }
    case RunEventKind::kGoal: {
      read_robot(r, p, may_be_same, robots);
      read_name(r, "kind", p);
      const bool known = p.name.empty() || p.name == "open_play" || p.name == "restart" ||
                         p.name == "deflection" || p.name == "own_goal";
      if (!known)
        r.fail("kind", std::string("expected one of ") + kGoalKinds + ", got \"" + p.name + "\"");
      break;
    }
    case RunEventKind::kGapOpen: {
      p.min_width_m = 0.2;
      r.read("min_width_m", p.min_width_m);
      if (const auto why = bounds::out_of_range(p.min_width_m, bounds::Range{0.01, 0.7, false, ""}))
        r.fail("min_width_m", *why);
      break;
    }
    case RunEventKind::kSkill:
      read_robot(r, p, may_be_same, robots);
      r.read_required("skill", p.name);
      if (!known_skill(p.name))
        r.fail("skill", "expected one of " + skill_names() + ", got \"" + p.name + "\"");
      break;
    case RunEventKind::kPlayStart:
      read_name(r, "play", p);
      break;
    case RunEventKind::kPlayEnd: {
      read_name(r, "play", p);
      std::string result;
      r.read("result", result);
      if (!result.empty() && !stp::plays::play_result_from(result))
        r.fail("result",
               "expected one of succeeded, completed, aborted, failed, got \"" + result + "\"");
      p.name = p.name + "\n" + result;  // play and result, matched apart
      break;
    }
    case RunEventKind::kRoleSwitch: {
      read_robot(r, p, may_be_same, robots);
      if (r.has("role")) {
        r.read("role", p.role);
        if (const auto why = bounds::out_of_range(p.role, bounds::count(1, robots)))
          r.fail("role", *why);
      }
      break;
    }
  }
  return p;
}

ExpectCriterion read_criterion(JsonReader& r, double duration_s, int robots,
                               std::map<std::string, int>& names) {
  ExpectCriterion c;
  r.read_required("name", c.name);
  if (c.name.empty()) r.fail("name", "must not be empty");
  if (names[c.name]++ > 0) r.fail("name", "\"" + c.name + "\" is used by an earlier criterion");
  r.read("description", c.description);
  r.require("sequence");
  std::vector<JsonReader> steps = r.object_array("sequence");
  if (steps.empty()) r.fail("sequence", "must hold at least one step");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    JsonReader& s = steps[i];
    ExpectStep step;
    step.event = read_predicate(s, i > 0, robots);
    if (s.has("within_s")) {
      if (i == 0)
        s.fail("within_s", "is not allowed in the first step (it is after the previous step)");
      double within = 0.0;
      s.read("within_s", within);
      if (const auto why = bounds::out_of_range(within, bounds::Range{0.0, duration_s, false, ""}))
        s.fail("within_s", *why);
      step.within_s = within;
    }
    s.finish();
    c.sequence.push_back(std::move(step));
  }
  for (JsonReader& f : r.object_array("forbid")) {
    c.forbid.push_back(read_predicate(f, false, robots));
    f.finish();
  }
  r.finish();
  return c;
}

bool name_matches(const EventPredicate& p, const RunEvent& e) {
  if (p.kind == RunEventKind::kPlayEnd) {
    const std::size_t cut = p.name.find('\n');
    const std::string play = p.name.substr(0, cut), result = p.name.substr(cut + 1);
    return (play.empty() || play == e.name) && (result.empty() || result == e.result);
  }
  if (p.name.empty()) return true;
  if (p.kind == RunEventKind::kKick || p.kind == RunEventKind::kTactic)
    return first_word(e.name) == p.name;
  return p.name == e.name;
}

// The search for the earliest occurrence: whether steps k.. can follow event j (which matched
// step k - 1) depends only on (k, j), so each pair is tried once.
class SequenceSearch {
 public:
  SequenceSearch(const ExpectCriterion& c, const std::vector<RunEvent>& events,
                 sim::wire::TickRate rate)
      : c_(c), events_(events), rate_(rate) {}

  std::vector<std::size_t> run() {
    for (std::size_t j = 0; j < events_.size(); ++j) {
      if (!matches(c_.sequence[0].event, events_[j], std::nullopt)) continue;
      if (follow(1, j)) return chain(j);
    }
    return {};
  }

 private:
  bool follow(std::size_t k, std::size_t j) {
    if (k == c_.sequence.size()) return true;
    const auto key = std::make_pair(k, j);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second.has_value();
    const ExpectStep& step = c_.sequence[k];
    const RunEvent& previous = events_[j];
    std::optional<std::size_t> found;
    for (std::size_t n = j + 1; n < events_.size(); ++n) {
      const RunEvent& e = events_[n];
      if (step.within_s && e.tick - previous.tick > rate_.ticks(*step.within_s)) break;
      if (matches(step.event, e, previous.robot) && follow(k + 1, n)) {
        found = n;
        break;
      }
      if (forbidden(e)) break;
    }
    memo_[key] = found;
    return found.has_value();
  }

  bool forbidden(const RunEvent& e) const {
    return std::any_of(c_.forbid.begin(), c_.forbid.end(),
                       [&](const EventPredicate& f) { return matches(f, e, std::nullopt); });
  }

  std::vector<std::size_t> chain(std::size_t j) const {
    std::vector<std::size_t> out{j};
    for (std::size_t k = 1; k < c_.sequence.size(); ++k) out.push_back(*memo_.at({k, out.back()}));
    return out;
  }

  const ExpectCriterion& c_;
  const std::vector<RunEvent>& events_;
  sim::wire::TickRate rate_;
  std::map<std::pair<std::size_t, std::size_t>, std::optional<std::size_t>> memo_;
};

}  // namespace

std::vector<ExpectCriterion> read_expect(JsonReader& scenario, double duration_s, int robots) {
  std::vector<ExpectCriterion> out;
  std::map<std::string, int> names;
  for (JsonReader& c : scenario.object_array("expect"))
    out.push_back(read_criterion(c, duration_s, robots, names));
  return out;
}

std::vector<double> gap_widths(const std::vector<ExpectCriterion>& criteria) {
  std::vector<double> out;
  auto add = [&](const EventPredicate& p) {
    if (p.kind == RunEventKind::kGapOpen) out.push_back(p.min_width_m);
  };
  for (const ExpectCriterion& c : criteria) {
    for (const ExpectStep& s : c.sequence) add(s.event);
    for (const EventPredicate& f : c.forbid) add(f);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool matches(const EventPredicate& p, const RunEvent& e, std::optional<int> previous_robot) {
  if (p.kind != e.kind || p.team != e.team) return false;
  if (p.robot && e.robot != p.robot) return false;
  if (p.same_robot && (!previous_robot || e.robot != previous_robot)) return false;
  if (p.role != 0 && e.role != p.role) return false;
  if (p.on_target && (e.name == "on_target") != *p.on_target) return false;
  if (p.kind == RunEventKind::kGapOpen && e.width_m != p.min_width_m) return false;
  return name_matches(p, e);
}

ExpectResult evaluate(const ExpectCriterion& c, const std::vector<RunEvent>& events,
                      sim::wire::TickRate rate) {
  ExpectResult r;
  r.name = c.name;
  r.description = c.description;
  const std::vector<std::size_t> chain = SequenceSearch(c, events, rate).run();
  if (chain.empty()) return r;
  r.met = true;
  for (std::size_t j : chain) {
    r.steps.push_back(events[j]);
    r.step_s.push_back(rate.seconds(events[j].tick));
  }
  r.start_s = rate.seconds(r.steps.front().tick);
  r.end_s = rate.seconds(r.steps.back().tick);
  return r;
}

Json to_json(const ExpectResult& r) {
  Json out = {{"name", r.name}, {"description", r.description}, {"met", r.met}};
  if (!r.met) return out;
  out["start_s"] = round_for_log(r.start_s);
  out["end_s"] = round_for_log(r.end_s);
  out["duration_s"] = round_for_log(r.duration_s());
  Json steps = Json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const RunEvent& e = r.steps[i];
    Json s = {{"event", to_string(e.kind)}, {"t_s", round_for_log(r.step_s[i])}};
    if (e.robot) s["robot"] = *e.robot;
    if (!e.name.empty()) s["name"] = e.name;
    if (!e.result.empty()) s["result"] = e.result;
    if (e.previous) s["previous"] = *e.previous;
    steps.push_back(std::move(s));
  }
  out["steps"] = std::move(steps);
  return out;
}

}  // namespace arena
