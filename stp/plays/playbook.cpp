// Playbook files; see playbook.h.
#include "stp/plays/playbook.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/wire/input_file.h"

namespace stp::plays {

namespace {

// The file's text, or why it cannot be read ("cannot read the file", "... is a directory").
bool read_text(const std::filesystem::path& path, std::string& out, std::string& why) {
  std::string error;
  if (sim::wire::read_input_file(path, out, error)) return true;
  why = error == "cannot open file" ? "cannot read the file" : "cannot read the file: " + error;
  return false;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// A CMDragons'02 playbook names a play by its file's stem: one word, no path.
bool is_play_stem(std::string_view ref) {
  return !ref.empty() && ref.find_first_of(" \t/\\") == std::string_view::npos;
}

// The plays of the folder by name, parsed once; files that fail to parse are left out here (they
// are reported if the playbook names them by file).
class PlayFolder {
 public:
  explicit PlayFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const PlaybookEntry* by_name(const std::string& name) {
    if (!scanned_) scan();
    const auto it = by_name_.find(name);
    return it == by_name_.end() ? nullptr : &it->second;
  }

 private:
  void scan() {
    scanned_ = true;
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
      if (e.path().extension() == ".play" || e.path().extension() == ".ply")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // deterministic: the first file wins a name clash
    for (const auto& f : files) {
      PlayParse p = load_play(f);
      if (p.play && !by_name_.contains(p.play->name))
        by_name_.emplace(p.play->name, PlaybookEntry{1.0, *p.play, f.string()});
    }
  }

  std::filesystem::path dir_;
  bool scanned_ = false;
  std::map<std::string, PlaybookEntry> by_name_;
};

}  // namespace

PlaybookParse load_playbook(const std::filesystem::path& path) {
  PlaybookParse out;
  const std::string file = path.string();
  std::string text;
  std::string why;
  if (!read_text(path, text, why)) {
    out.errors.push_back({file, 0, 0, why});
    return out;
  }
  Playbook book;
  book.name = path.stem().string();
  // A playbook named without a folder ("x.playbook") looks for its plays in the current one.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  PlayFolder folder(dir);
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size() && out.errors.size() < 20) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    ++number;
    std::string_view line = std::string_view(text).substr(pos, end - pos);
    pos = end + 1;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    const int col = static_cast<int>(first) + 1;
    const std::size_t weight_end = line.find_first_of(" \t", first);
    const std::string_view weight_text = line.substr(
        first, weight_end == std::string_view::npos ? std::string_view::npos : weight_end - first);
    double weight = 0.0;
    const auto [ptr, ec] =
        std::from_chars(weight_text.data(), weight_text.data() + weight_text.size(), weight);
    if (ec != std::errc() || ptr != weight_text.data() + weight_text.size() ||
        !std::isfinite(weight) || weight <= 0.0) {
      out.errors.push_back(
          {file, number, col,
           "expected a positive weight, found '" + std::string(weight_text) + "'"});
      continue;
    }
    const std::string_view ref =
        weight_end == std::string_view::npos ? std::string_view{} : trim(line.substr(weight_end));
    const int ref_col = ref.empty() ? static_cast<int>(line.size()) + 1
                                    : static_cast<int>(ref.data() - line.data()) + 1;
    if (ref.empty()) {
      out.errors.push_back(
          {file, number, ref_col, "expected a play file or play name after the weight"});
      continue;
    }
    PlaybookEntry entry;
    // A play file by its name (`x.play`, `x.ply`), a CMDragons'02 play by its file's stem (`x`
    // for x.ply beside the playbook), or a play by its PLAY name.
    std::string file_ref(ref);
    const bool names_file = ref.ends_with(".play") || ref.ends_with(".ply");
    // The error_code form: a name the file system refuses (too long, say) is no play file, and
    // must not throw.
    std::error_code fs_error;
    if (!names_file && is_play_stem(ref) &&
        std::filesystem::is_regular_file(path.parent_path() / (file_ref + ".ply"), fs_error))
      file_ref += ".ply";
    if (names_file || file_ref.ends_with(".ply")) {
      const std::filesystem::path play_path = path.parent_path() / file_ref;
      PlayParse p = load_play(play_path);
      if (!p.play) {
        if (!p.errors.empty() && p.errors.front().line == 0) {
          out.errors.push_back({file, number, ref_col, "cannot read play file '" + file_ref + "'"});
        } else {
          for (ParseError& e : p.errors) out.errors.push_back(std::move(e));
        }
        continue;
      }
      entry = {weight, std::move(*p.play), play_path.string()};
    } else if (const PlaybookEntry* found = folder.by_name(std::string(ref))) {
      entry = *found;
      entry.weight = weight;
    } else {
      const std::string stem_hint =
          is_play_stem(ref) ? ", nor a play file '" + std::string(ref) + ".ply'" : "";
      out.errors.push_back({file, number, ref_col,
                            "no play named '" + std::string(ref) + "' in " +
                                path.parent_path().string() + " (nor a .play file of that name" +
                                stem_hint + ")"});
      continue;
    }
    const bool duplicate =
        std::any_of(book.entries.begin(), book.entries.end(),
                    [&](const PlaybookEntry& e) { return e.play.name == entry.play.name; });
    if (duplicate) {
      out.errors.push_back({file, number, ref_col, "play '" + entry.play.name + "' listed twice"});
      continue;
    }
    book.entries.push_back(std::move(entry));
    if (end == text.size()) break;
  }
  if (out.errors.empty() && book.entries.empty())
    out.errors.push_back({file, 1, 1, "the playbook lists no play"});
  if (out.errors.empty()) out.playbook = std::move(book);
  return out;
}

void watch_predicates(const Playbook& playbook, world::Predicates& predicates) {
  for (const PlaybookEntry& entry : playbook.entries) {
    for (const Conjunction& c : entry.play.applicable)
      for (const Literal& l : c) predicates.watch(l.call);
    for (const DoneCondition& d : entry.play.done)
      for (const Literal& l : d.when) predicates.watch(l.call);
  }
}

}  // namespace stp::plays
