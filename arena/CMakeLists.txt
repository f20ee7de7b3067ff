# arena: the harness around the world (DESIGN.md section 1): strict JSON input, scenarios,
# team configs, perceiving and acting teams and their error reports, the match log with its
# SHA-256 digest, camera views as PNG, field pictures from logs as SVG, and the `arena` command
# line program.
add_library(arena STATIC
  json_reader.cpp
  json_writer.cpp
  shell_word.cpp
  config_json.cpp
  scenario.cpp
  sha256.cpp
  bandit.cpp
  playbook_cli.cpp
  log.cpp
  play_log.cpp
  png_writer.cpp
  team_config_json.cpp
  team_setup.cpp
  perception_config.cpp
  perception_report.cpp
  perceiving_team.cpp
  game_quality.cpp
  game_quality_totals.cpp
  game_quality_html.cpp
  scenario_run.cpp
  formation.cpp
  match.cpp
  match_report.cpp
  match_record.cpp
  tournament_spec.cpp
  tournament.cpp
  tournament_cli.cpp
  ab.cpp
  regret.cpp
  regret_verdicts.cpp
  junit.cpp
  overlay.cpp
  team_view.cpp
  field_svg.cpp
  log_frame.cpp
  journal.cpp
  statistics.cpp
  standings.cpp
  html_escape.cpp
  svg_plot.cpp
  html_document.cpp
  html_report_tables.cpp
  team_totals_report.cpp
  tournament_html_report.cpp
  ab_html_report.cpp
  regret_html_report.cpp
  match_html_report.cpp
)
target_include_directories(arena PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(arena PUBLIC sim stp nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)

# The `arena` executable, at the top of the build directory (build/arena).
add_executable(arena_cli cli/main.cpp)
target_link_libraries(arena_cli PRIVATE arena CLI11::CLI11)
target_compile_definitions(arena_cli PRIVATE STP_ARENA_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
set_target_properties(arena_cli PROPERTIES
  OUTPUT_NAME arena
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
