// `hawser spectrum`: the wave, swell and wind spectra of an environment and their moments
// (manual 3.4.2, LIST SPECTRA).

#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "hawser/analysis/environment.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/io/case_file.hpp"
#include "hawser/io/environment_line.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/report/environment_report.hpp"
#include "hawser/report/json.hpp"

namespace hawser::cli {

namespace {

/// Default grids: the wave-frequency range of moored-vessel analyses, and the gust range up to
/// the ISO spectrum's cut-off.
constexpr std::string_view default_omega = "0.02:2.0:0.02";       // [rad/s]
constexpr std::string_view default_frequency = "0.001:0.5:0.001"; // [Hz]

struct SpectrumArgs {
    std::string case_file;
    std::string environment;
    std::string omega{default_omega};
    std::string frequency{default_frequency};
    bool json = false;
    bool csv = false;
};

env::SeaState read_sea_state(const SpectrumArgs& args) {
    if (!args.environment.empty()) {
        io::EnvironmentLineOptions options;
        options.label = "--env";
        return io::read_environment_groups(
            args.environment, env::SeaState{}, SourceLocation{"--env", 1, 1}, options);
    }
    const auto c = io::read_case_file(args.case_file);
    if (!c.environment)
        throw InputError({c.path.string(), 0, 0},
                         "the case has no 'environment' key; give one or use --env");
    return io::read_case_environment(c);
}

int run_spectrum(const SpectrumArgs& args) {
    const env::SeaState sea_state = read_sea_state(args);
    const auto omega = io::parse_grid("--omega", args.omega, io::grid_limits::spectrum);
    const auto frequency = io::parse_grid("--freq", args.frequency, io::grid_limits::spectrum);
    const auto r = analysis::spectrum(sea_state, {omega, frequency});
    const env::SpectrumSummary& summary = r.summary;
    if (args.json)
        std::cout << report::dump(report::spectrum_json(summary));
    else if (args.csv)
        std::cout << report::spectrum_csv(summary);
    else
        std::cout << report::spectrum_report(sea_state, summary);
    return 0;
}

} // namespace

Runner add_spectrum_command(CLI::App& app) {
    auto args = std::make_shared<SpectrumArgs>();
    auto* cmd = app.add_subcommand(
        "spectrum",
        "Tabulate the wave, swell and wind spectra of an environment and their moments");
    auto* file =
        cmd->add_option("case", args->case_file, "case file (case.toml)")->check(CLI::ExistingFile);
    auto* env = cmd->add_option(
        "--env", args->environment, "environment as an LTS keyword line, e.g. 'WA JO 10 14'");
    file->excludes(env);
    cmd->add_option(
        "--omega",
        args->omega,
        fmt::format("angular frequencies [rad/s]: A:B:STEP or a list (default {})", default_omega));
    cmd->add_option(
        "--freq",
        args->frequency,
        fmt::format("wind frequencies [Hz]: A:B:STEP or a list (default {})", default_frequency));
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units");
    auto* csv = cmd->add_flag("--csv", args->csv, "CSV tables, SI units");
    json->excludes(csv);
    cmd->callback([cmd, file, env] {
        if (file->count() == 0 && env->count() == 0)
            throw CLI::RequiredError("a case file or --env");
        (void)cmd;
    });
    return [args] { return run_spectrum(*args); };
}

} // namespace hawser::cli
