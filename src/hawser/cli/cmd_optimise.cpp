// `hawser optimise`: the optimum line tensions (minimax, manual 3.7.8) or the optimum forces of
// lines and manual thrusters (least squares, 3.7.9), the winch runs that realise them and the
// equilibrium of the winched system.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/optimise.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/optimise_report.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

struct OptimiseArgs {
    std::string case_file;
    std::string method = "minimax";
    std::optional<std::string> offset; ///< DX,DY [m], global north, east
    std::vector<int> fixed;
    std::optional<double> min_tension; ///< [kN]
    std::optional<double> max_tension; ///< [kN]
    double weight = 1.0;
    bool no_thrusters = false;
    bool at_file_position = false;
    bool json = false;
    bool ata_off = false;
    std::vector<int> broken;
    std::string write_mooring;
};

/// A tension option in kN, positive and finite, in N.
double tension_option(std::string_view option, double kn) {
    if (!(kn > 0.0) || !std::isfinite(kn))
        throw InputError({std::string(option), 0, 0}, "the tension must be positive (kN)");
    return kn * units::kN;
}

int run_optimise(const OptimiseArgs& args) {
    analysis::OptimiseRequest request;
    request.method = args.method == "least-squares" ? analysis::OptimiseMethod::least_squares
                                                    : analysis::OptimiseMethod::minimax;
    if (args.offset) {
        const auto d = parse_numbers("--offset", *args.offset, {2});
        request.offset = Vec2(d[0], d[1]);
    }
    request.limits.fixed = args.fixed;
    if (args.min_tension)
        request.limits.min_tension = tension_option("--min-tension", *args.min_tension);
    if (args.max_tension)
        request.limits.max_tension = tension_option("--max-tension", *args.max_tension);
    if (request.limits.min_tension && request.limits.max_tension &&
        !(*request.limits.min_tension < *request.limits.max_tension))
        throw InputError({"--min-tension", 0, 0}, "the lower limit must be below --max-tension");
    if (!(args.weight > 0.0) || !std::isfinite(args.weight))
        throw InputError({"--weight", 0, 0}, "the weight parameter c must be positive");
    request.weight_factor = args.weight;
    request.include_thrusters = !args.no_thrusters;
    request.at_equilibrium = !args.at_file_position;
    const auto c = load_case(args.case_file);
    request.system = system_variant(args.ata_off, args.broken);
    const auto r = analysis::optimise(c, request);
    if (r.status == SolveStatus::invalid_input && r.lines.empty()) {
        fmt::print(stderr, "error: {}: {}\n", args.case_file, r.message);
        return 2;
    }
    if (args.json) {
        std::cout << report::dump(report::optimise_json(r));
    } else {
        std::cerr << report::warning_lines(r.warnings);
        std::cout << report::optimise_report(r);
    }
    if (!r.ok()) {
        fmt::print(stderr, "error: {}: {}\n", args.case_file, r.message);
        return r.status == SolveStatus::invalid_input ? 2 : 1;
    }
    if (!args.write_mooring.empty() && r.optimised_system) {
        // The optimum accepted: the lines winched, the thrusters set, the vessel at rest.
        io::write_mooring_file(*r.optimised_system, args.write_mooring);
        fmt::print(stderr, "optimised system written to {}\n", args.write_mooring);
    }
    return 0;
}

} // namespace

Runner add_optimise_command(CLI::App& app) {
    auto args = std::make_shared<OptimiseArgs>();
    auto* cmd = app.add_subcommand(
        "optimise",
        "Optimum line tensions (minimax: the largest horizontal tension as small as possible, "
        "the position an equilibrium) or optimum forces of lines and thrusters (least squares), "
        "with the winch runs and the new equilibrium");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--method", args->method, "minimax (the default) or least-squares")
        ->check(CLI::IsMember({"minimax", "least-squares"}));
    cmd->add_option("--offset",
                    args->offset,
                    "DX,DY: assumed dynamic offset, global north and east [m] (minimax)");
    cmd->add_option("--fixed", args->fixed, "line number(s) whose tension stays unchanged")
        ->delimiter(',');
    cmd->add_option("--min-tension",
                    args->min_tension,
                    "lower limit of the fairlead tension of every free line [kN] (default: half "
                    "its present tension)");
    cmd->add_option("--max-tension",
                    args->max_tension,
                    "upper limit of the fairlead tension [kN] (default: each line's breaking "
                    "strength)");
    cmd->add_option("--weight",
                    args->weight,
                    "least squares: weight parameter c of every line "
                    "and thruster (default 1)");
    cmd->add_flag("--no-thrusters", args->no_thrusters, "least squares: lines only");
    cmd->add_flag("--at-file-position",
                  args->at_file_position,
                  "optimise at the mooring file's position instead of the equilibrium");
    cmd->add_option("--broken", args->broken, "line number(s) broken for the analysis")
        ->delimiter(',');
    cmd->add_option("--write-mooring",
                    args->write_mooring,
                    "OUT.mim: write the mooring file of the winched system at its equilibrium");
    cmd->add_flag("--json", args->json, "one JSON object, SI units");
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    return [args] { return run_optimise(*args); };
}

} // namespace hawser::cli
