// The wave-frequency dynamics of one line of a case (docs/user/line-dynamics.md): `hawser
// line-dynamics`. The finite-element model (any line with a make-up) or SAM for comparison, under
// a harmonic fairlead motion in one component, or the tension transfer functions over a grid of
// frequencies (optionally written as an Appendix C file).

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/line_dynamics.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/line_transfer_file.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/line_dynamics_report.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

/// Most frequencies of --transfer-function: each is four harmonic solves of the line (some
/// 0.1 ms each for 50 bars), so 10 000 take seconds.
constexpr int max_transfer_frequencies = 10'000;

struct LineDynamicsArgs {
    std::string case_file;
    int line = 0;
    std::string method = "fem";
    std::optional<std::string> harmonic;
    std::optional<double> amplitude;
    std::optional<double> period;
    std::optional<std::string> transfer;
    std::optional<std::string> table;
    bool json = false;
};

double line_dynamics_number(const std::string& option, const std::string& text) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw InputError({option}, "expects FROM:TO:COUNT, not a number: '" + text + "'");
    return value;
}

/// FROM:TO:COUNT: COUNT frequencies from FROM to TO inclusive [rad/s].
std::vector<double> transfer_grid(const std::string& text) {
    const std::string option = "--transfer-function";
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t p = text.find(':');; p = text.find(':', start)) {
        parts.push_back(text.substr(start, p == std::string::npos ? std::string::npos : p - start));
        if (p == std::string::npos) break;
        start = p + 1;
    }
    if (parts.size() != 3)
        throw InputError({option},
                         "expects FROM:TO:COUNT (rad/s, rad/s, count), not '" + text + "'");
    const double from = line_dynamics_number(option, parts[0]);
    const double to = line_dynamics_number(option, parts[1]);
    const double count = line_dynamics_number(option, parts[2]);
    if (!(from > 0.0) || !(to >= from))
        throw InputError({option}, "needs 0 < FROM <= TO, not '" + text + "'");
    if (count != std::floor(count) || count < 1 || count > max_transfer_frequencies ||
        (count == 1 && to != from))
        throw InputError({option},
                         fmt::format("COUNT must be a whole number from 1 to {} (1 only when FROM "
                                     "= TO), not '{}'",
                                     max_transfer_frequencies,
                                     parts[2]));
    const auto n = static_cast<int>(count);
    std::vector<double> w;
    for (int k = 0; k < n; ++k)
        w.push_back(n == 1 ? from : from + (to - from) * k / (n - 1));
    return w;
}

linedyn::MotionComponent component_of(const std::string& text) {
    if (text == "inline") return linedyn::MotionComponent::inline_motion;
    if (text == "transverse") return linedyn::MotionComponent::transverse;
    if (text == "vertical") return linedyn::MotionComponent::vertical;
    throw InputError({"--harmonic"}, "expects inline, transverse or vertical, not '" + text + "'");
}

int run_line_dynamics(const LineDynamicsArgs& args) {
    analysis::LineDynamicsRequest request;
    request.line = args.line;
    if (args.method == "fem")
        request.method = analysis::LineDynamicsMethod::fem;
    else if (args.method == "sam")
        request.method = analysis::LineDynamicsMethod::sam;
    else
        throw InputError({"--method"}, "expects fem or sam, not '" + args.method + "'");
    if (args.transfer) {
        request.omega = transfer_grid(*args.transfer);
        if (args.amplitude) request.amplitude = *args.amplitude;
    } else {
        if (!args.harmonic || !args.amplitude || !args.period)
            throw InputError({"--harmonic"},
                             "give --harmonic inline|transverse|vertical with --amplitude A and "
                             "--period T, or --transfer-function FROM:TO:COUNT");
        request.component = component_of(*args.harmonic);
        request.amplitude = *args.amplitude;
        request.period = *args.period;
    }
    if (args.table && (!args.transfer || request.method != analysis::LineDynamicsMethod::fem))
        throw InputError({"--write-table"},
                         "needs --transfer-function with --method fem (1 to 8 frequencies)");
    const auto c = load_case(args.case_file);
    const auto a = analysis::line_dynamics(c, request);
    if (args.table) {
        if (!a.has_table)
            throw InputError({"--write-table"},
                             "the Appendix C file holds 1 to 8 frequencies: give COUNT <= 8");
        std::ofstream file(*args.table);
        file << io::write_line_transfer_table(a.table);
        if (!file) throw InputError({"--write-table"}, "cannot write '" + *args.table + "'");
    }
    if (args.json)
        std::cout << report::dump(report::line_dynamics_json(a));
    else
        std::cout << report::line_dynamics_report(a);
    std::cerr << report::warning_lines(a.warnings);
    if (!a.ok()) std::cerr << "error: " << a.message << "\n";
    return a.ok() ? 0 : 1;
}

} // namespace

Runner add_line_dynamics_command(CLI::App& app) {
    auto args = std::make_shared<LineDynamicsArgs>();
    auto* cmd = app.add_subcommand(
        "line-dynamics",
        "wave-frequency dynamics of one line at its initial position: tension under a harmonic "
        "fairlead motion, or tension transfer functions");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--line", args->line, "the line (ILINE)")->required();
    cmd->add_option("--method", args->method, "fem (any line with a make-up) or sam");
    auto* harmonic = cmd->add_option(
        "--harmonic", args->harmonic, "fairlead motion component: inline, transverse, vertical");
    cmd->add_option("--amplitude",
                    args->amplitude,
                    "motion amplitude [m] (with --transfer-function: that of the drag's "
                    "linearisation, default 1 m)");
    cmd->add_option("--period", args->period, "motion period [s]");
    auto* transfer = cmd->add_option("--transfer-function",
                                     args->transfer,
                                     "FROM:TO:COUNT: tension per unit fairlead motion at COUNT "
                                     "frequencies from FROM to TO [rad/s]");
    harmonic->excludes(transfer);
    cmd->add_option("--write-table",
                    args->table,
                    "with --transfer-function (COUNT <= 8): write the transfer function along "
                    "the top tangent as a line transfer function file (Appendix C)");
    cmd->add_flag("--json", args->json, "one JSON object, SI units (N, m, s, N/m)");
    return [args] { return run_line_dynamics(*args); };
}

} // namespace hawser::cli
