#include "hawser/mooring/static_equilibrium.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/mooring/moves.hpp"

namespace hawser::mooring {

namespace {

using component::heave;
constexpr Eigen::Index vertical_components = 3; ///< heave, roll, pitch
using constants::full_circle;

/// The thrusters' and the ATA's force on the vessel of `system` at `pose` and `velocity`.
ThrustForces thrust_at(const PositioningSystem& system, const Vec6& pose, const Vec6& velocity) {
    return thrust_forces(system.thrusters ? &*system.thrusters : nullptr,
                         system.assistance ? &*system.assistance : nullptr,
                         pose,
                         velocity,
                         system.thrust,
                         system.allocation ? &*system.allocation : nullptr);
}

} // namespace

PositioningSystem make_positioning_system(const MooringSystem& system,
                                          const vessel::Vessel* vessel,
                                          const loads::EnvironmentForceOptions& load_options,
                                          const line::CatenaryOptions& catenary) {
    LineSolveOptions lines;
    lines.catenary = catenary;
    return make_positioning_system(system, vessel, load_options, lines);
}

PositioningSystem make_positioning_system(const MooringSystem& system,
                                          const vessel::Vessel* vessel,
                                          const loads::EnvironmentForceOptions& load_options,
                                          const LineSolveOptions& lines) {
    const line::CatenaryOptions& catenary = lines.catenary;
    PositioningSystem s;
    s.dof = load_options.dof;
    s.lines = initialise_lines(system, lines);
    s.positioning.fem = lines.fem;
    s.positioning.line_current = lines.current;
    s.thrusters = system.thrusters;
    s.assistance = system.assistance;
    if (s.assistance) {
        // The allocation does not depend on the demand: planned once for every evaluation.
        const ThrusterSystem no_thrusters;
        s.allocation = make_allocation_plan(
            s.thrusters ? *s.thrusters : no_thrusters, s.assistance->mask, s.thrust.allocation);
    }
    s.load_options = load_options;
    s.positioning.dof = s.dof;
    s.positioning.catenary = catenary;
    s.initial_pose = initial_pose(system);
    if (vessel) {
        s.has_vessel = true;
        s.loads = loads::load_model(*vessel, load_options);
        // The hydrostatics act about the ballasted initial position (D-19), not about the
        // still-water origin that loads::environment_forces assumes: handled here.
        s.hydrostatic = s.loads.hydrostatic;
        s.loads.hydrostatic.reset();
    }
    if (s.dof.six()) {
        const MooringForce initial =
            require_converged(mooring_force(s.lines, s.initial_pose, s.positioning));
        s.ballast.segment<vertical_components>(heave) =
            -initial.force.segment<vertical_components>(heave);
    }
    return s;
}

PositioningSystem
with_lines_intact(const PositioningSystem& system, const std::vector<int>& numbers, bool intact) {
    PositioningSystem s = system;
    set_lines_intact(s.lines, numbers, intact);
    return s;
}

PositioningSystem with_ata(const PositioningSystem& system, bool on) {
    PositioningSystem s = system;
    s.thrust.ata_on = on;
    return s;
}

SeaStateLoads::SeaStateLoads(const PositioningSystem& system, env::SeaState sea_state)
    : sea_state_(std::move(sea_state)), line_current_(make_line_current(sea_state_.current)) {
    if (system.has_vessel)
        drift_weights_ = loads::drift_weights(system.loads, sea_state_, system.load_options);
}

PositioningOptions positioning_in(const PositioningSystem& system, const SeaStateLoads& loads) {
    PositioningOptions in_sea_state = system.positioning;
    in_sea_state.line_current = loads.line_current();
    return in_sea_state;
}

StaticForces static_forces(const PositioningSystem& system,
                           const SeaStateLoads& loads,
                           const Vec6& pose,
                           const Vec6& velocity,
                           FemStarts* starts) {
    StaticForces f;
    f.pose = pose;
    if (loads.line_current() == system.positioning.line_current)
        f.mooring = mooring_force(system.lines, pose, system.positioning, starts);
    else
        f.mooring = mooring_force(system.lines, pose, positioning_in(system, loads), starts);
    f.thrust = thrust_at(system, pose, velocity);
    f.environment = loads::environment_forces(system.loads,
                                              loads.sea_state(),
                                              loads.drift_weights(),
                                              pose,
                                              velocity,
                                              system.load_options);
    Mat6 d_hydrostatic = Mat6::Zero();
    if (system.dof.six()) {
        f.hydrostatic = system.ballast;
        if (system.hydrostatic) {
            const Vec3 displacement =
                (pose - system.initial_pose).segment<vertical_components>(heave);
            f.hydrostatic.segment<vertical_components>(heave) -= *system.hydrostatic * displacement;
            d_hydrostatic.block<vertical_components, vertical_components>(heave, heave) =
                -*system.hydrostatic;
        }
    }
    f.total = f.mooring.force + f.thrust.force + f.environment.total() + f.hydrostatic;
    f.d_pose = f.mooring.d_pose + f.thrust.d_pose + f.environment.total_d_pose() + d_hydrostatic;
    f.ok = f.mooring.ok();
    if (!f.ok) f.message = f.mooring.message;
    return f;
}

Equilibrium find_equilibrium(const PositioningSystem& system,
                             const SeaStateLoads& loads,
                             const std::optional<Vec6>& start,
                             const EquilibriumOptions& options) {
    // The finite-element lines start each solve where the last pose left them.
    FemStarts starts;
    const StaticForceModel model = [&system, &loads, &starts](const Vec6& pose) {
        const StaticForces f = static_forces(system, loads, pose, Vec6::Zero(), &starts);
        return StaticEvaluation{f.total, f.d_pose, f.ok, f.message};
    };
    Equilibrium e;
    e.solution = solve_equilibrium(model, start.value_or(system.initial_pose), system.dof, options);
    e.forces = static_forces(system, loads, e.solution.pose, Vec6::Zero(), &starts);
    e.offset = e.solution.pose.head<2>() - system.initial_pose.head<2>();
    e.offset_distance = e.offset.norm();
    if (e.offset_distance > 0.0) {
        const double d = std::atan2(e.offset[1], e.offset[0]);
        e.offset_direction = d < 0.0 ? d + full_circle : d;
    }
    return e;
}

Mat6 positioning_stiffness(const PositioningSystem& system, const Vec6& pose, StiffnessAxes axes) {
    const MooringForce lines =
        require_converged(mooring_force(system.lines, pose, system.positioning));
    const ThrustForces thrust = thrust_at(system, pose, Vec6::Zero());
    // The thrust Jacobian is with respect to the global position; a body translation u moves the
    // origin by T u (T = Rz(heading): the ATA is a horizontal-plane model).
    Mat6 to_body = Mat6::Identity();
    const double c = std::cos(pose[5]);
    const double s = std::sin(pose[5]);
    to_body.block<2, 2>(0, 0) << c, -s, s, c;
    Mat6 k;
    if (axes == StiffnessAxes::vessel) {
        k = lines.stiffness - thrust.d_pose * to_body;
    } else {
        // Global axes (P.12): the thrust in inertial axes is F_g = Ad F_v, Ad = diag(T, T). A
        // global translation dp and rotation dtheta are the body perturbation Ad^T (dp, dtheta),
        // and turn the frame of F_v with the vessel: d F_g = Ad d F_v + dtheta x F_g per
        // 3-vector. Hence K_g = Ad K_v Ad^T plus, in each rotation column j, -(e_j x F_g); in
        // 3-DOF, F_g = R(psi) F_v and -d F_g / d psi gains -R'(psi) F_v = (F_g2, -F_g1).
        const Mat3 T = system.dof.rotation(pose);
        Mat6 Ad = Mat6::Zero();
        Ad.topLeftCorner<3, 3>() = T;
        Ad.bottomRightCorner<3, 3>() = T;
        const Vec6 thrust_global = Ad * thrust.force;
        Mat6 k_thrust = Ad * (-thrust.d_pose * to_body) * Ad.transpose();
        for (Eigen::Index j = 0; j < 3; ++j) {
            const Vec3 axis = Vec3::Unit(j);
            k_thrust.block<3, 1>(0, 3 + j) -= axis.cross(Vec3(thrust_global.head<3>()));
            k_thrust.block<3, 1>(3, 3 + j) -= axis.cross(Vec3(thrust_global.tail<3>()));
        }
        k = lines.stiffness_global + k_thrust;
    }
    system.dof.restrict(k);
    return k;
}

namespace {

PositioningPoint positioning_point(const PositioningSystem& system,
                                   double offset,
                                   const Vec6& pose,
                                   FemStarts& starts) {
    PositioningPoint p;
    p.offset = offset;
    p.pose = pose;
    const MooringForce lines = mooring_force(system.lines, p.pose, system.positioning, &starts);
    const ThrustForces thrust = thrust_at(system, p.pose, Vec6::Zero());
    p.force = lines.force + thrust.force;
    for (const auto& l : lines.lines)
        p.tensions.push_back(l.intact && l.solution.ok() ? l.solution.fairlead_tension : 0.0);
    p.ok = lines.ok();
    if (!p.ok) p.message = lines.message;
    return p;
}

} // namespace

std::vector<PositioningPoint> positioning_restoring(const PositioningSystem& system,
                                                    double direction,
                                                    const std::vector<double>& offsets) {
    std::vector<PositioningPoint> points;
    const Vec2 along(std::cos(direction), std::sin(direction));
    FemStarts starts; // each point's finite-element lines from the last point's
    for (const double offset : offsets) {
        Vec6 pose = system.initial_pose;
        pose.head<2>() += offset * along;
        points.push_back(positioning_point(system, offset, pose, starts));
    }
    return points;
}

std::vector<PositioningPoint> positioning_yaw_restoring(const PositioningSystem& system,
                                                        const std::vector<double>& rotations) {
    std::vector<PositioningPoint> points;
    FemStarts starts;
    for (const double rotation : rotations) {
        Vec6 pose = system.initial_pose;
        pose[5] += rotation;
        points.push_back(positioning_point(system, rotation, pose, starts));
    }
    return points;
}

} // namespace hawser::mooring
