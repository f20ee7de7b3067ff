// Play records, usage tables and the play part of frame lines as JSON (play_log.h). The frame
// line's part is streamed (json_writer.h); usage tables and the summary are built as Json.
#include "arena/log/play_log.h"

#include <algorithm>
#include <cstdio>

#include "arena/io/json_writer.h"
#include "arena/io/number_format.h"

namespace arena {

namespace {

// to_json(PlayRecord) reads the writer's bytes back, so the frame line and the summary's records
// share one definition (see match_log.cpp).

void write_record(JsonWriter& out, const stp::plays::PlayRecord& r) {
  out.begin_object();
  out.member("play", r.name);
  out.member("entry", r.play);
  out.member("start_t", round_for_log(r.start_s));
  out.member("probability", round_for_log(r.probability));
  if (r.end_s) out.member("end_t", round_for_log(*r.end_s));
  if (r.result) out.member("result", stp::plays::to_string(*r.result));
  if (r.cause) out.member("cause", stp::plays::to_string(*r.cause));
  out.member("credited", r.credited);
  if (r.late_result) out.member("late_result", stp::plays::to_string(*r.late_result));
  out.end_object();
}

void write_records(JsonWriter& out, const std::vector<stp::plays::PlayRecord>& records) {
  out.begin_array();
  for (const stp::plays::PlayRecord& r : records) write_record(out, r);
  out.end_array();
}

void write_running(JsonWriter& out, const std::optional<stp::PlayReport>& running) {
  if (!running) {
    out.null();
    return;
  }
  out.begin_object();
  out.member("play", running->name);
  out.member("step", running->step);
  out.key("roles").begin_array();
  for (const std::optional<int>& r : running->roles) {
    if (r) {
      out.value(*r);
    } else {
      out.null();
    }
  }
  out.end_array();
  out.end_object();
}

Json records_json(const std::vector<stp::plays::PlayRecord>& records) {
  Json j = Json::array();
  for (const stp::plays::PlayRecord& r : records) j.push_back(to_json(r));
  return j;
}

}  // namespace

Json to_json(const stp::plays::PlayRecord& r) {
  JsonWriter out;
  write_record(out, r);
  return Json::parse(out.text());
}

void write_json(JsonWriter& out, const PlayLine& p) {
  out.begin_object();
  write_running(out.key("running"), p.running);
  if (!p.started.empty()) write_records(out.key("started"), p.started);
  if (!p.ended.empty()) write_records(out.key("ended"), p.ended);
  if (!p.late_credits.empty()) write_records(out.key("late_credits"), p.late_credits);
  if (!p.weights.empty()) {
    out.key("weights").begin_array();
    for (double w : p.weights) out.value(round_for_log(w));
    out.end_array();
  }
  out.end_object();
}

Json usage_json(const std::vector<stp::plays::PlayUsage>& usage) {
  Json rows = Json::array();
  for (const stp::plays::PlayUsage& u : usage) {
    rows.push_back({{"play", u.name},
                    {"weight", round_for_log(u.weight)},
                    {"selections", u.selections},
                    {"selection_percent", round_for_log(u.selection_fraction * 100.0)}});
  }
  return rows;
}

std::string usage_table(const std::vector<stp::plays::PlayUsage>& usage) {
  std::size_t width = 4;
  for (const stp::plays::PlayUsage& u : usage) width = std::max(width, u.name.size());
  std::string out;
  char buffer[64];
  out += "Play";
  out.append(width - 4 + 2, ' ');
  out += "  weight   Sel    Sel %\n";
  for (const stp::plays::PlayUsage& u : usage) {
    out += u.name;
    out.append(width - u.name.size() + 2, ' ');
    std::snprintf(buffer, sizeof buffer, "%8.3f %5d %7.2f%%\n", u.weight, u.selections,
                  u.selection_fraction * 100.0);
    out += buffer;
  }
  return out;
}

Json to_json(const TeamPlaySummary& s) {
  Json j = Json::object();
  j["rule"] = s.rule;
  j["records"] = records_json(s.history);
  Json tables = Json::object();
  tables["half_time"] = s.half_time ? usage_json(*s.half_time) : Json(nullptr);
  tables["end"] = usage_json(s.end);
  j["tables"] = std::move(tables);
  j["table_end"] = usage_table(s.end);
  if (s.half_time) j["table_half_time"] = usage_table(*s.half_time);
  j["frames_without_play"] = s.diagnostics.frames_without_play;
  j["rejected_updates"] = s.diagnostics.rejected_updates;
  return j;
}

// Records only grow at the end and end in order, so counters suffice for starts and ends.
PlayLine PlayLogCursor::next(const stp::plays::PlayEngine& engine,
                             const std::optional<stp::PlayReport>& running) {
  const std::vector<stp::plays::PlayRecord>& history = engine.history();
  PlayLine line;
  line.running = running;
  if (line.running && line.running->name.empty()) line.running.reset();
  for (; started_logged_ < history.size(); ++started_logged_)
    line.started.push_back(history[started_logged_]);
  for (; ended_logged_ < history.size() && history[ended_logged_].end_s; ++ended_logged_)
    line.ended.push_back(history[ended_logged_]);
  late_logged_.resize(history.size(), false);
  for (std::size_t i = 0; i < history.size(); ++i) {
    if (!history[i].late_result || late_logged_[i]) continue;
    late_logged_[i] = true;
    line.late_credits.push_back(history[i]);
  }
  if (!line.started.empty() || !line.ended.empty() || !line.late_credits.empty())
    line.weights = engine.weights();
  return line;
}

TeamPlaySummary PlayLogCursor::summary(const stp::plays::PlayEngine& engine,
                                       sim::wire::TeamColour team, const std::string& rule) const {
  TeamPlaySummary s;
  s.team = team;
  s.rule = rule;
  s.history = engine.history();
  s.half_time = half_time_usage_;
  s.end = engine.usage();
  s.diagnostics = engine.diagnostics();
  return s;
}

}  // namespace arena
