#include "hawser/report/plot_figure.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/line/catenary.hpp"

namespace hawser::report {

namespace plot_figure_detail {

/// Plotted units: what one unit of each axis is in SI.
constexpr double force_unit = units::kN;   // kN
constexpr double moment_unit = units::kNm; // kN m
constexpr double angle_unit = units::degree;

/// Anchor depths (and seabed slopes) closer than this share one seabed line of a plot [m, rad].
constexpr double same_seabed_depth = 0.05;
constexpr double same_seabed_slope = 1e-6;

/// Length of the heading arrow of the vessel in the plan, as a fraction of the plan's extent [-].
constexpr double heading_arrow_fraction = 0.06;

const char* line_name(PlotLine l) {
    switch (l) {
    case PlotLine::solid:
        return "solid";
    case PlotLine::dashed:
        return "dashed";
    case PlotLine::dotted:
        return "dotted";
    case PlotLine::none:
        return "none";
    }
    return "solid";
}

const char* marker_name(PlotMarker m) {
    switch (m) {
    case PlotMarker::none:
        return "none";
    case PlotMarker::circle:
        return "circle";
    case PlotMarker::cross:
        return "cross";
    case PlotMarker::square:
        return "square";
    case PlotMarker::triangle:
        return "triangle";
    }
    return "none";
}

PlotSeries points_series(std::string name, PlotMarker marker, int color) {
    PlotSeries s;
    s.name = std::move(name);
    s.style.line = PlotLine::none;
    s.style.marker = marker;
    s.style.color = color;
    return s;
}

/// Palette entries the builders name (the renderer's palette, SeriesStyle::color).
constexpr int black = 0;
constexpr int grey = 11;
constexpr int first_colour = 1;
constexpr int colour_count = 10;

/// The colour of the i-th line of a system (0-based): lines keep their colour in every panel.
int line_colour(std::size_t i) {
    return first_colour + static_cast<int>(i % colour_count);
}

/// Dashed for the second round of colours, so that 11 and more lines stay apart.
PlotLine line_dash(std::size_t i) {
    return (i / colour_count) % 2 == 0 ? PlotLine::solid : PlotLine::dashed;
}

/// A point of a line in space: global north, east, depth [m].
struct SpacePoint {
    double north = 0.0;
    double east = 0.0;
    double depth = 0.0;
};

/// The finite-element solution a LINPTY 3 line was placed with, which is drawn instead of a
/// catenary; null for the other lines (and for a finite-element line without a solution).
const line::FemStaticSolution* fem_shape(const mooring::LineState& state) {
    if (!state.finite_element || !state.fem || state.fem->nodes.empty() || !state.anchor_depth)
        return nullptr;
    return state.fem.get();
}

/// The intact line `state` as it hangs, anchor to fairlead, in global axes: a LINPTY 3 line as
/// its finite-element nodes, a catenary line as its profile, a direct-table line (no make-up, no
/// anchor depth) as its two ends at the fairlead's depth. Empty when the line's solution did not
/// converge.
std::vector<SpacePoint> line_in_space(const mooring::LineState& state) {
    std::vector<SpacePoint> points;
    if (!state.solution.ok()) return points;
    const double dn = state.fairlead.x() - state.anchor.x();
    const double de = state.fairlead.y() - state.anchor.y();
    const double span = std::hypot(dn, de);
    // A vertical line (fairlead over its anchor) lies in the plane of its initial azimuth.
    const double un = span > 0.0 ? dn / span : -std::cos(state.azimuth);
    const double ue = span > 0.0 ? de / span : -std::sin(state.azimuth);
    if (state.is_table()) {
        points.push_back({state.anchor.x(), state.anchor.y(), state.fairlead.z()});
        points.push_back({state.fairlead.x(), state.fairlead.y(), state.fairlead.z()});
        return points;
    }
    if (const auto* fem = fem_shape(state)) {
        // The finite-element nodes in 3-D: out of the line's plane where a current pushes it.
        const Mat3 to_global = state.line_to_global();
        for (const auto& n : fem->nodes) {
            const Vec3 g = to_global * n.position; // north, east, down from the anchor
            points.push_back(
                {state.anchor.x() + g.x(), state.anchor.y() + g.y(), *state.anchor_depth + g.z()});
        }
        return points;
    }
    for (const auto& p : line::line_profile(state.model, state.ends(), state.solution))
        points.push_back({state.anchor.x() + p.x * un, state.anchor.y() + p.x * ue, p.depth});
    return points;
}

/// A curve's nodes in global axes: local curves at the vessel's pose (its heading and position).
std::vector<SpacePoint> curve_in_space(const mooring::Curve& curve, const Vec6& pose) {
    std::vector<SpacePoint> points;
    const double c = std::cos(pose(5));
    const double s = std::sin(pose(5));
    for (const auto& n : curve.nodes) {
        if (curve.global)
            points.push_back({n.x(), n.y(), n.z()});
        else
            points.push_back({pose(0) + c * n.x() - s * n.y(),
                              pose(1) + s * n.x() + c * n.y(),
                              pose(2) + n.z()});
    }
    return points;
}

std::string curve_name(const mooring::Curve& curve, std::size_t index) {
    return curve.description.empty() ? fmt::format("curve {}", index + 1) : curve.description;
}

/// The colour of the i-th curve: after the lines' colours in reverse, so that few lines and
/// curves do not share one.
int curve_colour(std::size_t i) {
    return first_colour + colour_count - 1 - static_cast<int>(i % colour_count);
}

PlotPanel plan_panel(const mooring::PositioningSystem& system,
                     const std::vector<mooring::Curve>& curves,
                     const LayoutOptions& options) {
    PlotPanel p;
    p.title = "Horizontal projection";
    p.x = {"East", "m"};
    p.y = {"North", "m"};
    p.equal_scale = true;
    auto anchors = points_series("anchors", PlotMarker::square, black);
    auto fairleads = points_series("fairleads", PlotMarker::circle, black);
    double extent = 0.0;
    for (std::size_t i = 0; i < system.lines.size(); ++i) {
        const auto& state = system.lines[i];
        if (!state.intact) continue;
        const auto points = line_in_space(state);
        if (points.empty()) continue;
        PlotSeries s;
        s.name = fmt::format("line {}", state.number);
        s.style.color = line_colour(i);
        s.style.line = state.is_table() ? PlotLine::dashed : line_dash(i);
        for (const auto& q : points) {
            s.x.push_back(q.east);
            s.y.push_back(q.north);
            extent = std::max({extent,
                               std::abs(q.east - system.initial_pose(1)),
                               std::abs(q.north - system.initial_pose(0))});
        }
        p.series.push_back(std::move(s));
        anchors.x.push_back(state.anchor.y());
        anchors.y.push_back(state.anchor.x());
        fairleads.x.push_back(state.fairlead.y());
        fairleads.y.push_back(state.fairlead.x());
    }
    if (options.include_curves) {
        for (std::size_t i = 0; i < curves.size(); ++i) {
            PlotSeries s;
            s.name = curve_name(curves[i], i);
            s.style.color = curve_colour(i);
            s.style.width = 2.0;
            for (const auto& q : curve_in_space(curves[i], system.initial_pose)) {
                s.x.push_back(q.east);
                s.y.push_back(q.north);
            }
            p.series.push_back(std::move(s));
        }
    }
    p.series.push_back(std::move(anchors));
    p.series.push_back(std::move(fairleads));
    // The vessel origin and its heading: an arrow from the origin towards the bow.
    const double n0 = system.initial_pose(0);
    const double e0 = system.initial_pose(1);
    const double heading = system.initial_pose(5);
    const double arrow = heading_arrow_fraction * std::max(extent, 1.0);
    PlotSeries vessel;
    vessel.name = fmt::format("vessel heading {:.1f} deg", heading / angle_unit);
    vessel.style.color = black;
    vessel.style.width = 2.0;
    vessel.style.marker = PlotMarker::triangle;
    vessel.x = {e0, e0 + arrow * std::sin(heading)};
    vessel.y = {n0, n0 + arrow * std::cos(heading)};
    p.series.push_back(std::move(vessel));
    return p;
}

PlotPanel vertical_panel(const mooring::PositioningSystem& system,
                         const std::vector<mooring::Curve>& curves,
                         const LayoutOptions& options) {
    const double cd = std::cos(options.vertical_direction);
    const double sd = std::sin(options.vertical_direction);
    const auto along = [&](const SpacePoint& q) { return q.north * cd + q.east * sd; };
    PlotPanel p;
    p.title = fmt::format("Vertical projection, plane towards {:.1f} deg",
                          options.vertical_direction / angle_unit);
    p.x = {fmt::format("Position towards {:.1f} deg", options.vertical_direction / angle_unit),
           "m"};
    p.y = {"Height above still water", "m"};
    // Not to scale: a spread some times wider than the water is deep would be a flat band.
    p.equal_scale = false;
    auto anchors = points_series("anchors", PlotMarker::square, black);
    auto fairleads = points_series("fairleads", PlotMarker::circle, black);
    double low = 0.0;
    double high = 0.0;
    std::vector<double> seabed_depths;
    for (std::size_t i = 0; i < system.lines.size(); ++i) {
        const auto& state = system.lines[i];
        if (!state.intact || state.is_table()) continue;
        const auto points = line_in_space(state);
        if (points.empty()) continue;
        PlotSeries s;
        s.name = fmt::format("line {}", state.number);
        s.style.color = line_colour(i);
        s.style.line = line_dash(i);
        for (const auto& q : points) {
            s.x.push_back(along(q));
            s.y.push_back(-q.depth);
            low = std::min(low, along(q));
            high = std::max(high, along(q));
        }
        anchors.x.push_back(s.x.front());
        anchors.y.push_back(s.y.front());
        fairleads.x.push_back(s.x.back());
        fairleads.y.push_back(s.y.back());
        p.series.push_back(std::move(s));
        const double depth = *state.anchor_depth;
        if (std::none_of(seabed_depths.begin(), seabed_depths.end(), [&](double d) {
                return std::abs(d - depth) <= same_seabed_depth;
            }))
            seabed_depths.push_back(depth);
    }
    if (options.include_curves) {
        for (std::size_t i = 0; i < curves.size(); ++i) {
            PlotSeries s;
            s.name = curve_name(curves[i], i);
            s.style.color = curve_colour(i);
            s.style.width = 2.0;
            for (const auto& q : curve_in_space(curves[i], system.initial_pose)) {
                s.x.push_back(along(q));
                s.y.push_back(-q.depth);
            }
            p.series.push_back(std::move(s));
        }
    }
    // The seabed at each anchor depth across the plot, and the still water level.
    for (const double d : seabed_depths) {
        PlotSeries s;
        s.name = seabed_depths.size() == 1 ? "seabed" : fmt::format("seabed {:.1f} m", d);
        s.style.color = grey;
        s.style.width = 2.0;
        s.x = {low, high};
        s.y = {-d, -d};
        p.series.push_back(std::move(s));
    }
    PlotSeries water;
    water.name = "still water level";
    water.style.color = grey;
    water.style.line = PlotLine::dotted;
    water.x = {low, high};
    water.y = {0.0, 0.0};
    p.series.push_back(std::move(water));
    p.series.push_back(std::move(anchors));
    p.series.push_back(std::move(fairleads));
    return p;
}

/// The restoring figure's x values: offsets [m] or rotations [deg].
double restoring_abscissa(const analysis::RestoringAnalysis& r, double offset) {
    return r.yaw ? offset / angle_unit : offset;
}

/// Spectra of several components on one grid as series, each scaled by `scale`.
void add_spectra(PlotPanel& p,
                 const std::vector<double>& omega,
                 const std::vector<std::pair<std::string, const std::vector<double>*>>& parts,
                 double scale) {
    for (std::size_t k = 0; k < parts.size(); ++k) {
        PlotSeries s;
        s.name = parts[k].first;
        s.style.color = line_colour(k);
        s.x = omega;
        for (const double v : *parts[k].second)
            s.y.push_back(v * scale);
        p.series.push_back(std::move(s));
    }
}

} // namespace plot_figure_detail

namespace pfd = plot_figure_detail;

std::string axis_text(const PlotAxis& axis) {
    return axis.unit.empty() ? axis.label : fmt::format("{} ({})", axis.label, axis.unit);
}

nlohmann::json figure_json(const PlotFigure& figure) {
    nlohmann::json panels = nlohmann::json::array();
    for (const auto& p : figure.panels) {
        nlohmann::json series = nlohmann::json::array();
        for (const auto& s : p.series)
            series.push_back({{"name", s.name},
                              {"x", s.x},
                              {"y", s.y},
                              {"line", pfd::line_name(s.style.line)},
                              {"marker", pfd::marker_name(s.style.marker)}});
        panels.push_back({{"title", p.title},
                          {"x", {{"label", p.x.label}, {"unit", p.x.unit}}},
                          {"y", {{"label", p.y.label}, {"unit", p.y.unit}}},
                          {"equal_scale", p.equal_scale},
                          {"series", std::move(series)}});
    }
    return {{"title", figure.title},
            {"identification", figure.identification},
            {"panels", std::move(panels)}};
}

PlotFigure horizontal_projection_figure(const mooring::PositioningSystem& system,
                                        const std::vector<mooring::Curve>& curves,
                                        const LayoutOptions& options) {
    PlotFigure f;
    f.title = "Horizontal projection of the mooring system";
    f.panels.push_back(pfd::plan_panel(system, curves, options));
    return f;
}

PlotFigure vertical_projection_figure(const mooring::PositioningSystem& system,
                                      const std::vector<mooring::Curve>& curves,
                                      const LayoutOptions& options) {
    PlotFigure f;
    f.title = "Vertical projection of the mooring system";
    f.panels.push_back(pfd::vertical_panel(system, curves, options));
    return f;
}

PlotFigure layout_figure(const mooring::PositioningSystem& system,
                         const std::vector<mooring::Curve>& curves,
                         const LayoutOptions& options) {
    PlotFigure f;
    f.title = "Mooring system";
    f.panels.push_back(pfd::plan_panel(system, curves, options));
    f.panels.push_back(pfd::vertical_panel(system, curves, options));
    return f;
}

PlotFigure profiles_figure(const mooring::PositioningSystem& system, int only) {
    PlotFigure f;
    f.title = only > 0 ? fmt::format("Profile of line {}", only) : "Line profiles";
    PlotPanel p;
    p.title = "Each line in its vertical plane, anchor at 0";
    p.x = {"Horizontal distance from the anchor", "m"};
    p.y = {"Height above still water", "m"};
    struct Seabed {
        double depth = 0.0;
        double slope = 0.0;
        double length = 0.0; ///< the longest horizontal distance over it [m]
        std::vector<int> lines;
    };
    std::vector<Seabed> seabeds;
    for (std::size_t i = 0; i < system.lines.size(); ++i) {
        const auto& state = system.lines[i];
        if (!state.intact || state.is_table() || (only > 0 && state.number != only)) continue;
        if (!state.solution.ok()) continue;
        PlotSeries s;
        s.name = fmt::format("line {}", state.number);
        s.style.color = pfd::line_colour(i);
        s.style.line = pfd::line_dash(i);
        if (const auto* fem = pfd::fem_shape(state)) {
            // The nodes' distance along the line's plane (x of its axes) and their height.
            for (const auto& n : fem->nodes) {
                s.x.push_back(n.position.x());
                s.y.push_back(n.position.z() - *state.anchor_depth);
            }
        } else {
            for (const auto& q : line::line_profile(state.model, state.ends(), state.solution)) {
                s.x.push_back(q.x);
                s.y.push_back(-q.depth);
            }
        }
        const double depth = *state.anchor_depth;
        const double slope = state.model.seabed_contact ? state.model.seabed_slope : 0.0;
        const double length = s.x.empty() ? 0.0 : s.x.back();
        auto it = std::find_if(seabeds.begin(), seabeds.end(), [&](const Seabed& b) {
            return std::abs(b.depth - depth) <= pfd::same_seabed_depth &&
                   std::abs(b.slope - slope) <= pfd::same_seabed_slope;
        });
        if (it == seabeds.end()) {
            seabeds.push_back({depth, slope, length, {state.number}});
        } else {
            it->length = std::max(it->length, length);
            it->lines.push_back(state.number);
        }
        p.series.push_back(std::move(s));
    }
    for (const auto& b : seabeds) {
        PlotSeries s;
        s.name = seabeds.size() == 1   ? "seabed"
                 : b.lines.size() == 1 ? fmt::format("seabed (line {})", b.lines.front())
                                       : fmt::format("seabed ({} lines)", b.lines.size());
        s.style.color = pfd::grey;
        s.style.width = 2.0;
        // Positive slope: the seabed goes down towards the anchor, so up away from it.
        s.x = {0.0, b.length};
        s.y = {-b.depth, -b.depth + b.length * std::tan(b.slope)};
        p.series.push_back(std::move(s));
    }
    f.panels.push_back(std::move(p));
    return f;
}

PlotFigure characteristic_figure(const analysis::CharacteristicAnalysis& table) {
    PlotFigure f;
    f.title = fmt::format("Characteristic of line {} (characteristic {}{})",
                          table.line,
                          table.characteristic,
                          table.is_given() ? ", given table"
                          : table.table.model == line::CharacteristicModel::finite_element
                              ? ", finite-element statics"
                              : "");
    PlotPanel p;
    p.title = "Forces at the fairlead";
    p.x = {"Horizontal distance to anchor", "m"};
    p.y = {"Force", "kN"};
    const auto& levels = table.table.levels;
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const auto& level = levels[k];
        const std::string suffix =
            levels.size() > 1 ? fmt::format(", fairlead at {:.1f} m depth", level.fairlead_depth)
                              : std::string();
        PlotSeries tension;
        PlotSeries horizontal;
        PlotSeries vertical;
        tension.name = "tension" + suffix;
        horizontal.name = "horizontal force" + suffix;
        vertical.name = "vertical force" + suffix;
        const int colour = pfd::first_colour + static_cast<int>(3 * k);
        tension.style.color = colour;
        horizontal.style.color = colour + 1;
        vertical.style.color = colour + 2;
        const PlotLine dash = k == 0 ? PlotLine::solid : PlotLine::dashed;
        for (auto* s : {&tension, &horizontal, &vertical}) {
            s->style.line = dash;
            s->style.marker = PlotMarker::circle;
        }
        for (const auto& row : level.rows) {
            for (auto* s : {&tension, &horizontal, &vertical})
                s->x.push_back(row.horizontal_distance);
            tension.y.push_back(row.tension / pfd::force_unit);
            horizontal.y.push_back(row.horizontal / pfd::force_unit);
            vertical.y.push_back(row.vertical / pfd::force_unit);
        }
        p.series.push_back(std::move(tension));
        p.series.push_back(std::move(horizontal));
        p.series.push_back(std::move(vertical));
    }
    f.panels.push_back(std::move(p));
    return f;
}

