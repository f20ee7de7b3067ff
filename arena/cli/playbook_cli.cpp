// Checking and printing plays and playbooks; see playbook_cli.h.
#include "arena/cli/playbook_cli.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "arena/batch/log_coverage.h"
#include "arena/batch/playbook_coverage.h"
#include "arena/io/json_reader.h"
#include "arena/report/coverage_report.h"
#include "stp/plays/playbook.h"

namespace arena {

namespace {

std::string applicability(const stp::plays::Play& play) {
  std::string out;
  for (const stp::plays::Conjunction& c : play.applicable) {
    if (!out.empty()) out += " | ";
    std::string conj;
    for (const stp::plays::Literal& l : c) {
      if (!conj.empty()) conj += ' ';
      conj += stp::plays::to_text(l);
    }
    out += conj;
  }
  return out;
}

std::string summary_line(const stp::plays::Play& play, const std::string& source) {
  return source + ": " + play.name + " (" + std::to_string(play.roles.size()) +
         " roles) applicable: " + applicability(play) + "\n";
}

void add_errors(const std::vector<stp::plays::ParseError>& errors, PlaybookCommandResult& r) {
  for (const stp::plays::ParseError& e : errors) r.err += "arena: error: " + e.what() + "\n";
  if (!errors.empty()) r.ok = false;
}

bool write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

std::string format_weight(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", w);
  return buf;
}

}  // namespace

namespace {

// The hole situations of a playbook, as errors.
void add_coverage_holes(const std::filesystem::path& f, const stp::plays::Playbook& playbook,
                        PlaybookCommandResult& r) {
  const CoverageResult c = playbook_coverage(playbook);
  if (c.holes() == 0) {
    r.out += f.string() + ": coverage: a play applies in every one of " +
             std::to_string(c.states()) + " game states\n";
    return;
  }
  r.holes = true;
  r.err += f.string() + ": coverage: no play applies in " + std::to_string(c.holes()) + " of " +
           std::to_string(c.states()) + " game states:\n";
  for (const CoverageSituation& s : c.situations) {
    const auto n = std::count(s.count.begin(), s.count.end(), 0);
    if (n > 0)
      r.err += "  " + std::string(to_string(s.referee)) + ", ball " + to_string(s.owner) + ", " +
               std::to_string(s.opponents_our_half) +
               " opponents in our half: " + std::to_string(n) + " ball cells\n";
  }
}

}  // namespace

PlaybookCommandResult coverage_of_playbook(const std::filesystem::path& file,
                                           const std::filesystem::path& out_dir, double cell_m,
                                           int many, const std::vector<std::filesystem::path>& logs,
                                           const std::string& command) {
  PlaybookCommandResult r;
  if (!(cell_m > 0.0 && cell_m <= 0.1)) {
    r.ok = false;
    r.err = "--cell-m: must be in (0, 0.1] metres, got " + format_number(cell_m) + "\n";
    return r;
  }
  if (many < 0) {
    r.ok = false;
    r.err = "--many: must be 0 (half the playbook) or more, got " + std::to_string(many) + "\n";
    return r;
  }
  const stp::plays::PlaybookParse p = stp::plays::load_playbook(file);
  add_errors(p.errors, r);
  if (!p.playbook) return r;
  CoverageConfig config;
  config.cell_m = cell_m;
  config.many = many;
  const CoverageResult c = playbook_coverage(*p.playbook, config);
  r.out = coverage_summary(c);
  std::optional<LogCoverage> seen;
  if (!logs.empty()) {
    Result<LogCoverage> l = log_coverage(*p.playbook, logs, config);
    if (!l.ok()) {
      r.ok = false;
      r.err += std::string("arena: error: ") + l.error().what() + "\n";
      return r;
    }
    seen = l.value();
    r.out += log_coverage_summary(*seen);
  }
  Json json = to_json(c);
  if (seen) json["logs"] = to_json(*seen);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const bool written = !ec && write_text_file(out_dir / "coverage.json", json.dump(1) + "\n") &&
                       write_text_file(out_dir / "coverage.html", coverage_html(c, seen, command));
  if (!written) {
    r.ok = false;
    r.err += out_dir.string() + ": cannot write coverage.json and coverage.html there\n";
    return r;
  }
  r.out += "wrote " + (out_dir / "coverage.json").string() + " and " +
           (out_dir / "coverage.html").string() + "\n";
  return r;
}

PlaybookCommandResult check_playbook_files(const std::vector<std::filesystem::path>& files,
                                           bool coverage) {
  PlaybookCommandResult r;
  for (const std::filesystem::path& f : files) {
    if (f.extension() == ".playbook" || f.extension() == ".plb") {
      const stp::plays::PlaybookParse p = stp::plays::load_playbook(f);
      add_errors(p.errors, r);
      if (p.playbook) {
        for (const stp::plays::PlaybookEntry& e : p.playbook->entries)
          r.out += summary_line(e.play, f.string() + " [" + format_weight(e.weight) + "]");
        if (coverage) add_coverage_holes(f, *p.playbook, r);
      }
    } else {
      const stp::plays::PlayParse p = stp::plays::load_play(f);
      add_errors(p.errors, r);
      if (p.play) r.out += summary_line(*p.play, f.string());
    }
  }
  return r;
}

PlaybookCommandResult show_playbook_file(const std::filesystem::path& file) {
  PlaybookCommandResult r;
  if (file.extension() == ".playbook" || file.extension() == ".plb") {
    const stp::plays::PlaybookParse p = stp::plays::load_playbook(file);
    add_errors(p.errors, r);
    if (!p.playbook) return r;
    for (const stp::plays::PlaybookEntry& e : p.playbook->entries)
      r.out += "# weight " + format_weight(e.weight) + ", from " + e.source + "\n" +
               stp::plays::to_text(e.play) + "\n";
    return r;
  }
  const stp::plays::PlayParse p = stp::plays::load_play(file);
  add_errors(p.errors, r);
  if (p.play) r.out = stp::plays::to_text(*p.play);
  return r;
}

}  // namespace arena
