#include "hawser/analysis/check.hpp"

#include <fmt/format.h>

#include "hawser/io/line_transfer_file.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/mooring/line_state.hpp"

namespace hawser::analysis {

namespace {

void check_lines(const mooring::MooringSystem& system, CaseCheck& check) {
    for (const auto& data : system.lines) {
        try {
            (void)mooring::initialise_line(system, data);
            ++check.mooring->lines_initialised;
        } catch (const InputError& e) {
            check.problems.push_back(e.describe());
        } catch (const ConvergenceError& e) {
            check.problems.push_back(fmt::format("{}: error: {}", data.at.to_string(), e.what()));
        }
    }
}

void check_mooring(CaseCheck& check) {
    try {
        std::vector<io::Diagnostic> warnings;
        const auto system = io::read_mooring_file(check.file.mooring, &warnings);
        for (const auto& w : warnings)
            check.warnings.push_back(w.describe());
        check.mooring = MooringFacts{system.lines.size(),
                                     system.characteristics.size(),
                                     system.buoys.size(),
                                     system.thrusters ? system.thrusters->thrusters.size() : 0,
                                     0};
        check_lines(system, check);
    } catch (const InputError& e) {
        check.problems.push_back(e.describe());
    }
}

std::vector<std::string> vessel_blocks(const vessel::Vessel& v) {
    std::vector<std::string> blocks;
    if (v.added_mass) blocks.emplace_back("added mass");
    if (v.hydrostatic) blocks.emplace_back("hydrostatics");
    if (!v.current_quadratic.empty()) blocks.emplace_back("current coefficients");
    if (!v.current_linear.empty()) blocks.emplace_back("linear current coefficients");
    if (!v.wind.empty()) blocks.emplace_back("wind coefficients");
    if (v.damping.quadratic_given || v.damping.linear_given) blocks.emplace_back("damping");
    if (v.motion)
        blocks.push_back(fmt::format("RAOs {} frequencies x {} directions",
                                     v.motion->frequencies.size(),
                                     v.motion->directions.size()));
    if (v.drift)
        blocks.push_back(fmt::format("drift {} frequencies x {} directions{}",
                                     v.drift->frequencies.size(),
                                     v.drift->directions.size(),
                                     v.drift->damping.empty() ? "" : " with drift damping"));
    return blocks;
}

void check_vessel(CaseCheck& check) {
    const io::CaseFile& c = check.file;
    if (!c.vessel) return;
    if (!std::filesystem::exists(*c.vessel)) {
        check.problems.push_back(fmt::format(
            "{}: error: vessel file {} not found", c.vessel_at.to_string(), c.vessel->string()));
        return;
    }
    try {
        std::vector<io::Diagnostic> warnings;
        const auto v = io::read_vessel_file(*c.vessel, io::vessel_file_options(c), &warnings);
        for (const auto& w : warnings)
            check.warnings.push_back(w.describe());
        VesselFacts facts;
        facts.file = *c.vessel;
        if (v.mass) facts.mass = (*v.mass)(0, 0);
        facts.blocks = vessel_blocks(v);
        check.vessel = std::move(facts);
    } catch (const InputError& e) {
        check.problems.push_back(e.describe());
    }
}

void check_environment(CaseCheck& check) {
    const io::CaseFile& c = check.file;
    if (!c.environment) return;
    try {
        const env::SeaState sea_state = io::read_case_environment(c);
        check.environment = EnvironmentFacts{
            *c.environment, env::summarise_spectra(sea_state, {}, {}), sea_state.current.speed};
    } catch (const InputError& e) {
        // A sea state outside the spectra's domain is located at the case's environment key.
        check.problems.push_back(
            e.where().file.empty()
                ? fmt::format("{}: error: environment: {}", c.environment_at.to_string(), e.what())
                : e.describe());
    }
}

/// Every line transfer function file of [tension] external reads.
void check_transfer_files(CaseCheck& check) {
    for (const auto& [line, transfer] : check.file.transfer_files) {
        if (!std::filesystem::exists(transfer.path)) {
            check.problems.push_back(fmt::format("{}: error: line {}'s transfer function file {} "
                                                 "not found",
                                                 transfer.at.to_string(),
                                                 line,
                                                 transfer.path.string()));
            continue;
        }
        try {
            std::vector<io::Diagnostic> warnings;
            (void)io::read_line_transfer_file(transfer.path, &warnings);
            for (const auto& w : warnings)
                check.warnings.push_back(w.describe());
        } catch (const InputError& e) {
            check.problems.push_back(e.describe());
        }
    }
}

} // namespace

CaseCheck check_case(const std::filesystem::path& path) {
    CaseCheck check;
    check.file = io::read_case_file(path); // a case that cannot be read stops here
    check_mooring(check);
    check_vessel(check);
    check_environment(check);
    check_transfer_files(check);
    return check;
}

} // namespace hawser::analysis
