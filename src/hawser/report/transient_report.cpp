#include "hawser/report/transient_report.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

constexpr std::size_t rule_width = 70;

double largest_tension(const mooring::TransientResult& r, std::size_t step) {
    double most = 0.0;
    for (const auto& line : r.tensions)
        most = std::max(most, line[step]);
    return most;
}

nlohmann::json extreme_json(const mooring::TransientExtreme& e) {
    return {{"value", e.value}, {"time", e.time}, {"line", e.line}};
}

nlohmann::json time_extreme_json(const mooring::TransientExtreme& e) {
    return {{"value", e.value}, {"time", e.time}};
}

} // namespace

std::string transient_line_maximum(const mooring::TransientResult& result, std::size_t row) {
    if (row >= result.tensions.size()) return {};
    const auto& tension = result.tensions[row];
    const auto top = std::max_element(tension.begin(), tension.end());
    const auto step = static_cast<std::size_t>(top - tension.begin());
    if (top == tension.end() || step >= result.time.size()) return {};
    return fmt::format(
        "Maximum tension in line {:.2f} kN at time {:.1f} s", *top / units::kN, result.time[step]);
}

std::string transient_tension_block(const tension::TransientTensionMaximum& m) {
    std::string text = " MAXIMUM TENSION DURING TRANSIENT MOTION\n";
    text += " " + std::string(39, '-') + "\n";
    if (!m.ok()) return text + fmt::format(" ** not computed: {} **\n", m.message);
    const auto pair = [&](std::string_view label, const tension::TransientTensionValue& v) {
        return labelled_value(label, v.tension / units::kN, "kN") +
               labelled_line("Corresponding safety factor",
                             v.safety_factor ? fixed(*v.safety_factor, 8, 2) : "       -");
    };
    text += labelled_line(fmt::format("Line No. {:3d} at time", m.line),
                          fmt::format("{:8.1f} s", m.time));
    text += pair("Max. static tension", m.quasi_static) + "\n";
    text += pair("Max. tension incl. sign. WF motion", m.with_wf) + "\n";
    text += pair("Max. tension incl. sign. LF motion", m.with_lf) + "\n";
    text += pair("Max. tension incl. sign. LF and WF motion", m.with_lf_and_wf);
    text += fmt::format(" (significant offsets along the line: WF {:.2f} m, LF {:.2f} m)\n",
                        m.wf_offset,
                        m.lf_offset);
    return text;
}

nlohmann::json transient_tension_json(const tension::TransientTensionMaximum& m) {
    const auto value = [](const tension::TransientTensionValue& v) {
        return nlohmann::json{{"tension", v.tension},
                              {"safety_factor", optional_json(v.safety_factor)}};
    };
    return {{"line", m.line},
            {"time", m.time},
            {"quasi_static", value(m.quasi_static)},
            {"with_wf", value(m.with_wf)},
            {"with_lf", value(m.with_lf)},
            {"with_lf_and_wf", value(m.with_lf_and_wf)},
            {"wf_offset", m.wf_offset},
            {"lf_offset", m.lf_offset},
            {"breaking_strength", m.breaking_strength},
            {"status", std::string(to_string(m.status))},
            {"message", m.message}};
}

std::string point_motion_block(const Vec3& point, const mooring::PointMotionSummary& m) {
    const Vec3& f = m.fixed_point;
    std::string text =
        fmt::format(" TRANSIENT MOTION OF POINT ({:7.2f},{:7.2f},{:7.2f}) (m) IN THE VESSEL\n",
                    point.x(),
                    point.y(),
                    point.z());
    text += " " + std::string(rule_width, '-') + "\n";
    text += fmt::format(" Maximum offset in direction {:6.1f} deg : {:9.2f} m, after {:7.1f} s\n",
                        units::to_degrees(m.direction),
                        m.max_offset_along.value,
                        m.max_offset_along.time);
    const auto distance = [&](const char* which, const mooring::TransientExtreme& e) {
        return fmt::format(" {} distance from point ({:7.2f} m,{:7.2f} m,{:7.2f} m) : {:9.2f} m, "
                           "after {:7.1f} s\n",
                           which,
                           f.x(),
                           f.y(),
                           f.z(),
                           e.value,
                           e.time);
    };
    text += distance("Maximum", m.max_distance);
    text += distance("Minimum", m.min_distance);
    return text;
}

