// `hawser convert VESSEL OUT.mos [--merge EXTRA]... [--replace]`: reads a vessel file of any
// format hawser reads (MOSSI, WAMIT, SESAM), adds the blocks of the --merge files, and writes the
// result as a MOSSI file (docs/user/vessel-files.md).

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/cli/commands.hpp"
#include "hawser/core/constants.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/io/vessel_merge.hpp"
#include "hawser/report/case_report.hpp"

namespace hawser::cli {

namespace {

struct ConvertArgs {
    std::string vessel;
    std::string output;
    std::vector<std::string> merges;
    bool replace = false;
    double gravity = constants::standard_gravity;
    std::optional<double> water_density;
};

void print_warnings(std::vector<io::Diagnostic>& warnings) {
    for (const auto& w : warnings)
        fmt::print(stderr, "{}\n", w.describe());
    warnings.clear();
}

int run_convert(const ConvertArgs& args) {
    const auto format = io::vessel_format(args.output);
    if (format != io::VesselFormat::mossi) {
        throw InputError({args.output, 0, 0},
                         "the output is written as a MOSSI file: its name must end in .mos");
    }
    io::VesselFileOptions options;
    options.gravity = args.gravity;
    options.water_density = args.water_density;

    std::vector<io::Diagnostic> warnings;
    auto vessel = io::read_vessel_file(args.vessel, options, &warnings);
    print_warnings(warnings);
    std::map<io::VesselBlock, std::string> source_of;
    for (const auto block : io::vessel_blocks(vessel))
        source_of[block] = args.vessel;

    for (const auto& file : args.merges) {
        const auto extra = io::read_vessel_file(file, options, &warnings);
        print_warnings(warnings);
        try {
            vessel = io::merge_vessel(vessel, extra, {.replace = args.replace});
        } catch (const InputError& e) {
            throw InputError(e.where(),
                             fmt::format("{} (--replace takes them from {})", e.what(), file));
        }
        for (const auto block : io::vessel_blocks(extra))
            source_of[block] = file;
    }

    try {
        io::write_mossi_file(vessel, args.output, {.gravity = args.gravity}, &warnings);
    } catch (const std::invalid_argument& e) {
        throw InputError({args.output, 0, 0},
                         fmt::format("the vessel cannot be written as a MOSSI file: {}", e.what()));
    }
    print_warnings(warnings);
    std::cout << report::conversion_summary(args.output, vessel, source_of);
    return 0;
}

} // namespace

Runner add_convert_command(CLI::App& app) {
    auto args = std::make_shared<ConvertArgs>();
    auto* cmd = app.add_subcommand(
        "convert",
        "Convert a vessel file (MOSSI .mos, WAMIT .out, SESAM .sif) to a MOSSI file, adding the "
        "data blocks of other vessel files");
    cmd->add_option("vessel", args->vessel, "vessel file: .mos, .out (WAMIT) or .sif (SESAM)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("output", args->output, "MOSSI file to write (.mos)")->required();
    cmd->add_option("--merge",
                    args->merges,
                    "vessel file whose blocks are added (e.g. current and wind coefficients); "
                    "may be repeated")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(CLI::ExistingFile);
    cmd->add_flag("--replace",
                  args->replace,
                  "a block that a --merge file and the data before it both hold is taken from "
                  "the --merge file (else it is an error)");
    cmd->add_option("--gravity",
                    args->gravity,
                    "acceleration of gravity for the wave number of MOSSI rotational RAOs [m/s^2]")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--water-density",
                    args->water_density,
                    "water density for WAMIT's coefficients [kg/m^3] (default: the .out's)")
        ->check(CLI::PositiveNumber);
    return [args] { return run_convert(*args); };
}

} // namespace hawser::cli
