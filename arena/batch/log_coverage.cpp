// Playbook coverage over logged matches; see log_coverage.h.
#include "arena/batch/log_coverage.h"

#include <algorithm>
#include <array>
#include <optional>

#include "arena/io/config_json.h"
#include "arena/io/line_limit.h"
#include "arena/log/log_input.h"
#include "sim/wire/referee_command.h"
#include "stp/plays/play_executor.h"
#include "stp/world/game_state.h"
#include "stp/world/team_frame.h"
#include "stp/world/world_model.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

std::optional<RefereeSituation> situation_of(const stp::world::GameState& g) {
  using stp::world::Restart;
  using stp::world::RunState;
  if (g.run == RunState::kHalted || g.half_time || g.timeout) return std::nullopt;  // a break
  if (g.run == RunState::kRunning) return RefereeSituation::kRunning;
  if (!g.restart_pending()) return RefereeSituation::kStopped;
  const bool ours = g.restart_ours;
  switch (g.restart) {
    case Restart::kKickoff:
      return ours ? RefereeSituation::kOurKickoff : RefereeSituation::kTheirKickoff;
    case Restart::kDirectFreeKick:
      return ours ? RefereeSituation::kOurFreeKick : RefereeSituation::kTheirFreeKick;
    case Restart::kIndirectFreeKick:
      return ours ? RefereeSituation::kOurIndirect : RefereeSituation::kTheirIndirect;
    case Restart::kPenalty:
      return ours ? RefereeSituation::kOurPenalty : RefereeSituation::kTheirPenalty;
    case Restart::kNone:
      break;
  }
  return RefereeSituation::kStopped;
}

// One side of one log: its frame, game state and predicates, frame after frame.
struct Side {
  TeamColour colour;
  stp::world::TeamFrame frame;
  stp::world::GameStateTracker game;
  stp::world::Predicates predicates;
};

stp::world::Belief side_belief(const Json& line, Side& side, const sim::wire::FieldGeometry& field,
                               sim::wire::Time now) {
  stp::world::Belief b;
  b.time = now;
  b.field = field;
  b.goalie_id = 0;
  const Json& ball = line.at("ball");
  b.ball.valid = b.ball.seen = true;
  b.ball.pos_m = side.frame.to_team({ball.at("x").get<double>(), ball.at("y").get<double>()});
  b.ball.vel_mps = side.frame.to_team({ball.at("vx").get<double>(), ball.at("vy").get<double>()});
  for (const Json& r : line.at("robots")) {
    const Vec2 pos = side.frame.to_team({r.at("x").get<double>(), r.at("y").get<double>()});
    const Vec2 vel = side.frame.to_team({r.at("vx").get<double>(), r.at("vy").get<double>()});
    const int id = r.at("id").get<int>();
    if (r.at("team").get<std::string>() == sim::wire::to_string(side.colour)) {
      b.own.push_back(seen_own_robot(id, pos, vel));
    } else {
      b.opponents.push_back(seen_opponent(id, pos, vel));
    }
  }
  side.game.on_ball(b.ball.pos_m, now);
  b.game = side.game.state();
  b.proximity = stp::world::ball_proximity(b);
  return b;
}

BallOwner owner_of(const stp::world::Predicates& p) {
  using stp::world::PredicateId;
  if (p.value(PredicateId::kOurBall)) return BallOwner::kOurs;
  if (p.value(PredicateId::kTheirBall)) return BallOwner::kTheirs;
  return BallOwner::kLoose;
}

