#include "hawser/report/forces_report.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/units.hpp"
#include "hawser/report/environment_report.hpp"
#include "hawser/report/force_columns.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

constexpr int force_name_width = 20;
constexpr int forces_column_width = 13;
constexpr int forces_decimals = 1;
using constants::full_circle;

std::string row(std::string_view name, const Vec6& force, DofModel dof) {
    std::string text = fmt::format(" {:<{}}", name, force_name_width);
    for_force_columns(dof, [&](const ForceColumn& c) {
        text += fixed(c.in_kilo(force[c.component]), forces_column_width, forces_decimals);
    });
    return text + '\n';
}

} // namespace

Vec6 ExternalForces::total() const {
    Vec6 sum = Vec6::Zero();
    for (const auto& r : rows)
        if (r.present) sum += r.force;
    return sum;
}

double ExternalForces::direction() const {
    const Vec6 t = total();
    if (t[0] == 0.0 && t[1] == 0.0) return 0.0;
    // Vessel axes -> global: the heading turns x1 from north towards east.
    const double c = std::cos(pose[5]);
    const double s = std::sin(pose[5]);
    const double north = c * t[0] - s * t[1];
    const double east = s * t[0] + c * t[1];
    const double d = std::atan2(east, north);
    return d < 0.0 ? d + full_circle : d;
}

ExternalForces external_forces(const loads::EnvironmentForces& forces,
                               const Vec6& pose,
                               DofModel dof,
                               const std::optional<Vec6>& thrusters) {
    ExternalForces out;
    out.pose = pose;
    out.dof = dof;
    out.rows = {
        {"Wind", "wind", forces.wind.present, forces.wind.force},
        {"Current", "current", forces.current.present, forces.current.force},
        {"Waves (mean drift)", "wave_drift", forces.wave_drift.present, forces.wave_drift.force},
        {"Fixed force", "fixed", forces.fixed.present, forces.fixed.force}};
    if (thrusters) out.rows.push_back({"Thrusters", "thrusters", true, *thrusters});
    out.warnings = forces.warnings;
    return out;
}

std::string external_forces_table(const ExternalForces& forces, std::string_view title) {
    std::string text = title_block(title);
    text += fmt::format(" {:<{}}", "", force_name_width);
    for_force_columns(forces.dof, [&](const ForceColumn& c) {
        text += fmt::format("{:>{}}", c.heading, forces_column_width);
    });
    text += '\n';
    for (const auto& r : forces.rows)
        text += r.present
                    ? row(r.name, r.force, forces.dof)
                    : fmt::format(
                          " {:<{}}{:>{}}\n", r.name, force_name_width, "none", forces_column_width);
    const Vec6 total = forces.total();
    text += row("Total", total, forces.dof);
    text += labelled_line(
        "Total environmental force",
        fmt::format(
            "{} kN",
            fixed(std::hypot(total[0], total[1]) / units::kN, value_width, value_decimals)));
    text += labelled_line(
        "Environmental force direction",
        fmt::format("{} deg",
                    fixed(units::to_degrees(forces.direction()), value_width, value_decimals)));
    text += labelled_line("Total yaw moment",
                          fmt::format("{:.6g} kNm", total[5] / (units::kN * units::metre)));
    return text;
}

std::string forces_report(const env::SeaState& sea_state, const ExternalForces& forces) {
    return environment_block(sea_state) + '\n' + external_forces_table(forces);
}

nlohmann::json external_forces_json(const ExternalForces& forces) {
    nlohmann::json sources = nlohmann::json::object();
    for (const auto& r : forces.rows)
        sources[r.key] =
            r.present ? force_components_json(r.force, forces.dof) : nlohmann::json(nullptr);
    const Vec6 total = forces.total();
    return {{"order", force_order_json(forces.dof)},
            {"pose", pose_json(forces.pose)},
            {"sources", sources},
            {"total", force_components_json(total, forces.dof)},
            {"horizontal_force", std::hypot(total[0], total[1])},
            {"direction", forces.direction()},
            {"yaw_moment", total[5]},
            {"warnings", forces.warnings}};
}

} // namespace hawser::report
