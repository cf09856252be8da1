// The design assessment of a case (docs/user/assess.md): `hawser assess`. Every heading asked
// for, the intact, the one-line-damaged and the transient conditions, each line checked against
// DNV-OS-E301 or API RP 2SK with the case file's [assessment] options; the command line chooses
// the code, the consequence class and the headings.

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "hawser/analysis/assess.hpp"
#include "hawser/analysis/worst_environment.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/report/assess_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

struct AssessArgs {
    std::string case_file;
    std::optional<std::string> code;
    std::optional<int> consequence_class;
    std::optional<std::string> headings;
    std::optional<std::string> method;
    std::optional<int> threads;
    bool json = false;
    bool csv = false;
    bool summary = false;
    bool no_damaged = false;
    bool no_transient = false;
};

constexpr io::GridLimit assess_heading_limit{assess::max_headings, "assess::max_headings"};

analysis::AssessRequest assess_request(const analysis::Case& c, const AssessArgs& args) {
    analysis::AssessRequest request;
    if (args.code) {
        request.code = assess::design_code(*args.code);
        if (!request.code)
            throw InputError({"--code"},
                             "expects dnv-os-e301 or api-rp-2sk, not '" + *args.code + "'");
    }
    if (args.consequence_class) {
        if (*args.consequence_class < assess::least_consequence_class ||
            *args.consequence_class > assess::largest_consequence_class)
            throw InputError({"--consequence-class"}, "expects 1 or 2");
        request.consequence_class = *args.consequence_class;
    }
    if (args.headings)
        for (const double deg :
             io::parse_signed_grid("--headings", *args.headings, assess_heading_limit))
            request.headings.push_back(units::from_degrees(deg));
    if (args.method) {
        const auto method = tension::tension_method(*args.method);
        if (!method)
            throw InputError({"--method"},
                             "expects quasi-static, sam, external or fem, not '" + *args.method +
                                 "'");
        auto options = c.file().tension_options;
        // The command line's method is every line's: the case file's per-line choices go.
        options.method = *method;
        options.line_methods.clear();
        request.tension = options;
    }
    if (args.threads) {
        if (*args.threads < 1) throw InputError({"--threads"}, "expects a positive count");
        request.threads = *args.threads;
    }
    request.damaged = !args.no_damaged;
    request.transient = !args.no_transient;
    return request;
}

int run_assess(const AssessArgs& args) {
    const auto c = load_case(args.case_file);
    const auto r = analysis::assess(c, assess_request(c, args));
    if (args.json)
        std::cout << report::dump(report::assess_json(r));
    else if (args.csv)
        std::cout << report::assess_csv(r);
    else if (args.summary)
        std::cout << report::assess_choices(r) << report::assess_summary(r);
    else
        std::cout << report::assess_report(r);
    if (!r.ok()) std::cerr << "error: " << r.message << "\n";
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_assess_command(CLI::App& app) {
    auto args = std::make_shared<AssessArgs>();
    auto* cmd = app.add_subcommand(
        "assess",
        "design assessment: intact, one-line-damaged and transient conditions over headings, "
        "checked against DNV-OS-E301 or API RP 2SK");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--code", args->code, "dnv-os-e301 or api-rp-2sk (replaces [assessment])");
    cmd->add_option("--consequence-class",
                    args->consequence_class,
                    "DNV-OS-E301 consequence class, 1 or 2 (replaces [assessment])");
    cmd->add_option("--headings",
                    args->headings,
                    "wave directions in degrees, FIRST:LAST:STEP or a list (default: the case's)");
    cmd->add_option("--method",
                    args->method,
                    "WF tension of every line: quasi-static, sam, external or fem (replaces "
                    "[tension])");
    cmd->add_option("--threads", args->threads, "threads of the conditions' loop (default: all)");
    cmd->add_flag("--no-damaged", args->no_damaged, "leave out the one-line-damaged conditions");
    cmd->add_flag("--no-transient", args->no_transient, "leave out the transients");
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units (N, m, rad)");
    auto* csv = cmd->add_flag("--csv", args->csv, "one row per heading, condition and line");
    auto* summary =
        cmd->add_flag("--summary", args->summary, "only the choices and the governing conditions");
    json->excludes(csv);
    json->excludes(summary);
    csv->excludes(summary);
    return [args] { return run_assess(*args); };
}

namespace {

struct WorstEnvironmentArgs {
    std::string case_file;
    std::optional<std::string> headings;
    std::optional<std::string> wind_offsets;
    std::optional<std::string> current_offsets;
    std::optional<int> line;
    bool json = false;
};

int run_worst_environment(const WorstEnvironmentArgs& args) {
    const auto c = load_case(args.case_file);
    analysis::WorstEnvironmentRequest request;
    if (args.headings)
        for (const double deg :
             io::parse_signed_grid("--headings", *args.headings, assess_heading_limit))
            request.headings.push_back(units::from_degrees(deg));
    constexpr io::GridLimit offset_limit{assess::max_headings, "assess::max_headings"};
    if (args.wind_offsets)
        for (const double deg :
             io::parse_signed_grid("--wind-offsets", *args.wind_offsets, offset_limit))
            request.wind_offsets.push_back(units::from_degrees(deg));
    if (args.current_offsets)
        for (const double deg :
             io::parse_signed_grid("--current-offsets", *args.current_offsets, offset_limit))
            request.current_offsets.push_back(units::from_degrees(deg));
    request.line = args.line;
    const auto r = analysis::worst_environment(c, request);
    if (args.json)
        std::cout << report::dump(report::worst_environment_json(r));
    else
        std::cout << report::worst_environment_report(r);
    if (!r.ok()) std::cerr << "error: " << r.message << "\n";
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_worst_environment_command(CLI::App& app) {
    auto args = std::make_shared<WorstEnvironmentArgs>();
    auto* cmd = app.add_subcommand("worst-environment",
                                   "the heading (and wind and current misalignment) of the "
                                   "largest environmental force, offset or line tension");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--headings",
                    args->headings,
                    "wave directions in degrees, FIRST:LAST:STEP or a list (default: 0:345:15)");
    cmd->add_option("--wind-offsets",
                    args->wind_offsets,
                    "also search the wind's direction from the waves', degrees clockwise, "
                    "FIRST:LAST:STEP or a list (default: the case's)");
    cmd->add_option("--current-offsets",
                    args->current_offsets,
                    "also search the current's direction from the waves' (its profile turned "
                    "with it), as --wind-offsets");
    cmd->add_option("--line", args->line, "also this line's largest tension");
    cmd->add_flag("--json", args->json, "one JSON object, SI units (N, m, rad)");
    return [args] { return run_worst_environment(*args); };
}

} // namespace hawser::cli
