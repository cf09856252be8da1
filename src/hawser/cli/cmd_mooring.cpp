// Mooring-system statics of a case (manual 3.7): `hawser equilibrium`, `hawser stiffness`,
// `hawser restoring` and `hawser transient`.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/positioning_report.hpp"
#include "hawser/report/tables.hpp"
#include "hawser/report/transient_report.hpp"

namespace hawser::cli {

namespace {

struct CaseArgs {
    std::string case_file;
    bool json = false;
    bool csv = false;
    bool ata_off = false;
    double direction_deg = 0.0;
    std::string offsets = "0:50:5";
    std::string yaw;                        ///< heading rotations of a yaw restoring curve [deg]
    std::string axes = "vessel";            ///< stiffness: "vessel" or "global"
    std::vector<int> broken;                ///< transient: broken at t = 0
    std::vector<int> broken_static;         ///< broken before the analysis (--broken)
    std::optional<std::string> reference;   ///< reference point, vessel axes [m]
    std::optional<std::string> point;       ///< transient: followed point, vessel axes [m]
    std::optional<std::string> fixed_point; ///< transient: fixed point, global [m]
    std::string keep_final;                 ///< transient: mooring file of the last position
    double time_step = mooring::TimeIntegrationOptions{}.time_step;
    double duration = mooring::TimeIntegrationOptions{}.duration;
    bool rk4 = false;
};

analysis::SystemVariant variant(const CaseArgs& args) {
    return system_variant(args.ata_off, args.broken_static);
}

std::optional<Vec3> point_option(std::string_view option, const std::optional<std::string>& text) {
    if (!text) return std::nullopt;
    return parse_point(option, *text);
}

int run_equilibrium(const CaseArgs& args) {
    analysis::EquilibriumRequest request;
    request.reference_point = point_option("--reference-point", args.reference);
    const auto c = load_case(args.case_file);
    request.system = variant(args);
    const auto r = analysis::equilibrium(c, request);
    if (args.json) {
        std::cout << report::dump(
            report::equilibrium_json(r.equilibrium, r.dof, r.reference_point));
    } else {
        std::cerr << report::warning_lines(r.warnings);
        std::cout << report::equilibrium_report(r.equilibrium, r.dof, r.reference_point);
    }
    return r.ok() ? 0 : 1;
}

int run_stiffness(const CaseArgs& args) {
    const auto c = load_case(args.case_file);
    analysis::StiffnessRequest request;
    request.system = variant(args);
    request.axes =
        args.axes == "global" ? mooring::StiffnessAxes::global : mooring::StiffnessAxes::vessel;
    const auto r = analysis::stiffness(c, request);
    if (args.json)
        std::cout << report::dump(report::stiffness_json(r.stiffness, r.dof));
    else
        std::cout << report::stiffness_report(r.stiffness, r.dof, r.axes);
    return r.ok() ? 0 : 1;
}

/// `restoring --yaw GRID`: the moment (and forces) against the heading rotation.
int run_yaw_restoring(const CaseArgs& args, const analysis::Case& c) {
    analysis::RestoringRequest request;
    request.system = variant(args);
    request.yaw = true;
    for (const double r : io::parse_signed_grid("--yaw", args.yaw, io::grid_limits::restoring))
        request.offsets.push_back(units::from_degrees(r));
    const auto r = analysis::restoring(c, request);
    const auto& lines = c.positioning().lines;
    std::cerr << report::yaw_restoring_failures(r.points);
    if (args.json)
        std::cout << report::dump(report::yaw_restoring_json(r.points, lines));
    else if (args.csv)
        std::cout << report::yaw_restoring_csv(r.points, lines);
    else
        std::cout << report::yaw_restoring_report(r.points);
    return r.ok() ? 0 : 1;
}

int run_restoring(const CaseArgs& args) {
    const auto c = load_case(args.case_file);
    if (!args.yaw.empty()) return run_yaw_restoring(args, c);
    analysis::RestoringRequest request;
    request.system = variant(args);
    request.offsets = io::parse_signed_grid("--offsets", args.offsets, io::grid_limits::restoring);
    request.direction = units::from_degrees(args.direction_deg);
    const auto r = analysis::restoring(c, request);
    const auto& lines = c.positioning().lines;
    std::cerr << report::restoring_failures(r.points);
    if (args.json)
        std::cout << report::dump(report::restoring_json(r.direction, r.points, lines));
    else if (args.csv)
        std::cout << report::restoring_csv(r.points, lines);
    else
        std::cout << report::restoring_report(r.direction, r.points);
    return r.ok() ? 0 : 1;
}

/// --dt and --duration, refused before anything is computed when they are not positive or ask
/// for more steps than the limit (TimeIntegrationOptions::max_steps).
mooring::TimeIntegrationOptions integration_options(const CaseArgs& args) {
    mooring::TimeIntegrationOptions o;
    o.time_step = args.time_step;
    o.duration = args.duration;
    o.integrator =
        args.rk4 ? mooring::Integrator::runge_kutta_4 : mooring::Integrator::modified_euler;
    try {
        (void)mooring::step_count(o);
    } catch (const InputError& e) {
        const auto& field = e.where().field;
        if (field == "TimeIntegrationOptions::time_step") throw invalid_value("--dt", e.what());
        if (field == "TimeIntegrationOptions::duration")
            throw invalid_value("--duration", e.what());
        throw invalid_value(
            "--duration", fmt::format("{}; give a longer --dt or a shorter --duration", e.what()));
    }
    return o;
}

int run_transient(const CaseArgs& args) {
    analysis::TransientRequest request;
    mooring::TransientOptions& o = request.transient;
    o.point = point_option("--point", args.point).value_or(Vec3::Zero());
    o.fixed_point = point_option("--fixed-point", args.fixed_point);
    o.broken_lines = args.broken;
    o.integration = integration_options(args);
    o.offset_direction = units::from_degrees(args.direction_deg);
    const auto c = load_case(args.case_file);
    request.system = variant(args);
    const auto r = analysis::transient(c, request);
    if (!r.intact.ok()) {
        std::cerr << report::equilibrium_not_found(r.intact);
        return 1;
    }
    if (args.json) {
        nlohmann::json j = report::transient_json(r.transient, o);
        j["max_tension_with_motion"] = r.tension_maximum
                                           ? report::transient_tension_json(*r.tension_maximum)
                                           : nlohmann::json();
        std::cout << report::dump(j);
    } else if (args.csv) {
        std::cout << report::transient_csv(r.transient);
    } else {
        std::cout << report::transient_report(r.transient, o);
        if (r.tension_maximum)
            std::cout << "\n" << report::transient_tension_block(*r.tension_maximum);
    }
    if (!args.keep_final.empty() && r.final_system) {
        // The vessel remains in its last position (manual 3.7.10): the mooring file the next
        // analysis reads, with the lines placed there and the broken ones INTACT = 0.
        io::write_mooring_file(*r.final_system, args.keep_final);
        std::cerr << report::final_position_note(r.transient.final_pose, args.keep_final);
    }
    if (!r.ok()) fmt::print(stderr, "{}\n", r.message);
    return r.ok() ? 0 : 1;
}

CLI::App* case_command(CLI::App& app, const char* name, const char* help, CaseArgs& args) {
    auto* cmd = app.add_subcommand(name, help);
    cmd->add_option("case", args.case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_flag("--ata-off", args.ata_off, "switch the automatic thruster assistance off");
    return cmd;
}

/// `--broken N,...`: lines broken (INTACT = 0) for the whole analysis.
void add_broken_option(CLI::App* cmd, CaseArgs& args) {
    cmd->add_option("--broken", args.broken_static, "line number(s) broken for the analysis")
        ->delimiter(',');
}

} // namespace

Runner add_equilibrium_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(app,
                             "equilibrium",
                             "Equilibrium position of the moored vessel in the case's environment",
                             *args);
    cmd->add_flag("--json", args->json, "one JSON object, SI units");
    add_broken_option(cmd, *args);
    cmd->add_option("--reference-point",
                    args->reference,
                    "X,Y[,Z]: reference point in vessel axes [m] whose offset is reported "
                    "(default: the ATA's reference point)");
    return [args] { return run_equilibrium(*args); };
}

Runner add_stiffness_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd =
        case_command(app,
                     "stiffness",
                     "Positioning-system stiffness at the vessel's position (lines and ATA)",
                     *args);
    cmd->add_flag("--json", args->json, "{\"order\": [...], \"stiffness\": [[...]]}, SI units");
    cmd->add_option("--axes",
                    args->axes,
                    "vessel: -dF/d(body translation, rotation), force in vessel axes (default); "
                    "global: the same in inertial axes, the form of published mooring matrices")
        ->check(CLI::IsMember({"vessel", "global"}));
    add_broken_option(cmd, *args);
    return [args] { return run_stiffness(*args); };
}

