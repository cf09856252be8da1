#include "hawser/mooring/line_state.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::mooring {

namespace {

const VesselPosition& vessel_of(const MooringSystem& system) {
    static const VesselPosition origin{};
    return system.vessel ? *system.vessel : origin;
}

const line::LineCharacteristic& characteristic_of(const MooringSystem& system,
                                                  const LineData& data) {
    const auto* c = system.find_characteristic(data.characteristic);
    if (!c)
        throw InputError(data.at,
                         fmt::format("line {}: line characteristic {} is not defined",
                                     data.number,
                                     data.characteristic));
    return *c;
}

double weakest_segment(const line::LineCharacteristic& c) {
    double weakest = std::numeric_limits<double>::infinity();
    for (const auto& s : c.segments)
        weakest = std::min(weakest, s.breaking_strength);
    return std::isfinite(weakest) ? weakest : 0.0;
}

void apply_winch(LineState& state, const LineData& data) {
    if (state.winch_run == 0.0 || state.model.segments.empty()) return;
    auto& top = state.model.segments.back();
    if (!(top.length - state.winch_run > 0.0))
        throw InputError(data.at,
                         fmt::format("line {}: winch run {:.6g} m is not shorter than the top "
                                     "segment ({:.6g} m)",
                                     data.number,
                                     state.winch_run,
                                     top.length));
    top.length -= state.winch_run;
}

/// A table the line layer refused, placed at the characteristic's record.
InputError table_error(const line::LineCharacteristic& c, const InputError& e) {
    return located(e, c.at, fmt::format("line characteristic {}", c.number));
}

const line::LineSolution& converged(const line::LineSolution& s, const LineData& data) {
    return line::require_converged(s, data.number);
}

line::FemOptions fem_options(const LineSolveOptions& options) {
    line::FemOptions fem = options.fem;
    fem.catenary = options.catenary;
    return fem;
}

} // namespace

LineCurrent::LineCurrent(const env::Current& current) {
    env::validate(current);
    for (const auto& level : current.profile) {
        depths_.push_back(level.depth);
        velocities_.push_back(env::velocity(level.speed, level.direction));
    }
}

Vec2 LineCurrent::at(double depth) const {
    // As env::profile_current, without its checks at every call (the constructor's).
    return env::interpolate_profile(
        depths_.size(),
        [this](std::size_t i) { return depths_[i]; },
        [this](std::size_t i) { return velocities_[i]; },
        depth);
}

std::shared_ptr<const LineCurrent> make_line_current(const env::Current& current) {
    if (current.profile.empty()) return nullptr;
    return std::make_shared<const LineCurrent>(current);
}

line::CurrentAt current_in_line_axes(const std::shared_ptr<const LineCurrent>& current,
                                     const Vec2& plane) {
    if (!current || current->empty()) return {};
    // x along the plane, y = z x x: (north, east) -> (p . u, (p_e, -p_n) . u).
    const Vec2 x = plane;
    const Vec2 y(plane.y(), -plane.x());
    return [current, x, y](double depth) {
        const Vec2 u = current->at(depth);
        return Vec3(u.dot(x), u.dot(y), 0.0);
    };
}

Mat3 line_axes_to_global(const Vec2& plane) {
    // Global axes are north, east, down; the line's x is `plane`, its z up, y = z x x.
    Mat3 R;
    R << plane.x(), plane.y(), 0.0, plane.y(), -plane.x(), 0.0, 0.0, 0.0, -1.0;
    return R;
}

line::CurrentAt LineState::current_at(const std::shared_ptr<const LineCurrent>& current) const {
    if (!current_on_line) return {};
    return current_in_line_axes(current, plane);
}

Mat3 LineState::line_to_global() const {
    return line_axes_to_global(plane);
}

line::FemLineInput fem_line_input(const LineState& state,
                                  const Vec3& fairlead,
                                  const LineSolveOptions& options,
                                  const line::FemStaticSolution* start) {
    line::FemLineInput input;
    input.model = &state.model;
    input.drag = state.drag;
    const double anchor_depth = state.anchor_depth_or_fairlead();
    input.ends = {fairlead.x(), anchor_depth - fairlead.z(), anchor_depth};
    input.transverse_offset = fairlead.y();
    input.current = state.current_at(options.current);
    input.start = start ? start : state.fem.get();
    return input;
}

