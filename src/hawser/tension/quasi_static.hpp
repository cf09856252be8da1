#pragma once
// Quasi-static LF and WF line tension (manual 2.6.1.4, eqs 2.70-2.75; theory.md 2.6.1.4;
// docs/theory/tension.md). The tension of a line is a function T(r) of where its fairlead is in
// the line's vertical plane, r = (x, z): x the horizontal distance from the anchor, z the height
// of the fairlead above the anchor. About the mean position r0 with the unit gradient u0 of the
// fairlead tension (horizontal in the 3-DOF model: the fairlead's depth stays fixed there):
//   T_stat^LF = T(r0 + xi_stat^LF u0) - T(r0),   stat in {sdev, sign, extr}            (2.71)
// with xi the statistics of the fairlead's LF motion along u0. The WF part is about the WF base
// point r_b: r1 = r0 + xi_sign^LF u0, u1 the unit gradient at r1 (2.72),
//   xi_1 = |xi_sign^LF u0 + xi_extr^WF u1|,   xi_2 = |xi_extr^LF u0 + xi_sign^WF u1|        (2.73)
//   r_b = r0 + xi_extr^LF u0 + (xi_sign^WF - xi_extr^WF) u1   when xi_1 < xi_2,  else r_b = r1
//                                                                     (2.74, the corrected rule)
//   T_stat^WF = T(r_b + xi_stat^WF u1) - T(r_b),   T_extr^(static+LF+WF) = T(r_b + xi_extr^WF u1)
// The minimum tension is the same with the offsets towards the anchor (-u0, -u1). Each position is
// solved exactly by the line solver (a direct-table line is interpolated in its table); the
// anchor tension and every segment's largest tension are taken at the same positions.

#include <functional>
#include <string>

#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"

namespace hawser::tension {

/// The line with its fairlead at one point of its plane: the solution holds the fairlead and
/// anchor tensions and every segment's largest tension.
struct TensionSample {
    Vec2 position = Vec2::Zero(); ///< (x, z): distance from the anchor, height above it [m]
    /// Unit gradient of the fairlead tension in the plane, (dT/dx, dT/dz) / |.|: horizontal (its z
    /// part dropped) when the fairlead's height is held [-].
    Vec2 gradient{1.0, 0.0};
    line::LineSolution solution;
};

/// Statistics of the fairlead's offset along one direction of the line's plane [m].
struct OffsetStatistics {
    double sdev = 0.0;        ///< standard deviation
    double significant = 0.0; ///< 2 sigma
    double extreme = 0.0;     ///< the largest value the statistical parameters ask for
};

/// The statistics of the fairlead's LF and of its WF motion along a unit direction (x, z) of the
/// line's plane (from the motion analysis: tension/fairlead_motion.hpp).
struct FairleadOffsets {
    std::function<OffsetStatistics(const Vec2&)> lf;
    std::function<OffsetStatistics(const Vec2&)> wf;
};

/// The positions of (2.71)-(2.75) on one side: towards larger tension (maximum) or towards the
/// anchor (minimum).
struct QuasiStaticSide {
    int sign = 1;                       ///< +1 maximum side, -1 minimum side
    Vec2 lf_direction{1.0, 0.0};        ///< sign u0 [-]
    Vec2 wf_direction{1.0, 0.0};        ///< sign u1 [-]
    OffsetStatistics lf;                ///< along u0 [m]
    OffsetStatistics wf;                ///< along u1 [m]
    bool base_after_lf_extreme = false; ///< (2.74): xi_1 < xi_2, r_b past the LF extreme
    TensionSample lf_sdev;              ///< r0 + sign xi_sdev^LF u0
    TensionSample lf_significant;       ///< r1
    TensionSample lf_extreme;           ///< r0 + sign xi_extr^LF u0
    TensionSample wf_base;              ///< r_b
    TensionSample wf_sdev;              ///< r_b + sign xi_sdev^WF u1
    TensionSample wf_significant;       ///< r_b + sign xi_sign^WF u1
    TensionSample wf_extreme;           ///< r_b + sign xi_extr^WF u1
};

/// The quasi-static tension of one line.
struct QuasiStaticTension {
    int line = 0;
    TensionSample mean; ///< r0
    QuasiStaticSide max;
    QuasiStaticSide min;
    SolveStatus status = SolveStatus::converged; ///< of the first line solve that failed
    std::string message;                         ///< which position failed, and why
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The line `state` in its vertical plane: T(r) and its samples.
class LinePlane {
public:
    /// `mean` is the line's solution at the mean pose (horizontal distance and vertical span);
    /// `vertical` says whether the fairlead's height varies (6-DOF) or stays (3-DOF).
    LinePlane(const mooring::LineState& state,
              const line::LineSolution& mean,
              bool vertical,
              const mooring::PositioningOptions& options);

    /// The line solved with its fairlead at r = (x, z); its status when the solve failed.
    [[nodiscard]] TensionSample sample(const Vec2& r) const;
    /// The sample at the mean position: the mean solution itself.
    [[nodiscard]] TensionSample mean_sample() const;
    [[nodiscard]] const Vec2& mean_position() const noexcept { return mean_position_; }
    [[nodiscard]] bool vertical() const noexcept { return vertical_; }
    [[nodiscard]] const mooring::LineState& state() const noexcept { return state_; }

private:
    mooring::LineState state_; ///< a copy whose last solution is the mean one: the warm start
    mooring::PositioningOptions options_;
    Vec2 mean_position_;
    double anchor_depth_ = 0.0;
    bool vertical_ = false;
};

/// The quasi-static tension of the line of `plane` with fairlead offsets `offsets` (2.70-2.75).
/// A position where the line does not solve gives the status of that solve, never a throw.
[[nodiscard]] QuasiStaticTension quasi_static_tension(const LinePlane& plane,
                                                      const FairleadOffsets& offsets);

} // namespace hawser::tension
