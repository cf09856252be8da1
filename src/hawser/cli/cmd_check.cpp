// `hawser check case.toml`: validates the case and everything it references, and reports every
// problem it finds (not only the first).

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "hawser/analysis/check.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/report/check_report.hpp"

namespace hawser::cli {

namespace {

int run_check(const std::string& file) {
    const auto check = analysis::check_case(file);
    std::cerr << report::check_diagnostics(check);
    std::cout << report::check_report(check);
    return check.ok() ? 0 : 2;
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
