# arena/report: what people read: the HTML reports and their tables, SVG plots, the field
# picture of a log frame, the replay page of a log, the camera view with its vision overlay, and a
# match's folder.

# The replay page's markup, style and script (replay/) embedded as C++ (replay_assets.h).
set(replay_dir ${CMAKE_CURRENT_SOURCE_DIR}/replay)
set(replay_scripts ${replay_dir}/labels.js ${replay_dir}/replay.js)
string(REPLACE ";" "|" replay_scripts_arg "${replay_scripts}")  # one argument to the script
set(replay_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
add_custom_command(
  OUTPUT ${replay_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${replay_assets_cpp} -DMARKUP=${replay_dir}/replay.html
          -DSTYLE=${replay_dir}/replay.css -DSCRIPTS=${replay_scripts_arg}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${replay_dir}/replay.html
          ${replay_dir}/replay.css ${replay_scripts}
  COMMENT "Embedding the replay page's files"
  VERBATIM)

find_package(simdjson REQUIRED)

arena_room(report
  SOURCES
    html_document.cpp
    svg_plot.cpp
    label_placement.cpp
    field_svg.cpp
    log_header.cpp
    log_frame.cpp
    replay_strings.cpp
    replay_log_reader.cpp
    replay_page.cpp
    ${replay_assets_cpp}
    team_totals_report.cpp
    html_report_tables.cpp
    game_quality_html.cpp
    tournament_html_report.cpp
    ab_html_report.cpp
    sweep_html_report.cpp
    branch_html_report.cpp
    regret_html_report.cpp
    match_report.cpp
    match_html_report.cpp
    match_folder.cpp
    overlay.cpp
    team_view.cpp
    coverage_report.cpp
    reproduce_html_report.cpp
  LINKS arena_batch)
target_link_libraries(arena_report PRIVATE simdjson::simdjson)
