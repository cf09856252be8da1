// `hawser line` and `hawser characteristics`: single-line computations (manual 3.6).

#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/line_report.hpp"

namespace hawser::cli {

namespace {

mooring::MooringSystem read_system(const std::string& file) {
    std::vector<io::Diagnostic> warnings;
    auto system = io::read_mooring_file(file, &warnings);
    for (const auto& w : warnings)
        fmt::print(stderr, "{}\n", w.describe());
    return system;
}

std::vector<const mooring::LineData*> select_lines(const mooring::MooringSystem& system,
                                                   std::optional<int> number) {
    std::vector<const mooring::LineData*> lines;
    for (const auto& l : system.lines)
        if (!number || l.number == *number) lines.push_back(&l);
    if (number && lines.empty())
        throw InputError({}, fmt::format("--line {}: the file has no line {}", *number, *number));
    return lines;
}

struct LineArgs {
    std::string file;
    std::optional<int> line;
    std::optional<double> tension_kN;
    std::optional<double> distance_m;
    bool json = false;
    bool profile = false;
};

int run_line(const LineArgs& args) {
    const auto system = read_system(args.file);
    int failures = 0;
    std::vector<report::SolvedLine> solved;
    for (const auto* data : select_lines(system, args.line)) {
        try {
            const auto state = mooring::initialise_line(system, *data);
            line::LineSolution s = state.solution;
            if (args.tension_kN)
                s = mooring::solve_with_tension(state, *args.tension_kN * units::kN);
            if (args.distance_m) s = mooring::solve_with_distance(state, *args.distance_m);
            (void)line::require_converged(s, data->number);
            const auto ends = line::LineEnds{s.horizontal_distance,
                                             state.fairlead.z(),
                                             state.anchor_depth.value_or(state.fairlead.z())};
            if (args.profile) {
                if (state.is_table())
                    throw NotApplicable(fmt::format(
                        "line {} has a direct characteristic: no profile", data->number));
                std::cout << report::line_profile_csv(line::line_profile(state.model, ends, s));
            } else {
                solved.push_back({data->number, s, state.is_table()});
                if (!args.json) std::cout << report::lines_report({solved.back()});
            }
        } catch (const ConvergenceError& e) {
            ++failures;
            fmt::print(stderr, "error: {}\n", e.what());
        }
    }
    if (args.json && !args.profile) std::cout << report::dump(report::lines_json(solved));
    return failures > 0 ? 1 : 0;
}

struct CharacteristicArgs {
    std::string file;
    int line = 0;
    bool csv = false;
    bool json = false;
};

int run_characteristics(const CharacteristicArgs& args) {
    const auto system = read_system(args.file);
    const auto* data = select_lines(system, args.line).front();
    const auto state = mooring::initialise_line(system, *data);
    const auto* c = system.find_characteristic(data->characteristic);
    if (state.is_table()) {
        const auto& rows = state.table->rows();
        if (args.csv)
            std::cout << report::characteristic_csv(rows);
        else if (args.json)
            std::cout << report::dump(
                report::characteristic_json(c->number, rows, state.fairlead.z()));
        else
            std::cout << report::characteristic_table(c->number, rows);
        return 0;
    }
    const auto table = line::compute_characteristic(state.model,
                                                    state.fairlead.z(),
                                                    *state.anchor_depth,
                                                    c->points,
                                                    c->max_tension,
                                                    c->vertical_levels);
    if (!table.ok())
        throw ConvergenceError(fmt::format("characteristic of line {}", data->number),
                               0,
                               0.0,
                               fmt::format("line {}: {}", data->number, table.message));
    if (args.csv)
        std::cout << report::characteristic_csv(table);
    else if (args.json)
        std::cout << report::dump(report::characteristic_json(c->number, table));
    else
        std::cout << report::characteristic_table(c->number, table);
    return 0;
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
