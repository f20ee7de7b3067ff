// `arena export-ssl` (arena/ssl/ssl_export.h) on real logs: a shipped scenario whose two idle
// teams perceive on pixels (their calibrations in the header, their detections in the frame
// lines) and a short match (the referee's whole procedure). The SSL log file is read back with
// the project's reader and with protoc --decode, and its counts, times and positions are checked
// against the JSON log; a truncated or corrupt log is an error naming the file and the line,
// exit code 2.
#include "arena/ssl/ssl_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "arena/ssl/ssl_log_file.h"
#include "arena/ssl/ssl_referee.h"
#include "run_arena.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "temp_dir.h"

namespace arena::ssl {
namespace {

using testing::contains;
using testing::quoted;
using testing::run_arena;
using testing::TempDir;

std::vector<nlohmann::json> json_lines(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  for (std::string text; std::getline(in, text);) lines.push_back(nlohmann::json::parse(text));
  return lines;
}

std::vector<LogRecord> records_of(const std::filesystem::path& path) {
  std::vector<LogRecord> records;
  SslLogReader reader(path);
  while (auto r = reader.next()) records.push_back(std::move(*r));
  return records;
}

class SslExportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const Outcome_ scenario =
        run(std::string("scenario ") + STP_ARENA_SOURCE_DIR +
            "/scenarios/perception_moving.json --out " + quoted(dir_->path() / "scenario"));
    ASSERT_EQ(scenario.exit_code, 0) << scenario.output;
    dir_->write("m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
    const Outcome_ match =
        run(std::string("match --yellow ") + STP_ARENA_SOURCE_DIR +
            "/playbooks/teams/cmdragons.json --blue " + STP_ARENA_SOURCE_DIR +
            "/playbooks/teams/wall.json --config " + quoted(dir_->path() / "m.json") +
            " --half-s 2 --out " + quoted(dir_->path() / "match"));
    ASSERT_EQ(match.exit_code, 0) << match.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  using Outcome_ = testing::Outcome;
  static Outcome_ run(const std::string& args) { return run_arena(args); }
  static std::filesystem::path scenario_log() { return dir_->path() / "scenario" / "log.jsonl"; }
  static std::filesystem::path match_log() { return dir_->path() / "match" / "log.jsonl"; }

  static TempDir* dir_;
};

TempDir* SslExportTest::dir_ = nullptr;

TEST_F(SslExportTest, VisionFramesAreTheTeamsLoggedDetections) {
  TempDir out;
  ExportOptions options;
  options.log = scenario_log();
  options.out = out.path() / "vision.log";
  const ExportCounts counts = export_ssl(options);

  const std::vector<nlohmann::json> log = json_lines(scenario_log());
  const nlohmann::json& header = log[0];
  // The logged detections, by camera: yellow's camera is 0, blue's 1.
  std::vector<std::vector<nlohmann::json>> logged(2);
  for (std::size_t i = 1; i < log.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      const char* team = c == 0 ? "yellow" : "blue";
      if (!log[i]["teams"][team].contains("detections")) continue;
      for (const auto& d : log[i]["teams"][team]["detections"]) logged[c].push_back(d);
    }
  }
  ASSERT_GT(logged[0].size(), 100u);
  EXPECT_EQ(counts.frame_lines, static_cast<std::int64_t>(log.size() - 1));
  EXPECT_EQ(counts.detection_frames[0], static_cast<std::int64_t>(logged[0].size()));
  EXPECT_EQ(counts.detection_frames[1], static_cast<std::int64_t>(logged[1].size()));

