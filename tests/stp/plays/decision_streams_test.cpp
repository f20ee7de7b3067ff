// One random stream per consumer of a team's decisions (stp/plays/decision_streams.h, DESIGN.md
// section 4): a draw added to one stream (one robot's tactic, or play selection) leaves every
// other stream's draws, and so the play engine's choices, unchanged.
#include "stp/plays/decision_streams.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stp/plays/play_engine.h"

namespace stp::plays {
namespace {

const sim::wire::RandomStream kDecisions{42, "yellow/decisions"};

std::vector<std::uint64_t> draws(sim::wire::RandomStream& s, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(s.next_u64());
  return out;
}

TEST(DecisionStreamsTest, ADrawInOneStreamLeavesEveryOtherUnchanged) {
  DecisionStreams plain(kDecisions, 5);
  DecisionStreams extra_tactic(kDecisions, 5);
  DecisionStreams extra_selection(kDecisions, 5);
  extra_tactic.tactic(1).next_u64();
  extra_selection.selection().uniform();

  EXPECT_EQ(draws(extra_tactic.selection(), 8), draws(plain.selection(), 8));
  for (int id : {0, 2, 3, 4}) {
    DecisionStreams fresh(kDecisions, 5);
    EXPECT_EQ(draws(extra_tactic.tactic(id), 8), draws(fresh.tactic(id), 8)) << "robot " << id;
  }
  DecisionStreams fresh(kDecisions, 5);
  for (int id = 0; id < 5; ++id) {
    DecisionStreams again(kDecisions, 5);
    EXPECT_EQ(draws(extra_selection.tactic(id), 8), draws(again.tactic(id), 8)) << "robot " << id;
  }
  EXPECT_NE(draws(extra_tactic.tactic(1), 8), draws(fresh.tactic(1), 8)) << "the one drawn from";
  // No two consumers share a stream.
  DecisionStreams a(kDecisions, 5);
  EXPECT_NE(draws(a.selection(), 1), draws(a.tactic(0), 1));
  EXPECT_NE(draws(a.tactic(0), 1), draws(a.tactic(1), 1));
}

Play parse(const std::string& text) {
  const PlayParse p = parse_play(text, "test.play");
  EXPECT_TRUE(p.play.has_value()) << (p.errors.empty() ? "" : p.errors[0].what());
  return p.play.value_or(Play{});
}

// Three plays that always apply and time out after 0.2 s: the engine selects at random every six
// frames. Returns the names of the plays in the order they ran; `extra` adds a draw to robot 1's
// tactic stream on every frame, as a tactic that samples once more would.
std::vector<std::string> selections(bool extra) {
  Playbook book;
  for (const char* name : {"A", "B", "C"}) {
    book.entries.push_back({1.0,
                            parse(std::string("PLAY ") + name +
                                  "\nAPPLICABLE ball_x_gt -10000\nTIMEOUT 0.2\n"
                                  "ROLE 1\n position {0 0} 0\n none\n"),
                            std::string(name) + ".play"});
  }
  PlayEngineConfig config;
  config.adaptation.rule = RuleKind::kCmdragons;
  PlayEngine engine(book, config);
  world::Belief belief;
  world::OwnRobot r;
  r.id = 1;
  r.seen = true;
  belief.own.push_back(r);
  belief.ball.valid = true;
  belief.ball.seen = true;
  belief.game.run = world::RunState::kRunning;
  world::Predicates predicates;
  DecisionStreams streams(kDecisions, 5);
  const std::vector<int> robots = {1};
  for (int frame = 0; frame < 300; ++frame) {
    belief.time = belief.time + 8;
    predicates.update(belief);
    engine.step(belief, predicates, robots, streams);
    if (extra) streams.tactic(1).next_u64();
  }
  std::vector<std::string> names;
  for (const PlayRecord& p : engine.history()) names.push_back(p.name);
  return names;
}

TEST(DecisionStreamsTest, AnExtraTacticDrawDoesNotShiftAnyLaterPlayChoice) {
  const std::vector<std::string> plain = selections(false);
  ASSERT_GE(plain.size(), 40u);
  EXPECT_NE(std::count(plain.begin(), plain.end(), "A"), static_cast<long>(plain.size()))
      << "the choice is random";
  EXPECT_EQ(selections(true), plain);
}

}  // namespace
}  // namespace stp::plays
