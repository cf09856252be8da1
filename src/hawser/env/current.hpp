#pragma once
// Current (theory.md 2.2.3, manual 2.2.3): one constant horizontal vector on the vessel, and a
// depth profile of horizontal vectors on the mooring lines, interpolated component by
// component between the given depths and zero above the first and below the last.

#include <cstddef>
#include <vector>

#include "hawser/core/vec.hpp"

namespace hawser::env {

/// One level of the current profile.
struct CurrentLevel {
    double depth = 0.0;     ///< below still water level, positive down [m]
    double speed = 0.0;     ///< [m/s]
    double direction = 0.0; ///< propagation direction, global [rad]
};

/// The current on the vessel and on the lines. The surface value of the profile need not equal
/// the vessel current (the manual does not check it either).
struct Current {
    double speed = 0.0;                ///< current on the vessel [m/s]
    double direction = 0.0;            ///< its propagation direction, global [rad]
    std::vector<CurrentLevel> profile; ///< depths strictly increasing; empty = no line current
};

/// Horizontal velocity (north, east) of a speed going towards `direction` (from north
/// clockwise) [m/s].
[[nodiscard]] Vec2 velocity(double speed, double direction);
/// The current on the vessel as (north, east) [m/s].
[[nodiscard]] Vec2 vessel_current(const Current& current);
/// The line current at `depth` as (north, east) [m/s]: linear in each component between the two
/// levels around it, the level's value at a level, zero above the first and below the last.
/// Throws InputError as validate() does.
[[nodiscard]] Vec2 profile_current(const Current& current, double depth);

/// Throws InputError at the member ("Current::speed", "Current::profile[1].depth", ...) for a
/// negative speed, a non-finite value or depths that are not strictly increasing.
void validate(const Current& current);

/// profile_current's interpolation without its checks, over `levels` levels already validated
/// (depths strictly increasing): `level_depth(i)` [m] and `level_velocity(i)` (north, east)
/// [m/s] of level i. For callers that check a profile once and interpolate it often.
template <class DepthOf, class VelocityOf>
[[nodiscard]] Vec2 interpolate_profile(std::size_t levels,
                                       const DepthOf& level_depth,
                                       const VelocityOf& level_velocity,
                                       double depth) {
    if (levels == 0 || depth < level_depth(0) || depth > level_depth(levels - 1))
        return Vec2::Zero();
    for (std::size_t i = 1; i < levels; ++i) {
        if (depth > level_depth(i)) continue;
        const double t = (depth - level_depth(i - 1)) / (level_depth(i) - level_depth(i - 1));
        return (1.0 - t) * level_velocity(i - 1) + t * level_velocity(i);
    }
    return level_velocity(0); // one level, at its depth
}

} // namespace hawser::env