Runner add_restoring_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(
        app, "restoring", "Restoring force of the positioning system against offset", *args);
    cmd->add_option("--direction",
                    args->direction_deg,
                    "global direction of the offsets, from north clockwise [deg]");
    auto* offsets = cmd->add_option(
        "--offsets", args->offsets, "offsets [m]: A:B:STEP or a list (default 0:50:5)");
    auto* yaw = cmd->add_option(
        "--yaw",
        args->yaw,
        "heading rotations [deg]: A:B:STEP or a list; the yaw moment against rotation");
    yaw->excludes(offsets);
    add_broken_option(cmd, *args);
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units");
    auto* csv = cmd->add_flag("--csv", args->csv, "CSV, SI units");
    json->excludes(csv);
    return [args] { return run_restoring(*args); };
}

Runner add_transient_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(
        app, "transient", "Transient motion after lines break at the intact equilibrium", *args);
    cmd->add_option("--break", args->broken, "line number(s) broken at t = 0")->required();
    cmd->add_option("--dt", args->time_step, "time step [s] (default 2)");
    cmd->add_option("--duration", args->duration, "duration [s] (default 200)");
    cmd->add_flag("--rk4", args->rk4, "fourth-order Runge-Kutta instead of modified Euler");
    auto* csv = cmd->add_flag(
        "--csv", args->csv, "time series and the point's trajectory as CSV, SI units");
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units");
    json->excludes(csv);
    cmd->add_option("--point", args->point, "X,Y[,Z]: followed point in vessel axes [m] (origin)");
    cmd->add_option("--direction",
                    args->direction_deg,
                    "global direction of the point's offset, from north clockwise [deg] (0)");
    cmd->add_option(
        "--fixed-point",
        args->fixed_point,
        "N,E[,Z]: fixed global point for the distance extremes [m] (the point's start)");
    cmd->add_option("--keep-final",
                    args->keep_final,
                    "OUT.mim: the vessel remains in its last position; write the mooring file "
                    "the next analysis reads");
    return [args] { return run_transient(*args); };
}

} // namespace hawser::cli
