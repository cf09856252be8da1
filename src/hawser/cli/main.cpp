// hawser's command line. Exit codes: 0 ok, 1 some computations failed, 2 bad input,
// 3 internal error; bad arguments keep CLI11's own codes.

#include <exception>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"hawser: static and dynamic analysis of moored vessels"};
    app.require_subcommand(1);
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
    CLI11_PARSE(app, argc, argv);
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
        return 0;
    } catch (const hawser::InputError& e) {
        fmt::print(stderr, "{}\n", e.describe());
        return 2;
    } catch (const hawser::ConvergenceError& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 1;
    } catch (const hawser::NotApplicable& e) {
        fmt::print(stderr, "** Chosen method of calculation not applicable ** ({})\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "internal error: {}\n", e.what());
        return 3;
    }
}