PlotFigure restoring_figure(const analysis::RestoringAnalysis& r) {
    PlotFigure f;
    const PlotAxis abscissa =
        r.yaw ? PlotAxis{"Heading rotation", "deg"}
              : PlotAxis{fmt::format("Offset towards {:.1f} deg", r.direction / pfd::angle_unit),
                         "m"};
    f.title = r.yaw ? "Restoring yaw moment of the positioning system"
                    : fmt::format("Restoring force of the positioning system, offsets towards "
                                  "{:.1f} deg",
                                  r.direction / pfd::angle_unit);
    PlotPanel force;
    force.x = abscissa;
    PlotPanel tensions;
    tensions.title = "Line tensions";
    tensions.x = abscissa;
    tensions.y = {"Fairlead tension", "kN"};
    if (r.yaw) {
        force.title = "Yaw moment about the vessel origin";
        force.y = {"Moment", "kN m"};
    } else {
        force.title = "Horizontal force of lines and thrusters";
        force.y = {"Force", "kN"};
    }
    PlotSeries surge;
    PlotSeries sway;
    PlotSeries along;
    PlotSeries moment;
    surge.name = "surge (vessel axes)";
    sway.name = "sway (vessel axes)";
    along.name = "along the offset";
    moment.name = "yaw moment";
    surge.style.color = pfd::line_colour(0);
    sway.style.color = pfd::line_colour(1);
    along.style.color = pfd::black;
    along.style.line = PlotLine::dashed;
    moment.style.color = pfd::line_colour(0);
    for (auto* s : {&surge, &sway, &along, &moment})
        s->style.marker = PlotMarker::circle;
    std::vector<PlotSeries> lines(r.line_numbers.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        lines[i].name = fmt::format("line {}", r.line_numbers[i]);
        lines[i].style.color = pfd::line_colour(i);
        lines[i].style.line = pfd::line_dash(i);
    }
    const double cd = std::cos(r.direction);
    const double sd = std::sin(r.direction);
    for (const auto& point : r.points) {
        if (!point.ok) continue;
        const double x = pfd::restoring_abscissa(r, point.offset);
        if (r.yaw) {
            moment.x.push_back(x);
            moment.y.push_back(point.force[5] / pfd::moment_unit);
        } else {
            // The vessel-axes force turned to global axes, then along the offset's direction.
            const double ch = std::cos(point.pose(5));
            const double sh = std::sin(point.pose(5));
            const double north = ch * point.force[0] - sh * point.force[1];
            const double east = sh * point.force[0] + ch * point.force[1];
            for (auto* s : {&surge, &sway, &along})
                s->x.push_back(x);
            surge.y.push_back(point.force[0] / pfd::force_unit);
            sway.y.push_back(point.force[1] / pfd::force_unit);
            along.y.push_back((north * cd + east * sd) / pfd::force_unit);
        }
        for (std::size_t i = 0; i < lines.size() && i < point.tensions.size(); ++i) {
            lines[i].x.push_back(x);
            lines[i].y.push_back(point.tensions[i] / pfd::force_unit);
        }
    }
    if (r.yaw) {
        force.series.push_back(std::move(moment));
    } else {
        force.series.push_back(std::move(surge));
        force.series.push_back(std::move(sway));
        force.series.push_back(std::move(along));
    }
    for (auto& s : lines)
        tensions.series.push_back(std::move(s));
    f.panels.push_back(std::move(force));
    f.panels.push_back(std::move(tensions));
    return f;
}

