// `hawser distances`: the least distances between the mooring lines and between the lines and
// the curves (manual 3.4.4 item 9, docs/user/distances.md), at the mooring file's position or at
// the equilibrium, and the lines' geometry as a curve file (item 8, STORE LINE GEOMETRY ON FILE).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/distances.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/report/distances_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

struct DistancesArgs {
    std::string case_file;
    bool at_equilibrium = false;
    bool json = false;
    std::string kind = "absolute";
    std::string curves;         ///< a mooring-format file whose CURVE DATA replace the case's
    std::string write_geometry; ///< the line geometry file to write
    std::vector<int> lines;     ///< the lines of the geometry file (empty: all)
    std::vector<int> broken;
    bool ata_off = false;
};

int run_distances(const DistancesArgs& args) {
    const auto c = load_case(args.case_file);
    std::vector<mooring::Curve> curves;
    analysis::DistanceRequest request;
    request.system = system_variant(args.ata_off, args.broken);
    request.at_equilibrium = args.at_equilibrium;
    request.kind = mooring::distance_kind(args.kind).value_or(mooring::DistanceKind::absolute);
    if (!args.curves.empty()) {
        std::vector<io::Diagnostic> warnings;
        curves = io::read_mooring_file(args.curves, &warnings).curves;
        for (const auto& w : warnings)
            std::cerr << w.describe() << '\n';
        request.curves = &curves;
    }
    const auto r = analysis::distances(c, request);
    if (!args.write_geometry.empty() && r.ok()) {
        mooring::MooringSystem file;
        file.curves = analysis::line_geometry_curves(r, args.lines);
        io::write_mooring_file(file, args.write_geometry);
        if (const auto note = report::geometry_file_note(file.curves.size()); !note.empty())
            std::cerr << note << '\n';
    }
    if (args.json) {
        std::cout << report::dump(report::distances_json(r));
    } else {
        std::cerr << report::warning_lines(r.warnings);
        std::cout << report::distances_report(r);
    }
    return r.ok() ? 0 : 1;
}

} // namespace

Runner add_distances_command(CLI::App& app) {
    auto args = std::make_shared<DistancesArgs>();
    auto* cmd = app.add_subcommand("distances",
                                   "Least distances between the mooring lines and between the "
                                   "lines and the curves (CURVE DATA)");
    cmd->add_option("case", args->case_file, "case file (case.toml) or mooring file")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_flag("--at-equilibrium",
                  args->at_equilibrium,
                  "at the equilibrium in the case's environment (else the mooring file's "
                  "position)");
    cmd->add_option("--kind", args->kind, "absolute (3-D), horizontal (in plan) or vertical")
        ->check(CLI::IsMember({"absolute", "horizontal", "vertical"}));
    cmd->add_option("--curves",
                    args->curves,
                    "a mooring-format file whose CURVE DATA replace the mooring file's curves "
                    "(e.g. a line geometry file of another vessel)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--write-geometry",
                    args->write_geometry,
                    "write the lines as CURVE DATA (global coordinates, anchor to fairlead)");
    cmd->add_option("--lines", args->lines, "the lines of --write-geometry (default: all, <= 10)")
        ->delimiter(',');
    cmd->add_option("--broken", args->broken, "line number(s) broken for the analysis")
        ->delimiter(',');
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    cmd->add_flag("--json", args->json, "one JSON object, SI units, global axes");
    return [args] { return run_distances(*args); };
}

} // namespace hawser::cli
