// Line tensions of a case in its sea state (manual 2.6.1.4, 2.6.3, 3.7.6, 3.7.7; dialogue.md
// 8.2-8.5): `hawser tension`. Finds the equilibrium, the vessel motion about it and every intact
// line's maximum and minimum tension, segment tensions and anchor load, with the case's
// [statistics], [motion] and [tension] options; the command line overrides the method.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hawser/analysis/tension.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/motion_report.hpp"
#include "hawser/report/tables.hpp"
#include "hawser/report/tension_report.hpp"

namespace hawser::cli {

namespace {

struct TensionArgs {
    std::string case_file;
    std::optional<std::string> method;
    std::optional<int> line;
    bool json = false;
    bool csv = false;
    bool ata_off = false;
    std::vector<int> broken;
};

tension::TensionOptions tension_options(const analysis::Case& c, const TensionArgs& args) {
    tension::TensionOptions options = c.file().tension_options;
    if (args.method) {
        const auto method = tension::tension_method(*args.method);
        if (!method)
            throw InputError({"--method"},
                             "expects quasi-static, sam, external or fem, not '" + *args.method +
                                 "'");
        // The command line's method is every line's: the case file's per-line choices go.
        options.method = *method;
        options.line_methods.clear();
    }
    return options;
}

int run_tension(const TensionArgs& args) {
    const auto c = load_case(args.case_file);
    analysis::TensionRequest request;
    request.system = system_variant(args.ata_off, args.broken);
    request.tension = tension_options(c, args);
    auto r = analysis::tension(c, request);
    if (!r.equilibrium.ok()) {
        std::cerr << report::equilibrium_not_found(r.equilibrium);
        return 1;
    }
    if (r.tension.lines.empty() && !r.ok()) {
        std::cerr << report::lf_not_converged(r.motion) << "error: " << r.message << "\n";
        return 1;
    }
    if (args.line) {
        std::erase_if(r.tension.lines, [&](const auto& t) { return t.line != *args.line; });
        if (r.tension.lines.empty())
            throw InputError({"--line"},
                             "no intact line " + std::to_string(*args.line) + " in the case");
    }
    if (args.json)
        std::cout << report::dump(report::tension_json(r.tension));
    else if (args.csv)
        std::cout << report::tension_csv(r.tension);
    else
        std::cout << report::tension_report(r.tension);
    std::cerr << report::warning_lines(r.warnings);
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_tension_command(CLI::App& app) {
    auto args = std::make_shared<TensionArgs>();
    auto* cmd = app.add_subcommand(
        "tension", "maximum and minimum line tensions, segment tensions and anchor loads");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--method",
                    args->method,
                    "WF tension of every line: quasi-static, sam, external or fem (replaces the "
                    "case "
                    "file's [tension])");
    cmd->add_option("--line", args->line, "only this line");
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units (N, m, s)");
    auto* csv = cmd->add_flag("--csv", args->csv, "one row per line and place, tensions in kN");
    json->excludes(csv);
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    cmd->add_option("--broken", args->broken, "line number(s) broken for the analysis")
        ->delimiter(',');
    return [args] { return run_tension(*args); };
}

} // namespace hawser::cli
