// `arena frame` and the perception inputs of the CLI: a PNG of what a
// team's camera sees at t, with and without the vision overlay (signature, IHDR 640 x 480, the
// pixels inflated with zlib and unfiltered, every chunk's CRC), and exit code 2 with a message
// naming the flag, file or key for bad input. Runs the real binary (STP_ARENA_BINARY), like
// cli_test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <zlib.h>

#include "arena/report/team_view.h"
#include "perception_fixture.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::TempDir;

using arena::testing::Outcome;
using arena::testing::quoted;
using arena::testing::run_arena;

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

struct Png {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // filter bytes removed
  std::size_t file_bytes = 0;
};

// Reads the PNG that arena writes: IHDR, the IDAT chunks (their data one zlib stream, inflated
// by zlib), IEND; every chunk's CRC-32 checked.
Png decode(const std::string& file) {
  Png png;
  EXPECT_EQ(file.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << "PNG signature";
  EXPECT_EQ(file.substr(12, 4), "IHDR");
  png.width = be32(file, 16);
  png.height = be32(file, 20);
  EXPECT_EQ(file[24], 8) << "bit depth";
  EXPECT_EQ(file[25], 2) << "RGB";
  std::string z;
  bool ended = false;
  for (std::size_t at = 8; at + 12 <= file.size() && !ended;) {
    const std::size_t length = be32(file, at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + length > file.size()) break;
    const auto* body = reinterpret_cast<const Bytef*>(file.data() + at + 4);
    EXPECT_EQ(crc32(0, body, static_cast<uInt>(length + 4)), be32(file, at + 8 + length))
        << type << " CRC";
    if (type == "IDAT") z += file.substr(at + 8, length);
    ended = type == "IEND";
    at += 12 + length;
  }
  EXPECT_TRUE(ended) << "IEND";
  const std::size_t row = png.width * 3;
  std::vector<std::uint8_t> raw(png.height * (row + 1));
  uLongf size = static_cast<uLongf>(raw.size());
  EXPECT_EQ(uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(z.data()),
                       static_cast<uLong>(z.size())),
            Z_OK)
      << "one zlib stream of exactly height * (1 + width * 3) bytes";
  EXPECT_EQ(size, raw.size());
  for (std::size_t y = 0; y < png.height; ++y) {
    EXPECT_EQ(raw[y * (row + 1)], 1) << "filter type Sub in row " << y;
    const std::uint8_t* line = &raw[y * (row + 1) + 1];
    for (std::size_t i = 0; i < row; ++i) {
      const std::uint8_t left = i >= 3 ? png.rgb[png.rgb.size() - 3] : 0;
      png.rgb.push_back(static_cast<std::uint8_t>(line[i] + left));
    }
  }
  png.file_bytes = file.size();
  return png;
}

std::filesystem::path shipped(const char* name) {
  return std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / name;
}

TEST(PerceptionFrameTest, WritesTheCameraImageWithAndWithoutOverlay) {
  const TempDir dir;
  const auto plain_png = dir.path() / "plain.png";
  const auto overlay_png = dir.path() / "overlay.png";
  const std::string common =
      "frame " + quoted(shipped("perception_moving.json")) + " --t 1.0 --team yellow";
  const Outcome plain = run_arena(common + " --out " + quoted(plain_png));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_PRED2(contains, plain.output, "640 x 480 PNG");
  const Outcome overlay = run_arena(common + " --overlay --out " + quoted(overlay_png));
  ASSERT_EQ(overlay.exit_code, 0) << overlay.output;

  const Png a = decode(arena::testing::read_file(plain_png));
  const Png b = decode(arena::testing::read_file(overlay_png));
  EXPECT_EQ(a.width, 640u);
  EXPECT_EQ(a.height, 480u);
  EXPECT_EQ(b.width, 640u);
  EXPECT_EQ(b.height, 480u);
  ASSERT_EQ(a.rgb.size(), 640u * 480u * 3u);
  ASSERT_EQ(b.rgb.size(), a.rgb.size());
  // Filtered and deflated: the raw rows are 922 kB, this camera image about 540 kB.
  EXPECT_LT(a.file_bytes, 640u * 480u * 3u * 2u / 3u);
  // The idle team's camera is in the same state in both runs: only the overlay differs.
  std::size_t changed = 0, magenta = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    if (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2])
      ++changed;
    if (b.rgb[i] == 255 && b.rgb[i + 1] == 0 && b.rgb[i + 2] == 255) ++magenta;
  }
  EXPECT_GT(changed, 500u) << "boxes, crosses, headings and ids";
  EXPECT_LT(changed, a.rgb.size() / 3 / 10);
  EXPECT_GT(magenta, 20u) << "the circle around the ball";
}

