#pragma once
// The force of the positioning system (mooring lines) on the vessel at any pose, its stiffness,
// and the restoring curves (manual 2.5.4.1, 3.7.1, 3.7.2; docs/theory/positioning.md).
//
// A pose is the 6-vector (X1 north, X2 east, X3 down [m], x4 roll, x5 pitch, x6 heading [rad])
// in global axes, as in loads/. T(pose) turns vessel axes into global axes: 3-DOF T = Rz(x6),
// 6-DOF T = Rz(x6) Ry(x5) Rx(x4) (DofModel::rotation). A fairlead at r (vessel axes) is at
// p + T r. In the 3-DOF model the fairleads keep the depth of the initial position and heave,
// roll and pitch of the pose are ignored; forces, moments and matrices have their heave, roll
// and pitch entries zero (as loads/).
//
// Every intact line is solved exactly at its new horizontal distance and vertical span (BVP 2,
// line::solve_line_ends), or interpolated in its table (LINPTY = 1). A line whose solve fails
// carries no force and is reported with its status: the aggregate never throws (the equilibrium
// solver decides what to do); require_converged() turns a failure into ConvergenceError.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

struct PositioningOptions {
    DofModel dof; ///< 3-DOF: surge, sway, yaw, fairlead depths fixed; or 6-DOF
    line::CatenaryOptions catenary;
    /// Below this horizontal distance between fairlead and anchor the line is taken as vertical:
    /// its horizontal direction is the initial azimuth and the geometric stiffness H/L is left
    /// out (it is 0/0 there) [m].
    double vertical_line_distance = 1e-9;
    /// Begin each line's Newton iteration at its last solution (LineState::solution), moved to
    /// first order by its stiffness to the new ends, instead of the built-in estimate: faster
    /// when the lines were last solved close by (a time step before, the mean pose of a
    /// linearisation), slower when far away. The answer is the same to the closure tolerance.
    bool start_from_last_solution = false;
    /// Assemble the stiffness matrices and d_pose (each line's own 2x2 stiffness is always
    /// solved for). Off where only the force is wanted, as in the explicit time integration of
    /// the transient; MooringForce's matrices are then zero.
    bool stiffness = true;
    /// The finite-element model of LINPTY 3 lines; its water density is that of the current's
    /// drag on every line (the case file's [constants]).
    line::FemOptions fem;
    /// The current on the lines with ICURLI = 1 (a finite-element line is deflected by it, a
    /// catenary line gets its approximate top force, line/catenary_current.hpp); null: still
    /// water. static_forces uses its sea state's instead.
    std::shared_ptr<const LineCurrent> line_current;
};

/// The line-solver options of positioning options.
[[nodiscard]] LineSolveOptions line_solve_options(const PositioningOptions& options);

/// The last finite-element solution of each line in a sequence of evaluations of the same lines
/// (an equilibrium iteration, a restoring curve): the next solve of a line starts from it. One
/// object per sequence, owned by its caller (never shared between threads); mooring_force fills
/// it. Entries are by the line's position in the list.
struct FemStarts {
    std::vector<std::shared_ptr<const line::FemStaticSolution>> lines;
};

/// The initial pose of the mooring file: VESSEL POSITION (x1, x2, x3, heading), roll = pitch = 0;
/// the origin with heading 0 when the file has no VESSEL POSITION.
[[nodiscard]] Vec6 initial_pose(const MooringSystem& system);

/// The line `state` solved with its fairlead at `distance` [m] horizontally from its anchor and at
/// depth `fairlead_depth` [m] (global, down), in the line's vertical plane; the winch run and the
/// start of the Newton iteration as options say. A finite-element line (LINPTY 3) is solved in
/// the plane where it was placed (LineState::plane), in the current of options.line_current. A
/// table line (LINPTY = 1) depends on the horizontal distance only (one vertical level,
/// manual 2.6.1.3): its stiffness column for the vertical span is zero. A failure is returned with
/// its status.
[[nodiscard]] line::LineSolution solve_line_at(const LineState& state,
                                               double distance,
                                               double fairlead_depth,
                                               const PositioningOptions& options = {});

