// A JUnit XML summary of a batch command (`--junit FILE`), the format CI
// systems (GitLab, Jenkins, GitHub test reporters) read: one <testsuite> whose <testcase>s are
// the matches of a tournament, or the verdicts of an A/B comparison; a failed case carries a
// <failure> with its message. Written through a temporary file and a rename.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace arena {

struct JunitCase {
  std::string classname;  // e.g. "tournament.default", "ab.wall"
  std::string name;       // e.g. "cmdragons|wall|seed=1"
  double time_s = 0.0;
  std::optional<std::string> failure;  // the message of a failed case
  std::string output;                  // <system-out>: the result in words
};

std::string junit_xml(const std::string& suite, const std::vector<JunitCase>& cases);
// Writes the XML to `path`; why not, when it cannot be written (arena/io/replace_file.h: only a
// regular file or nothing is replaced).
std::optional<std::string> write_junit(const std::filesystem::path& path, const std::string& suite,
                                       const std::vector<JunitCase>& cases);

}  // namespace arena
