#pragma once
// The static force balance of the moored vessel (manual 2.5.1, (2.44); docs/theory/equilibrium.md):
// mooring lines, thrusters with the ATA, current, wind, mean wave drift and the fixed force, and
// in 6-DOF the hydrostatic restoring about the ballasted initial position; and the equilibrium
// pose where they balance.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/loads/environment_forces.hpp"
#include "hawser/mooring/equilibrium_solver.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/system.hpp"
#include "hawser/mooring/thrusters.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::mooring {

/// The positioning system as loaded (manual 2.5): the vessel's DOF model and load data, the lines
/// placed at the initial pose, the thrusters and the ATA, and the options that fix how their
/// forces are computed. Built once by make_positioning_system and not changed afterwards: every
/// analysis takes it by const reference, so one system serves many sea states and threads. A
/// variant (lines broken, ATA off) is a new system (with_lines_intact, with_ata).
struct PositioningSystem {
    DofModel dof;
    std::vector<LineState> lines; ///< placed at the initial pose; broken ones carry no force
    std::optional<ThrusterSystem> thrusters;
    std::optional<ThrusterAssistance> assistance;
    ThrustOptions thrust; ///< ATA on/off, allocation parameters
    /// The ATA's allocation plan (make_allocation_plan of thrusters, assistance->mask and
    /// thrust.allocation), built with the system when there is ATA data: every thrust evaluation
    /// reuses it.
    std::optional<AllocationPlan> allocation;
    bool has_vessel = false; ///< built with vessel data (else no environment force but the fixed)
    loads::VesselLoadModel loads;
    loads::EnvironmentForceOptions load_options;
    PositioningOptions positioning;
    Vec6 initial_pose = Vec6::Zero(); ///< the ballasted position of the 6-DOF model
    /// Heave, roll and pitch: the hydrostatic stiffness about initial_pose (6-DOF) [N/m, N m/rad].
    std::optional<Mat3> hydrostatic;
    /// The force that keeps the vessel at initial_pose in calm water (6-DOF, heave, roll and
    /// pitch): minus the lines' vertical force and moments there. The vessel is ballasted to
    /// float at its initial position with its lines attached (decisions D-19).
    Vec6 ballast = Vec6::Zero();
};

/// The positioning system of a mooring system and a vessel (optional: without one there are no
/// environment forces but the fixed force) in the DOF model of `load_options`. Places every line
/// at the initial pose (throws as initialise_lines), builds the load model (InputError as
/// loads::load_model) and, in 6-DOF, the ballast.
[[nodiscard]] PositioningSystem
make_positioning_system(const MooringSystem& system,
                        const vessel::Vessel* vessel,
                        const loads::EnvironmentForceOptions& load_options,
                        const line::CatenaryOptions& catenary = {});
/// The same with the finite-element model and the current on the lines of `lines` (a case's
/// sea state and [constants]): the lines are placed with them, and the system's
/// PositioningOptions keep them.
[[nodiscard]] PositioningSystem
make_positioning_system(const MooringSystem& system,
                        const vessel::Vessel* vessel,
                        const loads::EnvironmentForceOptions& load_options,
                        const LineSolveOptions& lines);

/// `system` with the lines `numbers` broken (intact = false) or restored; InputError naming a
/// line number the system does not have.
[[nodiscard]] PositioningSystem
with_lines_intact(const PositioningSystem& system, const std::vector<int>& numbers, bool intact);

/// `system` with the automatic thruster assistance switched on or off.
[[nodiscard]] PositioningSystem with_ata(const PositioningSystem& system, bool on);

/// The loads of one sea state on a positioning system's vessel: the environment and what it
/// costs to prepare for every pose (the wave-drift spectral weights), computed once when the
/// object is made. A new sea state is a new object, so nothing can go stale.
class SeaStateLoads {
public:
    SeaStateLoads() = default; ///< calm water: no waves, wind or current
    SeaStateLoads(const PositioningSystem& system, env::SeaState sea_state);

    [[nodiscard]] const env::SeaState& sea_state() const noexcept { return sea_state_; }
    /// The wave-drift spectral weights of the sea state on the vessel's drift table; null without
    /// waves, drift data or vessel.
    [[nodiscard]] const loads::DriftSpectralWeights* drift_weights() const noexcept {
        return drift_weights_ ? &*drift_weights_ : nullptr;
    }
    /// The sea state's current profile on the lines; null without one.
    [[nodiscard]] const std::shared_ptr<const LineCurrent>& line_current() const noexcept {
        return line_current_;
    }

private:
    env::SeaState sea_state_;
    std::shared_ptr<const LineCurrent> line_current_;
    std::optional<loads::DriftSpectralWeights> drift_weights_;
};

