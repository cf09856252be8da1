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

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/vessel/interpolation.hpp"

namespace hawser::loads {

// The component indices, the 3-DOF set and the restriction to the plane are the DOF model's
// (core/dof.hpp); the names stay here for the loads code.
namespace component = hawser::component;
using hawser::planar_components;

using hawser::relative_direction;
using hawser::to_vessel_axes;
using hawser::to_vessel_axes_rate;
using hawser::wrapped_angle;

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

} // namespace hawser::loads
