#include "hawser/report/equilibrium_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/force_columns.hpp"
#include "hawser/report/forces_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

constexpr int force_width = 13;
constexpr int force_decimals = 1;
constexpr int name_width = 20;

std::string metres(double v) {
    return fmt::format("{} m", fixed(v, value_width, value_decimals));
}
std::optional<double> least_segment_factor(const mooring::LineForce& line) {
    std::optional<double> least;
    for (const auto& f : line.segment_safety_factors)
        if (f && (!least || *f < *least)) least = f;
    return least;
}

std::string factor(const std::optional<double>& f) {
    return f ? fmt::format("{:>8.2f}", *f) : fmt::format("{:>8}", "n/a");
}

std::string force_row(std::string_view name, const Vec6& v, DofModel dof) {
    std::string text = fmt::format(" {:<{}}", name, name_width);
    for_force_columns(dof, [&](const ForceColumn& c) {
        text += fixed(c.in_kilo(v[c.component]), force_width, force_decimals);
    });
    return text + '\n';
}

} // namespace

std::string equilibrium_position_block(const mooring::Equilibrium& e, DofModel dof) {
    std::string text;
    if (!e.ok()) {
        text += " *** Equilibrium position not found ***\n";
        text += fmt::format(" {}\n", e.solution.ok() ? e.forces.message : e.solution.message);
        text += " Best position found:\n";
    }
    const Vec6& p = e.solution.pose;
    text += title_block("EQUILIBRIUM POSITION");
    text += labelled_line("Position X1 (north)", metres(p[0]));
    text += labelled_line("Position X2 (east)", metres(p[1]));
    if (dof.six()) {
        text += labelled_line("Position X3 (down)", metres(p[2]));
        text += labelled_line("Roll", degrees(p[3]));
        text += labelled_line("Pitch", degrees(p[4]));
    }
    text += labelled_line("Heading", degrees(p[5]));
    text += labelled_line("Offset", metres(e.offset_distance));
    text += labelled_line(
        "Direction of offset",
        fmt::format("{} deg",
                    fixed(units::to_degrees(e.offset_direction), value_width, value_decimals)));
    text += labelled_line(
        "Iterations / residual",
        fmt::format("{} / {:.3g} N", e.solution.iterations, e.solution.residual_norm));
    return text;
}

std::string line_tensions_table(const mooring::MooringForce& mooring, std::string_view title) {
    std::string text = title_block(title);
    text += " Line  Fairlead tension  Hor. comp.  Vert. comp.  Hor. distance  Azimuth  Safety   "
            "Least\n";
    text +=
        " No.        (kN)           (kN)        (kN)          (m)        (deg)   factor  segment\n";
    for (const auto& line : mooring.lines) {
        if (!line.intact) {
            text += fmt::format(" {:>4}  broken\n", line.number);
            continue;
        }
        if (!line.solution.ok()) {
            text += fmt::format(" {:>4}  no solution: {}\n", line.number, line.solution.message);
            continue;
        }
        const auto& s = line.solution;
        text += fmt::format(" {:>4}  {}  {}  {}  {}  {}  {} {}\n",
                            line.number,
                            fixed(s.fairlead_tension / units::kN, 16, 1),
                            fixed(s.fairlead_horizontal / units::kN, 10, 1),
                            fixed(s.fairlead_vertical / units::kN, 11, 1),
                            fixed(s.horizontal_distance, 13, 1),
                            fixed(bearing_deg(line.azimuth), 7, 1),
                            factor(line.safety_factor),
                            factor(least_segment_factor(line)));
    }
    return text;
}

std::string mooring_force_table(const mooring::MooringForce& mooring, DofModel dof) {
    std::string text = title_block("STATIC FORCE FROM MOORING SYSTEM");
    text += fmt::format(" {:<{}}", "", name_width);
    for_force_columns(
        dof, [&](const ForceColumn& c) { text += fmt::format("{:>{}}", c.heading, force_width); });
    text += '\n';
    text += force_row("Mooring lines", mooring.force, dof);
    return text + '\n' + line_tensions_table(mooring, "LINE TENSIONS");
}

