// `hawser forces`: the static external forces at the vessel's position (manual 3.7.3).

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/loads/environment_forces.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/thrusters.hpp"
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
    const auto c = io::load_case(args.case_file);
    for (const auto& w : c.warnings)
        fmt::print(stderr, "{}\n", w.describe());
    const Vec6 pose = mooring::initial_pose(c.mooring);
    vessel::Vessel none;
    none.name = "none";
    loads::EnvironmentForces forces;
    try {
        forces = loads::environment_forces(
            c.vessel ? *c.vessel : none, c.sea_state, pose, Vec6::Zero(), c.file.force_options);
    } catch (const std::invalid_argument& e) {
        throw InputError({c.file.path.string(), 0, 0}, e.what());
    }
    // Manual thrusters and the ATA at the vessel's position, at rest (manual 3.7.3).
    std::optional<Vec6> thrust;
    if (c.mooring.thrusters || c.mooring.assistance) {
        thrust = mooring::thrust_forces(c.mooring.thrusters ? &*c.mooring.thrusters : nullptr,
                                        c.mooring.assistance ? &*c.mooring.assistance : nullptr,
                                        pose,
                                        Vec6::Zero())
                     .force;
    }
    auto table = report::external_forces(forces, pose, c.file.force_options.six_dof, thrust);
    if (!c.vessel)
        table.warnings.insert(
            table.warnings.begin(),
            "the case has no vessel: wind, current and wave forces need its data");
    if (args.json) {
        std::cout << report::dump(report::external_forces_json(table));
    } else {
        std::cerr << report::warning_lines(table.warnings);
        std::cout << report::forces_report(c.sea_state, table);
    }
    return 0;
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
