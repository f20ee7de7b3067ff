# arena/batch: many matches and their figures: tournament specs and runs, journals, standings,
# statistics, A/B comparisons, regret, synthetic bandits, JUnit summaries, and playbook coverage
# (many game states).
arena_room(batch
  SOURCES
    statistics.cpp
    standings.cpp
    journal.cpp
    tournament_spec.cpp
    match_record.cpp
    tournament.cpp
    game_quality_totals.cpp
    paired_quality.cpp
    ab.cpp
    regret_verdicts.cpp
    regret.cpp
    regret_journals.cpp
    bandit.cpp
    junit.cpp
    playbook_coverage.cpp
    log_coverage.cpp
    branch.cpp
    paper_claims.cpp
    reproduction.cpp
    sweep_design.cpp
    sweep_spec.cpp
    sweep.cpp
  LINKS arena_run)