std::string force_balance_table(const mooring::StaticForces& f, DofModel dof) {
    std::string text = title_block("FORCE BALANCE");
    text += fmt::format(" {:<{}}", "", name_width);
    for_force_columns(
        dof, [&](const ForceColumn& c) { text += fmt::format("{:>{}}", c.heading, force_width); });
    text += '\n';
    text += force_row("Mooring lines", f.mooring.force, dof);
    text += force_row("Thrusters", f.thrust.force, dof);
    text += force_row("Environment", f.environment.total(), dof);
    if (dof.six()) text += force_row("Hydrostatics", f.hydrostatic, dof);
    text += force_row("Residual", f.total, dof);
    return text;
}

std::string thruster_forces_table(const mooring::ThrustForces& thrust) {
    std::vector<mooring::ThrusterOutput> all = thrust.manual.thrusters;
    if (thrust.ata_active)
        all.insert(all.end(),
                   thrust.ata.allocation.thrusters.begin(),
                   thrust.ata.allocation.thrusters.end());
    if (all.empty() && !thrust.ata_active) return {};
    std::sort(
        all.begin(), all.end(), [](const auto& a, const auto& b) { return a.number < b.number; });
    std::string text = title_block("THRUSTER FORCES");
    text += " Thruster  Control   Force (kN)  Direction (deg)  Utilisation\n";
    for (const auto& t : all)
        text += fmt::format(" {:>8}  {:<9}{}  {}  {}{}\n",
                            t.number,
                            t.control == mooring::ThrusterControl::manual ? "manual" : "ATA",
                            fixed(t.force / units::kN, 10, 1),
                            fixed(units::to_degrees(t.direction), 15, 1),
                            fixed(t.utilisation, 11, 3),
                            t.limited ? "  limited" : "");
    if (thrust.ata_active) {
        const auto& a = thrust.ata.allocation;
        text += labelled_line("ATA demand surge / sway",
                              fmt::format("{} {} kN",
                                          fixed(a.demand[0] / units::kN, value_width, 1),
                                          fixed(a.demand[1] / units::kN, value_width, 1)));
        text += labelled_line(
            "ATA demand yaw",
            fmt::format("{} kNm", fixed(a.demand[2] / (units::kN * units::metre), value_width, 1)));
        text += labelled_line("ATA allocation", std::string(mooring::to_string(a.status)));
        text += labelled_line("ATA saturation", std::string(mooring::to_string(a.saturation)));
    }
    return text;
}

nlohmann::json equilibrium_state_json(const mooring::Equilibrium& e, DofModel dof) {
    const auto& f = e.forces;
    const auto source = [&](const loads::SourceForce& s) {
        return s.present ? force_components_json(s.force, dof) : nlohmann::json(nullptr);
    };
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& line : f.mooring.lines) {
        const auto& s = line.solution;
        nlohmann::json l = {{"line", line.number}, {"intact", line.intact}};
        if (line.intact) {
            l["status"] = std::string(to_string(s.status));
            l["tension"] = s.fairlead_tension;
            l["horizontal"] = s.fairlead_horizontal;
            l["vertical"] = s.fairlead_vertical;
            l["horizontal_distance"] = s.horizontal_distance;
            l["azimuth"] = bearing(line.azimuth);
            l["regime"] = std::string(to_string(s.regime));
            l["safety_factor"] = optional_json(line.safety_factor);
            l["least_segment_safety_factor"] = optional_json(least_segment_factor(line));
            if (!s.ok()) l["message"] = s.message;
        }
        lines.push_back(l);
    }
    return {{"converged", e.ok()},
            {"message", e.solution.ok() && !f.ok ? f.message : e.solution.message},
            {"iterations", e.solution.iterations},
            {"residual", e.solution.residual_norm},
            {"pose", pose_json(e.solution.pose)},
            {"offset", e.offset_distance},
            {"offset_direction", e.offset_direction},
            {"forces",
             {{"order", force_order_json(dof)},
              {"mooring", force_components_json(f.mooring.force, dof)},
              {"thrusters", force_components_json(f.thrust.force, dof)},
              {"wind", source(f.environment.wind)},
              {"current", source(f.environment.current)},
              {"wave_drift", source(f.environment.wave_drift)},
              {"fixed", source(f.environment.fixed)},
              {"hydrostatic", force_components_json(f.hydrostatic, dof)},
              {"total", force_components_json(f.total, dof)}}},
            {"lines", lines}};
}