TEST(PerceptionFrameTest, TeamWithoutProgramCalibratesForTheOverlay) {
  const Scenario s = arena::testing::shipped_scenario("ball_roll");
  ASSERT_FALSE(s.teams.blue.has_team());
  const Result<RgbImage> image = render_team_view(s, 1, {0.5, sim::wire::TeamColour::kBlue, true});
  ASSERT_TRUE(image.ok()) << image.error().what();
  EXPECT_EQ(image.value().width, 640);
  EXPECT_EQ(image.value().height, 480);
  const Result<RgbImage> late = render_team_view(s, 1, {99, sim::wire::TeamColour::kBlue, false});
  ASSERT_FALSE(late.ok());
  EXPECT_PRED2(contains, late.error().what(), "--t: must be in [0, duration_s = ");
}

TEST(PerceptionFrameTest, BadFlagsExitTwoNamingTheFlag) {
  const TempDir dir;
  const std::string file = quoted(shipped("perception_moving.json"));
  const std::string out = " --out " + quoted(dir.path() / "f.png");
  const auto expect_error = [](const Outcome& o, const std::string& message) {
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_PRED2(contains, o.output, message);
  };
  expect_error(run_arena("frame " + file + " --t 1 --team red" + out), "arena: error: --team");
  expect_error(run_arena("frame " + file + " --t 9 --team blue" + out), "arena: error: --t");
  expect_error(run_arena("frame " + file + " --t -1 --team blue" + out), "arena: error: --t");
  expect_error(run_arena("frame " + file + " --t soon --team blue" + out), "--t");
  expect_error(run_arena("frame " + file + " --team blue" + out), "--t");
  expect_error(run_arena("frame " + file + " --t 1 --team blue"), "--out");
  expect_error(run_arena("frame " + file + " --t 1 --team blue --seed x" + out),
               "arena: error: --seed");
  expect_error(run_arena("frame " + file + " --t 1 --team blue --out " +
                         quoted(dir.path() / "missing" / "f.png")),
               "arena: error: --out: cannot open");
  const auto absent = dir.path() / "absent.json";
  expect_error(run_arena("frame " + quoted(absent) + " --t 1 --team blue" + out),
               "arena: error: " + absent.string() + ": cannot open file");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "f.png"));
}

TEST(PerceptionFrameTest, BadPerceptionConfigExitsTwoNamingTheKey) {
  const TempDir dir;
  const auto bad_mode = dir.write(
      "mode.json", R"({"name": "x", "duration_s": 1, "config": {"perception": "pixel"}})");
  Outcome o = run_arena("scenario " + quoted(bad_mode) + " --out " + quoted(dir.path() / "o"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_PRED2(contains, o.output,
               "arena: error: " + bad_mode.string() +
                   ": key 'config.perception': expected \"pixels\" or "
                   "\"detections\"");
  const auto bad_noise = dir.write("noise.json", R"({"name": "x", "duration_s": 1, "config":
      {"perception": {"mode": "detections", "detection_noise": {"ball_sigma_m": -1}}}})");
  o = run_arena("frame " + quoted(bad_noise) + " --t 0 --team yellow --out " +
                quoted(dir.path() / "f.png"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_PRED2(contains, o.output,
               "arena: error: " + bad_noise.string() +
                   ": key 'config.perception.detection_noise.ball_sigma_m': must be in [0, 1]");
  const auto bad_team =
      dir.write("team.json", R"({"name": "x", "duration_s": 1, "teams": {"yellow": "idel"}})");
  o = run_arena("scenario " + quoted(bad_team) + " --out " + quoted(dir.path() / "o"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_PRED2(contains, o.output,
               ": key 'teams.yellow': cannot open team config file '" +
                   (dir.path() / "idel").string() + "'");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
}

TEST(PerceptionFrameTest, ScenarioCommandPrintsTheReportAndSpeed) {
  const TempDir dir;
  const auto file = dir.write("idle.json", R"({"name": "idle", "duration_s": 0.5,
      "ball": {"vx": 1}, "robots": [{"team": "yellow", "id": 1, "x": -0.5, "y": 0}],
      "teams": {"yellow": "idle"}})");
  const Outcome o = run_arena("scenario " + quoted(file) + " --out " + quoted(dir.path() / "o"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_PRED2(contains, o.output, "perception yellow (pixels)");
  EXPECT_PRED2(contains, o.output, "calibration ok");
  EXPECT_PRED2(contains, o.output, "x real time");
  EXPECT_PRED2(contains, o.output, "render ");
  const Json summary = Json::parse(arena::testing::read_file(dir.path() / "o" / "summary.json"));
  EXPECT_TRUE(summary.at("perception").contains("yellow"));
  EXPECT_FALSE(summary.at("perception").contains("blue")) << "blue is \"none\"";
}

}  // namespace
}  // namespace arena
