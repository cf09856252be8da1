// `hawser forces`: the static external forces at the vessel's position (manual 3.7.3).

#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "hawser/analysis/environment.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/report/forces_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

struct ForcesArgs {
    std::string case_file;
    bool json = false;
};

int run_forces(const ForcesArgs& args) {
    const auto c = load_case(args.case_file);
    const auto r = analysis::forces(c);
    auto table = report::external_forces(r.environment, r.pose, r.dof, r.thrust);
    table.warnings = r.warnings;
    if (args.json) {
        std::cout << report::dump(report::external_forces_json(table));
    } else {
        std::cerr << report::warning_lines(table.warnings);
        std::cout << report::forces_report(r.sea_state, table);
    }
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_forces_command(CLI::App& app) {
    auto args = std::make_shared<ForcesArgs>();
    auto* cmd = app.add_subcommand(
        "forces",
        "Static external forces (wind, current, waves, fixed force) at the vessel's position");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_flag("--json", args->json, "one JSON object, SI units, vessel axes");
    return [args] { return run_forces(*args); };
}

} // namespace hawser::cli
