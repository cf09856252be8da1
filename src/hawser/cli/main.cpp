// hawser's command line. Exit codes (README, "Exit codes"): 0 ok, 1 an analysis failed, 2 bad
// input (a file, a case, or the command line itself), 3 internal error.

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/core/error.hpp"
#include "hawser/mais/input_system.hpp"
#include "hawser/mais/line_editor.hpp"
#include "hawser/mais/menu_program.hpp"

namespace {

/// The process's exit codes.
enum ExitCode : int {
    exit_ok = 0,
    exit_analysis_failed = 1,
    exit_bad_input = 2,
    exit_internal_error = 3,
};

/// The arguments after the program name, and whether they start the menu program: none, `mais`
/// and its options, or only the menu program's options (`/BATCH=ON`, `--batch`).
bool starts_menu_program(std::vector<std::string>& arguments) {
    if (!arguments.empty() && arguments.front() == "mais") {
        arguments.erase(arguments.begin());
        return true;
    }
    return arguments.empty() || hawser::mais::menu_program_options(arguments).has_value();
}

/// The interactive menu program (docs/user/mais.md) on the console; its exit status.
int run_menu_program(const std::vector<std::string>& arguments) {
    const auto options = hawser::mais::menu_program_options(arguments);
    if (!options) {
        std::cerr << "usage: hawser [mais] [/BATCH=ON | /BATCH=OFF | --batch]\n";
        return hawser::mais::exit_status::error;
    }
    auto terminal = hawser::mais::make_console_terminal(std::cout);
    auto input_options = *options;
    input_options.screen_is_terminal = terminal->interactive();
    hawser::mais::DiskFiles files;
    hawser::mais::InputSystem input(*terminal, std::cout, files, input_options);
    const int status = hawser::mais::run_menu_program(input, std::filesystem::current_path());
    std::cout.flush();
    return status;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> arguments(argv + 1, argv + argc);
    if (starts_menu_program(arguments)) {
        try {
            return run_menu_program(arguments);
        } catch (const std::exception& e) {
            fmt::print(stderr, "internal error: {}\n", e.what());
            return exit_internal_error;
        }
    }
    CLI::App app{"hawser: static and dynamic analysis of moored vessels; without a command, "
                 "the interactive menu program (hawser mais)"};
    app.require_subcommand(1);
    app.add_subcommand("mais",
                       "The interactive menu program (also: no command); /BATCH=ON or "
                       "--batch for batch operation")
        ->allow_extras();
    const auto run_line = hawser::cli::add_line_command(app);
    const auto run_characteristics = hawser::cli::add_characteristics_command(app);
    const auto run_check = hawser::cli::add_check_command(app);
    const auto run_spectrum = hawser::cli::add_spectrum_command(app);
    const auto run_forces = hawser::cli::add_forces_command(app);
    const auto run_equilibrium = hawser::cli::add_equilibrium_command(app);
    const auto run_stiffness = hawser::cli::add_stiffness_command(app);
    const auto run_restoring = hawser::cli::add_restoring_command(app);
    const auto run_transient = hawser::cli::add_transient_command(app);
    const auto run_motion = hawser::cli::add_motion_command(app);
    const auto run_convert = hawser::cli::add_convert_command(app);
    const auto run_move = hawser::cli::add_move_command(app);
    const auto run_optimise = hawser::cli::add_optimise_command(app);
    const auto run_tension = hawser::cli::add_tension_command(app);
    const auto run_line_dynamics = hawser::cli::add_line_dynamics_command(app);
    const auto run_assess = hawser::cli::add_assess_command(app);
    const auto run_worst = hawser::cli::add_worst_environment_command(app);
    const auto run_lts = hawser::cli::add_lts_command(app);
    const auto run_plot = hawser::cli::add_plot_command(app);
    const auto run_distances = hawser::cli::add_distances_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 prints the help (--help, exit 0) or the error naming the option; any error of
        // the command line itself is bad input, not one of CLI11's own codes (100-127).
        return app.exit(e) == 0 ? exit_ok : exit_bad_input;
    }
    try {
        if (app.got_subcommand("line")) return run_line();
        if (app.got_subcommand("characteristics")) return run_characteristics();
        if (app.got_subcommand("check")) return run_check();
        if (app.got_subcommand("spectrum")) return run_spectrum();
        if (app.got_subcommand("forces")) return run_forces();
        if (app.got_subcommand("equilibrium")) return run_equilibrium();
        if (app.got_subcommand("stiffness")) return run_stiffness();
        if (app.got_subcommand("restoring")) return run_restoring();
        if (app.got_subcommand("transient")) return run_transient();
        if (app.got_subcommand("motion")) return run_motion();
        if (app.got_subcommand("convert")) return run_convert();
        if (app.got_subcommand("move")) return run_move();
        if (app.got_subcommand("optimise")) return run_optimise();
        if (app.got_subcommand("tension")) return run_tension();
        if (app.got_subcommand("line-dynamics")) return run_line_dynamics();
        if (app.got_subcommand("assess")) return run_assess();
        if (app.got_subcommand("worst-environment")) return run_worst();
        if (app.got_subcommand("lts")) return run_lts();
        if (app.got_subcommand("plot")) return run_plot();
        if (app.got_subcommand("distances")) return run_distances();
        return exit_ok;
    } catch (const hawser::InputError& e) {
        fmt::print(stderr, "{}\n", e.describe());
        return exit_bad_input;
    } catch (const hawser::ConvergenceError& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return exit_analysis_failed;
    } catch (const hawser::NotApplicable& e) {
        fmt::print(stderr, "** Chosen method of calculation not applicable ** ({})\n", e.what());
        return exit_analysis_failed;
    } catch (const hawser::InternalError& e) {
        // HAWSER_ASSERT: the message already says "internal error at FILE:LINE".
        fmt::print(stderr, "{}\nthis is a bug in hawser, not in the input\n", e.what());
        return exit_internal_error;
    } catch (const std::exception& e) {
        fmt::print(stderr, "internal error: {}\n", e.what());
        return exit_internal_error;
    } catch (...) {
        fmt::print(stderr, "internal error: an unknown exception\n");
        return exit_internal_error;
    }
}
