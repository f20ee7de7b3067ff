// Writing the replay page of a match log; see replay_page.h.
#include "arena/report/replay_page.h"

#include <charconv>
#include <fstream>
#include <string>

#include "arena/io/html_escape.h"
#include "arena/log/log_compression.h"
#include "arena/report/replay_assets.h"
#include "arena/report/replay_log_reader.h"

namespace arena {

namespace {

constexpr int kReplayFormatVersion = 1;

std::int64_t mm(double m) {
  return std::llround(m * 1000.0);
}

// JSON inside a <script> element: "</" would end the element, so it is written "<\/".
std::string script_json(const Json& value) {
  const std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

Json header_json(const LogHeader& h) {
  const sim::wire::FieldGeometry& f = h.config.field;
  Json field = {{"length_mm", mm(f.length_m)},
                {"width_mm", mm(f.width_m)},
                {"goal_width_mm", mm(f.goal_width_m)},
                {"goal_depth_mm", mm(f.goal_depth_m)},
                {"goal_wall_thickness_mm", mm(f.goal_wall_thickness_m)},
                {"wall_thickness_mm", mm(f.wall_thickness_m)},
                {"line_width_mm", mm(f.line_width_m)},
                {"centre_circle_radius_mm", mm(f.centre_circle_radius_m)},
                {"defense_area_depth_mm", mm(f.defense_area_depth_m)},
                {"defense_area_width_mm", mm(f.defense_area_width_m)},
                {"penalty_mark_distance_mm", mm(f.penalty_mark_distance_m)}};
  return {{"format", "stp-arena-replay"},
          {"version", kReplayFormatVersion},
          {"log_version", h.version},
          {"scenario", h.scenario},
          {"seed", h.seed},
          {"teams", {h.teams[0], h.teams[1]}},
          {"physics_hz", h.config.physics.physics_hz},
          {"frame_hz", h.config.camera.frame_hz},
          {"field", field},
          {"robot_radius_mm", mm(h.config.robot.radius_m)},
          {"ball_radius_mm", mm(h.config.ball.radius_m)}};
}

// A column as the page stores it (docs/replay-page.md): each value less the value of the same
// item in the previous frame of the chunk, when that frame had as many items (a per-frame
// column: the previous frame's value); the values themselves in the chunk's first frame, where
// the count changed, and for the path columns. Robots, beliefs and reports come in the same
// order every frame and move a little per frame, so most differences are a digit or two.
ReplayColumn frame_differences(const ReplayColumn& items, const ReplayColumn* counts,
                               std::size_t frames) {
  if (counts == &kNoDelta) return items;
  ReplayColumn out(items.size());
  std::size_t start = 0, previous_start = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t n = counts ? static_cast<std::size_t>((*counts)[f]) : 1;
    const bool aligned = f > 0 && (counts ? (*counts)[f - 1] == (*counts)[f] : true);
    for (std::size_t j = 0; j < n; ++j)
      out[start + j] = aligned ? items[start + j] - items[previous_start + j] : items[start + j];
    previous_start = start;
    start += n;
  }
  return out;
}

void append_column(std::string& out, const char* name, const ReplayColumn& column) {
  out += '"';
  out += name;
  out += "\":[";
  char buffer[16];
  for (std::size_t i = 0; i < column.size(); ++i) {
    if (i) out += ',';
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, column[i]).ptr;
    out.append(buffer, end);
  }
  out += ']';
}

// {"frames":N,"tick":[...],...,"yellow":{"ball_n":[...],...},"blue":{...}}
void write_chunk(std::ostream& out, const ReplayColumns& c, std::string& buffer) {
  buffer.clear();
  buffer += "<script type=\"application/json\" class=\"replay-chunk\">{\"frames\":";
  buffer += std::to_string(c.frames());
  const std::size_t frames = c.frames();
  for_each_frame_column(
      c, [&](const char* name, const ReplayColumn& column, const ReplayColumn* counts) {
        buffer += ',';
        append_column(buffer, name, frame_differences(column, counts, frames));
      });
  const char* colours[] = {"yellow", "blue"};
  for (int team = 0; team < 2; ++team) {
    buffer += ",\"";
    buffer += colours[team];
    buffer += "\":{";
    bool first = true;
    for_each_team_column(c.teams[team], [&](const char* name, const ReplayColumn& column,
                                            const ReplayColumn* counts) {
      if (!first) buffer += ',';
      first = false;
      append_column(buffer, name, frame_differences(column, counts, frames));
    });
    buffer += '}';
  }
  buffer += "}</script>\n";
  out << buffer;
}

}  // namespace

std::size_t write_replay_page(const std::filesystem::path& log, std::ostream& out) {
  ReplayStrings strings;
  std::string buffer;
  ReplayLogHandlers handlers;
  handlers.header = [&](const LogHeader& h) {
    const std::string title = "Replay: " + (h.scenario.empty() ? log.string() : h.scenario) +
                              " (seed " + std::to_string(h.seed) + ")";
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        << "<link rel=\"icon\" href=\"data:,\">\n"
        << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        << "<title>" << xml_escaped(title) << "</title>\n<style>\n"
        << replay_page_style() << "</style>\n</head>\n<body>\n"
        << replay_page_markup() << "<script type=\"application/json\" id=\"replay-header\">"
        << script_json(header_json(h)) << "</script>\n";
  };
  handlers.chunk = [&](const ReplayColumns& c) { write_chunk(out, c, buffer); };
  const std::size_t frames = read_replay_log(log, kReplayChunkFrames, strings, handlers);
  out << "<script type=\"application/json\" id=\"replay-strings\">"
      << script_json(Json(strings.texts())) << "</script>\n<script>\n"
      << replay_page_script() << "</script>\n</body>\n</html>\n";
  return frames;
}

Result<std::size_t> write_replay_page_file(const std::filesystem::path& log,
                                           const std::filesystem::path& page) {
  std::filesystem::path part = page;
  part += ".part";
  std::error_code ec;
  try {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(page.string() + ": cannot write file");
    const std::size_t frames = write_replay_page(log, out);
    out.close();
    if (!out) throw InputError(page.string() + ": cannot write file");
    std::filesystem::rename(part, page, ec);
    if (ec) throw InputError(page.string() + ": cannot write file (" + ec.message() + ")");
    return frames;
  } catch (const InputError& e) {
    std::filesystem::remove(part, ec);
    return e;
  }
}

std::filesystem::path replay_page_path(const std::filesystem::path& log) {
  if (log.filename() == "log.jsonl" || log.filename() == "log.jsonl.zst")
    return log.parent_path() / "view.html";
  std::filesystem::path page = plain_log_path(log);
  page.replace_extension(".html");
  return page;
}

}  // namespace arena
