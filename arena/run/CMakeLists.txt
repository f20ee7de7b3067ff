# arena/run: one scenario or match, from the scenario file to its log and summary: perceiving
# and acting teams, their perception scores, the game-quality figures and the run profile.
arena_room(run
  SOURCES
    profile.cpp
    perception_report.cpp
    game_quality.cpp
    run_events.cpp
    expect.cpp
    match_summary.cpp
    scenario.cpp
    perceiving_team.cpp
    scenario_run.cpp
    formation.cpp
    match.cpp
    logged_moment.cpp
  LINKS arena_log)
