#pragma once
// The approximate top force of a current on a catenary line (LINPTY 2 with ICURLI = 1; manual
// 2.6.1.1.1 and Appendix A, LC-4: "the effect of the current in terms of top end force is taken
// into account, yet based on the approximate vertical-plane geometry"; decisions D-165):
// the line keeps the catenary's shape in its vertical plane, the current's drag on each of its
// elements (NEL per segment) is computed on that shape, and the fairlead takes the share of
// each element's drag that a string between the touchdown point and the fairlead carries at
// its upper end.

#include <span>

#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/fem_statics.hpp"

namespace hawser::line {

/// The drag of the current on the catenary solution `solution` of `model` between `ends`, as
/// far as it loads the fairlead, in the line's axes (x horizontal from the anchor towards the
/// fairlead, y to its left, z up) [N]: the force on the vessel. Each profile element (the
/// chord between two points of line_profile) carries ½ ρ DIA l (CDN |U_n| U_n + CDL |U_t| U_t)
/// with the current U at its mid-depth (as the finite-element model, D-101); an element of the
/// suspended part gives the fairlead the fraction (x_mid − x_td)/(X − x_td) of it, x_td the
/// touchdown point's horizontal distance (0 for a suspended line) and X the fairlead's; the
/// seabed carries the elements resting on it. Zero without a current, drag data or a converged
/// solution. `drag` holds one entry per segment.
[[nodiscard]] Vec3 catenary_current_force(const LineModel& model,
                                          const LineEnds& ends,
                                          const LineSolution& solution,
                                          std::span<const FemSegmentDrag> drag,
                                          const CurrentAt& current,
                                          double water_density);

} // namespace hawser::line