namespace {

constexpr const char* plot_transient_title = "Transient motion after line break";

/// The followed point's track in the north-east plane [m], its start and end marked.
PlotPanel plot_transient_track(const mooring::TransientResult& t) {
    PlotPanel track;
    track.title = "Track of the point, north-east system";
    track.x = {"East", "m"};
    track.y = {"North", "m"};
    track.equal_scale = true;
    PlotSeries path;
    path.name = "track";
    path.style.color = pfd::line_colour(0);
    for (const auto& q : t.point) {
        path.x.push_back(q.y());
        path.y.push_back(q.x());
    }
    auto start = pfd::points_series("start", PlotMarker::square, pfd::black);
    auto end = pfd::points_series("end", PlotMarker::cross, pfd::line_colour(3));
    if (!t.point.empty()) {
        start.x.push_back(path.x.front());
        start.y.push_back(path.y.front());
        end.x.push_back(path.x.back());
        end.y.push_back(path.y.back());
    }
    track.series.push_back(std::move(path));
    track.series.push_back(std::move(start));
    track.series.push_back(std::move(end));
    return track;
}

/// The fairlead tensions [kN] against time [s] of the intact lines (`only` > 0: line `only`
/// alone, each line in its colour of the whole panel).
PlotPanel plot_transient_tensions(const mooring::TransientResult& t, int only) {
    PlotPanel tensions;
    tensions.title = "Fairlead tensions of the intact lines";
    tensions.x = {"Time", "s"};
    tensions.y = {"Tension", "kN"};
    for (std::size_t i = 0; i < t.line_numbers.size() && i < t.tensions.size(); ++i) {
        const int number = t.line_numbers[i];
        if (only > 0 && number != only) continue;
        const auto state = std::find_if(
            t.lines.begin(), t.lines.end(), [&](const auto& l) { return l.number == number; });
        if (state != t.lines.end() && !state->intact) continue;
        PlotSeries s;
        s.name = fmt::format("line {}", number);
        s.style.color = pfd::line_colour(i);
        s.style.line = pfd::line_dash(i);
        for (std::size_t k = 0; k < t.time.size() && k < t.tensions[i].size(); ++k) {
            s.x.push_back(t.time[k]);
            s.y.push_back(t.tensions[i][k] / pfd::force_unit);
        }
        tensions.series.push_back(std::move(s));
    }
    return tensions;
}

/// The point's north and east offsets from its start [m] against time [s].
PlotPanel plot_transient_offsets(const mooring::TransientResult& t) {
    PlotPanel offsets;
    offsets.title = "Offset of the point from its start";
    offsets.x = {"Time", "s"};
    offsets.y = {"Offset", "m"};
    PlotSeries north;
    PlotSeries east;
    north.name = "north";
    east.name = "east";
    north.style.color = pfd::line_colour(0);
    east.style.color = pfd::line_colour(1);
    east.style.line = PlotLine::dashed;
    for (std::size_t k = 0; k < t.time.size() && k < t.point.size(); ++k) {
        north.x.push_back(t.time[k]);
        north.y.push_back(t.point[k].x() - t.point.front().x());
        east.x.push_back(t.time[k]);
        east.y.push_back(t.point[k].y() - t.point.front().y());
    }
    offsets.series.push_back(std::move(north));
    offsets.series.push_back(std::move(east));
    return offsets;
}

PlotFigure plot_transient_panels(std::vector<PlotPanel> panels) {
    PlotFigure f;
    f.title = plot_transient_title;
    f.panels = std::move(panels);
    return f;
}

} // namespace

