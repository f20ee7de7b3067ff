// Play records, usage tables and the play part of frame lines as JSON (play_log.h).
#include "arena/play_log.h"

#include <algorithm>
#include <cstdio>

#include "arena/log.h"

namespace arena {

namespace {

Json roles_json(const std::vector<std::optional<int>>& roles) {
  Json j = Json::array();
  for (const std::optional<int>& r : roles) j.push_back(r ? Json(*r) : Json(nullptr));
  return j;
}

Json weights_json(const std::vector<double>& weights) {
  Json j = Json::array();
  for (double w : weights) j.push_back(round_for_log(w));
  return j;
}

Json records_json(const std::vector<stp::plays::PlayRecord>& records) {
  Json j = Json::array();
  for (const stp::plays::PlayRecord& r : records) j.push_back(to_json(r));
  return j;
}

}  // namespace

Json to_json(const stp::plays::PlayRecord& r) {
  Json j = Json::object();
  j["play"] = r.name;
  j["entry"] = r.play;
  j["start_t"] = round_for_log(r.start_s);
  j["probability"] = round_for_log(r.probability);
  if (r.end_s) j["end_t"] = round_for_log(*r.end_s);
  if (r.result) j["result"] = stp::plays::to_string(*r.result);
  if (r.cause) j["cause"] = stp::plays::to_string(*r.cause);
  j["credited"] = r.credited;
  if (r.late_result) j["late_result"] = stp::plays::to_string(*r.late_result);
  return j;
}

Json to_json(const PlayLine& p) {
  Json j = Json::object();
  if (p.running) {
    j["running"] = {{"play", p.running->name},
                    {"step", p.running->step},
                    {"roles", roles_json(p.running->roles)}};
  } else {
    j["running"] = nullptr;
  }
  if (!p.started.empty()) j["started"] = records_json(p.started);
  if (!p.ended.empty()) j["ended"] = records_json(p.ended);
  if (!p.late_credits.empty()) j["late_credits"] = records_json(p.late_credits);
  if (!p.weights.empty()) j["weights"] = weights_json(p.weights);
  return j;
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

}  // namespace arena
