// Tests for the tactic registry (stp/tactics/tactic_registry.h): every declaration is whole
// and makes its own tactic from its defaults, names are unique, and the tactic table of
// docs/play-language.md lists exactly the registry's tactics and aliases, in its order.
#include "stp/tactics/tactic_registry.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace stp::tactics {
namespace {

TEST(TacticRegistryTest, NamesAndAliasesAreUniqueAndFindTheirDeclaration) {
  std::set<std::string_view> seen;
  for (const TacticDeclaration& d : tactic_registry()) {
    EXPECT_TRUE(seen.insert(d.name).second) << d.name;
    EXPECT_EQ(find_tactic(d.name), &d);
    for (std::string_view alias : d.aliases) {
      EXPECT_TRUE(seen.insert(alias).second) << alias;
      EXPECT_EQ(find_tactic(alias), &d);
    }
  }
  EXPECT_EQ(find_tactic("defend_lien"), nullptr);
}

TEST(TacticRegistryTest, EveryDeclarationIsWhole) {
  for (const TacticDeclaration& d : tactic_registry()) {
    EXPECT_NE(d.make, nullptr) << d.name;
    EXPECT_LE(d.required, static_cast<int>(d.kinds.size())) << d.name;
    EXPECT_LE(d.required + d.defaults.size(), d.kinds.size()) << d.name;
  }
}

TEST(TacticRegistryTest, ATacticWithNoRequiredParametersIsMadeFromItsDefaults) {
  for (const TacticDeclaration& d : tactic_registry()) {
    if (d.required > 0) continue;
    TacticSpec spec{std::string(d.name), d.defaults};
    const std::unique_ptr<Tactic> t = make_tactic(spec);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->name(), d.name);
  }
}

TEST(TacticRegistryTest, ASpecThatFitsNoDeclarationMakesStop) {
  EXPECT_EQ(make_tactic({"pass", {}})->name(), "stop");
  EXPECT_EQ(make_tactic({"no_such_tactic", {}})->name(), "stop");
  EXPECT_EQ(make_tactic({"defend_point", {1.0, 2.0}})->name(), "stop");
}

// The backticked names of the first column of the tactic table, row by row.
std::vector<std::string> documented_names() {
  std::ifstream in(std::string(STP_ARENA_SOURCE_DIR) + "/docs/play-language.md");
  std::vector<std::string> names;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.starts_with("| tactic | parameters |")) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (!line.starts_with("|")) break;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::size_t a = first.find('`'); a != std::string::npos; a = first.find('`', a + 1)) {
      const std::size_t b = first.find('`', a + 1);
      names.push_back(first.substr(a + 1, b - a - 1));
      a = b;
    }
  }
  return names;
}

TEST(TacticRegistryTest, ThePlayLanguageDocListsTheRegistryInOrder) {
  std::vector<std::string> expected;
  for (const TacticDeclaration& d : tactic_registry()) {
    expected.emplace_back(d.name);
    for (std::string_view alias : d.aliases) expected.emplace_back(alias);
  }
  EXPECT_EQ(documented_names(), expected);
}

}  // namespace
}  // namespace stp::tactics
