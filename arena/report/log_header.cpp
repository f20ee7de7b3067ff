// Reading a match log's header line; see log_header.h.
#include "arena/report/log_header.h"

#include <cstdint>

#include "sim/wire/input_file.h"

#include "arena/io/config_json.h"
#include "arena/io/line_limit.h"
#include "arena/io/perception_config.h"
#include "arena/log/match_log.h"

namespace arena {

namespace {

// A team's entry in the header's "teams": a string before version 3, else a string or the team
// config object (a playbook team names its playbook).
std::string team_name(const Json& team) {
  if (team.is_string()) return team.get<std::string>();
  if (team.is_object() && team.contains("playbook") && team.at("playbook").is_string())
    return team.at("playbook").get<std::string>();
  return team.is_object() ? "tactics" : "none";
}

}  // namespace

// parse_json_text numbers lines within its text, which here is the one line: its
// "NAME:1:COL: ..." becomes "LOG:LINE:COL: ...".
Json parse_log_line(const std::string& text, const std::filesystem::path& log, std::int64_t line) {
  try {
    return parse_json_text(text, "");
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string rest = message.rfind(":1:", 0) == 0 ? message.substr(2) : message;
    throw InputError(log.string() + ":" + std::to_string(line) + rest);
  }
}

OpenLog open_log(const std::filesystem::path& log) {
  // A log is read line by line, not whole: no size limit, but it must be a regular file.
  if (const auto problem = sim::wire::input_file_problem(log, UINTMAX_MAX))
    throw InputError(log.string() + ": " + *problem);
  OpenLog open{LogInput(log), {}};
  if (!open.in) throw InputError(log.string() + ": cannot open file");
  std::string text;
  if (!read_line(open.in, text, log.string(), 1))
    throw InputError(log.string() + ": empty file, not a match log");
  open.header = read_log_header(parse_log_line(text, log, 1), log.string() + ":1");
  return open;
}

LogHeader read_log_header(const Json& json, const std::string& name) {
  JsonReader reader(json, name);
  LogHeader header;
  header.version = read_log_header_version(json, reader);
  reader.read("scenario", header.scenario);
  reader.read("seed", header.seed);
  if (reader.has("teams") && reader.raw("teams").is_object()) {
    const Json& teams = reader.raw("teams");
    if (teams.contains("yellow")) header.teams[0] = team_name(teams.at("yellow"));
    if (teams.contains("blue")) header.teams[1] = team_name(teams.at("blue"));
  }
  JsonReader config = reader.object("config");
  PerceptionConfig perception;
  read_perception(config, perception);  // first: from_json rejects keys not yet read
  from_json(config, header.config);
  return header;
}

}  // namespace arena
