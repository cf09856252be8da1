// Vessel motion of a case (manual 3.5.1, dialogue.md 5.7): `hawser motion`. Finds the
// equilibrium in the case's environment (lines broken and the ATA off on request), then the WF
// and LF motion statistics about it with the case's [statistics] and [motion] options; the
// command line overrides them.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hawser/analysis/motion.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/motion_report.hpp"

namespace hawser::cli {

namespace {

struct MotionArgs {
    std::string case_file;
    bool wf_only = false;
    bool lf_only = false;
    bool both = false;
    std::optional<std::string> point;
    std::optional<double> direction_deg;
    bool json = false;
    bool matrices = false;
    bool velocity = false;
    bool acceleration = false;
    bool ata_off = false;
    std::vector<int> broken;
};

int run_motion(const MotionArgs& args) {
    const auto c = load_case(args.case_file);
    response::MotionOptions options = c.file().motion_options;
    if (args.wf_only || args.lf_only) {
        options.wf = args.wf_only;
        options.lf = args.lf_only;
    }
    if (args.both) options.wf = options.lf = true;
    if (args.point) {
        options.point = parse_point("--point", *args.point);
        options.direction.reset(); // a new point: the case's direction belonged to its point
    }
    if (args.direction_deg) {
        if (!options.point)
            throw InputError({"--direction"},
                             "needs a point: --point X,Y[,Z] or [motion] point_m in the case");
        if (!std::isfinite(*args.direction_deg))
            throw InputError({"--direction"}, "expects a number (degrees)");
        options.direction = units::from_degrees(*args.direction_deg);
    }

    analysis::MotionRequest request;
    request.system = system_variant(args.ata_off, args.broken);
    request.options = options;
    const auto r = analysis::motion(c, request);
    if (!r.equilibrium.ok()) {
        std::cerr << report::equilibrium_not_found(r.equilibrium);
        return 1;
    }
    report::MotionReportOptions shown;
    shown.velocity = args.velocity;
    shown.acceleration = args.acceleration;
    shown.matrices = args.matrices;
    shown.wave_drift_damping = report::wave_drift_damping_label(c.file().force_options);
    if (args.json)
        std::cout << report::dump(report::motion_json(r.motion, shown, &r.equilibrium));
    else
        std::cout << report::motion_report(r.motion, shown);
    std::cerr << report::lf_not_converged(r.motion);
    return r.lf_failed ? 1 : 0;
}

} // namespace

Runner add_motion_command(CLI::App& app) {
    auto args = std::make_shared<MotionArgs>();
    auto* cmd = app.add_subcommand(
        "motion", "WF and LF motion statistics of the vessel about its equilibrium");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    auto* wf = cmd->add_flag("--wf", args->wf_only, "WF motion only");
    auto* lf = cmd->add_flag("--lf", args->lf_only, "LF motion only");
    auto* both = cmd->add_flag("--both", args->both, "WF and LF motion and their total (default)");
    wf->excludes(lf)->excludes(both);
    lf->excludes(both);
    cmd->add_option("--point",
                    args->point,
                    "response point X,Y[,Z] in vessel axes [m] (replaces [motion] point_m)");
    cmd->add_option("--direction",
                    args->direction_deg,
                    "with a point: its motion along this vessel direction, from x1 towards x2 "
                    "[deg]");
    cmd->add_flag("--json", args->json, "one JSON object, SI units (m, rad, s)");
    cmd->add_flag(
        "--matrices", args->matrices, "print the LF model matrices, their parts and eigenvectors");
    cmd->add_flag("--velocity", args->velocity, "also the WF velocity statistics");
    cmd->add_flag("--acceleration", args->acceleration, "also the WF acceleration statistics");
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    cmd->add_option("--broken", args->broken, "line number(s) broken for the analysis")
        ->delimiter(',');
    return [args] { return run_motion(*args); };
}

} // namespace hawser::cli
