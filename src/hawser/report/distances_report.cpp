#include "hawser/report/distances_report.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <vector>

#include <fmt/format.h>

#include "hawser/core/solve_status.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

/// Columns of the least-distance matrix in one block, and their width (F7.1).
constexpr std::size_t distances_matrix_columns = 10;
constexpr int distances_matrix_width = 7;
constexpr int distances_matrix_decimals = 1;
/// Coordinates and distances of the pair tables: F9.2; arc lengths F8.1.
constexpr int distances_coordinate_width = 9;
constexpr int distances_arc_width = 8;

std::string distances_object_name(const analysis::DistanceAnalysis& a,
                                  const analysis::DistanceObject& o) {
    if (!o.curve) return fmt::format("Line {}", o.number);
    for (const auto& c : a.curves)
        if (c.number == o.number && !c.description.empty())
            return fmt::format("Curve {} ({})", o.number, c.description);
    return fmt::format("Curve {}", o.number);
}

std::string distances_point(const Vec3& p) {
    return fixed(p.x(), distances_coordinate_width, 2) +
           fixed(p.y(), distances_coordinate_width, 2) +
           fixed(p.z(), distances_coordinate_width, 2);
}

std::string distances_position_block(const analysis::DistanceAnalysis& a) {
    std::string text = labelled_line("Vessel position",
                                     a.at_equilibrium ? "equilibrium in the environment"
                                                      : "as the mooring file gives it");
    text += labelled_value("X1 (north)", a.pose(0), "m");
    text += labelled_value("X2 (east)", a.pose(1), "m");
    text += labelled_line("Heading", degrees(a.pose(5)));
    text += labelled_line("Distance type", std::string(mooring::to_string(a.kind)));
    return text;
}

const mooring::PolylineClosest*
distances_pair_of(const analysis::DistanceAnalysis& a, int first, int second) {
    for (const auto& p : a.line_pairs)
        if ((p.first.number == first && p.second.number == second) ||
            (p.first.number == second && p.second.number == first))
            return &p.closest;
    return nullptr;
}

std::string distances_matrix(const analysis::DistanceAnalysis& a) {
    std::vector<int> shaped;
    for (const auto& l : a.lines)
        if (!l.polyline.nodes.empty()) shaped.push_back(l.number);
    std::string text;
    for (std::size_t first = 0; first < shaped.size(); first += distances_matrix_columns) {
        const std::size_t last = std::min(shaped.size(), first + distances_matrix_columns);
        text += " Line";
        for (std::size_t j = first; j < last; ++j)
            text += fmt::format("{:>{}}", shaped[j], distances_matrix_width);
        text += '\n';
        for (const int row : shaped) {
            text += fmt::format(" {:>4}", row);
            for (std::size_t j = first; j < last; ++j) {
                const auto* c = distances_pair_of(a, row, shaped[j]);
                if (row == shaped[j])
                    text += fmt::format("{:>{}}", "-", distances_matrix_width);
                else if (c == nullptr || !c->found)
                    text += fmt::format("{:>{}}", "none", distances_matrix_width);
                else
                    text += fixed(c->distance, distances_matrix_width, distances_matrix_decimals);
            }
            text += '\n';
        }
        if (last < shaped.size()) text += '\n';
    }
    return text;
}

std::string distances_pair_row(const std::string& first,
                               const std::string& second,
                               const mooring::PolylineClosest& c,
                               bool second_is_line) {
    if (!c.found) return fmt::format(" {:>4} {:>5}  none (no crossing in plan)\n", first, second);
    return fmt::format(
        " {:>4} {:>5}{}{}{}{}{}\n",
        first,
        second,
        fixed(c.distance, distances_coordinate_width, 2),
        distances_point(c.first.point),
        fixed(c.first.along, distances_arc_width, 1),
        distances_point(c.second.point),
        second_is_line
            ? fixed(c.second.along, distances_arc_width, 1)
            : fmt::format("{:>{}}",
                          fmt::format("{}+{:.2f}", c.second.segment + 1, c.second.fraction),
                          distances_arc_width));
}

std::string distances_pair_header(bool curves) {
    if (curves)
        return " Line Curve Distance   Point on the line (m)         Arc   Point on the curve (m)"
               "        Node\n"
               "              (m)    North     East    Depth     (m)    North     East    Depth"
               "\n";
    return " Line  Line Distance   Point on the first line (m)   Arc   Point on the second line (m)"
           "   Arc\n"
           "              (m)    North     East    Depth     (m)    North     East    Depth     (m)"
           "\n";
}

nlohmann::json distances_nodes_json(const mooring::Polyline& p) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& n : p.nodes)
        nodes.push_back(vec3_json(n));
    return nodes;
}

nlohmann::json distances_where_json(const mooring::PolylinePoint& p) {
    return {{"point", vec3_json(p.point)},
            {"segment", p.segment + 1},
            {"fraction", p.fraction},
            {"along", p.along}};
}

