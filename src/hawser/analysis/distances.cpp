#include "hawser/analysis/distances.hpp"

#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::analysis {

namespace {

/// Why a line has no polyline at the pose.
std::string distances_missing(const mooring::LineState& state, const mooring::LineForce& force) {
    if (!state.intact || !force.intact) return "broken";
    if (state.is_table()) return "direct characteristic table: no shape";
    if (!force.solution.ok()) return "not solved: " + force.solution.message;
    return "no shape";
}

/// The curves must read back as CURVE DATA: at most max_curves curves of at most 500 nodes
/// (formats.md 2.10, decisions D-198, D-215).
void distances_check_limits(const std::vector<mooring::Curve>& curves) {
    if (curves.size() > static_cast<std::size_t>(io::mooring_limits::max_curves))
        throw invalid_value("line numbers",
                            fmt::format("{} lines: a line geometry file holds at most {} (CURVE "
                                        "DATA groups); give the line numbers",
                                        curves.size(),
                                        io::mooring_limits::max_curves));
    for (const auto& c : curves)
        if (c.nodes.size() > static_cast<std::size_t>(io::mooring_limits::max_curve_nodes))
            throw invalid_value("line numbers",
                                fmt::format("{}: {} nodes, more than the {} of a curve (fewer "
                                            "elements NEL)",
                                            c.description,
                                            c.nodes.size(),
                                            io::mooring_limits::max_curve_nodes));
}

} // namespace

DistanceAnalysis distances(const Case& c, const DistanceRequest& request) {
    const SystemRef system(c, request.system);
    DistanceAnalysis r;
    r.dof = system->dof;
    r.kind = request.kind;
    r.at_equilibrium = request.at_equilibrium;
    mooring::MooringForce force;
    if (request.at_equilibrium) {
        EquilibriumRequest e;
        e.system = request.system;
        auto found = equilibrium(c, e);
        r.warnings = found.warnings;
        r.pose = found.equilibrium.solution.pose;
        if (!found.ok()) {
            r.status = found.status;
            r.message = found.message;
            return r;
        }
        force = std::move(found.equilibrium.forces.mooring);
    } else {
        r.pose = system->initial_pose;
        force = mooring::mooring_force(
            system->lines, r.pose, mooring::positioning_in(*system, c.loads()));
    }
    for (std::size_t i = 0; i < system->lines.size() && i < force.lines.size(); ++i) {
        const auto& state = system->lines[i];
        LineGeometry g;
        g.number = state.number;
        g.polyline = mooring::line_geometry(state, force.lines[i]);
        if (g.polyline.nodes.empty()) g.missing = distances_missing(state, force.lines[i]);
        r.lines.push_back(std::move(g));
    }
    const auto& curves = request.curves ? *request.curves : c.mooring().curves;
    for (std::size_t k = 0; k < curves.size(); ++k) {
        CurveGeometry g;
        g.number = static_cast<int>(k) + 1;
        g.description = curves[k].description;
        g.global = curves[k].global;
        g.polyline = mooring::curve_geometry(curves[k], r.pose, r.dof);
        r.curves.push_back(std::move(g));
    }
    for (std::size_t i = 0; i < r.lines.size(); ++i) {
        const auto& a = r.lines[i];
        if (a.polyline.nodes.empty()) continue;
        for (std::size_t j = i + 1; j < r.lines.size(); ++j) {
            const auto& b = r.lines[j];
            if (b.polyline.nodes.empty()) continue;
            r.line_pairs.push_back({{false, a.number},
                                    {false, b.number},
                                    mooring::least_distance(a.polyline, b.polyline, r.kind)});
        }
        for (const auto& curve : r.curves)
            r.line_curves.push_back({{false, a.number},
                                     {true, curve.number},
                                     mooring::least_distance(a.polyline, curve.polyline, r.kind)});
    }
    const auto shaped = std::count_if(
        r.lines.begin(), r.lines.end(), [](const auto& l) { return !l.polyline.nodes.empty(); });
    r.message = fmt::format("{} lines with a shape, {} curves, at the {}",
                            shaped,
                            r.curves.size(),
                            r.at_equilibrium ? "equilibrium" : "mooring file's position");
    return r;
}

const mooring::Polyline* find_geometry(const DistanceAnalysis& a, const DistanceObject& object) {
    if (object.curve) {
        for (const auto& c : a.curves)
            if (c.number == object.number) return &c.polyline;
        return nullptr;
    }
    for (const auto& l : a.lines)
        if (l.number == object.number) return l.polyline.nodes.empty() ? nullptr : &l.polyline;
    return nullptr;
}

DistancePair object_distance(const DistanceAnalysis& a,
                             const DistanceObject& first,
                             const DistanceObject& second,
                             mooring::DistanceKind kind) {
    DistancePair pair{first, second, {}};
    const auto* x = find_geometry(a, first);
    const auto* y = find_geometry(a, second);
    if (x != nullptr && y != nullptr) pair.closest = mooring::least_distance(*x, *y, kind);
    return pair;
}

std::vector<mooring::Curve> line_geometry_curves(const DistanceAnalysis& a,
                                                 const std::vector<int>& lines) {
    std::vector<mooring::Curve> curves;
    const std::string where = fmt::format("vessel at {:.2f} m N, {:.2f} m E, {:.2f} deg{}",
                                          a.pose(0),
                                          a.pose(1),
                                          a.pose(5) / units::degree,
                                          a.at_equilibrium ? " (equilibrium)" : "");
    const auto add = [&](const LineGeometry& l) {
        curves.push_back(
            mooring::polyline_curve(l.polyline, fmt::format("Line {}, {}", l.number, where)));
    };
    if (lines.empty()) {
        for (const auto& l : a.lines)
            if (!l.polyline.nodes.empty()) add(l);
        distances_check_limits(curves);
        return curves;
    }
    for (const int number : lines) {
        const auto it = std::find_if(
            a.lines.begin(), a.lines.end(), [number](const auto& l) { return l.number == number; });
        if (it == a.lines.end())
            throw invalid_value("line numbers", fmt::format("no line {} in the system", number));
        if (it->polyline.nodes.empty())
            throw invalid_value("line numbers",
                                fmt::format("line {} has no geometry ({})", number, it->missing));
        add(*it);
    }
    distances_check_limits(curves);
    return curves;
}

} // namespace hawser::analysis
