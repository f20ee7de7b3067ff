# arena/report: what people read: the HTML reports and their tables, SVG plots, the field
# picture of a log frame, the camera view with its vision overlay, and a match's folder.
arena_room(report
  SOURCES
    html_document.cpp
    svg_plot.cpp
    field_svg.cpp
    log_frame.cpp
    team_totals_report.cpp
    html_report_tables.cpp
    game_quality_html.cpp
    tournament_html_report.cpp
    ab_html_report.cpp
    regret_html_report.cpp
    match_report.cpp
    match_html_report.cpp
    match_folder.cpp
    overlay.cpp
    team_view.cpp
    coverage_report.cpp
  LINKS arena_batch)