/// The line options of `system` in the sea state of `loads`: the system's, with the sea state's
/// current profile on the lines (SeaStateLoads::line_current), as static_forces solves them.
[[nodiscard]] PositioningOptions positioning_in(const PositioningSystem& system,
                                                const SeaStateLoads& loads);

/// Every force at one pose, at rest.
struct StaticForces {
    Vec6 pose = Vec6::Zero();
    MooringForce mooring;
    ThrustForces thrust;
    loads::EnvironmentForces environment;
    Vec6 hydrostatic = Vec6::Zero(); ///< restoring plus ballast (6-DOF), vessel axes
    Vec6 total = Vec6::Zero();       ///< vessel axes [N, N m]
    Mat6 d_pose = Mat6::Zero();      ///< d total / d pose
    bool ok = true;                  ///< every intact line solved
    std::string message;
};

/// The forces of `system` in the sea state of `loads` at `pose`, with the vessel moving at
/// `velocity` (over ground, vessel axes; zero for statics): the current force then acts on the
/// relative velocity, and the damping models and the ATA's velocity feedback act. Lines are
/// quasi-static, in the current of the sea state (SeaStateLoads::line_current); each
/// finite-element line starts from its entry in `starts` when given (and is stored there).
[[nodiscard]] StaticForces static_forces(const PositioningSystem& system,
                                         const SeaStateLoads& loads,
                                         const Vec6& pose,
                                         const Vec6& velocity = Vec6::Zero(),
                                         FemStarts* starts = nullptr);

/// The equilibrium and the forces there.
struct Equilibrium {
    EquilibriumResult solution;
    StaticForces forces;           ///< at solution.pose
    Vec2 offset = Vec2::Zero();    ///< (north, east) from the initial position [m]
    double offset_distance = 0.0;  ///< [m]
    double offset_direction = 0.0; ///< global, from north clockwise, in [0, 2 pi) [rad]
    [[nodiscard]] bool ok() const { return solution.ok() && forces.ok; }
};

/// Solves the force balance of `system` in the sea state of `loads` from `start` (its initial pose
/// when absent).
[[nodiscard]] Equilibrium find_equilibrium(const PositioningSystem& system,
                                           const SeaStateLoads& loads,
                                           const std::optional<Vec6>& start = std::nullopt,
                                           const EquilibriumOptions& options = {});

/// The axes of a stiffness matrix (MooringForce::stiffness, MooringForce::stiffness_global).
enum class StiffnessAxes {
    vessel, ///< -d F_vessel / d(u, phi): body translations and rotations, force in vessel axes
    global, ///< -d F_global / d(dp, dtheta): global translations and rotations, inertial axes
};

/// The positioning system's stiffness at `pose`, lines and thrusters with the ATA; no
/// hydrostatics. Vessel axes: the lines' MooringForce::stiffness plus the thrusters',
/// -d F_thrust / d(body translation, rotation). Global axes: the lines'
/// MooringForce::stiffness_global plus the thrusters' linearisation in inertial axes, which
/// adds the turning of their vessel-axes force with the vessel (docs/theory/positioning.md,
/// P.12). 3x3 entries (surge, sway, yaw) only in 3-DOF.
[[nodiscard]] Mat6 positioning_stiffness(const PositioningSystem& system,
                                         const Vec6& pose,
                                         StiffnessAxes axes = StiffnessAxes::vessel);

/// One point of a restoring curve of the whole positioning system (lines and thrusters).
struct PositioningPoint {
    double offset = 0.0; ///< along the direction [m], or the heading rotation of a yaw curve [rad]
    Vec6 pose = Vec6::Zero();
    Vec6 force = Vec6::Zero();    ///< lines + thrusters, vessel axes [N, N m]
    std::vector<double> tensions; ///< fairlead tension per line, input order; 0 broken/failed [N]
    bool ok = true;
    std::string message;
};

/// The force of the positioning system with the vessel moved from its initial pose by each of
/// `offsets` [m] along the global direction `direction` (from north, clockwise [rad]), heading
/// unchanged (manual 3.7.1).
[[nodiscard]] std::vector<PositioningPoint> positioning_restoring(
    const PositioningSystem& system, double direction, const std::vector<double>& offsets);

/// The force (chiefly the yaw moment about the vessel origin) of the positioning system with the
/// vessel turned from its initial pose by each of `rotations` [rad], position unchanged (manual
/// 3.7.1, "Restoring ... moment"). PositioningPoint::offset holds the rotation.
[[nodiscard]] std::vector<PositioningPoint>
positioning_yaw_restoring(const PositioningSystem& system, const std::vector<double>& rotations);

} // namespace hawser::mooring
