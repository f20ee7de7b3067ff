// A stretch of a match log's frames as columns of integers, the data of the replay page
// (`arena view`, docs/replay-page.md): millimetres, milliradians, ticks, counts and indices into
// the page's string table (replay_strings.h). A frame has one value in each per-frame column;
// a list in a frame (robots, events, a team's plans, ...) has a per-frame count column and one
// value per item in its item columns, items in frame order, so the page finds frame k's items
// by the running sum of the counts. The page stores most columns as differences from the
// previous frame (replay_page.h), which these columns do not: they hold the values.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace arena {

using ReplayColumn = std::vector<std::int32_t>;

// What a team knew and did, per frame (docs/log-format.md, "A perceiving team in a frame line").
struct TeamReplayColumns {
  // Per frame.
  ReplayColumn ball_n;     // 0 or 1: the team believes it knows where the ball is
  ReplayColumn own_n;      // believed own robots
  ReplayColumn opp_n;      // believed opponents
  ReplayColumn plan_n;     // robot reports (a team that acts)
  ReplayColumn play;       // the running play's name, -1 for none
  ReplayColumn weight_n;   // the playbook's weights when they changed in this frame, else 0
  ReplayColumn started_n;  // plays that started
  ReplayColumn ended_n;    // plays that ended
  // Per believed ball.
  ReplayColumn ball_x, ball_y, ball_seen;
  // Per believed own robot.
  ReplayColumn own_id, own_x, own_y, own_theta;
  // Per believed opponent.
  ReplayColumn opp_x, opp_y;
  // Per robot report: kPlanAim and kPlanTarget in flags say whether aim and target are known
  // (they are 0 when not).
  ReplayColumn plan_id, plan_tactic, plan_skill, plan_flags;
  ReplayColumn plan_aim_x, plan_aim_y, plan_target_x, plan_target_y, plan_path_n;
  // Per path way-point (plan_path_n of each report).
  ReplayColumn path_x, path_y;
  // Per weight (thousandths).
  ReplayColumn weight;
  // Per started play: its name and playbook entry; per ended play: its name and result.
  ReplayColumn started_play, started_entry;
  ReplayColumn ended_play, ended_result;
};

inline constexpr std::int32_t kPlanAim = 1;
inline constexpr std::int32_t kPlanTarget = 2;

struct ReplayColumns {
  // Per frame.
  ReplayColumn tick, phase, referee, score_yellow, score_blue, ball_x, ball_y, robot_n, event_n;
  // Per true robot: key = 16 * colour (0 yellow, 1 blue) + id.
  ReplayColumn robot_key, robot_x, robot_y, robot_theta;
  // Per referee event: kind and detail (strings), and the team it favours (0, 1, or -1: none).
  ReplayColumn event_kind, event_team, event_detail;
  std::array<TeamReplayColumns, 2> teams;  // yellow, blue

  std::size_t frames() const { return tick.size(); }
};

// Calls f(name, column, counts) for every column, in the order the page's script lists them
// too (arena/report/replay/replay.js, COLUMNS); team columns are named "yellow.ball_n", ...
// `counts` is the per-frame count column of an item column, nullptr for a per-frame column,
// and &kNoDelta for the path columns, whose items follow each robot report's path_n.
inline const ReplayColumn kNoDelta;

template <class Columns, class F>
void for_each_team_column(Columns& t, F&& f) {
  for (auto [name, column] : {std::pair{"ball_n", &t.ball_n},
                              {"own_n", &t.own_n},
                              {"opp_n", &t.opp_n},
                              {"plan_n", &t.plan_n},
                              {"play", &t.play},
                              {"weight_n", &t.weight_n},
                              {"started_n", &t.started_n},
                              {"ended_n", &t.ended_n}})
    f(name, *column, nullptr);
  f("ball_x", t.ball_x, &t.ball_n), f("ball_y", t.ball_y, &t.ball_n);
  f("ball_seen", t.ball_seen, &t.ball_n);
  f("own_id", t.own_id, &t.own_n), f("own_x", t.own_x, &t.own_n);
  f("own_y", t.own_y, &t.own_n), f("own_theta", t.own_theta, &t.own_n);
  f("opp_x", t.opp_x, &t.opp_n), f("opp_y", t.opp_y, &t.opp_n);
  f("plan_id", t.plan_id, &t.plan_n), f("plan_tactic", t.plan_tactic, &t.plan_n);
  f("plan_skill", t.plan_skill, &t.plan_n), f("plan_flags", t.plan_flags, &t.plan_n);
  f("plan_aim_x", t.plan_aim_x, &t.plan_n), f("plan_aim_y", t.plan_aim_y, &t.plan_n);
  f("plan_target_x", t.plan_target_x, &t.plan_n);
  f("plan_target_y", t.plan_target_y, &t.plan_n);
  f("plan_path_n", t.plan_path_n, &t.plan_n);
  f("path_x", t.path_x, &kNoDelta), f("path_y", t.path_y, &kNoDelta);
  f("weight", t.weight, &t.weight_n);
  f("started_play", t.started_play, &t.started_n);
  f("started_entry", t.started_entry, &t.started_n);
  f("ended_play", t.ended_play, &t.ended_n), f("ended_result", t.ended_result, &t.ended_n);
}

template <class Columns, class F>
void for_each_frame_column(Columns& c, F&& f) {
  for (auto [name, column] : {std::pair{"tick", &c.tick},
                              {"phase", &c.phase},
                              {"referee", &c.referee},
                              {"score_yellow", &c.score_yellow},
                              {"score_blue", &c.score_blue},
                              {"ball_x", &c.ball_x},
                              {"ball_y", &c.ball_y},
                              {"robot_n", &c.robot_n},
                              {"event_n", &c.event_n}})
    f(name, *column, nullptr);
  f("robot_key", c.robot_key, &c.robot_n), f("robot_x", c.robot_x, &c.robot_n);
  f("robot_y", c.robot_y, &c.robot_n), f("robot_theta", c.robot_theta, &c.robot_n);
  f("event_kind", c.event_kind, &c.event_n), f("event_team", c.event_team, &c.event_n);
  f("event_detail", c.event_detail, &c.event_n);
}

}  // namespace arena
