#pragma once
// Transient motion of the moored vessel (manual 2.5.2, 3.7.10; docs/theory/equilibrium.md):
// from a pose at rest (typically the intact equilibrium) with some lines broken at t = 0, the
// vessel moves under its mass and added mass, the static environment loads, the current force on
// the relative velocity, the vessel damping, the quasi-static lines and the thrusters with the
// ATA (allocation at every step).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/time_integration.hpp"

namespace hawser::mooring {

struct TransientOptions {
    TimeIntegrationOptions integration; ///< 2 s steps over 200 s with modified Euler by default
    std::vector<int> broken_lines;      ///< line numbers broken at t = 0
    Vec3 point = Vec3::Zero();          ///< vessel point whose track is followed (vessel axes) [m]
    /// Fixed horizontal direction of the offset of the point (the manual's Psi, DATA
    /// MODIFICATION): global, from north clockwise [rad].
    double offset_direction = 0.0;
    /// Fixed point in space whose distance from the point is followed: global (xG, yG, zG) [m];
    /// the point's own start when absent.
    std::optional<Vec3> fixed_point;
};

/// An extreme over the run: its value, and when and on which line it happened.
struct TransientExtreme {
    double value = 0.0;
    double time = 0.0; ///< [s]
    int line = 0;      ///< 0 when not per line
};

/// What the manual's PRINT RESULTS of TRANSIENT MOTION OF SELECTED POINT gives (dialogue.md 8.6).
struct PointMotionSummary {
    double direction = 0.0;          ///< of the offset: global, from north clockwise [rad]
    Vec3 fixed_point = Vec3::Zero(); ///< global [m]
    /// Largest offset of the point from its start along `direction`, (x(t) - x(0)) . u; 0 at
    /// t = 0, so never negative [m].
    TransientExtreme max_offset_along;
    TransientExtreme max_distance; ///< largest distance |x(t) - fixed_point| (3-D) [m]
    TransientExtreme min_distance; ///< least distance |x(t) - fixed_point| (3-D) [m]
    TransientExtreme max_offset;   ///< largest horizontal distance from the start [m]
};

/// The extremes of a track `track` (global positions of a point at the times `time`), the first
/// sample being the start; the first time of each extreme is kept. `fixed_point` defaults to the
/// start. Throws InputError at "summarise_point_motion(track)" when it is empty, or at
/// "summarise_point_motion(time)" when the spans differ in length.
[[nodiscard]] PointMotionSummary summarise_point_motion(std::span<const double> time,
                                                        std::span<const Vec3> track,
                                                        double direction,
                                                        const std::optional<Vec3>& fixed_point);

struct TransientResult {
    std::vector<double> time; ///< [s]
    std::vector<Vec6> pose;   ///< global [m, rad]
    /// Global position of the followed point: its trajectory (X1, X2 the north-east plane) [m].
    std::vector<Vec3> point;
    std::vector<int> line_numbers;             ///< the order of `tensions` rows
    std::vector<std::vector<double>> tensions; ///< [line][step] fairlead tension; 0 broken [N]
    TransientExtreme max_tension;              ///< largest fairlead tension [N]
    TransientExtreme min_safety_factor;        ///< least fairlead safety factor [-]
    TransientExtreme max_offset; ///< largest horizontal distance of the point from its start [m]
    PointMotionSummary point_motion; ///< the point's offset along a direction, distance extremes
    /// Where the vessel is at the end of the run (the last pose reached): what the next analysis
    /// uses if the vessel is to remain in its last position (manual 3.7.10); the lines, with the
    /// broken ones marked, are in `lines`.
    Vec6 final_pose = Vec6::Zero();
    std::vector<LineState> lines; ///< the lines of the run (options.broken_lines broken)
    SolveStatus status = SolveStatus::converged; ///< numerical_failure when a force failed mid-run
    int iterations = 0;                          ///< steps taken
    double residual = 0.0;                       ///< unused (0): time stepping has none
    std::string message;
    [[nodiscard]] bool ok() const { return status == SolveStatus::converged; }
};

/// The vessel's virtual mass: mass plus zero-frequency added mass (6x6, vessel axes). Throws
/// InputError at "Vessel::mass" when the vessel has no mass.
[[nodiscard]] Mat6 virtual_mass(const vessel::Vessel& vessel);

/// The motion of `system` (with options.broken_lines removed) in the sea state of `loads` from
/// `start` at rest. Throws InputError at "simulate_transient(mass)" when `mass` (restricted to the
/// model's degrees of freedom) is singular, as set_lines_intact for options.broken_lines, and as
/// integrate for options.integration. A step whose forces fail ends the run with a status.
[[nodiscard]] TransientResult simulate_transient(const PositioningSystem& system,
                                                 const SeaStateLoads& loads,
                                                 const Mat6& mass,
                                                 const Vec6& start,
                                                 const TransientOptions& options = {});

} // namespace hawser::mooring
