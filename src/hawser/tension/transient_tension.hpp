#pragma once
// The maximum tension during the transient after a line break with the significant WF and LF
// motion added (manual 3.7.10, dialogue.md 8.6 "MAXIMUM TENSION DURING TRANSIENT MOTION"): the
// line of the largest quasi-static tension of the run, at the time and pose of that maximum, with
// its fairlead moved further away from the anchor along the line's horizontal projection by the
// significant WF offset, the significant LF offset, and both: sqrt(xi_LF^2 + xi_WF^2) (the two
// motions are independent, so their significant offsets add in quadrature). The offsets are those
// of the vessel's motion about the pose of the maximum, the LF model linearised there.

#include <optional>
#include <string>

#include "hawser/core/solve_status.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/response/motion.hpp"

namespace hawser::tension {

/// One tension of the transient table and its safety factor.
struct TransientTensionValue {
    double tension = 0.0;                ///< [N]
    std::optional<double> safety_factor; ///< breaking strength / tension [-]
};

struct TransientTensionMaximum {
    int line = 0;
    double time = 0.0;                    ///< of the largest quasi-static tension [s]
    TransientTensionValue quasi_static;   ///< the largest tension of the run
    TransientTensionValue with_wf;        ///< plus the significant WF offset
    TransientTensionValue with_lf;        ///< plus the significant LF offset
    TransientTensionValue with_lf_and_wf; ///< plus both, in quadrature
    double wf_offset = 0.0;               ///< significant WF offset along the line [m]
    double lf_offset = 0.0;               ///< significant LF offset along the line [m]
    double breaking_strength = 0.0;       ///< [N]
    SolveStatus status = SolveStatus::converged;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The table of line `state` whose largest quasi-static tension in the run was at `time` with the
/// vessel at pose `motion.mean_pose`, the line then as `force` gives it (its solution and
/// azimuth), and the vessel's motion about that pose `motion`. A position where the line does
/// not solve gives its status.
[[nodiscard]] TransientTensionMaximum
transient_tension_maximum(const mooring::LineState& state,
                          const mooring::LineForce& force,
                          double time,
                          const response::MotionResult& motion,
                          const mooring::PositioningOptions& positioning);

} // namespace hawser::tension
