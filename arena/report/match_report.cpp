// The one-screen match result (match_report.h).
#include "arena/report/match_report.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

#include "arena/io/number_format.h"
#include "arena/io/shell_word.h"

namespace arena {

namespace {

std::string goals_line(const MatchSummary& s) {
  std::string line;
  for (const sim::RefereeEvent& e : s.referee_events) {
    if (e.kind != "goal" || !e.team) continue;
    if (!line.empty()) line += ", ";
    line += fixed(s.rate.seconds(e.time), 1) + " s " + std::string(sim::wire::to_string(*e.team));
  }
  return line.empty() ? "none" : line;
}

// "31 plays: 4 succeeded, 12 completed, 13 aborted, 2 failed, 0 running"
std::string results_line(const TeamPlaySummary& p) {
  std::array<int, 4> counts{};
  int open = 0;
  for (const stp::plays::PlayRecord& r : p.history) {
    if (r.result) {
      ++counts[static_cast<std::size_t>(*r.result)];
    } else {
      ++open;
    }
  }
  std::string line = std::to_string(p.history.size()) + " plays (" + p.rule + " weights): ";
  for (std::size_t i = 0; i < counts.size(); ++i) {
    line += std::to_string(counts[i]) + " " +
            stp::plays::to_string(static_cast<stp::plays::PlayResult>(i)) + ", ";
  }
  return line + std::to_string(open) + " unfinished";
}

// The most selected plays, most first (ties by playbook order), up to `n`.
std::string most_selected(const TeamPlaySummary& p, std::size_t n) {
  std::vector<stp::plays::PlayUsage> rows = p.end;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.selections > b.selections; });
  std::string line;
  for (std::size_t i = 0; i < rows.size() && i < n && rows[i].selections > 0; ++i) {
    if (!line.empty()) line += ", ";
    line += rows[i].name + " " + std::to_string(rows[i].selections) + " (w " +
            fixed(rows[i].weight, 2) + ")";
  }
  return line.empty() ? "none selected" : line;
}

const MatchTeam& team_of(const MatchSetup& setup, sim::wire::TeamColour c) {
  return c == sim::wire::TeamColour::kYellow ? setup.yellow : setup.blue;
}

std::string of_text(int part, int whole) {
  return std::to_string(part) + "/" + std::to_string(whole);
}

// "yellow possession 54.1 %, shots 12 (7 on target), saves 3, goals 2+1+0+0 (open play, restart,
// deflection, opponent's own), passes 5/9 completed (4 to the receiver), restarts placed 6/10,
// free kicks taken 5/6, defense-area fouls 1"
std::string quality_line(const GameQuality& q, sim::wire::TeamColour c) {
  const TeamQuality& t = q.of(c);
  return std::string(sim::wire::to_string(c)) + " possession " +
         fixed(q.in_play_s > 0 ? 100 * t.possession_s / q.in_play_s : 0.0, 1) + " %, shots " +
         std::to_string(t.shots) + " (" + std::to_string(t.shots_on_target) +
         " on target), saves " + std::to_string(t.saves) + ", goals " +
         std::to_string(t.goals.open_play) + "+" + std::to_string(t.goals.restart) + "+" +
         std::to_string(t.goals.deflection) + "+" + std::to_string(t.goals.own_goal) +
         " (open play+restart+deflection+own goal), passes " +
         of_text(t.passes.completed, t.passes.tried) + " completed (" +
         std::to_string(t.passes.to_receiver) + " to the receiver), restarts placed " +
         of_text(t.restarts.placed, t.restarts.prepared) + ", free kicks taken " +
         of_text(t.restarts.free_kicks_taken, t.restarts.free_kicks) + ", defense-area fouls " +
         std::to_string(t.defense_area_fouls) + "\n";
}

}  // namespace

std::string match_result_text(const MatchSetup& setup, const MatchSummary& s,
                              const std::filesystem::path& out_dir) {
  std::string out;
  out += "match     " + setup.yellow.name + " (yellow) vs " + setup.blue.name + " (blue), seed " +
         std::to_string(s.seed) + ", two halves of " +
         fixed(setup.config.world.referee.half_duration_s, 0) + " s\n";
  out += "score     yellow " + std::to_string(s.score.yellow) + " : " +
         std::to_string(s.score.blue) + " blue\n";
  out += "goals     " + goals_line(s) + "\n";
  for (const TeamPlaySummary& p : s.plays) {
    const std::string colour(sim::wire::to_string(p.team));
    out +=
        "plays     " + colour + " " + team_of(setup, p.team).name + ": " + results_line(p) + "\n";
    out += "          most selected: " + most_selected(p, 4) + "\n";
  }
  const GameQuality& q = s.quality;
  out += "quality   " + quality_line(q, sim::wire::TeamColour::kYellow);
  out += "          " + quality_line(q, sim::wire::TeamColour::kBlue);
  out += "          stuck-ball free kicks " + std::to_string(q.stuck_at_wall) + " at a wall, " +
         std::to_string(q.stuck_between_robots) + " between robots; kickoffs and penalties " +
         of_text(q.ready_placed, q.ready_restarts) + " with every robot placed; in play " +
         fixed(q.in_play_s, 0) + " s of " + fixed(q.game_time_s, 0) + " s\n";
  for (const PerceptionReport& r : s.perception) {
    // No samples (a camera that drops every frame) must not read as a perfect 0.0 mm.
    const auto mm = [](const ErrorStats& e) {
      return e.count > 0 ? fixed(e.rms() * 1000, 1) + " mm" : std::string("no samples");
    };
    const std::string ball = r.ball_seen_m.count > 0
                                 ? mm(r.ball_seen_m) + " RMS (median " +
                                       fixed(r.ball_seen_m.percentile(0.5) * 1000, 1) + ", 95 % " +
                                       fixed(r.ball_seen_m.percentile(0.95) * 1000, 1) + ")"
                                 : mm(r.ball_seen_m);
    out += "seeing    " + std::string(sim::wire::to_string(r.team)) + " ball " + ball +
           " while seen (" + fixed(r.ball_seen_fraction() * 100, 1) + " % of frames), own robots " +
           mm(r.own_position_m) + ", opponents " + mm(r.opponent_position_m) + "\n";
  }
  out += "time      " + fixed(s.rate.seconds(s.ticks), 1) + " s simulated in " +
         fixed(s.wall_time_s, 1) + " s wall: " + fixed(s.speed_factor(), 2) + "x real time\n";
  out += "digest    " + s.log_digest + "\n";
  out += "out       " + out_dir.string() + " (" + s.log_file +
         "; summary.json with Tables 9 and 10 under \"plays\")\n";
  out += "report    " + (out_dir / "report.html").string() + "\n";
  out += "view      " + (out_dir / "view.html").string() + " (the replay page)\n";
  return out;
}

std::string match_replay_command(const MatchSetup& setup, std::uint64_t seed,
                                 const std::filesystem::path& config) {
  return "arena match --yellow " + shell_word(setup.yellow.setup.source) + " --blue " +
         shell_word(setup.blue.setup.source) + " --config " + shell_word(config.string()) +
         " --seed " + std::to_string(seed);
}

}  // namespace arena
