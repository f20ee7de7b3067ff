// Table 11 statistics; see transition_stats.h.
#include "stp/skills/transition_stats.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>

namespace stp::skills {

void TransitionStats::add(Skill from, Cause cause, Skill to, std::int64_t count) {
  if (count <= 0) return;
  counts_[Key{from, cause, to}] += count;
}

void TransitionStats::merge(const TransitionStats& other) {
  for (const auto& [key, n] : other.counts_) counts_[key] += n;
}

std::int64_t TransitionStats::count(Skill from, Cause cause, Skill to) const {
  const auto it = counts_.find(Key{from, cause, to});
  return it == counts_.end() ? 0 : it->second;
}

std::int64_t TransitionStats::total_from(Skill from) const {
  std::int64_t n = 0;
  for (const auto& [key, c] : counts_)
    if (std::get<0>(key) == from) n += c;
  return n;
}

std::int64_t TransitionStats::total() const {
  std::int64_t n = 0;
  for (const auto& [key, c] : counts_) n += c;
  return n;
}

std::vector<TransitionRow> TransitionStats::rows() const {
  std::vector<TransitionRow> out;
  out.reserve(counts_.size());
  std::optional<Skill> current;
  std::int64_t skill_total = 0;
  for (const auto& [key, n] : counts_) {
    const auto [from, cause, to] = key;
    TransitionRow row{from, cause, to, n, 0.0, false};
    if (current != from) {
      current = from;
      skill_total = total_from(from);
      row.first_of_skill = true;
    }
    row.percent = 100.0 * static_cast<double>(n) / static_cast<double>(skill_total);
    out.push_back(row);
  }
  return out;
}

namespace {

std::string pad_right(const std::string& s, std::size_t width) {
  return s + std::string(width > s.size() ? width - s.size() : 0, ' ');
}

std::string pad_left(const std::string& s, std::size_t width) {
  return std::string(width > s.size() ? width - s.size() : 0, ' ') + s;
}

}  // namespace

std::string TransitionStats::table() const {
  using Cells = std::array<std::string, 5>;
  std::vector<Cells> lines{{"Skill", "Cause", "Transition", "Count", "Percent"}};
  for (const TransitionRow& r : rows()) {
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.2f%%", r.percent);
    lines.push_back({r.first_of_skill ? to_string(r.skill) : "", to_string(r.cause),
                     to_string(r.to), std::to_string(r.count), percent});
  }
  std::array<std::size_t, 5> width{};
  for (const Cells& cells : lines)
    for (std::size_t i = 0; i < cells.size(); ++i) width[i] = std::max(width[i], cells[i].size());
  std::string out;
  for (const Cells& cells : lines) {
    out += pad_right(cells[0], width[0]) + "  " + pad_right(cells[1], width[1]) + "  " +
           pad_right(cells[2], width[2]) + "  " + pad_left(cells[3], width[3]) + "  " +
           pad_left(cells[4], width[4]) + "\n";
  }
  return out;
}

}  // namespace stp::skills
