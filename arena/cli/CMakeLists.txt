# arena/cli: the `arena` command line program: the subcommands as a library (one file each,
# registering its own options; the tests call the batch and playbook commands), and main().
arena_room(commands
  SOURCES
    command.cpp
    tournament_cli.cpp
    playbook_cli.cpp
    scenario_command.cpp
    match_command.cpp
    tournament_command.cpp
    ab_command.cpp
    regret_command.cpp
    merge_command.cpp
    verify_command.cpp
    frame_command.cpp
    render_command.cpp
    view_command.cpp
    bandit_command.cpp
    playbook_command.cpp
    coverage_command.cpp
    export_ssl_command.cpp
    branch_command.cpp
    reproduce_command.cpp
    sweep_command.cpp
  LINKS arena_report arena_ssl CLI11::CLI11)
target_compile_definitions(arena_commands PRIVATE STP_ARENA_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

# The `arena` executable, at the top of the build directory (build/arena).
add_executable(arena_cli main.cpp)
target_link_libraries(arena_cli PRIVATE arena_commands)
set_target_properties(arena_cli PROPERTIES
  OUTPUT_NAME arena
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
