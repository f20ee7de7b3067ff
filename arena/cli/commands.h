// The subcommands of the `arena` program, in the order `arena --help` lists them; each adds
// itself and its options to the program's app (one file each, named for the subcommand).
#pragma once

#include <CLI/CLI.hpp>

#include "arena/cli/command.h"

namespace arena::cli {

Command add_scenario_command(CLI::App& app);    // scenario_command.cpp
Command add_match_command(CLI::App& app);       // match_command.cpp
Command add_tournament_command(CLI::App& app);  // tournament_command.cpp
Command add_ab_command(CLI::App& app);          // ab_command.cpp
Command add_regret_command(CLI::App& app);      // regret_command.cpp
Command add_merge_command(CLI::App& app);       // merge_command.cpp
Command add_verify_command(CLI::App& app);      // verify_command.cpp
Command add_frame_command(CLI::App& app);       // frame_command.cpp
Command add_render_command(CLI::App& app);      // render_command.cpp
Command add_view_command(CLI::App& app);        // view_command.cpp
Command add_bandit_command(CLI::App& app);      // bandit_command.cpp
Command add_playbook_command(CLI::App& app);    // playbook_command.cpp
Command add_coverage_command(CLI::App& app);    // coverage_command.cpp
Command add_export_ssl_command(CLI::App& app);  // export_ssl_command.cpp
Command add_branch_command(CLI::App& app);      // branch_command.cpp
Command add_reproduce_command(CLI::App& app);   // reproduce_command.cpp
Command add_sweep_command(CLI::App& app);       // sweep_command.cpp

}  // namespace arena::cli
