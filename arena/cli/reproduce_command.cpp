// `arena reproduce [--seeds 1-20] [--out DIR] [--jobs N] [--match-half-s S] [--t910-seeds R]
// [--t910-half-s S] [--perception pixels|detections] [--t910-perception detections|pixels]`: the
// paper's results (section 6) checked in the arena (arena/batch/reproduction.h): every paper
// scenario (scenarios/paper/, one per figure) over the seeds with its criterion judged, one full
// match for Table 11 (cmdragons against man_to_man), and a short Tables 9/10 experiment (`arena
// regret`'s machinery: the Tables 9/10 team against wall and man_to_man). Writes DIR/reproduce.json
// and DIR/report.html (reproduce_html_report.h), the runs under DIR/figures/, DIR/table11/ and
// DIR/tables_9_10/.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "arena/batch/paper_claims.h"
#include "arena/batch/reproduction.h"
#include "arena/batch/tournament_spec.h"
#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"
#include "arena/io/bounds.h"
#include "arena/io/number_format.h"
#include "arena/report/field_svg.h"
#include "arena/report/html_document.h"
#include "arena/report/log_frame.h"
#include "arena/report/reproduce_html_report.h"
#include "arena/run/match.h"

namespace arena::cli {

namespace {

namespace fs = std::filesystem;

struct ReproduceOptions {
  std::string seeds = "1-20";
  std::string out = "runs/reproduce";
  int jobs = 0;
  double match_half_s = 600.0;
  std::string t910_seeds = "1-2";
  double t910_half_s = 120.0;
  std::string t910_perception = "detections";
  std::string perception = "pixels";
  std::string command_line;
};

fs::path source_root() {
  return STP_ARENA_SOURCE_ROOT;
}

bool write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

std::string criterion_description(const Scenario& s, const std::string& name) {
  for (const ExpectCriterion& c : s.expect)
    if (c.name == name) return c.description.empty() ? c.name : c.description;
  return name;
}

// The frames of the shown run at each step of its criterion, with the claim's moment labels.
ClaimFrames frames_of(const ClaimResult& r, const Scenario& s, const fs::path& runs_dir) {
  ClaimFrames out;
  if (!r.shown) return out;
  const ClaimRun& run = r.runs[*r.shown];
  const fs::path log = runs_dir / ("seed-" + std::to_string(run.seed)) / "log.jsonl";
  for (std::size_t i = 0; i < run.step_s.size(); ++i) {
    const auto frame =
        static_cast<std::int64_t>(std::floor(run.step_s[i] * s.config.camera.frame_hz + 1e-9));
    const Result<FieldPicture> picture = read_log_frame(log, frame);
    if (!picture.ok()) continue;
    const std::string moment = i < r.claim.moments.size() ? r.claim.moments[i] : "";
    out.frames.push_back(
        {moment + " at t = " + fixed_text(run.step_s[i], 2) + " s", field_svg(picture.value())});
  }
  return out;
}

Result<ClaimResult> reproduce_claim(const FigureClaim& claim, const ReproduceOptions& o,
                                    const std::vector<std::uint64_t>& seeds, int jobs,
                                    ClaimFrames& frames) {
  Result<Scenario> loaded = load_scenario(source_root() / claim.scenario);
  if (!loaded.ok()) return loaded.error();
  Scenario& s = loaded.value();
  s.perception.mode =
      o.perception == "detections" ? PerceptionMode::kDetections : PerceptionMode::kPixels;
  const fs::path dir = fs::path(o.out) / "figures" / claim.id;
  Result<std::vector<MatchSummary>> summaries = run_seeds(s, seeds, jobs, dir);
  if (!summaries.ok()) return summaries.error();
  std::vector<ClaimRun> runs;
  for (const MatchSummary& m : summaries.value()) runs.push_back(claim_run(m, claim.criterion));
  ClaimResult r = judge_claim(claim, criterion_description(s, claim.criterion), std::move(runs));
  frames = frames_of(r, s, dir);
  return r;
}

Result<MatchConfig> match_config(const ReproduceOptions& o, double half_s) {
  Result<MatchConfig> config = load_match_config(std::nullopt);
  if (!config.ok()) return config;
  config.value().perception.mode =
      o.perception == "detections" ? PerceptionMode::kDetections : PerceptionMode::kPixels;
  return with_half_duration(config.value(), half_s);
}

Result<Table11Result> reproduce_table_11(const ReproduceOptions& o, std::string& setup) {
  Result<MatchConfig> config = match_config(o, o.match_half_s);
  if (!config.ok()) return config.error();
  MatchSetup match;
  match.config = config.value();
  const fs::path teams = source_root() / "playbooks" / "teams";
  Result<MatchTeam> yellow =
      load_match_team(teams / "cmdragons.json", match.config, sim::wire::TeamColour::kYellow);
  if (!yellow.ok()) return yellow.error();
  Result<MatchTeam> blue =
      load_match_team(teams / "man_to_man.json", match.config, sim::wire::TeamColour::kBlue);
  if (!blue.ok()) return blue.error();
  match.yellow = yellow.value();
  match.blue = blue.value();
  const Scenario s = match_scenario(match, 1);
  Result<MatchSummary> summary = run_scenario_to_dir(s, 1, fs::path(o.out) / "table11");
  if (!summary.ok()) return summary.error();
  setup = "cmdragons (yellow) against man_to_man, seed 1, halves of " +
          format_number(o.match_half_s) + " s, " + o.perception + "; score " +
          std::to_string(summary.value().score.yellow) + ":" +
          std::to_string(summary.value().score.blue);
  return table_11(summary.value(), sim::wire::TeamColour::kYellow);
}

// The short Tables 9/10 experiment through `arena regret`, its mean half-time tables read back.
std::optional<std::string> reproduce_tables_9_10(const ReproduceOptions& o, int jobs,
                                                 std::vector<OpponentPlayTable>& tables) {
  const fs::path dir = fs::path(o.out) / "tables_9_10";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path config = dir / "match_config.json";
  if (!write_text(config, Json{{"perception", o.t910_perception}}.dump() + "\n"))
    return config.string() + ": cannot write";
  const fs::path teams = source_root() / "playbooks" / "teams";
  RegretFlags flags;
  flags.team = (teams / "cmdragons_tables_9_10.json").string();
  flags.opponents = (teams / "wall.json").string() + "," + (teams / "man_to_man.json").string();
  flags.seeds = o.t910_seeds;
  flags.rules = "cmdragons";
  flags.out = dir.string();
  flags.config = config.string();
  flags.jobs = jobs;
  flags.half_s = o.t910_half_s;
  flags.resume = fs::exists(dir / "results.jsonl");
  std::ostringstream quiet, errors;
  if (regret_command(flags, quiet, errors) != 0) return "tables 9/10: " + errors.str();
  try {
    const Json report = parse_json_file(dir / "regret.json");
    for (const Json& opponent : report.at("opponents")) {
      OpponentPlayTable t;
      t.opponent = opponent.at("opponent").get<std::string>();
      for (const Json& row : opponent.at("rules").at(0).at("table_half_time")) {
        t.rows.push_back({row.at("play").get<std::string>(), row.at("weight").get<double>(),
                          row.at("selections").get<double>(),
                          row.at("selection_percent").get<double>()});
      }
      tables.push_back(std::move(t));
    }
  } catch (const std::exception& e) {
    return (dir / "regret.json").string() + ": " + e.what();
  }
  return std::nullopt;
}

// Rows of Tables 9 and 10, the paper's or the arena's.
Json paper_rows_json(const std::vector<PaperPlayRow>& rows) {
  Json out = Json::array();
  for (const PaperPlayRow& r : rows)
    out.push_back({{"play", r.play},
                   {"weight", r.weight},
                   {"selections", r.selections},
                   {"selection_percent", r.selection_percent}});
  return out;
}

Json tables_json(const std::vector<OpponentPlayTable>& tables) {
  Json out = Json::array();
  for (const OpponentPlayTable& t : tables)
    out.push_back({{"opponent", t.opponent}, {"half_time", paper_rows_json(t.rows)}});
  return out;
}

int run_reproduce(const ReproduceOptions& o) {
  const Result<std::vector<std::uint64_t>> seeds = parse_seed_list(o.seeds);
  if (!seeds.ok()) return bad_input(seeds.error().what());
  const Result<std::vector<std::uint64_t>> t910 = parse_seed_list(o.t910_seeds);
  if (!t910.ok()) {
    const std::string why = t910.error().what();
    return bad_input("--t910-seeds" + why.substr(std::min(why.find(':'), why.size())));
  }
  if (auto why = bounds::check("--match-half-s", o.match_half_s, bounds::duration_s(240)))
    return bad_input(*why);
  if (auto why = bounds::check("--t910-half-s", o.t910_half_s, bounds::duration_s(240)))
    return bad_input(*why);
  if (o.perception != "pixels" && o.perception != "detections")
    return bad_input("--perception: expected pixels or detections, got \"" + o.perception + "\"");
  if (o.t910_perception != "pixels" && o.t910_perception != "detections")
    return bad_input("--t910-perception: expected pixels or detections, got \"" +
                     o.t910_perception + "\"");
  if (o.jobs < 0 || o.jobs > bounds::kMaxJobs)
    return bad_input("--jobs: must be in [0, " + std::to_string(bounds::kMaxJobs) + "], got " +
                     std::to_string(o.jobs));
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return bad_input("--out: " + o.out + ": cannot create the folder: " + ec.message());

  ReproductionPage page;
  page.command = o.command_line;
  Json claims = Json::array();
  for (const FigureClaim& claim : figure_claims()) {
    ClaimFrames frames;
    Result<ClaimResult> r = reproduce_claim(claim, o, seeds.value(), jobs, frames);
    if (!r.ok()) return bad_input(r.error().what());
    std::cout << "reproduce " << claim.id << ": " << r.value().met << "/" << r.value().runs.size()
              << " seeds, " << to_string(r.value().verdict) << "\n";
    claims.push_back(to_json(r.value()));
    page.claims.push_back(std::move(r.value()));
    page.frames.push_back(std::move(frames));
  }
  Result<Table11Result> t11 = reproduce_table_11(o, page.table_11_setup);
  if (!t11.ok()) return bad_input(t11.error().what());
  std::cout << "reproduce table11: " << t11.value().paper_rows_seen << "/" << t11.value().paper_rows
            << " rows, " << t11.value().loops << " loops, " << to_string(t11.value().verdict)
            << "\n";
  page.table_11 = t11.value();
  if (const auto error = reproduce_tables_9_10(o, jobs, page.tables_9_10)) return bad_input(*error);
  page.tables_9_10_setup =
      "The Tables 9/10 team (playbooks/teams/cmdragons_tables_9_10.json, the cmdragons rule) "
      "against wall and man_to_man, seeds " +
      o.t910_seeds + " in both colours, halves of " + format_number(o.t910_half_s) + " s, " +
      o.perception +
      ", beside one fixed-play baseline per offensive play (arena regret; its full report is in "
      "tables_9_10/report.html). A short experiment: scripts/tables-9-10 runs the full one.";
  page.tables_9_10_note =
      "The paper's opponents (ToinAlbatross, Field Rangers) are not available; the point it makes "
      "is that the weights end differently against different opponents.";
  std::cout << "reproduce tables 9/10: " << page.tables_9_10.size() << " opponents\n";
  page.facts = {
      {"seeds", o.seeds}, {"perception", o.perception}, {"Table 11 match", page.table_11_setup}};

  const Json report = {
      {"format", "stp-arena-reproduce"},
      {"version", 1},
      {"seeds", o.seeds},
      {"perception", o.perception},
      {"figures", std::move(claims)},
      {"table_11", {{"setup", page.table_11_setup}, {"result", to_json(t11.value())}}},
      {"tables_9_10",
       {{"setup", page.tables_9_10_setup},
        {"paper",
         {{"table_9", paper_rows_json(paper_table_9())},
          {"table_10", paper_rows_json(paper_table_10())}}},
        {"arena", tables_json(page.tables_9_10)}}}};
  const fs::path json_path = fs::path(o.out) / "reproduce.json";
  if (!write_text(json_path, report.dump(2) + "\n"))
    return bad_input(json_path.string() + ": cannot write");
  const fs::path html_path = fs::path(o.out) / "report.html";
  if (!write_text(html_path, reproduction_html(page)))
    return bad_input(html_path.string() + ": cannot write");
  std::cout << "out       " << o.out << " (reproduce.json)\n";
  std::cout << "report: " << html_path.string() << "\n";
  return 0;
}

}  // namespace

Command add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Check the paper's results (Fig. 5-8, Table 11, Tables 9/10) in the arena; write "
      "reproduce.json and report.html.");
  cmd->add_option("--seeds", o->seeds,
                  "Seeds of each paper scenario: 7, 1-20 or 1,2,9 (default 1-20)");
  cmd->add_option("--out", o->out, "Output folder (default: runs/reproduce)");
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the cores)");
  cmd->add_option("--match-half-s", o->match_half_s,
                  "Half length of the Table 11 match (default 600)");
  cmd->add_option("--t910-seeds", o->t910_seeds,
                  "Seeds of the Tables 9/10 experiment (default 1-2)");
  cmd->add_option("--t910-half-s", o->t910_half_s,
                  "Half length in the Tables 9/10 experiment (default 120)");
  cmd->add_option("--perception", o->perception,
                  "Perception of the paper scenarios and the Table 11 match: pixels (default) or "
                  "detections");
  cmd->add_option("--t910-perception", o->t910_perception,
                  "Perception in the Tables 9/10 experiment: detections (default) or pixels");
  return {cmd, [o] {
            o->command_line = "arena reproduce --seeds " + o->seeds + " --out " + o->out +
                              " --match-half-s " + format_number(o->match_half_s) +
                              " --t910-seeds " + o->t910_seeds + " --t910-half-s " +
                              format_number(o->t910_half_s) + " --perception " + o->perception +
                              " --t910-perception " + o->t910_perception;
            return run_reproduce(*o);
          }};
}

}  // namespace arena::cli
