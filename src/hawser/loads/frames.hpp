#pragma once
// Shared helpers of the loads layer (docs/theory/loads.md, "Frames and directions"): the
// horizontal-plane rotation between global and vessel axes, relative directions, the slope of
// the periodic-linear coefficient tables, and the 3-DOF restriction.
//
// A pose is the 6-vector (X1 north, X2 east, X3 down [m], x4 roll, x5 pitch, x6 heading [rad])
// in global axes; a velocity is the 6-vector (v1..v3 [m/s], v4..v6 [rad/s]) over ground in vessel
// axes. The environment loads other than the fixed force see the vessel through its heading x6
// only (horizontal-plane model, as MIMOSA's).

#include <array>
#include <span>

#include "hawser/core/vec.hpp"
#include "hawser/vessel/interpolation.hpp"

namespace hawser::loads {

/// Indices of the six rigid-body components (0-based: surge, sway, heave, roll, pitch, yaw).
namespace component {
inline constexpr Eigen::Index surge = 0;
inline constexpr Eigen::Index sway = 1;
inline constexpr Eigen::Index heave = 2;
inline constexpr Eigen::Index roll = 3;
inline constexpr Eigen::Index pitch = 4;
inline constexpr Eigen::Index yaw = 5;
} // namespace component

/// The 3-DOF set I3 = {surge, sway, yaw} (2.19).
inline constexpr std::array<Eigen::Index, 3> planar_components = {
    component::surge, component::sway, component::yaw};

/// A horizontal vector given as (north, east) resolved in vessel axes (x1 forward, x2
/// starboard) at heading `heading` [rad]: (c n + s e, -s n + c e).
[[nodiscard]] Vec2 to_vessel_axes(const Vec2& global, double heading);
/// d/d(heading) of to_vessel_axes(global, heading), written with the local vector: (l2, -l1).
[[nodiscard]] Vec2 to_vessel_axes_rate(const Vec2& local);

/// The angle in (-pi, pi] [rad].
[[nodiscard]] double wrapped_angle(double angle);
/// Going-to direction relative to the vessel x1 axis of the global going-to direction
/// `global_direction`: global_direction - heading, wrapped to (-pi, pi] [rad].
[[nodiscard]] double relative_direction(double global_direction, double heading);

/// A coefficient vector of a periodic-linear table and its slope in direction.
struct DirectionalSample {
    Vec6 value = Vec6::Zero(); ///< as DirectionalInterpolator::value
    Vec6 slope = Vec6::Zero(); ///< d value / d beta; right-hand slope at a table node [per rad]
};
/// Value and slope at going-to relative direction `beta` [rad].
[[nodiscard]] DirectionalSample sample(const vessel::DirectionalInterpolator& coefficients,
                                       double beta);

/// Where a direction falls in a full-circle direction table, with the angular span of its
/// bracket (0 for a one-direction table).
struct DirectionBracket {
    vessel::Bracket1D bracket;
    double span = 0.0; ///< directions[upper] - directions[lower], across 2 pi -> 0 [rad]
};
[[nodiscard]] DirectionBracket bracket_on_circle(std::span<const double> directions, double beta);

/// Zeroes the heave, roll and pitch entries (3-DOF model): of a vector, and the rows and columns
/// of a matrix.
void restrict_to_plane(Vec6& vector);
void restrict_to_plane(Mat6& matrix);

} // namespace hawser::loads