/// Breaking strength / tension; none when either is unknown or not positive [-].
[[nodiscard]] std::optional<double> safety_factor(double breaking_strength, double tension);

/// One line at one pose.
struct LineForce {
    int number = 0;               ///< ILINE
    bool intact = true;           ///< false: broken, no force, no solution
    Vec3 fairlead = Vec3::Zero(); ///< global position at the pose [m]
    double azimuth = 0.0;         ///< global direction fairlead -> anchor, from north [rad]
    /// The force of the line on the vessel at the fairlead, global axes: H towards the anchor
    /// horizontally, V downwards (X3) [N]. Zero for a broken or failed line.
    Vec3 force_global = Vec3::Zero();
    Vec3 force_local = Vec3::Zero(); ///< the same in vessel axes [N]
    /// Tension, H, V, horizontal distance, vertical span, regime, method, status, message,
    /// segment maximum tensions and the 2x2 line stiffness, as the line solver returns them.
    line::LineSolution solution;
    double breaking_strength = 0.0;      ///< weakest segment or BRKSTR; 0 = unknown [N]
    std::optional<double> safety_factor; ///< breaking strength / fairlead tension [-]
    /// The finite-element solution of a LINPTY 3 line (line axes, LineState::plane): its 3-D
    /// shape; null for other lines.
    std::shared_ptr<const line::FemStaticSolution> fem;
    /// The approximate top force of the current on a catenary line with ICURLI = 1, global axes,
    /// included in force_global [N]; zero otherwise.
    Vec3 current_force = Vec3::Zero();
    /// Per segment (anchor first): breaking strength / largest tension in the segment; none when
    /// either is unknown or zero (direct-table lines have no segments) [-].
    boost::container::small_vector<std::optional<double>, 8> segment_safety_factors;

    /// A broken line is fine (it carries no force); an intact one needs a converged solution.
    [[nodiscard]] bool ok() const noexcept { return !intact || solution.ok(); }
};

/// The positioning-system force on the vessel at one pose (manual 3.7.2) and its derivatives.
/// Moments are about the vessel origin. Vectors are (F1, F2, F3, M4, M5, M6).
struct MooringForce {
    DofModel dof;
    Vec6 pose = Vec6::Zero();
    Vec6 force = Vec6::Zero();        ///< vessel axes [N, N m]
    Vec6 force_global = Vec6::Zero(); ///< global axes [N, N m]
    /// d force / d pose: the Jacobian of the vessel-axes force with respect to the pose (global
    /// position, Euler angles), the convention of loads::SourceForce::d_pose (for the
    /// equilibrium solver).
    Mat6 d_pose = Mat6::Zero();
    /// Stiffness in vessel axes: -d force / d(u, phi), u a translation along the vessel axes and
    /// phi a small rotation about the vessel axes, T -> T (I + [phi]x). The K of the LF model
    /// (2.55). At zero roll and pitch phi = the increments of roll, pitch and heading
    /// [N/m, N/rad; N m/m, N m/rad].
    Mat6 stiffness = Mat6::Zero();
    /// Stiffness in global axes: -d force_global / d(dp, dtheta), dp a global translation and
    /// dtheta a small rotation about the global axes, T -> (I + [dtheta]x) T. Symmetric for
    /// lines with a symmetric 2x2 stiffness (no friction) wherever the moment vanishes; the form
    /// of published linearised mooring matrices. Related to `stiffness` by eq. P.8 of
    /// docs/theory/positioning.md.
    Mat6 stiffness_global = Mat6::Zero();
    std::vector<LineForce> lines;      ///< in the order of the input
    std::vector<std::string> warnings; ///< e.g. a table line extrapolated, table line in 6-DOF

    // Outcome, as every solver result (style.md E1), so that hawser::require_converged applies.
    SolveStatus status = SolveStatus::converged; ///< the first failed line's status, else converged
    int iterations = 0;                          ///< line-solver iterations, summed
    double residual = 0.0;                       ///< largest line closure error [m]
    int failed_lines = 0;                        ///< intact lines whose solve failed
    std::string message; ///< "12 lines, 1 broken" or the failed lines with their messages

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
    /// The 3x3 (surge, sway, yaw) block of stiffness.
    [[nodiscard]] Mat3 planar_stiffness() const;
};

