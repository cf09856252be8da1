// `hawser check case.toml`: validates the case and everything it references, and reports every
// problem it finds (not only the first).

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/env/spectrum_summary.hpp"
#include "hawser/io/case_file.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/report/case_report.hpp"

namespace hawser::cli {

namespace {

using Findings = report::CheckFindings;

std::optional<mooring::MooringSystem> check_mooring(const io::CaseFile& c, Findings& f) {
    try {
        std::vector<io::Diagnostic> warnings;
        auto system = io::read_mooring_file(c.mooring, &warnings);
        for (const auto& w : warnings)
            f.warnings.push_back(w.describe());
        f.facts.push_back(report::mooring_fact(system));
        return system;
    } catch (const InputError& e) {
        f.problems.push_back(e.describe());
        return std::nullopt;
    }
}

void check_lines(const mooring::MooringSystem& system, Findings& f) {
    std::size_t solved = 0;
    for (const auto& data : system.lines) {
        try {
            (void)mooring::initialise_line(system, data);
            ++solved;
        } catch (const InputError& e) {
            f.problems.push_back(e.describe());
        } catch (const ConvergenceError& e) {
            f.problems.push_back(fmt::format("{}: error: {}", data.at.to_string(), e.what()));
        }
    }
    f.facts.push_back(report::lines_fact(solved, system.lines.size()));
}

void check_vessel(const io::CaseFile& c, Findings& f) {
    if (!c.vessel) {
        f.facts.push_back(report::no_vessel_fact());
        return;
    }
    if (!std::filesystem::exists(*c.vessel)) {
        f.problems.push_back(fmt::format(
            "{}: error: vessel file {} not found", c.vessel_at.to_string(), c.vessel->string()));
        return;
    }
    try {
        std::vector<io::Diagnostic> warnings;
        const auto v = io::read_vessel_file(*c.vessel, io::vessel_file_options(c), &warnings);
        for (const auto& w : warnings)
            f.warnings.push_back(w.describe());
        f.facts.push_back(report::vessel_fact(c.vessel->string(), v));
    } catch (const InputError& e) {
        f.problems.push_back(e.describe());
    }
}

void check_environment(const io::CaseFile& c, Findings& f) {
    if (!c.environment) {
        f.facts.push_back(report::no_environment_fact());
        return;
    }
    try {
        const env::SeaState sea_state = io::read_case_environment(c);
        const auto summary = env::summarise_spectra(sea_state, {}, {});
        f.facts.push_back(report::environment_fact(*c.environment, sea_state, summary));
    } catch (const InputError& e) {
        f.problems.push_back(e.describe());
    } catch (const std::invalid_argument& e) {
        f.problems.push_back(
            fmt::format("{}: error: environment: {}", c.environment_at.to_string(), e.what()));
    }
}

int run_check(const std::string& file) {
    const auto c = io::read_case_file(file); // a case that cannot be read stops here
    Findings f;
    f.facts.push_back(report::model_fact(c.dof, c.constants.gravity, c.constants.water_density));
    if (auto system = check_mooring(c, f)) check_lines(*system, f);
    check_vessel(c, f);
    check_environment(c, f);
    std::cerr << report::check_diagnostics(f);
    std::cout << report::check_report(file, f);
    return f.problems.empty() ? 0 : 2;
}

} // namespace

Runner add_check_command(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    auto* cmd = app.add_subcommand(
        "check", "Validate a case file and everything it references; report every problem");
    cmd->add_option("case", *file, "case file (case.toml)")->required()->check(CLI::ExistingFile);
    return [file] { return run_check(*file); };
}

} // namespace hawser::cli
