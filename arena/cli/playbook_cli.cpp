// Checking and printing plays and playbooks; see playbook_cli.h.
#include "arena/cli/playbook_cli.h"

#include <cstdio>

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

std::string format_weight(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", w);
  return buf;
}

}  // namespace

PlaybookCommandResult check_playbook_files(const std::vector<std::filesystem::path>& files) {
  PlaybookCommandResult r;
  for (const std::filesystem::path& f : files) {
    if (f.extension() == ".playbook" || f.extension() == ".plb") {
      const stp::plays::PlaybookParse p = stp::plays::load_playbook(f);
      add_errors(p.errors, r);
      if (p.playbook) {
        for (const stp::plays::PlaybookEntry& e : p.playbook->entries)
          r.out += summary_line(e.play, f.string() + " [" + format_weight(e.weight) + "]");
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
