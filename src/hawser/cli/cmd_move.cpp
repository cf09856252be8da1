// `hawser move`: the vessel moved to a new position with the winches locked, by running the
// winches, or reset with the lines re-placed by their INILIN (manual 3.7.4, 3.4.3.9); optionally
// the equilibrium of the moved system and the mooring file of the moved state.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/move_report.hpp"

namespace hawser::cli {

namespace {

constexpr std::size_t planar_values = 3; ///< x1, x2, heading
constexpr Eigen::Index heading = 5;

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

/// A pose from X1, X2, HEADING (the rest of `base`) or X1, X2, X3, ROLL, PITCH, HEADING; angles
/// in degrees.
Vec6 pose_from(std::string_view option, const std::string& text, const Vec6& base) {
    const auto c = parse_numbers(option, text, {planar_values, 6});
    Vec6 p = base;
    if (c.size() == planar_values) {
        p << c[0], c[1], base[2], base[3], base[4], units::from_degrees(c[2]);
    } else {
        p << c[0], c[1], c[2], units::from_degrees(c[3]), units::from_degrees(c[4]),
            units::from_degrees(c[5]);
    }
    return p;
}

/// The increments of --by as a pose increment (angles in degrees).
Vec6 increment_from(const std::string& text) {
    return pose_from("--by", text, Vec6::Zero());
}

int run_move(const MoveArgs& args) {
    if (args.to.has_value() == args.by.has_value())
        throw InputError({"move", 0, 0}, "give the new position with --to or the move with --by");
    auto l = load_system(args.case_file, args.ata_off, args.broken);
    auto& system = l.system;
    const bool six = system.six_dof;

    Vec6 from = system.initial_pose;
    if (args.from_equilibrium) {
        const auto e = mooring::find_equilibrium(system);
        if (!e.ok()) {
            std::cerr << report::equilibrium_not_found(e);
            return 1;
        }
        from = e.solution.pose;
    }
    const Vec6 to =
        args.to ? pose_from("--to", *args.to, from) : Vec6(from + increment_from(*args.by));

    mooring::MoveResult move;
    if (args.winches) {
        const Vec6 d = to - from;
        if (d[2] != 0.0 || d[3] != 0.0 || d[4] != 0.0)
            throw InputError({args.to ? "--to" : "--by", 0, 0},
                             "a winch move changes X1, X2 and the heading only (3-DOF, manual "
                             "3.7.4); give three values");
        move = mooring::move_by_winches(
            system.lines, from, Vec3(d[0], d[1], d[heading]), system.positioning);
    } else if (args.reset) {
        move = mooring::reset_vessel_position(system.lines, from, to, system.positioning);
    } else {
        move = mooring::move_with_winches_locked(system.lines, from, to, system.positioning);
    }
    if (move.status == SolveStatus::invalid_input) {
        fmt::print(stderr, "error: {}\n", move.message);
        return 2;
    }

    std::optional<mooring::Equilibrium> e;
    if (args.equilibrium && move.ok()) {
        // The moved system: its lines as the move left them, from where the move put the vessel.
        mooring::StaticSystem moved = system;
        moved.lines = move.lines;
        e = mooring::find_equilibrium(moved, move.pose_after);
    }

    if (args.json)
        std::cout << report::dump(report::move_json(move, six, e));
    else
        std::cout << report::move_report(move, six, e);

    if (!args.write_mooring.empty() && move.ok()) {
        // The state the next analysis starts from: at the equilibrium when it was asked for
        // ("Move vessel to equilibrium position? (Y)"), else where the move put the vessel.
        Vec6 pose = move.pose_after;
        auto lines = move.lines;
        if (e && e->ok()) {
            pose = e->solution.pose;
            lines = mooring::place_lines(lines, pose, system.positioning);
        }
        io::write_mooring_file(mooring::mooring_system_at(l.c.mooring, lines, pose),
                               args.write_mooring);
        fmt::print(stderr, "moved system written to {}\n", args.write_mooring);
    }
    if (!move.ok()) {
        fmt::print(stderr, "error: {}\n", move.message);
        return 1;
    }
    return e && !e->ok() ? 1 : 0;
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