  const std::vector<LogRecord> records = records_of(options.out);
  EXPECT_EQ(static_cast<std::int64_t>(records.size()), counts.records);
  std::vector<std::size_t> seen(2, 0);
  std::int64_t last_ns = 0;
  int geometry = 0;
  for (const LogRecord& r : records) {
    EXPECT_GE(r.receive_time_ns, last_ns);
    last_ns = r.receive_time_ns;
    if (r.type != 4) continue;
    SSL_WrapperPacket packet;
    ASSERT_TRUE(packet.ParseFromString(r.message));
    if (packet.has_geometry()) {
      ASSERT_EQ(packet.geometry().calib_size(), 2);
      // The calibration is the one the team estimated, from the header.
      EXPECT_FLOAT_EQ(packet.geometry().calib(1).focal_length(),
                      header["calibration"]["blue"]["focal_px"].get<float>());
      ++geometry;
      continue;
    }
    const SSL_DetectionFrame& f = packet.detection();
    ASSERT_LT(f.camera_id(), 2u);
    const nlohmann::json& d = logged[f.camera_id()][seen[f.camera_id()]++];
    EXPECT_EQ(f.frame_number(), d["frame"].get<std::uint32_t>());
    // 30 Hz frames of 8 ticks at 240 Hz, sent 50 ms after capture.
    EXPECT_NEAR(f.t_capture(), f.frame_number() * 8 / 240.0, 1e-12);
    EXPECT_NEAR(f.t_sent(), f.t_capture() + 0.05, 1e-12);
    EXPECT_EQ(r.receive_time_ns, std::llround(f.t_sent() * 1e9));
    ASSERT_EQ(static_cast<std::size_t>(f.balls_size()), d["balls"].size());
    for (int b = 0; b < f.balls_size(); ++b) {
      EXPECT_NEAR(f.balls(b).x(), d["balls"][b][0].get<double>() * 1000, 1e-3);
      EXPECT_NEAR(f.balls(b).y(), d["balls"][b][1].get<double>() * 1000, 1e-3);
    }
    const auto& own = f.camera_id() == 0 ? f.robots_yellow() : f.robots_blue();
    const auto& opponents = f.camera_id() == 0 ? f.robots_blue() : f.robots_yellow();
    ASSERT_EQ(static_cast<std::size_t>(own.size()), d["own"].size());
    ASSERT_EQ(static_cast<std::size_t>(opponents.size()), d["opponents"].size());
    for (int k = 0; k < own.size(); ++k) {
      EXPECT_EQ(own[k].robot_id(), d["own"][k][0].get<unsigned>());
      EXPECT_NEAR(own[k].x(), d["own"][k][1].get<double>() * 1000, 1e-3);
      EXPECT_NEAR(own[k].orientation(), d["own"][k][3].get<double>(), 1e-6);
      EXPECT_GT(own[k].pixel_x(), 0.0f);
    }
    for (int k = 0; k < opponents.size(); ++k) {
      EXPECT_FALSE(opponents[k].has_robot_id());
      EXPECT_NEAR(opponents[k].y(), d["opponents"][k][1].get<double>() * 1000, 1e-3);
    }
  }
  EXPECT_EQ(seen[0], logged[0].size());
  EXPECT_EQ(seen[1], logged[1].size());
  EXPECT_EQ(geometry, counts.geometry_packets);
  EXPECT_EQ(geometry, 5);  // at 0, 1, 2, 3 and 4 s of a 4 s scenario
}

TEST_F(SslExportTest, TruthFramesAreTheFrameLinesTruth) {
  TempDir out;
  ExportOptions options;
  options.log = scenario_log();
  options.out = out.path() / "truth.log.gz";
  options.source = Source::kTruth;
  options.team = sim::wire::TeamColour::kBlue;
  const ExportCounts counts = export_ssl(options);
  const std::vector<nlohmann::json> log = json_lines(scenario_log());
  EXPECT_EQ(counts.detection_frames[0], 0);
  EXPECT_EQ(counts.detection_frames[1], static_cast<std::int64_t>(log.size() - 1));
  std::size_t line = 1;
  for (const LogRecord& r : records_of(options.out)) {
    SSL_WrapperPacket packet;
    if (r.type != 4 || !packet.ParseFromString(r.message) || !packet.has_detection()) continue;
    const SSL_DetectionFrame& f = packet.detection();
    const nlohmann::json& truth = log[line++];
    EXPECT_EQ(f.camera_id(), 1u);
    EXPECT_DOUBLE_EQ(f.t_capture(), truth["t"].get<double>());
    EXPECT_EQ(r.receive_time_ns, std::llround(truth["t"].get<double>() * 1e9));
    ASSERT_EQ(f.balls_size(), 1);
    EXPECT_NEAR(f.balls(0).x(), truth["ball"]["x"].get<double>() * 1000, 1e-3);
    ASSERT_EQ(static_cast<std::size_t>(f.robots_yellow_size() + f.robots_blue_size()),
              truth["robots"].size());
    const nlohmann::json& first = truth["robots"][0];
    EXPECT_EQ(f.robots_yellow(0).robot_id(), first["id"].get<unsigned>());
    EXPECT_NEAR(f.robots_yellow(0).y(), first["y"].get<double>() * 1000, 1e-3);
    EXPECT_NEAR(f.robots_yellow(0).orientation(), first["theta"].get<double>(), 1e-6);
    EXPECT_FLOAT_EQ(f.robots_yellow(0).confidence(), 1.0f);
  }
  EXPECT_EQ(line, log.size());
}

TEST_F(SslExportTest, RefereeMessagesFollowTheDeliveredCharacters) {
  TempDir out;
  ExportOptions options;
  options.log = match_log();
  options.out = out.path() / "match.log";
  export_ssl(options);
  std::string delivered;
  for (const nlohmann::json& line : json_lines(match_log())) {
    if (line.contains("delivered"))
      for (const auto& c : line["delivered"]) delivered += c.get<std::string>();
  }
  std::vector<Referee> messages;
  for (const LogRecord& r : records_of(options.out)) {
    if (r.type != 3) continue;
    Referee m;
    ASSERT_TRUE(m.ParseFromString(r.message));
    EXPECT_EQ(static_cast<std::int64_t>(m.packet_timestamp()) * 1000, r.receive_time_ns);
    messages.push_back(m);
  }
  ASSERT_FALSE(messages.empty());
  // Every delivered character that is a command was counted, in order.
  std::string commands;
  for (char c : delivered)
    if (command_of(c)) commands += c;
  EXPECT_EQ(messages.back().command_counter(), commands.size());
  EXPECT_EQ(messages.back().stage(), Referee::POST_GAME);
  EXPECT_EQ(messages.back().command(), Referee::HALT);
  EXPECT_EQ(messages.back().yellow().name(), "cmdragons");
  EXPECT_EQ(messages.back().blue().name(), "wall");
  bool second_half = false;
  for (const Referee& m : messages) second_half |= m.stage() == Referee::NORMAL_SECOND_HALF;
  EXPECT_TRUE(second_half);
  // At 10 Hz at least (and at every command) over the whole match.
  EXPECT_GE(messages.size(), static_cast<std::size_t>(10 * 4));
}

TEST_F(SslExportTest, ProtocDecodesTheExport) {
  TempDir out;
  const testing::Outcome exported = run("export-ssl " + quoted(match_log()) + " --out " +
                                        quoted(out.path() / "match.log") + " --team yellow");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_PRED2(contains, exported.output, "camera 0   yellow's");
  const std::vector<LogRecord> records = records_of(out.path() / "match.log");
  const auto decode = [&](const LogRecord& r, const char* message, const char* file) {
    const auto bytes = out.write("record.bin", r.message);
    const std::string command =
        std::string(STP_ARENA_PROTOC) + " --proto_path=" + STP_ARENA_SOURCE_DIR +
        "/arena/ssl/proto --decode=" + message + " " + file + " < " + quoted(bytes) + " 2>&1";
    std::string text;
    FILE* pipe = ::popen(command.c_str(), "r");
    for (char buffer[4096]; const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe);)
      text.append(buffer, n);
    EXPECT_EQ(::pclose(pipe), 0) << text;
    return text;
  };
  const std::string geometry = decode(records[0], "SSL_WrapperPacket", "ssl_vision_wrapper.proto");
  EXPECT_PRED2(contains, geometry, "field_length: 2800");
  EXPECT_PRED2(contains, geometry, "name: \"CenterCircle\"");
  bool referee = false, detection = false;
  for (const LogRecord& r : records) {
    if (r.type == 3 && !referee) {
      referee = true;
      EXPECT_PRED2(contains, decode(r, "Referee", "ssl_gc_referee_message.proto"),
                   "stage: NORMAL_FIRST_HALF_PRE");
    }
    if (r.type == 4 && r.receive_time_ns > 0 && !detection) {
      detection = true;
      const std::string text = decode(r, "SSL_WrapperPacket", "ssl_vision_wrapper.proto");
      EXPECT_PRED2(contains, text, "camera_id: 0");
      EXPECT_PRED2(contains, text, "robots_yellow {");
    }
  }
  EXPECT_TRUE(referee && detection);
}

