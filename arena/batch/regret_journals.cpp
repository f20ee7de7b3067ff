// Combining `arena regret` journals of one setup on different seeds; see regret_journals.h.
#include "arena/batch/regret_journals.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "arena/batch/journal.h"

namespace arena {

namespace {

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::uint64_t seed : seeds) {
    if (!s.empty()) s += ',';
    s += std::to_string(seed);
  }
  return s;
}

// One folder's finished run: its entries, checked against the setup on the seeds it played.
Result<Journal> read_finished_run(const RegretSetup& setup, const std::filesystem::path& dir) {
  const std::filesystem::path file = journal_path(dir);
  if (!std::filesystem::is_regular_file(file))
    return InputError(dir.string() + ": no " + std::string(kJournalFileName) +
                      " here: not the folder of an `arena regret` run");
  Result<Journal> journal = read_journal(file);
  if (!journal.ok()) return journal.error();
  const std::vector<JournalEntry>& entries = journal.value().entries;
  if (entries.empty()) return InputError(file.string() + ": the run has no finished match yet");
  std::set<std::uint64_t> seeds;
  for (const JournalEntry& e : entries) {
    if (!e.value.contains("seed") || !e.value.at("seed").is_number_unsigned())
      return InputError(file.string() + ":" + std::to_string(e.line) +
                        ": key 'seed': expected the match's seed, a whole number");
    seeds.insert(e.value.at("seed").get<std::uint64_t>());
  }
  RegretSetup own = setup;
  own.seeds.assign(seeds.begin(), seeds.end());
  const Result<TournamentSpec> spec = regret_spec(own);
  if (!spec.ok()) return spec.error();
  if (spec.value().digest != journal.value().header.spec_digest)
    return InputError(file.string() + ": not a run of this setup on seeds " +
                      seeds_text(own.seeds) +
                      " (its spec_digest differs): give the --team, --opponent, --rules, "
                      "--half-s and --config that the run was made with; an unfinished run must "
                      "be finished first with --resume");
  const std::size_t expected = match_jobs(spec.value()).size();
  if (entries.size() != expected)
    return InputError(file.string() + ": an unfinished run: " + std::to_string(entries.size()) +
                      " of its " + std::to_string(expected) +
                      " matches are there; finish it with --resume first");
  return journal;
}

}  // namespace

Result<CombinedRegret> combine_regret_journals(const RegretSetup& setup,
                                               const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty())
    return InputError("--report: name at least one folder of an `arena regret` run");
  std::vector<Journal> runs;
  std::set<std::uint64_t> seeds;
  for (const std::filesystem::path& dir : dirs) {
    Result<Journal> run = read_finished_run(setup, dir);
    if (!run.ok()) return run.error();
    for (const JournalEntry& e : run.value().entries)
      seeds.insert(e.value.at("seed").get<std::uint64_t>());
    runs.push_back(std::move(run.value()));
  }
  RegretSetup all = setup;
  all.seeds.assign(seeds.begin(), seeds.end());
  Result<TournamentSpec> spec = regret_spec(all);
  if (!spec.ok()) return spec.error();
  std::map<std::string, std::int64_t> index_of;
  for (const MatchJob& job : match_jobs(spec.value())) index_of[job.key] = job.index;

  struct Found {
    Json entry;
    std::filesystem::path dir;
  };
  std::map<std::int64_t, Found> found;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const JournalEntry& e : runs[i].entries) {
      const auto at = index_of.find(e.key);
      if (at == index_of.end())  // cannot happen after the digest check, unless keys change
        return InputError(journal_path(dirs[i]).string() + ":" + std::to_string(e.line) +
                          ": match '" + e.key + "' is not one of this setup's");
      Json entry = e.value;
      entry["index"] = at->second;
      const auto [slot, fresh] = found.try_emplace(at->second, Found{entry, dirs[i]});
      if (fresh) continue;
      const Json& before = slot->second.entry;
      if (before.value("log_digest", Json()) != entry.value("log_digest", Json()))
        return InputError(dirs[i].string() + " and " + slot->second.dir.string() +
                          " both played '" + e.key +
                          "' with different results (log digests differ): they are not runs of "
                          "one build and setup");
    }
  }
  CombinedRegret combined;
  combined.spec = std::move(spec.value());
  for (auto& [index, f] : found) combined.entries.push_back(std::move(f.entry));
  return combined;
}

}  // namespace arena
