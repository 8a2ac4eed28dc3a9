// eomgen: symbolic equations of motion for robot arms and mechanisms.
// Exit status: 0 success; 1 a check that was asked for failed; 2 bad input or usage.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "model/model.hpp"
#include "simulation/cleanup_on_signal.hpp"
#include "simplification/inexact_numbers.hpp"

int main(int argc, char** argv) {
    // Floating-point model data are carried at this precision (inexact_numbers.hpp).
    GiNaC::Digits = eomgen::working_digits;
    // Temporary files and directories, and helper programs, go with eomgen when a
    // signal stops it.
    eomgen::install_cleanup_on_signal();
    CLI::App app{"eomgen " EOMGEN_VERSION
                 ": symbolic equations of motion (M, H, G, tau) of robot arms and mechanisms"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "eomgen " EOMGEN_VERSION);
    std::vector<eomgen::Command> commands;
    commands.push_back(eomgen::add_derive_command(app));
    commands.push_back(eomgen::add_check_command(app));
    commands.push_back(eomgen::add_simulate_command(app));
    commands.push_back(eomgen::add_identify_command(app));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    try {
        for (auto& c : commands)
            if (c.app->parsed()) return c.run();
    } catch (const eomgen::ModelError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "eomgen: error: " << e.what() << "\n";
        return 2;
    }
    return 2;
}