/// The force of the lines `lines` on the vessel at pose `pose`. Never throws for a line that
/// fails to solve: the line is reported with its status and left out of the sums.
[[nodiscard]] MooringForce mooring_force(const std::vector<LineState>& lines,
                                         const Vec6& pose,
                                         const PositioningOptions& options = {});
/// The same, each finite-element line started from its entry in `starts` (when present) and
/// its solution stored there.
[[nodiscard]] MooringForce mooring_force(const std::vector<LineState>& lines,
                                         const Vec6& pose,
                                         const PositioningOptions& options,
                                         FemStarts* starts);

/// The body perturbation per unit change of the pose (P.9): d(u, phi) = R d(pose), u a translation
/// along the vessel axes and phi a small rotation about them, at `pose` (3-DOF: the heading
/// only turns the translations). MooringForce::stiffness = -d_pose R^-1.
[[nodiscard]] Mat6 body_rates(const Vec6& pose, DofModel dof);

/// Throws ConvergenceError ("mooring force", naming every failed line) unless all intact lines
/// converged.
const MooringForce& require_converged(const MooringForce& force);

/// The manual's reference point (3.4.3.8): a point given in vessel axes, the forces about it and
/// where it is.
struct ReferencePointForce {
    Vec3 point = Vec3::Zero();        ///< vessel axes [m]
    Vec3 position = Vec3::Zero();     ///< global position at the pose [m]
    Vec3 offset = Vec3::Zero();       ///< position minus the position at the initial pose [m]
    Vec6 force = Vec6::Zero();        ///< vessel axes, moment about the point [N, N m]
    Vec6 force_global = Vec6::Zero(); ///< global axes, moment about the point [N, N m]
};

/// The mooring force about the reference point `point` (vessel axes) and the point's global
/// position at force.pose and offset from its position at `initial_pose`. In the 3-DOF model the
/// point keeps the heave, roll and pitch of `initial_pose`.
[[nodiscard]] ReferencePointForce
reference_point_force(const MooringForce& force, const Vec3& point, const Vec6& initial_pose);

/// One point of a restoring curve.
struct RestoringPoint {
    double offset = 0.0;          ///< offset along the direction [m], or yaw rotation [rad]
    Vec6 pose = Vec6::Zero();     ///< where the vessel was put
    Vec2 force = Vec2::Zero();    ///< horizontal resultant, global (north, east) [N]
    double force_along = 0.0;     ///< its component along the offset direction (< 0 restores) [N]
    double force_across = 0.0;    ///< its component 90 deg clockwise from the direction [N]
    double yaw_moment = 0.0;      ///< about the vessel origin [N m]
    std::vector<double> tensions; ///< fairlead tension per line, input order; 0 broken/failed [N]
    SolveStatus status = SolveStatus::converged;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Restoring force or moment as a function of offset or rotation (manual 3.7.1).
struct RestoringCurve {
    double direction = 0.0;        ///< global going-to direction of the offsets [rad]; 0 for yaw
    std::vector<int> line_numbers; ///< the order of RestoringPoint::tensions
    std::vector<RestoringPoint> points;
    int failed_points = 0; ///< points where some intact line did not solve
    [[nodiscard]] bool ok() const noexcept { return failed_points == 0; }
};

/// The resultant horizontal force of the lines with the vessel moved from `initial_pose` by each
/// of `offsets` [m] along the global horizontal direction `direction` (from north towards east
/// [rad]), heading unchanged.
[[nodiscard]] RestoringCurve restoring_curve(const std::vector<LineState>& lines,
                                             const Vec6& initial_pose,
                                             double direction,
                                             std::span<const double> offsets,
                                             const PositioningOptions& options = {});

/// The restoring yaw moment about the vessel origin with the vessel turned from `initial_pose`
/// by each of `rotations` [rad] (heading + rotation), position unchanged.
[[nodiscard]] RestoringCurve yaw_restoring_curve(const std::vector<LineState>& lines,
                                                 const Vec6& initial_pose,
                                                 std::span<const double> rotations,
                                                 const PositioningOptions& options = {});

} // namespace hawser::mooring
