// Every playbook and play shipped in playbooks/ parses (both forms, docs/play-language.md), and
// the CMDragons-style playbooks, paper form and CMDragons'02 dialect, have a play for every game
// state a match goes through (section 5.4: "some play is applicable").
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "stp/plays/playbook.h"

namespace stp::plays {
namespace {

namespace fs = std::filesystem;

fs::path root() {
  return fs::path(STP_ARENA_SOURCE_DIR) / "playbooks";
}

TEST(ShippedPlaybooksTest, EveryPlayAndPlaybookParses) {
  int plays = 0;
  int books = 0;
  for (const auto& e : fs::recursive_directory_iterator(root())) {
    if (e.path().extension() == ".play" || e.path().extension() == ".ply") {
      const PlayParse p = load_play(e.path());
      for (const ParseError& err : p.errors) ADD_FAILURE() << err.what();
      ++plays;
    } else if (e.path().extension() == ".playbook" || e.path().extension() == ".plb") {
      const PlaybookParse p = load_playbook(e.path());
      for (const ParseError& err : p.errors) ADD_FAILURE() << err.what();
      ++books;
    }
  }
  EXPECT_GE(plays, 20);
  EXPECT_GE(books, 5);
}

// Some play's APPLICABLE starts with each of offense, defense and the six restarts.
void expect_every_phase_and_restart(const Playbook& book) {
  std::set<world::PredicateId> first_literals;
  for (const PlaybookEntry& e : book.entries)
    for (const Conjunction& c : e.play.applicable)
      if (!c.empty() && !c.front().negated) first_literals.insert(c.front().call.id);
  using world::PredicateId;
  for (PredicateId id :
       {PredicateId::kOffense, PredicateId::kDefense, PredicateId::kOurKickoff,
        PredicateId::kTheirKickoff, PredicateId::kOurFreekick, PredicateId::kTheirFreekick,
        PredicateId::kOurPenalty, PredicateId::kTheirPenalty})
    EXPECT_TRUE(first_literals.contains(id)) << book.name << ": " << world::predicate_spec(id).name;
}

TEST(ShippedPlaybooksTest, DialectPlaybookCoversEveryRestartAndBothPhases) {
  const PlaybookParse p = load_playbook(root() / "cmdragons02" / "cmdragons02.plb");
  ASSERT_TRUE(p.playbook.has_value());
  expect_every_phase_and_restart(*p.playbook);
  for (const PlaybookEntry& e : p.playbook->entries) EXPECT_TRUE(e.source.ends_with(".ply"));
}

TEST(ShippedPlaybooksTest, CmdragonsPlaybookCoversEveryRestartAndBothPhases) {
  const PlaybookParse p = load_playbook(root() / "cmdragons" / "cmdragons.playbook");
  ASSERT_TRUE(p.playbook.has_value());
  expect_every_phase_and_restart(*p.playbook);
  // Tables 9 and 10's plays are there by name.
  std::set<std::string> names;
  for (const PlaybookEntry& e : p.playbook->entries) names.insert(e.play.name);
  for (const char* n :
       {"o1_deep_stagger", "o1_points_deep", "o2_deflection_deep", "o1_points_deep_deflections"})
    EXPECT_TRUE(names.contains(n)) << n;
}

}  // namespace
}  // namespace stp::plays
