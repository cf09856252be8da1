// `hawser line` and `hawser characteristics`: single-line computations (manual 3.6).

#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/lines.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/line_report.hpp"

namespace hawser::cli {

namespace {

struct LineArgs {
    std::string file;
    std::optional<int> line;
    std::optional<double> tension_kN;
    std::optional<double> distance_m;
    bool json = false;
    bool profile = false;
};

int run_line(const LineArgs& args) {
    const auto c = load_case(args.file);
    analysis::LineRequest request;
    request.line = args.line;
    if (args.tension_kN) request.tension = *args.tension_kN * units::kN;
    request.distance = args.distance_m;
    request.profile = args.profile;
    const auto r = analysis::line_data(c, request);
    std::vector<report::SolvedLine> solved;
    for (const auto& a : r.lines) {
        if (!a.ok()) {
            fmt::print(stderr, "error: {}\n", a.message);
        } else if (args.profile) {
            std::cout << report::line_profile_csv(a.profile);
        } else {
            solved.push_back({a.number, a.solution, a.table});
            if (!args.json) std::cout << report::lines_report({solved.back()});
        }
    }
    if (args.json && !args.profile) std::cout << report::dump(report::lines_json(solved));
    return r.failures > 0 ? 1 : 0;
}

struct CharacteristicArgs {
    std::string file;
    int line = 0;
    bool csv = false;
    bool json = false;
};

int run_characteristics(const CharacteristicArgs& args) {
    const auto c = load_case(args.file);
    const auto r = analysis::characteristics(c, args.line);
    // A finite-element table that stopped at a row keeps the rows it solved: they are written,
    // the failure said on stderr (exit 1).
    if (!r.ok()) {
        fmt::print(stderr, "error: {}\n", r.message);
        if (!r.partial()) return 1;
    }
    if (r.is_given()) {
        if (args.csv)
            std::cout << report::characteristic_csv(r.given);
        else if (args.json)
            std::cout << report::dump(report::characteristic_json(
                r.characteristic, r.given, r.table.levels.front().fairlead_depth));
        else
            std::cout << report::characteristic_table(r.characteristic, r.given);
        return 0;
    }
    if (args.csv)
        std::cout << report::characteristic_csv(r.table);
    else if (args.json)
        std::cout << report::dump(report::characteristic_json(r.characteristic, r.table));
    else
        std::cout << report::characteristic_table(r.characteristic, r.table);
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_line_command(CLI::App& app) {
    auto args = std::make_shared<LineArgs>();
    auto* cmd = app.add_subcommand(
        "line", "Line tensions, geometry and anchor loads by the CAT method (manual 3.6.2)");
    cmd->add_option("file", args->file, "mooring system file (.mim)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--line", args->line, "line number (default: every line)");
    auto* tension = cmd->add_option(
        "--tension", args->tension_kN, "fairlead tension [kN] (default: as initialised)");
    auto* distance = cmd->add_option(
        "--distance", args->distance_m, "horizontal distance between the line's ends [m]");
    tension->excludes(distance);
    cmd->add_flag("--json", args->json, "one JSON object {\"lines\": [...]} in SI units");
    cmd->add_flag("--profile", args->profile, "the line profile as CSV (needs --line)")
        ->needs(cmd->get_option("--line"));
    return [args] { return run_line(*args); };
}

Runner add_characteristics_command(CLI::App& app) {
    auto args = std::make_shared<CharacteristicArgs>();
    auto* cmd = app.add_subcommand("characteristics",
                                   "The tabulated characteristic of a line (manual 3.6.1)");
    cmd->add_option("file", args->file, "mooring system file (.mim)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--line", args->line, "line number")->required();
    auto* csv = cmd->add_flag("--csv", args->csv, "CSV for spreadsheets");
    auto* json = cmd->add_flag("--json", args->json, "JSON in SI units");
    csv->excludes(json);
    return [args] { return run_characteristics(*args); };
}

} // namespace hawser::cli