TEST_F(SslExportTest, TruncatedOrCorruptLogIsAnErrorWithItsLine) {
  TempDir out;
  const std::string text = testing::read_file(match_log());
  const std::size_t cut = text.find('\n', text.size() / 2) + 30;
  const std::size_t line =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + cut, '\n')) + 1;
  const auto truncated = out.write("truncated.jsonl", text.substr(0, cut));
  const testing::Outcome t =
      run("export-ssl " + quoted(truncated) + " --out " + quoted(out.path() / "t.log"));
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_PRED2(contains, t.output, "truncated.jsonl:" + std::to_string(line) + ":");
  EXPECT_PRED2(contains, t.output, "(the log is truncated or corrupt)");
  EXPECT_FALSE(std::filesystem::exists(out.path() / "t.log"));  // no half-written file
  EXPECT_FALSE(std::filesystem::exists(out.path() / ".t.log.part"));
  // A file of the output's name is left as it was.
  out.write("keep.log", "keep");
  EXPECT_EQ(run("export-ssl " + quoted(truncated) + " --out " + quoted(out.path() / "keep.log"))
                .exit_code,
            2);
  EXPECT_EQ(testing::read_file(out.path() / "keep.log"), "keep");

  std::string corrupt = text;
  const std::size_t third = corrupt.find('\n', corrupt.find('\n', corrupt.find('\n') + 1) + 1);
  const std::size_t x = corrupt.find("\"ball\":{\"x\":", third);
  corrupt.replace(x, 12, "\"ball\":{\"x\":\"");
  const auto bad = out.write("corrupt.jsonl", corrupt);
  const testing::Outcome c =
      run("export-ssl " + quoted(bad) + " --out " + quoted(out.path() / "c.log"));
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_PRED2(contains, c.output, "corrupt.jsonl:4:");

  const testing::Outcome none = run("export-ssl " + quoted(out.path() / "missing.jsonl") +
                                    " --out " + quoted(out.path() / "m.log"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_PRED2(contains, none.output, "missing.jsonl: cannot read the file");
  const testing::Outcome summary =
      run("export-ssl " + quoted(dir_->path() / "match" / "summary.json") + " --out " +
          quoted(out.path() / "s.log"));
  EXPECT_EQ(summary.exit_code, 2);
  EXPECT_PRED2(contains, summary.output, "summary.json:1:2: not a match log header");
  const testing::Outcome source = run("export-ssl " + quoted(match_log()) + " --out " +
                                      quoted(out.path() / "m.log") + " --source pixels");
  EXPECT_EQ(source.exit_code, 2);
  EXPECT_PRED2(contains, source.output, "--source");
}

}  // namespace
}  // namespace arena::ssl
