#include "hawser/report/positioning_report.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/units.hpp"

namespace hawser::report {

namespace {

constexpr std::array<const char*, 6> dof_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::vector<Eigen::Index> stiffness_order(DofModel dof) {
    return dof.six() ? std::vector<Eigen::Index>{0, 1, 2, 3, 4, 5}
                     : std::vector<Eigen::Index>{0, 1, 5};
}

const char* dof_name(Eigen::Index i) {
    return dof_names.at(static_cast<std::size_t>(i));
}

double largest_tension(const mooring::PositioningPoint& p) {
    double m = 0.0;
    for (const double t : p.tensions)
        m = std::max(m, t);
    return m;
}

/// The rows of a restoring curve: the offset (or the rotation in degrees) in a field of
/// `first_width`, then surge, sway and yaw in kN and kNm and the largest tension.
std::string
curve_rows(const std::vector<mooring::PositioningPoint>& points, bool rotation, int first_width) {
    std::string text;
    for (const auto& p : points)
        text += fmt::format(" {:>{}.2f} {:>12.1f} {:>12.1f} {:>12.1f} {:>17.1f}\n",
                            rotation ? units::to_degrees(p.offset) : p.offset,
                            first_width,
                            p.force[0] / units::kN,
                            p.force[1] / units::kN,
                            p.force[5] / (units::kN * units::metre),
                            largest_tension(p) / units::kN);
    return text;
}

/// The CSV of a restoring curve under the first column `first` (the offset, or the rotation in
/// degrees).
std::string curve_csv(std::string_view first,
                      const std::vector<mooring::PositioningPoint>& points,
                      const std::vector<mooring::LineState>& lines,
                      bool rotation) {
    std::string text = fmt::format("{},surge_N,sway_N,yaw_Nm", first);
    for (const auto& line : lines)
        text += fmt::format(",tension_line{}_N", line.number);
    text += '\n';
    for (const auto& p : points) {
        text += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}",
                            rotation ? units::to_degrees(p.offset) : p.offset,
                            p.force[0],
                            p.force[1],
                            p.force[5]);
        for (const double t : p.tensions)
            text += fmt::format(",{:.9g}", t);
        text += '\n';
    }
    return text;
}

/// The force and line-tension arrays of a restoring curve (SI).
void add_curve_json(nlohmann::json& j,
                    const std::vector<mooring::PositioningPoint>& points,
                    const std::vector<mooring::LineState>& lines) {
    j["force"] = nlohmann::json::array();
    for (const auto& p : points)
        j["force"].push_back({p.force[0], p.force[1], p.force[5]});
    j["lines"] = nlohmann::json::array();
    for (std::size_t n = 0; n < lines.size(); ++n) {
        nlohmann::json tensions = nlohmann::json::array();
        for (const auto& p : points)
            tensions.push_back(p.tensions[n]);
        j["lines"].push_back({{"line", lines[n].number}, {"tension", tensions}});
    }
}

nlohmann::json offsets_of(const std::vector<mooring::PositioningPoint>& points) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : points)
        a.push_back(p.offset);
    return a;
}

} // namespace

std::string stiffness_report(const Mat6& k, DofModel dof, mooring::StiffnessAxes axes) {
    const auto order = stiffness_order(dof);
    std::string text =
        fmt::format(" * POSITIONING SYSTEM STIFFNESS ({} axes, about the vessel origin) *\n"
                    " Units: N/m, N/rad, N m/m, N m/rad\n",
                    axes == mooring::StiffnessAxes::vessel ? "vessel" : "global");
    text += fmt::format(" {:>6}", "");
    for (const auto i : order)
        text += fmt::format("{:>14}", dof_name(i));
    text += '\n';
    for (const auto i : order) {
        text += fmt::format(" {:>6}", dof_name(i));
        for (const auto j : order)
            text += fmt::format("{:>14.5g}", k(i, j));
        text += '\n';
    }
    return text;
}

nlohmann::json stiffness_json(const Mat6& k, DofModel dof) {
    const auto order = stiffness_order(dof);
    nlohmann::json j;
    for (const auto i : order)
        j["order"].push_back(dof_name(i));
    for (const auto i : order) {
        nlohmann::json row = nlohmann::json::array();
        for (const auto jx : order)
            row.push_back(k(i, jx));
        j["stiffness"].push_back(row);
    }
    return j;
}

std::string restoring_report(double direction,
                             const std::vector<mooring::PositioningPoint>& points) {
    return fmt::format(" * RESTORING FORCE, OFFSET TOWARDS {:.1f} DEG *\n",
                       units::to_degrees(direction)) +
           "  Offset (m)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n" +
           curve_rows(points, false, 11);
}

std::string restoring_csv(const std::vector<mooring::PositioningPoint>& points,
                          const std::vector<mooring::LineState>& lines) {
    return curve_csv("offset_m", points, lines, false);
}

nlohmann::json restoring_json(double direction,
                              const std::vector<mooring::PositioningPoint>& points,
                              const std::vector<mooring::LineState>& lines) {
    nlohmann::json j = {{"direction", direction}, {"offsets", offsets_of(points)}};
    add_curve_json(j, points, lines);
    return j;
}

std::string restoring_failures(const std::vector<mooring::PositioningPoint>& points) {
    std::string text;
    for (const auto& p : points)
        if (!p.ok) text += fmt::format("offset {} m: {}\n", p.offset, p.message);
    return text;
}

std::string yaw_restoring_report(const std::vector<mooring::PositioningPoint>& points) {
    return std::string(
               " * RESTORING MOMENT, HEADING ROTATION *\n"
               " Rotation (deg)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n") +
           curve_rows(points, true, 14);
}

std::string yaw_restoring_csv(const std::vector<mooring::PositioningPoint>& points,
                              const std::vector<mooring::LineState>& lines) {
    return curve_csv("rotation_deg", points, lines, true);
}

nlohmann::json yaw_restoring_json(const std::vector<mooring::PositioningPoint>& points,
                                  const std::vector<mooring::LineState>& lines) {
    nlohmann::json j = {{"rotation", offsets_of(points)}};
    add_curve_json(j, points, lines);
    return j;
}

std::string yaw_restoring_failures(const std::vector<mooring::PositioningPoint>& points) {
    std::string text;
    for (const auto& p : points)
        if (!p.ok)
            text += fmt::format("rotation {:g} deg: {}\n", units::to_degrees(p.offset), p.message);
    return text;
}

} // namespace hawser::report