void add_log(const std::filesystem::path& path, const stp::plays::Playbook& playbook,
             const CoverageConfig& config, LogCoverage& out) {
  LogInput in(path);
  if (!in) throw InputError(path.string() + ": cannot be read");
  std::string text;
  int line_no = 0;
  sim::WorldConfig world;
  world.field = config.field;
  std::vector<Side> sides;
  double frame_s = 1.0 / 30;
  while (read_line(in, text, path.string(), line_no + 1)) {
    ++line_no;
    const std::string where = path.string() + ":" + std::to_string(line_no);
    Json line;
    try {
      line = Json::parse(text);
      if (line_no == 1) {
        if (line.value("format", "") != "stp-arena-log")
          throw InputError(where + ": not an stp-arena-log header");
        Json config_json = line.at("config");
        config_json.erase("perception");  // the arena's, not the world's (io/perception_config)
        JsonReader reader(config_json, path.string(), "config");
        from_json(reader, world);
        frame_s = 1.0 / world.camera.frame_hz;
        for (TeamColour c : sim::wire::kBothTeams) {
          stp::world::Predicates predicates(config.predicates);
          stp::plays::watch_predicates(playbook, predicates);
          sides.push_back(
              {c, stp::world::TeamFrame::first_half(c),
               stp::world::GameStateTracker(
                   c, {}, world.field.half_length() - world.field.penalty_mark_distance_m),
               predicates});
        }
        continue;
      }
      const sim::wire::Time now{line.at("tick").get<std::int64_t>()};
      for (Side& side : sides) {
        for (const Json& ch : line.value("delivered", Json::array())) {
          const std::string s = ch.get<std::string>();
          const auto command =
              s.size() == 1 ? sim::wire::referee_command_from_char(s[0]) : std::nullopt;
          if (!command) throw InputError(where + ": delivered: not a RefBox character: " + s);
          side.frame.on_referee(*command);
          side.game.on_referee(*command, now);
        }
        const stp::world::Belief b = side_belief(line, side, world.field, now);
        side.predicates.update(b);
        const std::optional<RefereeSituation> situation = situation_of(b.game);
        if (!situation) continue;
        int count = 0;
        for (std::size_t j = 0; j < playbook.entries.size(); ++j) {
          if (!stp::plays::applicable(playbook.entries[j].play, side.predicates)) continue;
          ++out.frames_per_play[j];
          ++count;
        }
        const std::size_t k = static_cast<std::size_t>(*situation) * kBallOwners +
                              static_cast<std::size_t>(owner_of(side.predicates));
        ++out.frames;
        ++out.situation_frames[k];
        out.seconds += frame_s;
        if (count == 0) {
          ++out.holes;
          ++out.situation_holes[k];
        }
        if (count > out.many) ++out.crowded;
      }
    } catch (const Json::exception& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (line_no == 0) throw InputError(path.string() + ": empty log");
  ++out.logs;
}

std::vector<std::filesystem::path> log_files(const std::filesystem::path& p) {
  if (!std::filesystem::is_directory(p)) return {p};
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(p))
    if (e.is_regular_file() &&
        (e.path().filename() == "log.jsonl" || e.path().filename() == "log.jsonl.zst"))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InputError(p.string() + ": no log.jsonl or log.jsonl.zst in this folder");
  return out;
}

}  // namespace

Result<LogCoverage> log_coverage(const stp::plays::Playbook& playbook,
                                 const std::vector<std::filesystem::path>& logs,
                                 const CoverageConfig& config) {
  LogCoverage out;
  for (const stp::plays::PlaybookEntry& e : playbook.entries) out.plays.push_back(e.play.name);
  out.many = config.many > 0 ? config.many : (static_cast<int>(out.plays.size()) + 1) / 2;
  out.frames_per_play.assign(out.plays.size(), 0);
  out.situation_frames.assign(kRefereeSituations * kBallOwners, 0);
  out.situation_holes.assign(kRefereeSituations * kBallOwners, 0);
  try {
    for (const std::filesystem::path& p : logs)
      for (const std::filesystem::path& f : log_files(p)) add_log(f, playbook, config, out);
  } catch (const InputError& e) {
    return e;
  }
  return out;
}

Json to_json(const LogCoverage& c) {
  Json j;
  j["logs"] = c.logs;
  j["frames"] = c.frames;
  j["seconds"] = c.seconds;
  j["holes"] = c.holes;
  j["hole_share"] = c.frames > 0 ? static_cast<double>(c.holes) / c.frames : 0.0;
  j["many"] = c.many;
  j["crowded"] = c.crowded;
  Json plays = Json::array(), never = Json::array();
  for (std::size_t i = 0; i < c.plays.size(); ++i) {
    plays.push_back(
        {{"play", c.plays[i]},
         {"frames", c.frames_per_play[i]},
         {"share", c.frames > 0 ? static_cast<double>(c.frames_per_play[i]) / c.frames : 0.0}});
    if (c.frames_per_play[i] == 0) never.push_back(c.plays[i]);
  }
  j["plays"] = plays;
  j["never_applicable"] = never;
  Json situations = Json::array();
  for (int r = 0; r < kRefereeSituations; ++r)
    for (int o = 0; o < kBallOwners; ++o) {
      const std::size_t k = static_cast<std::size_t>(r * kBallOwners + o);
      if (c.situation_frames[k] == 0) continue;
      situations.push_back({{"referee", to_string(static_cast<RefereeSituation>(r))},
                            {"ball", to_string(static_cast<BallOwner>(o))},
                            {"frames", c.situation_frames[k]},
                            {"holes", c.situation_holes[k]}});
    }
  j["situations"] = situations;
  return j;
}

}  // namespace arena
