# arena: the harness around the world (DESIGN.md section 1), in rooms that are build targets,
# lowest first (docs/architecture.md): each room's library links only the rooms below it, and
# check_rooms.cmake fails the build when a file includes a room above its own.
#
#   io      strict JSON input and output, configs, team setups, SHA-256, PNG, number text
#   log     the match log: sinks, frame lines, the play part of a line, reading it back
#   ssl     the SSL formats: vision and referee messages, the SSL log file, the export to it
#   run     a scenario or match: perceiving and acting teams, their scores, the summary
#   batch   many matches: tournaments, journals, standings, statistics, A/B, regret, bandits
#   report  pictures and pages: HTML reports, SVG plots and fields, camera views
#   cli     the `arena` command line program, one file per subcommand
add_custom_target(arena_rooms
  COMMAND ${CMAKE_COMMAND} -DARENA_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rooms.cmake
  COMMENT "Checking that no arena room includes a room above it")

# A room's library: its sources, the rooms (and other libraries) it links publicly.
function(arena_room name)
  cmake_parse_arguments(ROOM "" "" "SOURCES;LINKS" ${ARGN})
  add_library(arena_${name} STATIC ${ROOM_SOURCES})
  target_include_directories(arena_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(arena_${name} PUBLIC ${ROOM_LINKS})
  add_dependencies(arena_${name} arena_rooms)
endfunction()

add_subdirectory(io)
add_subdirectory(log)
add_subdirectory(ssl)
add_subdirectory(run)
add_subdirectory(batch)
add_subdirectory(report)
add_subdirectory(cli)

# Every room, for the tests and benchmarks.
add_library(arena INTERFACE)
target_link_libraries(arena INTERFACE arena_commands)
