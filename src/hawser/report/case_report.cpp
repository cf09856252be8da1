#include "hawser/report/case_report.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hawser::report {

namespace {
constexpr double kg_per_tonne = 1e3;
} // namespace

std::string model_fact(int dof, double gravity, double water_density) {
    return fmt::format(
        "model: {}-DOF, g = {} m/s^2, water density = {} kg/m^3", dof, gravity, water_density);
}

std::string mooring_fact(const mooring::MooringSystem& system) {
    return fmt::format("mooring system: {} lines, {} line characteristics, {} buoy types, {} "
                       "thrusters",
                       system.lines.size(),
                       system.characteristics.size(),
                       system.buoys.size(),
                       system.thrusters ? system.thrusters->thrusters.size() : 0);
}

std::string lines_fact(std::size_t initialised, std::size_t lines) {
    return fmt::format("lines initialised: {} of {}", initialised, lines);
}

std::string vessel_fact(std::string_view file, const vessel::Vessel& v) {
    std::vector<std::string> blocks;
    if (v.mass) blocks.push_back(fmt::format("mass {:.6g} t", (*v.mass)(0, 0) / kg_per_tonne));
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
    return fmt::format("vessel: {}: {}",
                       file,
                       blocks.empty() ? std::string("no data blocks")
                                      : fmt::format("{}", fmt::join(blocks, ", ")));
}

std::string no_vessel_fact() {
    return "vessel: none (line and positioning-system statics only)";
}

std::string environment_fact(std::string_view environment,
                             const env::SeaState& sea_state,
                             const env::SpectrumSummary& summary) {
    std::string parts;
    if (summary.waves)
        parts +=
            fmt::format(" waves Hm0 {:.2f} m Tz {:.2f} s;", summary.waves->Hm0, summary.waves->Tz);
    if (summary.swell)
        parts +=
            fmt::format(" swell Hm0 {:.2f} m Tz {:.2f} s;", summary.swell->Hm0, summary.swell->Tz);
    if (summary.wind) parts += fmt::format(" wind U10 {:.2f} m/s;", summary.wind->U10);
    if (sea_state.current.speed > 0.0)
        parts += fmt::format(" current {:.2f} m/s;", sea_state.current.speed);
    if (!parts.empty()) parts.pop_back();
    return fmt::format("environment: {} ->{}", environment, parts);
}

std::string no_environment_fact() {
    return "environment: none (calm sea)";
}

std::string check_report(std::string_view file, const CheckFindings& f) {
    std::string text;
    for (const auto& fact : f.facts)
        text += fact + '\n';
    if (f.problems.empty())
        text += fmt::format("{}: no problems found\n", file);
    else
        text += fmt::format(
            "{}: {} problem{} found\n", file, f.problems.size(), f.problems.size() == 1 ? "" : "s");
    return text;
}

std::string check_diagnostics(const CheckFindings& f) {
    std::string text;
    for (const auto& w : f.warnings)
        text += w + '\n';
    for (const auto& p : f.problems)
        text += p + '\n';
    return text;
}

std::string conversion_summary(std::string_view output,
                               const vessel::Vessel& v,
                               const std::map<io::VesselBlock, std::string>& source_of) {
    std::vector<std::pair<std::string, std::vector<std::string>>> by_file;
    for (const auto block : io::vessel_blocks(v)) {
        const std::string& file = source_of.at(block);
        auto it = std::find_if(
            by_file.begin(), by_file.end(), [&](const auto& entry) { return entry.first == file; });
        if (it == by_file.end()) it = by_file.insert(by_file.end(), {file, {}});
        it->second.emplace_back(io::block_name(block));
    }
    std::vector<std::string> parts;
    for (const auto& [file, blocks] : by_file)
        parts.push_back(fmt::format("{} from {}", fmt::join(blocks, ", "), file));
    return fmt::format("wrote {}: {}\n",
                       output,
                       parts.empty() ? std::string("no data blocks")
                                     : fmt::format("{}", fmt::join(parts, "; ")));
}

} // namespace hawser::report
