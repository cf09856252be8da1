// `hawser move`: the vessel moved to a new position with the winches locked, by running the
// winches, or reset with the lines re-placed by their INILIN (manual 3.7.4, 3.4.3.9); optionally
// the equilibrium of the moved system and the mooring file of the moved state.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/move_report.hpp"

namespace hawser::cli {

namespace {

constexpr std::size_t planar_values = 3; ///< x1, x2, heading

struct MoveArgs {
    std::string case_file;
    std::optional<std::string> to; ///< X1, X2, HEADING [m, m, deg] or all six
    std::optional<std::string> by; ///< DX1, DX2, DPSI [m, m, deg] or all six
    bool winches = false;
    bool locked = false;
    bool reset = false;
    bool from_equilibrium = false;
    bool equilibrium = false;
    bool json = false;
    bool ata_off = false;
    std::vector<int> broken;
    std::string write_mooring;
};

/// The pose (or increment) of --to or --by: X1, X2, HEADING or X1, X2, X3, ROLL, PITCH,
/// HEADING, angles in degrees; `planar` is set for the three-value form.
Vec6 pose_from(std::string_view option, const std::string& text, bool& planar) {
    const auto c = parse_numbers(option, text, {planar_values, 6});
    Vec6 p = Vec6::Zero();
    planar = c.size() == planar_values;
    if (planar) {
        p << c[0], c[1], 0.0, 0.0, 0.0, units::from_degrees(c[2]);
    } else {
        p << c[0], c[1], c[2], units::from_degrees(c[3]), units::from_degrees(c[4]),
            units::from_degrees(c[5]);
    }
    return p;
}

int run_move(const MoveArgs& args) {
    if (args.to.has_value() == args.by.has_value())
        throw InputError({"move", 0, 0}, "give the new position with --to or the move with --by");
    analysis::MoveRequest request;
    request.relative = args.by.has_value();
    request.target = args.to ? pose_from("--to", *args.to, request.planar_target)
                             : pose_from("--by", *args.by, request.planar_target);
    if (args.winches && !request.planar_target)
        throw InputError({args.to ? "--to" : "--by", 0, 0},
                         "a winch move changes X1, X2 and the heading only (3-DOF, manual "
                         "3.7.4); give three values");
    request.how = args.winches ? analysis::MoveHow::winches_running
                  : args.reset ? analysis::MoveHow::reset
                               : analysis::MoveHow::winches_locked;
    request.from_equilibrium = args.from_equilibrium;
    request.equilibrium_after = args.equilibrium;
    const auto c = load_case(args.case_file);
    request.system = system_variant(args.ata_off, args.broken);
    const auto r = analysis::move(c, request);
    if (r.start && !r.start->ok()) {
        std::cerr << report::equilibrium_not_found(*r.start); // nothing moved
        return 1;
    }
    if (r.move.status == SolveStatus::invalid_input) {
        fmt::print(stderr, "error: {}\n", r.move.message);
        return 2;
    }
    if (args.json)
        std::cout << report::dump(report::move_json(r.move, r.dof, r.equilibrium));
    else
        std::cout << report::move_report(r.move, r.dof, r.equilibrium);
    if (!args.write_mooring.empty() && r.moved_system) {
        // The state the next analysis starts from: at the equilibrium when it was asked for
        // ("Move vessel to equilibrium position? (Y)"), else where the move put the vessel.
        io::write_mooring_file(*r.moved_system, args.write_mooring);
        fmt::print(stderr, "moved system written to {}\n", args.write_mooring);
    }
    if (!r.move.ok()) {
        fmt::print(stderr, "error: {}\n", r.move.message);
        return 1;
    }
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_move_command(CLI::App& app) {
    auto args = std::make_shared<MoveArgs>();
    auto* cmd = app.add_subcommand(
        "move",
        "Move the vessel with the winches locked, by running the winches, or reset its position "
        "(lines re-placed by INILIN)");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    auto* to = cmd->add_option("--to",
                               args->to,
                               "X1,X2,HEADING: new position [m, m, deg] (or X1,X2,X3,ROLL,PITCH,"
                               "HEADING)");
    auto* by =
        cmd->add_option("--by", args->by, "DX1,DX2,DPSI: move [m, m, deg] (or six increments)");
    to->excludes(by);
    auto* winches =
        cmd->add_flag("--winches", args->winches, "move by running the winches (3-DOF)");
    auto* locked = cmd->add_flag("--locked", args->locked, "winches locked (the default)");
    auto* reset = cmd->add_flag(
        "--reset", args->reset, "reset the position: lines re-initialised by their INILIN");
    winches->excludes(locked)->excludes(reset);
    locked->excludes(reset);
    cmd->add_flag("--from-equilibrium",
                  args->from_equilibrium,
                  "start from the case's equilibrium instead of the mooring file's position");
    cmd->add_flag(
        "--equilibrium", args->equilibrium, "then solve the equilibrium of the moved system");
    cmd->add_option("--broken", args->broken, "line number(s) broken for the analysis")
        ->delimiter(',');
    cmd->add_option("--write-mooring",
                    args->write_mooring,
                    "OUT.mim: write the mooring file of the moved system (at the equilibrium "
                    "with --equilibrium)");
    cmd->add_flag("--json", args->json, "one JSON object, SI units");
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    return [args] { return run_move(*args); };
}

} // namespace hawser::cli