std::string transient_report(const mooring::TransientResult& r,
                             const mooring::TransientOptions& o) {
    std::string text = " * TRANSIENT MOTION *\n";
    text += fmt::format(" Broken lines: {}\n", fmt::join(o.broken_lines, ", "));
    text += fmt::format(
        " Maximum tension ........................... : {:8.1f} kN, line {} at {:.1f} s\n",
        r.max_tension.value / units::kN,
        r.max_tension.line,
        r.max_tension.time);
    if (r.min_safety_factor.line != 0)
        text += fmt::format(
            " Minimum safety factor ..................... : {:8.2f}, line {} at {:.1f} s\n",
            r.min_safety_factor.value,
            r.min_safety_factor.line,
            r.min_safety_factor.time);
    text += fmt::format(" Maximum offset from the start ............. : {:8.2f} m at {:.1f} s\n",
                        r.max_offset.value,
                        r.max_offset.time);
    if (!r.time.empty()) text += '\n' + point_motion_block(o.point, r.point_motion) + '\n';
    text += "   Time (s)  X1 (m)    X2 (m)  Heading (deg)  Max tension (kN)  Point X1 (m)  "
            "Point X2 (m)\n";
    for (std::size_t k = 0; k < r.time.size(); ++k)
        text +=
            fmt::format(" {:>10.1f} {:>8.2f} {:>9.2f} {:>14.2f} {:>17.1f} {:>13.2f} {:>13.2f}\n",
                        r.time[k],
                        r.pose[k][0],
                        r.pose[k][1],
                        units::to_degrees(r.pose[k][5]),
                        largest_tension(r, k) / units::kN,
                        r.point[k].x(),
                        r.point[k].y());
    return text;
}

std::string transient_csv(const mooring::TransientResult& r) {
    std::string text = "time_s,x1_m,x2_m,heading_deg";
    for (const int n : r.line_numbers)
        text += fmt::format(",tension_line{}_N", n);
    text += ",point_x1_m,point_x2_m,point_x3_m\n";
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        text += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}",
                            r.time[k],
                            r.pose[k][0],
                            r.pose[k][1],
                            units::to_degrees(r.pose[k][5]));
        for (const auto& line : r.tensions)
            text += fmt::format(",{:.9g}", line[k]);
        text +=
            fmt::format(",{:.9g},{:.9g},{:.9g}\n", r.point[k].x(), r.point[k].y(), r.point[k].z());
    }
    return text;
}

nlohmann::json transient_json(const mooring::TransientResult& r,
                              const mooring::TransientOptions& o) {
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& p : r.pose)
        poses.push_back(pose_json(p));
    nlohmann::json lines = nlohmann::json::array();
    for (std::size_t n = 0; n < r.line_numbers.size(); ++n)
        lines.push_back({{"line", r.line_numbers[n]}, {"tension", r.tensions.at(n)}});
    nlohmann::json track = nlohmann::json::array();
    for (const auto& x : r.point)
        track.push_back(vec3_json(x));
    const auto& m = r.point_motion;
    return {{"broken_lines", o.broken_lines},
            {"point", vec3_json(o.point)},
            {"time", r.time},
            {"pose", poses},
            {"lines", lines},
            {"point_track", track},
            {"max_tension", extreme_json(r.max_tension)},
            {"min_safety_factor",
             r.min_safety_factor.line != 0 ? extreme_json(r.min_safety_factor)
                                           : nlohmann::json(nullptr)},
            {"max_offset", time_extreme_json(r.max_offset)},
            {"point_motion",
             {{"direction", m.direction},
              {"fixed_point", vec3_json(m.fixed_point)},
              {"max_offset_along", time_extreme_json(m.max_offset_along)},
              {"max_distance", time_extreme_json(m.max_distance)},
              {"min_distance", time_extreme_json(m.min_distance)},
              {"max_offset", time_extreme_json(m.max_offset)}}},
            {"final_pose", pose_json(r.final_pose)},
            {"converged", r.ok()},
            {"message", r.message},
            {"steps", r.iterations}};
}

std::string final_position_note(const Vec6& pose, std::string_view file) {
    return fmt::format(
        "vessel kept at its last position ({:.2f} m N, {:.2f} m E, {:.2f} deg): {}\n",
        pose[0],
        pose[1],
        units::to_degrees(pose[5]),
        file);
}

} // namespace hawser::report
