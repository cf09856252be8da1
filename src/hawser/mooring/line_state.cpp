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

} // namespace

line::LineEnds LineState::ends() const {
    const double depth = anchor_depth.value_or(fairlead.z());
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
        apply_winch(state, data);
    }

    const Vec2 fairlead_xy(state.fairlead.x(), state.fairlead.y());
    double distance = 0.0;
    if (data.initialisation == LineInitialisation::anchor_position) {
        const Vec2 d = data.anchor - fairlead_xy;
        distance = d.norm();
        state.azimuth = std::atan2(d.y(), d.x());
        state.anchor = data.anchor;
        state.solution = solve_with_distance(state, distance, options);
    } else {
        state.azimuth = vessel.heading + data.angle;
        if (data.initialisation == LineInitialisation::fairlead_tension) {
            state.solution = solve_with_tension(state, data.tension, options);
            distance = state.solution.horizontal_distance;
        } else {
            distance = data.horizontal_distance;
            state.solution = solve_with_distance(state, distance, options);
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

line::LineSolution
solve_with_tension(const LineState& state, double tension, const line::CatenaryOptions& options) {
    if (state.table) {
        // A table has no make-up to shorten: the winch moves the anchor away (manual 2.6.1.5).
        const double x = state.table->distance_for_tension(tension);
        auto s = state.table->solution_at(x);
        s.horizontal_distance = x - state.winch_run;
        return s;
    }
    return line::solve_line_tension(state.model,
                                    tension,
                                    state.fairlead.z(),
                                    state.anchor_depth.value_or(state.fairlead.z()),
                                    options);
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
        horizontal_distance, state.fairlead.z(), state.anchor_depth.value_or(state.fairlead.z())};
    return line::solve_line_ends(state.model, ends, options);
}

} // namespace hawser::mooring
