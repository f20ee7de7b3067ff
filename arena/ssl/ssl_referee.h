// The SSL game controller's Referee message from a 2004 match log: the RefBox characters the
// teams were given (a frame line's "delivered") become commands, each with the next command
// counter and its time as command timestamp; the stage follows the halves ('1', 'h', '2', the
// start of play, the end of the match); the score is the frame line's; the team info holds what
// 2004 had: the name, the score, yellow and red cards, timeouts, the goalkeeper's id. The full
// mapping, and what is left out, is in docs/ssl-export.md.
//
// Times are microseconds from the start of the match (a 2004 log has no wall-clock time).
#pragma once

#include <cstdint>
#include <optional>

#include "arena/log/log_stream.h"
#include "ssl_gc_referee_message.pb.h"

namespace arena::ssl {

// The command a RefBox character gives, or nothing for one that changes no command ('1', '2',
// cancel, cards).
std::optional<Referee::Command> command_of(char refbox);

class RefereeTranslator {
 public:
  explicit RefereeTranslator(const LogStreamHeader& header);

  // A frame line's state: the stage clock runs from the previous line while the referee's
  // clock ran (sim::Referee::clock_runs: stopped, kickoff, penalty, restart ready, running), the
  // score is taken, and a match that ended enters POST_GAME.
  void advance(const LogFrameLine& line);
  // One delivered RefBox character at `time_us`; true when the message changed.
  bool deliver(char refbox, std::int64_t time_us);
  // The message as sent at `time_us`.
  const Referee& message(std::int64_t time_us);

 private:
  Referee message_;
  double half_duration_s_;
  double break_s_;
  double stage_elapsed_s_ = 0.0;
  double last_t_s_ = 0.0;
  std::string last_phase_;
  std::optional<sim::wire::TeamColour> in_timeout_;
  bool ended_ = false;
};

}  // namespace arena::ssl
