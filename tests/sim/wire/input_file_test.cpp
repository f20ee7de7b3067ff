// The rule for input files (sim/wire/input_file.h): a regular file, or a link to one, under the
// size limit is read whole; a folder, a device, a link to a device and a file over the limit are
// refused by name before anything is read.
#include "sim/wire/input_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace sim::wire {
namespace {

namespace fs = std::filesystem;

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("stp_arena_input_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(InputFileTest, ARegularFileAndALinkToOneAreReadWhole) {
  const fs::path file = write("a.json", std::string("{}\n\0x", 5));
  fs::create_symlink(file, dir_ / "link.json");
  for (const fs::path& p : {file, dir_ / "link.json"}) {
    std::string text;
    std::string error;
    ASSERT_TRUE(read_input_file(p, text, error)) << error;
    EXPECT_EQ(text, std::string("{}\n\0x", 5));
  }
}

TEST_F(InputFileTest, DevicesFoldersAndLinksToDevicesAreRefusedByName) {
  fs::create_symlink("/dev/zero", dir_ / "zero.json");
  for (const fs::path& p : {fs::path("/dev/zero"), dir_ / "zero.json", fs::path("/dev/null")}) {
    std::string text;
    std::string error;
    EXPECT_FALSE(read_input_file(p, text, error)) << p;
    EXPECT_EQ(error, "is not a regular file (a device, a pipe or a socket)") << p;
  }
  std::string text;
  std::string error;
  EXPECT_FALSE(read_input_file(dir_, text, error));
  EXPECT_EQ(error, "is a directory");
  EXPECT_FALSE(read_input_file(dir_ / "absent.json", text, error));
  EXPECT_EQ(error, "cannot open file");
}

TEST_F(InputFileTest, AFileOverTheLimitIsRefusedWithTheLimit) {
  const fs::path file = write("big.json", std::string(2048, ' '));
  std::string text;
  std::string error;
  EXPECT_TRUE(read_input_file(file, text, error, 2048)) << error;
  EXPECT_FALSE(read_input_file(file, text, error, 2047));
  EXPECT_EQ(error, "is larger than the limit of 2047 bytes");
  EXPECT_EQ(kMaxInputFileBytes, 64u << 20);
}

}  // namespace
}  // namespace sim::wire