line::FemStaticSolution solve_fem_at(const LineState& state,
                                     const Vec3& fairlead,
                                     const LineSolveOptions& options,
                                     const line::FemStaticSolution* start) {
    return line::solve_fem_line(fem_line_input(state, fairlead, options, start),
                                fem_options(options));
}

namespace {

/// The fairlead of a line at horizontal distance `distance` in its plane, line axes.
Vec3 in_plane(const LineState& state, double distance) {
    const double anchor_depth = state.anchor_depth_or_fairlead();
    return {distance, 0.0, anchor_depth - state.fairlead.z()};
}

/// Places a finite-element line whose plane (and, for INILIN 2 and 3, distance) is known:
/// solves it, keeps its solution. Returns the horizontal distance.
double place_fem_line(LineState& state,
                      const LineData& data,
                      double distance,
                      const LineSolveOptions& options) {
    line::FemLineInput input = fem_line_input(state, in_plane(state, distance), options, nullptr);
    const line::FemStaticSolution fem =
        data.initialisation == LineInitialisation::fairlead_tension
            ? line::solve_fem_line_tension(input, data.tension, fem_options(options))
            : line::solve_fem_line(input, fem_options(options));
    const double x = fem.ok() ? fem.nodes.back().position.x() : distance;
    state.solution = line::fem_line_solution(
        state.model, {x, input.ends.fairlead_depth, input.ends.anchor_depth}, 0.0, fem);
    if (fem.ok()) state.fem = std::make_shared<const line::FemStaticSolution>(fem);
    return x;
}

} // namespace

line::LineEnds LineState::ends() const {
    const double depth = anchor_depth_or_fairlead();
    return {std::hypot(anchor.x() - fairlead.x(), anchor.y() - fairlead.y()), fairlead.z(), depth};
}

Vec3 to_global(const VesselPosition& vessel, const Vec3& local) {
    const double c = std::cos(vessel.heading);
    const double s = std::sin(vessel.heading);
    return {vessel.x1 + c * local.x() - s * local.y(),
            vessel.x2 + s * local.x() + c * local.y(),
            vessel.x3 + local.z()};
}

LineState initialise_line(const MooringSystem& system,
                          const LineData& data,
                          const line::CatenaryOptions& options) {
    LineSolveOptions lines;
    lines.catenary = options;
    return initialise_line(system, data, lines);
}

LineState initialise_line(const MooringSystem& system,
                          const LineData& data,
                          const LineSolveOptions& options) {
    const auto& vessel = vessel_of(system);
    const auto& c = characteristic_of(system, data);
    LineState state;
    state.number = data.number;
    state.characteristic = data.characteristic;
    state.intact = data.intact;
    state.initialisation = data.initialisation;
    state.winch_operable = data.winch_operable;
    state.winch_run = data.winch_run;
    const bool table = c.source == line::CharacteristicSource::direct_table;
    state.finite_element = c.source == line::CharacteristicSource::finite_element;
    state.current_on_line = !table && c.current_on_line;
    const double fairlead_z = table ? 0.0 : c.fairlead_z;
    state.fairlead_local = {data.fairlead.x(), data.fairlead.y(), fairlead_z};
    state.fairlead = to_global(vessel, state.fairlead_local);
    if (table) {
        try {
            state.table.emplace(c.table);
        } catch (const InputError& e) {
            throw table_error(c, e);
        }
        state.breaking_strength = data.breaking_strength.value_or(0.0);
    } else {
        state.model = line::make_line_model(c, system.buoys);
        state.anchor_depth = c.anchor_z;
        state.breaking_strength = weakest_segment(c);
        for (const auto& seg : c.segments)
            state.drag.push_back({seg.diameter, seg.drag_normal, seg.drag_longitudinal});
        apply_winch(state, data);
    }

    const Vec2 fairlead_xy(state.fairlead.x(), state.fairlead.y());
    double distance = 0.0;
    if (data.initialisation == LineInitialisation::anchor_position) {
        const Vec2 d = data.anchor - fairlead_xy;
        distance = d.norm();
        state.azimuth = std::atan2(d.y(), d.x());
        state.plane = -Vec2(std::cos(state.azimuth), std::sin(state.azimuth));
        state.anchor = data.anchor;
        if (state.finite_element)
            (void)place_fem_line(state, data, distance, options);
        else
            state.solution = solve_with_distance(state, distance, options.catenary);
    } else {
        state.azimuth = vessel.heading + data.angle;
        state.plane = -Vec2(std::cos(state.azimuth), std::sin(state.azimuth));
        if (state.finite_element) {
            distance = data.initialisation == LineInitialisation::fairlead_tension
                           ? 0.0
                           : data.horizontal_distance;
            distance = place_fem_line(state, data, distance, options);
        } else if (data.initialisation == LineInitialisation::fairlead_tension) {
            state.solution = solve_with_tension(state, data.tension, options.catenary);
            distance = state.solution.horizontal_distance;
        } else {
            distance = data.horizontal_distance;
            state.solution = solve_with_distance(state, distance, options.catenary);
        }
        state.anchor =
            fairlead_xy + distance * Vec2(std::cos(state.azimuth), std::sin(state.azimuth));
    }
    (void)converged(state.solution, data);
    return state;
}

