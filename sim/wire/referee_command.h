// The 2003-04 RefBox serial protocol: one character per command (paper, section 2.1; the
// ssl-refbox program). Lower case commands name the yellow team, upper case the blue team.
#pragma once

#include <optional>
#include <string_view>

#include "sim/wire/team_colour.h"

namespace sim::wire {

enum class RefereeCommand : char {
  kHalt = 'H',
  kStop = 'S',
  kForceStart = 's',
  kReady = ' ',
  kFirstHalf = '1',
  kHalfTime = 'h',
  kSecondHalf = '2',
  kKickoffYellow = 'k',
  kKickoffBlue = 'K',
  kDirectFreeYellow = 'f',
  kDirectFreeBlue = 'F',
  kIndirectFreeYellow = 'i',
  kIndirectFreeBlue = 'I',
  kPenaltyYellow = 'p',
  kPenaltyBlue = 'P',
  kGoalYellow = 'g',
  kGoalBlue = 'G',
  kTimeoutYellow = 't',
  kTimeoutBlue = 'T',
  kTimeoutEnd = 'z',
  kCancel = 'c',
  kYellowCardYellow = 'y',
  kYellowCardBlue = 'Y',
  kRedCardYellow = 'r',
  kRedCardBlue = 'R',
};

constexpr char to_char(RefereeCommand c) {
  return static_cast<char>(c);
}

// The command for a RefBox character, or nothing for a character the protocol does not have.
constexpr std::optional<RefereeCommand> referee_command_from_char(char ch) {
  switch (ch) {
    case 'H':
    case 'S':
    case 's':
    case ' ':
    case '1':
    case 'h':
    case '2':
    case 'k':
    case 'K':
    case 'f':
    case 'F':
    case 'i':
    case 'I':
    case 'p':
    case 'P':
    case 'g':
    case 'G':
    case 't':
    case 'T':
    case 'z':
    case 'c':
    case 'y':
    case 'Y':
    case 'r':
    case 'R':
      return static_cast<RefereeCommand>(ch);
    default:
      return std::nullopt;
  }
}

// The team a command is addressed to, for the team-specific commands.
constexpr std::optional<TeamColour> team_of(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::kKickoffYellow:
    case RefereeCommand::kDirectFreeYellow:
    case RefereeCommand::kIndirectFreeYellow:
    case RefereeCommand::kPenaltyYellow:
    case RefereeCommand::kGoalYellow:
    case RefereeCommand::kTimeoutYellow:
    case RefereeCommand::kYellowCardYellow:
    case RefereeCommand::kRedCardYellow:
      return TeamColour::kYellow;
    case RefereeCommand::kKickoffBlue:
    case RefereeCommand::kDirectFreeBlue:
    case RefereeCommand::kIndirectFreeBlue:
    case RefereeCommand::kPenaltyBlue:
    case RefereeCommand::kGoalBlue:
    case RefereeCommand::kTimeoutBlue:
    case RefereeCommand::kYellowCardBlue:
    case RefereeCommand::kRedCardBlue:
      return TeamColour::kBlue;
    default:
      return std::nullopt;
  }
}

// The team-specific commands, built from a kind and a team.
constexpr RefereeCommand kickoff_for(TeamColour t) {
  return t == TeamColour::kYellow ? RefereeCommand::kKickoffYellow : RefereeCommand::kKickoffBlue;
}
constexpr RefereeCommand direct_free_kick_for(TeamColour t) {
  return t == TeamColour::kYellow ? RefereeCommand::kDirectFreeYellow
                                  : RefereeCommand::kDirectFreeBlue;
}
constexpr RefereeCommand penalty_for(TeamColour t) {
  return t == TeamColour::kYellow ? RefereeCommand::kPenaltyYellow : RefereeCommand::kPenaltyBlue;
}
constexpr RefereeCommand goal_for(TeamColour t) {
  return t == TeamColour::kYellow ? RefereeCommand::kGoalYellow : RefereeCommand::kGoalBlue;
}

constexpr std::string_view describe(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::kHalt:
      return "halt";
    case RefereeCommand::kStop:
      return "stop";
    case RefereeCommand::kForceStart:
      return "force start";
    case RefereeCommand::kReady:
      return "ready";
    case RefereeCommand::kFirstHalf:
      return "first half";
    case RefereeCommand::kHalfTime:
      return "half time";
    case RefereeCommand::kSecondHalf:
      return "second half";
    case RefereeCommand::kKickoffYellow:
      return "kickoff yellow";
    case RefereeCommand::kKickoffBlue:
      return "kickoff blue";
    case RefereeCommand::kDirectFreeYellow:
      return "direct free kick yellow";
    case RefereeCommand::kDirectFreeBlue:
      return "direct free kick blue";
    case RefereeCommand::kIndirectFreeYellow:
      return "indirect free kick yellow";
    case RefereeCommand::kIndirectFreeBlue:
      return "indirect free kick blue";
    case RefereeCommand::kPenaltyYellow:
      return "penalty yellow";
    case RefereeCommand::kPenaltyBlue:
      return "penalty blue";
    case RefereeCommand::kGoalYellow:
      return "goal yellow";
    case RefereeCommand::kGoalBlue:
      return "goal blue";
    case RefereeCommand::kTimeoutYellow:
      return "timeout yellow";
    case RefereeCommand::kTimeoutBlue:
      return "timeout blue";
    case RefereeCommand::kTimeoutEnd:
      return "timeout end";
    case RefereeCommand::kCancel:
      return "cancel";
    case RefereeCommand::kYellowCardYellow:
      return "yellow card yellow";
    case RefereeCommand::kYellowCardBlue:
      return "yellow card blue";
    case RefereeCommand::kRedCardYellow:
      return "red card yellow";
    case RefereeCommand::kRedCardBlue:
      return "red card blue";
  }
  return "unknown";
}

}  // namespace sim::wire
