// Outputs renamed into place (arena/io/replace_file.h, arena/batch/junit.h) replace only a
// regular file or nothing: a device, a symbolic link or a folder is refused and left as it was.
#include "arena/io/replace_file.h"

#include <gtest/gtest.h>

#include "arena/batch/junit.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::TempDir;
namespace fs = std::filesystem;

TEST(ReplaceFileTest, OnlyARegularFileOrNothingMayBeReplaced) {
  const TempDir dir;
  const fs::path file = dir.write("a.xml", "old");
  EXPECT_FALSE(replace_problem(file));
  EXPECT_FALSE(replace_problem(dir.path() / "absent.xml"));
  EXPECT_PRED2(contains, replace_problem("/dev/null").value_or(""), "is not a regular file");
  fs::create_symlink(file, dir.path() / "link.xml");
  EXPECT_PRED2(contains, replace_problem(dir.path() / "link.xml").value_or(""),
               "is a symbolic link");
  EXPECT_PRED2(contains, replace_problem(dir.path()).value_or(""), "is a directory");
}

TEST(ReplaceFileTest, JunitRefusesALinkAndLeavesItAndItsTarget) {
  const TempDir dir;
  const fs::path target = dir.write("target.xml", "keep");
  const fs::path link = dir.path() / "link.xml";
  fs::create_symlink(target, link);
  const std::optional<std::string> why = write_junit(link, "suite", {});
  ASSERT_TRUE(why);
  EXPECT_PRED2(contains, *why, "must be a regular file or absent");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(arena::testing::read_file(target), "keep");
  EXPECT_FALSE(fs::exists(dir.path() / "link.xml.tmp"));
  EXPECT_TRUE(write_junit("/dev/null", "suite", {}));  // refused: /dev/null stays a device
  EXPECT_FALSE(write_junit(dir.path() / "new.xml", "suite", {}));
  EXPECT_PRED2(contains, arena::testing::read_file(dir.path() / "new.xml"), "<testsuites>");
}

}  // namespace
}  // namespace arena
