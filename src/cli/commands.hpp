// The subcommands of the eomgen program (README.md, "Commands"; `eomgen --help`).
#pragma once

#include <CLI/CLI.hpp>

namespace eomgen {

/// Each registers its options on `app` and returns the handler to run when the
/// subcommand was chosen; the handler returns the exit status.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

Command add_derive_command(CLI::App& app);
/// eomgen check MODEL EXPECTED (check_command.cpp)
Command add_check_command(CLI::App& app);
/// eomgen simulate [MODEL] --to ... (simulate_command.cpp)
Command add_simulate_command(CLI::App& app);
/// eomgen identify MODEL DATA.csv (identify_command.cpp)
Command add_identify_command(CLI::App& app);

}  // namespace eomgen
