#include "hawser/report/check_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/units.hpp"

namespace hawser::report {

namespace {

std::string environment_fact(const analysis::EnvironmentFacts& e) {
    std::string parts;
    if (e.summary.waves)
        parts += fmt::format(
            " waves Hm0 {:.2f} m Tz {:.2f} s;", e.summary.waves->Hm0, e.summary.waves->Tz);
    if (e.summary.swell)
        parts += fmt::format(
            " swell Hm0 {:.2f} m Tz {:.2f} s;", e.summary.swell->Hm0, e.summary.swell->Tz);
    if (e.summary.wind) parts += fmt::format(" wind U10 {:.2f} m/s;", e.summary.wind->U10);
    if (e.current_speed > 0.0) parts += fmt::format(" current {:.2f} m/s;", e.current_speed);
    if (!parts.empty()) parts.pop_back();
    return fmt::format("environment: {} ->{}", e.line, parts);
}

std::string vessel_fact(const analysis::VesselFacts& v) {
    std::vector<std::string> blocks;
    if (v.mass) blocks.push_back(fmt::format("mass {:.6g} t", *v.mass / units::tonne));
    blocks.insert(blocks.end(), v.blocks.begin(), v.blocks.end());
    return fmt::format("vessel: {}: {}",
                       v.file.string(),
                       blocks.empty() ? std::string("no data blocks")
                                      : fmt::format("{}", fmt::join(blocks, ", ")));
}

} // namespace

std::string check_report(const analysis::CaseCheck& check) {
    const io::CaseFile& c = check.file;
    std::string text = fmt::format("model: {}-DOF, g = {} m/s^2, water density = {} kg/m^3\n",
                                   c.dof,
                                   c.constants.gravity,
                                   c.constants.water_density);
    if (check.mooring) {
        const auto& m = *check.mooring;
        text += fmt::format("mooring system: {} lines, {} line characteristics, {} buoy types, {} "
                            "thrusters\n",
                            m.lines,
                            m.characteristics,
                            m.buoys,
                            m.thrusters);
        text += fmt::format("lines initialised: {} of {}\n", m.lines_initialised, m.lines);
    }
    if (!c.vessel)
        text += "vessel: none (line and positioning-system statics only)\n";
    else if (check.vessel)
        text += vessel_fact(*check.vessel) + "\n";
    if (!c.environment)
        text += "environment: none (calm sea)\n";
    else if (check.environment)
        text += environment_fact(*check.environment) + "\n";
    const auto n = check.problems.size();
    text += n > 0 ? fmt::format("{}: {} problem{} found\n", c.path.string(), n, n == 1 ? "" : "s")
                  : fmt::format("{}: no problems found\n", c.path.string());
    return text;
}

std::string check_diagnostics(const analysis::CaseCheck& check) {
    std::string text;
    for (const auto& w : check.warnings)
        text += w + "\n";
    for (const auto& p : check.problems)
        text += p + "\n";
    return text;
}

} // namespace hawser::report