std::vector<LineState> initialise_lines(const MooringSystem& system,
                                        const line::CatenaryOptions& options) {
    std::vector<LineState> states;
    states.reserve(system.lines.size());
    for (const auto& data : system.lines)
        states.push_back(initialise_line(system, data, options));
    return states;
}

std::vector<LineState> initialise_lines(const MooringSystem& system,
                                        const LineSolveOptions& options) {
    std::vector<LineState> states;
    states.reserve(system.lines.size());
    for (const auto& data : system.lines)
        states.push_back(initialise_line(system, data, options));
    return states;
}

line::LineSolution
solve_with_tension(const LineState& state, double tension, const LineSolveOptions& options) {
    if (!state.finite_element) return solve_with_tension(state, tension, options.catenary);
    line::FemLineInput input = fem_line_input(
        state, in_plane(state, state.solution.horizontal_distance), options, nullptr);
    const auto fem = line::solve_fem_line_tension(input, tension, fem_options(options));
    const double x = fem.ok() ? fem.nodes.back().position.x() : input.ends.horizontal_distance;
    return line::fem_line_solution(
        state.model, {x, input.ends.fairlead_depth, input.ends.anchor_depth}, 0.0, fem);
}

line::LineSolution solve_with_distance(const LineState& state,
                                       double horizontal_distance,
                                       const LineSolveOptions& options) {
    if (!state.finite_element)
        return solve_with_distance(state, horizontal_distance, options.catenary);
    const Vec3 f = in_plane(state, horizontal_distance);
    const auto fem = solve_fem_at(state, f, options);
    const double anchor_depth = state.anchor_depth_or_fairlead();
    return line::fem_line_solution(
        state.model, {horizontal_distance, state.fairlead.z(), anchor_depth}, 0.0, fem);
}

line::LineSolution
solve_with_tension(const LineState& state, double tension, const line::CatenaryOptions& options) {
    if (state.table) {
        // A table has no make-up to shorten: the winch moves the anchor away (manual 2.6.1.5).
        const double x = state.table->distance_for_tension(tension);
        auto s = state.table->solution_at(x);
        s.horizontal_distance = x - state.winch_run;
        return s;
    }
    return line::solve_line_tension(
        state.model, tension, state.fairlead.z(), state.anchor_depth_or_fairlead(), options);
}

line::LineSolution solve_with_distance(const LineState& state,
                                       double horizontal_distance,
                                       const line::CatenaryOptions& options) {
    if (state.table) {
        auto s = state.table->solution_at(horizontal_distance + state.winch_run);
        s.horizontal_distance = horizontal_distance;
        return s;
    }
    const line::LineEnds ends{
        horizontal_distance, state.fairlead.z(), state.anchor_depth_or_fairlead()};
    return line::solve_line_ends(state.model, ends, options);
}

} // namespace hawser::mooring
