// eomgen: symbolic equations of motion for robot arms and mechanisms.
// Exit status: 0 success; 1 a check that was asked for failed; 2 bad input or usage.
#include <CLI/CLI.hpp>
#include <cln/malloc.h>

#include <cstdlib>
#include <iostream>
#include <exception>
#include <new>

#include <unistd.h>
#include <string>

#include "cli/commands.hpp"
#include "eomgen/result.hpp"
#include "model/model.hpp"
#include "system/cleanup_on_signal.hpp"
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
    // Limits for batch use (a server deriving users' files): given before or after the
    // command's name.
    app.fallthrough();
    double max_seconds = 0, max_memory = 0;
    app.add_option("--max-seconds", max_seconds,
                   "Stop with an error (exit status 2, nothing written) after this many seconds of wall-clock time")
        ->check(CLI::PositiveNumber);
    app.add_option("--max-memory", max_memory,
                   "Limit eomgen's memory (its address space, and that of the compiler and pdflatex it runs) to this "
                   "many MiB; beyond it: an error, exit status 2, nothing written")
        ->check(CLI::PositiveNumber);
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
    if (max_memory > 0 && !eomgen::limit_memory(static_cast<std::size_t>(max_memory * 1048576.0))) {
        std::cerr << "eomgen: error: --max-memory: the limit cannot be set on this system\n";
        return 2;
    }
    if (max_memory > 0)
        // CLN's allocations (GiNaC's numbers) fail with an exception of CLN's own,
        // "Out of virtual memory."; made std::bad_alloc like every other allocation.
        cln::malloc_hook = [](size_t size) -> void* {
            if (void* p = std::malloc(size)) return p;
            throw std::bad_alloc();
        };
    if (max_memory > 0)
        // An allocation that fails where no exception may leave (a destructor, a
        // noexcept function) ends in std::terminate: the same error, not an abort.
        std::set_terminate([] {
            eomgen::clean_up_now();
            static const char message[] =
                "eomgen: error: out of memory (the limit set by --max-memory); nothing was written\n";
            const ssize_t ignored = ::write(2, message, sizeof message - 1);
            (void)ignored;
            ::_exit(2);
        });
    if (max_seconds > 0) eomgen::stop_after_seconds(max_seconds);
    try {
        for (auto& c : commands)
            if (c.app->parsed()) return c.run();
    } catch (const std::bad_alloc&) {
        std::cerr << "eomgen: error: out of memory"
                  << (max_memory > 0 ? " (the limit set by --max-memory, " + std::to_string(static_cast<long>(max_memory)) +
                                           " MiB)"
                                     : std::string())
                  << "; nothing was written\n";
        return 2;
    } catch (const eomgen::ModelError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const eomgen::api::Error& e) {
        std::cerr << (e.located() ? "" : "eomgen: error: ") << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "eomgen: error: " << e.what() << "\n";
        return 2;
    }
    return 2;
}