PlotFigure transient_figure(const mooring::TransientResult& t) {
    return plot_transient_panels(
        {plot_transient_track(t), plot_transient_tensions(t, 0), plot_transient_offsets(t)});
}

PlotFigure transient_track_figure(const mooring::TransientResult& t) {
    return plot_transient_panels({plot_transient_track(t)});
}

PlotFigure transient_offsets_figure(const mooring::TransientResult& t) {
    return plot_transient_panels({plot_transient_offsets(t)});
}

PlotFigure transient_tension_figure(const mooring::TransientResult& t, int line) {
    return plot_transient_panels({plot_transient_tensions(t, line)});
}

PlotFigure line_profile_figure(int line, const std::vector<line::ProfilePoint>& profile) {
    PlotFigure figure;
    figure.title = fmt::format("Profile of line {}", line);
    PlotPanel panel;
    panel.title = "The line in its vertical plane, anchor at 0";
    panel.x = {"Horizontal distance from the anchor", "m"};
    panel.y = {"Height above still water", "m"};
    PlotSeries series;
    series.name = fmt::format("line {}", line);
    for (const auto& q : profile) {
        series.x.push_back(q.x);
        series.y.push_back(-q.depth);
    }
    panel.series.push_back(std::move(series));
    figure.panels.push_back(std::move(panel));
    return figure;
}