nlohmann::json distances_pair_json(const analysis::DistancePair& p) {
    const auto name = [](const analysis::DistanceObject& o) -> nlohmann::json {
        return {{o.curve ? "curve" : "line", o.number}};
    };
    nlohmann::json j = {
        {"first", name(p.first)}, {"second", name(p.second)}, {"found", p.closest.found}};
    if (p.closest.found) {
        j["distance"] = p.closest.distance;
        j["first_point"] = distances_where_json(p.closest.first);
        j["second_point"] = distances_where_json(p.closest.second);
    } else {
        j["distance"] = nullptr;
    }
    return j;
}

} // namespace

std::string distances_report(const analysis::DistanceAnalysis& a) {
    std::string text = title_block("DISTANCES BETWEEN MOORING LINES AND CURVES");
    text += distances_position_block(a);
    if (!a.ok()) return text + a.message + '\n';
    for (const auto& l : a.lines)
        if (l.polyline.nodes.empty())
            text += fmt::format(" Line {} left out: {}\n", l.number, l.missing);
    std::string kind = std::string(mooring::to_string(a.kind));
    std::transform(kind.begin(), kind.end(), kind.begin(), [](unsigned char ch) {
        return static_cast<char>(std::toupper(ch));
    });
    text += '\n' + title_block(fmt::format("LEAST {} DISTANCE BETWEEN LINES (m)", kind));
    text += distances_matrix(a);
    if (!a.line_pairs.empty()) {
        text += '\n' + title_block("CLOSEST POINTS OF THE LINES");
        text += distances_pair_header(false);
        for (const auto& p : a.line_pairs)
            text += distances_pair_row(fmt::format("{}", p.first.number),
                                       fmt::format("{}", p.second.number),
                                       p.closest,
                                       true);
    }
    text += '\n' + title_block("CURVES");
    if (a.curves.empty()) text += " No curves defined\n";
    for (const auto& c : a.curves)
        text += fmt::format(" {:>4}  {:<6}  {:>3} nodes  {}\n",
                            c.number,
                            c.global ? "GLOBAL" : "LOCAL",
                            c.polyline.nodes.size(),
                            c.description);
    if (!a.line_curves.empty()) {
        text += '\n' + title_block("CLOSEST POINTS OF THE LINES AND THE CURVES");
        text += distances_pair_header(true);
        for (const auto& p : a.line_curves)
            text += distances_pair_row(fmt::format("{}", p.first.number),
                                       fmt::format("{}", p.second.number),
                                       p.closest,
                                       false);
    }
    return text;
}

std::string distance_pair_block(const analysis::DistanceAnalysis& a,
                                const analysis::DistancePair& pair) {
    std::string text = title_block("DISTANCE CALCULATION");
    text += distances_position_block(a);
    text += labelled_line("First object", distances_object_name(a, pair.first));
    text += labelled_line("Second object", distances_object_name(a, pair.second));
    const std::string label =
        fmt::format("Minimum {} distance", std::string(mooring::to_string(a.kind)));
    const auto& c = pair.closest;
    if (!c.found) return text + labelled_line(label, "not found (no crossing in plan)");
    text += labelled_value(label, c.distance, "m");
    const auto where = [](const mooring::PolylinePoint& p, bool curve) {
        return curve
                   ? fmt::format(
                         "{}  node {}+{:.2f}", distances_point(p.point), p.segment + 1, p.fraction)
                   : fmt::format("{}  arc {:.1f} m", distances_point(p.point), p.along);
    };
    text += labelled_line("First point (north, east, depth, m)", where(c.first, pair.first.curve));
    text +=
        labelled_line("Second point (north, east, depth, m)", where(c.second, pair.second.curve));
    return text;
}

nlohmann::json distances_json(const analysis::DistanceAnalysis& a) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& l : a.lines) {
        nlohmann::json j = {{"line", l.number}, {"nodes", distances_nodes_json(l.polyline)}};
        j["arc_length"] = l.polyline.along;
        if (!l.missing.empty()) j["missing"] = l.missing;
        lines.push_back(std::move(j));
    }
    nlohmann::json curves = nlohmann::json::array();
    for (const auto& c : a.curves)
        curves.push_back({{"curve", c.number},
                          {"description", c.description},
                          {"axes", c.global ? "global" : "local"},
                          {"nodes", distances_nodes_json(c.polyline)}});
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& p : a.line_pairs)
        pairs.push_back(distances_pair_json(p));
    nlohmann::json line_curves = nlohmann::json::array();
    for (const auto& p : a.line_curves)
        line_curves.push_back(distances_pair_json(p));
    return {{"converged", a.ok()},
            {"status", std::string(to_string(a.status))},
            {"message", a.message},
            {"warnings", a.warnings},
            {"dof", a.dof.six() ? 6 : 3},
            {"at_equilibrium", a.at_equilibrium},
            {"kind", std::string(mooring::to_string(a.kind))},
            {"pose", pose_json(a.pose)},
            {"lines", std::move(lines)},
            {"curves", std::move(curves)},
            {"line_pairs", std::move(pairs)},
            {"line_curves", std::move(line_curves)}};
}

std::string geometry_file_note(std::size_t curves) {
    const auto mimosa = static_cast<std::size_t>(io::mooring_limits::mimosa_max_curves);
    if (curves <= mimosa) return {};
    return fmt::format("note: {} curves, where MIMOSA reads {} CURVE DATA groups: the file is "
                       "whole to hawser only",
                       curves,
                       mimosa);
}

} // namespace hawser::report
