// RefBox characters to Referee messages; see ssl_referee.h and docs/ssl-export.md.
#include "arena/ssl/ssl_referee.h"

#include <cmath>

namespace arena::ssl {

namespace {

using sim::wire::RefereeCommand;
using sim::wire::TeamColour;

// The current rules' allowance (the arena's referee counts no timeouts): four timeouts and five
// minutes in all per team.
constexpr unsigned kTimeouts = 4;
constexpr std::uint32_t kTimeoutTimeUs = 300'000'000;

void init_team(Referee::TeamInfo& info, const std::string& name, int goalie) {
  info.set_name(name);
  info.set_score(0);
  info.set_red_cards(0);
  info.set_yellow_cards(0);
  info.set_timeouts(kTimeouts);
  info.set_timeout_time(kTimeoutTimeUs);
  info.set_goalkeeper(static_cast<unsigned>(goalie));
}

bool clock_runs(const std::string& phase) {
  return phase == "stopped" || phase == "kickoff" || phase == "penalty" ||
         phase == "restart_ready" || phase == "running";
}

std::int64_t us(double s) {
  return std::llround(s * 1e6);
}

}  // namespace

std::optional<Referee::Command> command_of(char refbox) {
  const auto c = sim::wire::referee_command_from_char(refbox);
  if (!c) return std::nullopt;
  switch (*c) {
    case RefereeCommand::kHalt:
    case RefereeCommand::kHalfTime:
      return Referee::HALT;
    case RefereeCommand::kStop:
    case RefereeCommand::kTimeoutEnd:
      return Referee::STOP;
    case RefereeCommand::kForceStart:
      return Referee::FORCE_START;
    case RefereeCommand::kReady:
      return Referee::NORMAL_START;
    case RefereeCommand::kKickoffYellow:
      return Referee::PREPARE_KICKOFF_YELLOW;
    case RefereeCommand::kKickoffBlue:
      return Referee::PREPARE_KICKOFF_BLUE;
    case RefereeCommand::kPenaltyYellow:
      return Referee::PREPARE_PENALTY_YELLOW;
    case RefereeCommand::kPenaltyBlue:
      return Referee::PREPARE_PENALTY_BLUE;
    case RefereeCommand::kDirectFreeYellow:
      return Referee::DIRECT_FREE_YELLOW;
    case RefereeCommand::kDirectFreeBlue:
      return Referee::DIRECT_FREE_BLUE;
    case RefereeCommand::kIndirectFreeYellow:
      return Referee::INDIRECT_FREE_YELLOW;
    case RefereeCommand::kIndirectFreeBlue:
      return Referee::INDIRECT_FREE_BLUE;
    case RefereeCommand::kTimeoutYellow:
      return Referee::TIMEOUT_YELLOW;
    case RefereeCommand::kTimeoutBlue:
      return Referee::TIMEOUT_BLUE;
    case RefereeCommand::kGoalYellow:
      return Referee::GOAL_YELLOW;
    case RefereeCommand::kGoalBlue:
      return Referee::GOAL_BLUE;
    default:
      return std::nullopt;  // '1', '2', cancel and the cards change no command
  }
}

RefereeTranslator::RefereeTranslator(const LogStreamHeader& header)
    : half_duration_s_(header.config.referee.half_duration_s),
      break_s_(header.config.referee.half_time_break_s) {
  message_.set_packet_timestamp(0);
  message_.set_stage(Referee::NORMAL_FIRST_HALF_PRE);
  message_.set_command(Referee::HALT);
  message_.set_command_counter(0);
  message_.set_command_timestamp(0);
  init_team(*message_.mutable_yellow(), header.teams[0], header.config.referee.goalie_id_yellow);
  init_team(*message_.mutable_blue(), header.teams[1], header.config.referee.goalie_id_blue);
  // In the first half yellow defends -x (docs/log-format.md), so blue's goal is at +x.
  message_.set_blue_team_on_positive_half(true);
}

void RefereeTranslator::advance(const LogFrameLine& line) {
  const double dt = line.t_s - last_t_s_;
  const Referee::Stage stage = message_.stage();
  if (stage == Referee::NORMAL_HALF_TIME || clock_runs(last_phase_)) stage_elapsed_s_ += dt;
  if (last_phase_ == "timeout" && in_timeout_) {
    Referee::TeamInfo& info =
        *in_timeout_ == TeamColour::kYellow ? *message_.mutable_yellow() : *message_.mutable_blue();
    const std::int64_t left = static_cast<std::int64_t>(info.timeout_time()) - us(dt);
    info.set_timeout_time(static_cast<std::uint32_t>(std::max<std::int64_t>(0, left)));
  }
  last_t_s_ = line.t_s;
  last_phase_ = line.phase;
  message_.mutable_yellow()->set_score(static_cast<unsigned>(line.score.yellow));
  message_.mutable_blue()->set_score(static_cast<unsigned>(line.score.blue));
  if (line.phase == "ended" && !ended_) {
    ended_ = true;
    message_.set_stage(Referee::POST_GAME);
  }
}

bool RefereeTranslator::deliver(char refbox, std::int64_t time_us) {
  const auto c = sim::wire::referee_command_from_char(refbox);
  if (!c) return false;
  const std::optional<TeamColour> team = sim::wire::team_of(*c);
  Referee::TeamInfo* info = nullptr;
  if (team)
    info = *team == TeamColour::kYellow ? message_.mutable_yellow() : message_.mutable_blue();
  const Referee::Stage stage = message_.stage();
  switch (*c) {
    case RefereeCommand::kFirstHalf:
      message_.set_stage(Referee::NORMAL_FIRST_HALF_PRE);
      stage_elapsed_s_ = 0.0;
      return true;
    case RefereeCommand::kHalfTime:
      message_.set_stage(Referee::NORMAL_HALF_TIME);
      stage_elapsed_s_ = 0.0;
      break;
    case RefereeCommand::kSecondHalf:
      message_.set_stage(Referee::NORMAL_SECOND_HALF_PRE);
      message_.set_blue_team_on_positive_half(!message_.blue_team_on_positive_half());
      stage_elapsed_s_ = 0.0;
      return true;
    case RefereeCommand::kReady:
    case RefereeCommand::kForceStart:
      // Play starts the half (a scenario that starts running starts with a force start).
      if (stage == Referee::NORMAL_FIRST_HALF_PRE) message_.set_stage(Referee::NORMAL_FIRST_HALF);
      if (stage == Referee::NORMAL_SECOND_HALF_PRE) message_.set_stage(Referee::NORMAL_SECOND_HALF);
      break;
    case RefereeCommand::kTimeoutYellow:
    case RefereeCommand::kTimeoutBlue:
      if (info->timeouts() > 0) info->set_timeouts(info->timeouts() - 1);
      in_timeout_ = team;
      break;
    case RefereeCommand::kYellowCardYellow:
    case RefereeCommand::kYellowCardBlue:
      info->set_yellow_cards(info->yellow_cards() + 1);
      return true;
    case RefereeCommand::kRedCardYellow:
    case RefereeCommand::kRedCardBlue:
      info->set_red_cards(info->red_cards() + 1);
      return true;
    default:
      break;
  }
  const auto command = command_of(refbox);
  if (!command) return false;
  message_.set_command(*command);
  message_.set_command_counter(message_.command_counter() + 1);
  message_.set_command_timestamp(static_cast<std::uint64_t>(time_us));
  return true;
}

const Referee& RefereeTranslator::message(std::int64_t time_us) {
  message_.set_packet_timestamp(static_cast<std::uint64_t>(time_us));
  switch (message_.stage()) {
    case Referee::NORMAL_FIRST_HALF:
    case Referee::NORMAL_SECOND_HALF:
      message_.set_stage_time_left(us(half_duration_s_ - stage_elapsed_s_));
      break;
    case Referee::NORMAL_HALF_TIME:
      message_.set_stage_time_left(us(break_s_ - stage_elapsed_s_));
      break;
    default:
      message_.clear_stage_time_left();
      break;
  }
  return message_;
}

}  // namespace arena::ssl