PlotFigure spectrum_figure(const env::SpectrumSummary& sea, const analysis::MotionSpectra* motion) {
    PlotFigure f;
    f.title = motion ? "Wave and motion spectra" : "Wave spectra";
    PlotPanel waves;
    waves.title = "Wave spectrum";
    waves.x = {"Angular frequency", "rad/s"};
    waves.y = {"S", "m^2 s/rad"};
    std::vector<std::pair<std::string, const std::vector<double>*>> parts;
    std::vector<double> total;
    if (sea.waves) parts.emplace_back("wind sea", &sea.waves->density);
    if (sea.swell) parts.emplace_back("swell", &sea.swell->density);
    if (sea.waves && sea.swell) {
        total = sea.waves->density;
        for (std::size_t k = 0; k < total.size() && k < sea.swell->density.size(); ++k)
            total[k] += sea.swell->density[k];
        parts.emplace_back("total", &total);
    }
    pfd::add_spectra(waves, sea.omega, parts, 1.0);
    f.panels.push_back(std::move(waves));
    if (!motion) return f;

    static constexpr const char* component_names[] = {
        "surge", "sway", "heave", "roll", "pitch", "yaw"};
    constexpr std::size_t translations = 3;
    // Rotations in deg^2 s/rad: the square of the degree per radian.
    const double rotation_scale = 1.0 / (pfd::angle_unit * pfd::angle_unit);
    if (!motion->wf.empty()) {
        PlotPanel wf_t;
        wf_t.title = "WF motion spectra, translations";
        wf_t.x = {"Angular frequency", "rad/s"};
        wf_t.y = {"S", "m^2 s/rad"};
        PlotPanel wf_r;
        wf_r.title = "WF motion spectra, rotations";
        wf_r.x = wf_t.x;
        wf_r.y = {"S", "deg^2 s/rad"};
        std::vector<std::pair<std::string, const std::vector<double>*>> t_parts;
        std::vector<std::pair<std::string, const std::vector<double>*>> r_parts;
        for (std::size_t c = 0; c < motion->wf.size() && c < 6; ++c)
            (c < translations ? t_parts : r_parts).emplace_back(component_names[c], &motion->wf[c]);
        pfd::add_spectra(wf_t, motion->wf_omega, t_parts, 1.0);
        pfd::add_spectra(wf_r, motion->wf_omega, r_parts, rotation_scale);
        f.panels.push_back(std::move(wf_t));
        f.panels.push_back(std::move(wf_r));
    }
    if (!motion->lf_dofs.empty()) {
        PlotPanel lf_t;
        lf_t.title = "LF motion spectra (wave drift + wind), translations";
        lf_t.x = {"Angular frequency", "rad/s"};
        lf_t.y = {"S", "m^2 s/rad"};
        PlotPanel lf_r;
        lf_r.title = "LF motion spectra (wave drift + wind), rotations";
        lf_r.x = lf_t.x;
        lf_r.y = {"S", "deg^2 s/rad"};
        std::vector<std::vector<double>> sums(motion->lf_dofs.size());
        std::vector<std::pair<std::string, const std::vector<double>*>> t_parts;
        std::vector<std::pair<std::string, const std::vector<double>*>> r_parts;
        for (std::size_t d = 0; d < motion->lf_dofs.size(); ++d) {
            const auto c = static_cast<std::size_t>(motion->lf_dofs[d]);
            if (c >= 6 || d >= motion->lf_wave.size() || d >= motion->lf_wind.size()) continue;
            sums[d] = motion->lf_wave[d];
            for (std::size_t k = 0; k < sums[d].size() && k < motion->lf_wind[d].size(); ++k)
                sums[d][k] += motion->lf_wind[d][k];
            (c < translations ? t_parts : r_parts).emplace_back(component_names[c], &sums[d]);
        }
        pfd::add_spectra(lf_t, motion->lf_omega, t_parts, 1.0);
        pfd::add_spectra(lf_r, motion->lf_omega, r_parts, rotation_scale);
        f.panels.push_back(std::move(lf_t));
        if (!lf_r.series.empty()) f.panels.push_back(std::move(lf_r));
    }
    return f;
}

} // namespace hawser::report