nlohmann::json equilibrium_json(const mooring::Equilibrium& e,
                                DofModel dof,
                                const std::optional<mooring::ReferencePointForce>& point) {
    auto j = equilibrium_state_json(e, dof);
    j["reference_point"] = point ? reference_point_json(*point, dof) : nlohmann::json(nullptr);
    return j;
}

std::string equilibrium_report(const mooring::Equilibrium& e,
                               DofModel dof,
                               const std::optional<mooring::ReferencePointForce>& point) {
    std::string text = equilibrium_position_block(e, dof) + '\n';
    if (point) text += reference_point_block(*point, dof) + '\n';
    text += external_forces_table(external_forces(e.forces.environment, e.solution.pose, dof),
                                  "ENVIRONMENTAL FORCES AT EQUILIBRIUM");
    text += '\n';
    text += line_tensions_table(e.forces.mooring) + '\n';
    text += force_balance_table(e.forces, dof);
    const auto thrusters = thruster_forces_table(e.forces.thrust);
    if (!thrusters.empty()) text += '\n' + thrusters;
    return text;
}

std::string equilibrium_not_found(const mooring::Equilibrium& e) {
    return fmt::format("*** Equilibrium position not found ***\n{}\n",
                       e.solution.ok() ? e.forces.message : e.solution.message);
}

namespace {

/// The global direction of a horizontal offset [rad]; 0 without offset.
double offset_direction(const Vec3& offset) {
    return offset.head<2>().norm() > 0.0 ? std::atan2(offset.y(), offset.x()) : 0.0;
}

} // namespace

std::string reference_point_block(const mooring::ReferencePointForce& r, DofModel dof) {
    std::string text = title_block("REFERENCE POINT");
    text += labelled_line("Point in the vessel x, y, z",
                          fmt::format("{} {} {} m",
                                      fixed(r.point.x(), value_width, value_decimals),
                                      fixed(r.point.y(), value_width, value_decimals),
                                      fixed(r.point.z(), value_width, value_decimals)));
    text += labelled_line("Position X1 (north)", metres(r.position.x()));
    text += labelled_line("Position X2 (east)", metres(r.position.y()));
    if (dof.six()) text += labelled_line("Position X3 (down)", metres(r.position.z()));
    text += labelled_line("Offset X1 (north)", metres(r.offset.x()));
    text += labelled_line("Offset X2 (east)", metres(r.offset.y()));
    if (dof.six()) text += labelled_line("Offset X3 (down)", metres(r.offset.z()));
    text += labelled_line("Horizontal offset", metres(r.offset.head<2>().norm()));
    text += labelled_line(
        "Direction of offset",
        fmt::format("{} deg",
                    fixed(bearing_deg(offset_direction(r.offset)), value_width, value_decimals)));
    return text;
}

nlohmann::json reference_point_json(const mooring::ReferencePointForce& r, DofModel dof) {
    return {{"point", {r.point.x(), r.point.y(), r.point.z()}},
            {"position", {r.position.x(), r.position.y(), r.position.z()}},
            {"offset", {r.offset.x(), r.offset.y(), r.offset.z()}},
            {"horizontal_offset", r.offset.head<2>().norm()},
            {"offset_direction", bearing(offset_direction(r.offset))},
            {"force", force_components_json(r.force, dof)}};
}

} // namespace hawser::report
