#pragma once
// Thrusters and automatic thruster assistance (manual 2.6.4, theory.md 2.6.4, eqs (2.93)-(2.97);
// docs/theory/thrusters.md). Horizontal-plane model: every thruster is a horizontal force at a
// point of the vessel, and every force here is the planar triple (surge, sway, yaw moment about
// the vessel origin) in vessel axes [N, N, N m].
//
//   manual thrusters:  force and direction as given, the force capped at the capacity
//   ATA demand (2.93): F = mask * (-G_P dx - G_V v + F0), dx = (position error of the reference
//                      point from the target in vessel axes, heading error in (-pi, pi])
//   allocation:        F_c = A_c T over the ATA-controlled thruster DOFs (2.94), (2.95);
//                      T = W^1/2 (S A_c W^1/2)^+ S F_c, W = diag(T_max^2) (2.96), (2.97), which is
//                      A_c^-1 F_c for N = m independent DOFs and W A_c^T (A_c W A_c^T)^-1 F_c for
//                      N > m; a least-squares fit when A_c has rank < m
//   saturation:        T = t T_m + s T_h (theory.md's closed-form heading-priority algorithm), or
//                      one common factor s = t without heading priority
//
// Pure functions; no state. The ATA on/off switch and the choice of model are the caller's. The
// allocation splits into a plan (everything but the demand: make_allocation_plan) and its
// application to one demand, so that repeated evaluations build the plan once.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// The planar force components (indices into a planar triple): surge, sway, yaw.
namespace planar {
inline constexpr Eigen::Index surge = 0;
inline constexpr Eigen::Index sway = 1;
inline constexpr Eigen::Index yaw = 2;
} // namespace planar

/// The unit vector (vessel axes) of a direction from vessel x1, clockwise (towards x2) [rad].
[[nodiscard]] Vec2 unit_vector(double direction);

/// The planar triple (surge, sway, yaw moment about the vessel origin) of a force `f` [N] at `r`
/// [m], both in vessel axes: [f1, f2, r1 f2 - r2 f1] [N, N, N m] (a unit force gives the column
/// of the element in the planar force balance).
[[nodiscard]] Vec3 planar_of(const Vec2& r, const Vec2& f);

/// The force of one thruster as it acts on the vessel.
struct ThrusterOutput {
    int number = 0;                                    ///< ITHRUS
    ThrusterKind kind = ThrusterKind::fixed;           ///< ITHRTY
    ThrusterControl control = ThrusterControl::manual; ///< ITHRDP
    Vec2 position{0.0, 0.0};                           ///< vessel axes [m]
    Vec2 force_vector{0.0, 0.0};                       ///< vessel axes (x1 bow, x2 starboard) [N]
    double force = 0.0;                                ///< magnitude |force_vector| [N]
    double direction = 0.0;   ///< of force_vector, from vessel x1, clockwise, in (-pi, pi] [rad]
    double utilisation = 0.0; ///< force / capacity (0 for a zero capacity) [-]
    bool limited = false;     ///< manual: TFORCE capped at FTMAX; ATA: the unit limits s or t
};

/// The planar resultant (surge, sway, yaw moment about the vessel origin) of thruster forces.
[[nodiscard]] Vec3 planar_resultant(const std::vector<ThrusterOutput>& thrusters);

/// The manual thrusters (ITHRDP = 1) of a thruster system.
struct ManualThrust {
    std::vector<ThrusterOutput> thrusters; ///< in file order, manual ones only
    Vec3 resultant = Vec3::Zero();         ///< vessel axes [N, N, N m]
    bool capped = false;                   ///< some TFORCE exceeded its FTMAX
};

/// Force and direction as given (TDIR from vessel x1, clockwise), |TFORCE| capped at FTMAX.
[[nodiscard]] ManualThrust manual_thrust(const ThrusterSystem& system);

/// The demand of the ATA controller (2.93) at one pose and velocity.
struct AtaDemand {
    /// (dx1, dx2) [m]: reference point minus target, global, resolved in vessel axes; dpsi
    /// [rad]: heading minus target heading, wrapped to (-pi, pi].
    Vec3 error = Vec3::Zero();
    Vec3 velocity = Vec3::Zero(); ///< (v1, v2, v6) of the vessel origin, vessel axes [m/s, rad/s]
    Vec3 unmasked = Vec3::Zero(); ///< -G_P dx - G_V v + F0 [N, N, N m]
    Vec3 demand = Vec3::Zero();   ///< unmasked with the masked components zeroed [N, N, N m]
    Mat3 d_error_d_pose = Mat3::Zero(); ///< d error / d (X1, X2, x6) [-, m/rad]
};

/// F_ATA (2.93) at `pose` (global: X1 north, X2 east, X3 down, roll, pitch, heading) with
/// `velocity` (over ground, vessel axes, 6 components). Roll, pitch and heave play no part.
[[nodiscard]] AtaDemand
ata_demand(const ThrusterAssistance& assistance, const Vec6& pose, const Vec6& velocity);

/// How the allocation found the thruster forces.
enum class AllocationStatus {
    unlimited,     ///< no thruster system or no ATA-controlled thruster: demand delivered as is
    direct,        ///< as many independent thruster DOFs as controlled components: T = A^-1 F
    minimum_norm,  ///< more DOFs than controlled components: T = W A^T (A W A^T)^-1 F (T.7)
    least_squares, ///< fewer DOFs than controlled components, or A singular: best fit, A T != F
    no_demand,     ///< the mask controls no component: nothing to allocate
};
/// "unlimited", "direct", ... (the enumerator's name).
[[nodiscard]] std::string_view to_string(AllocationStatus status) noexcept;

/// How the saturation was resolved (theory.md 2.6.4). In every case T = t T_m + s T_h, with T_h
/// and T_m the allocations of the surge/sway part F_h and of the yaw part F_m of the demand.
enum class SaturationStep {
    none,          ///< s = t = 1: every unit within its capacity
    force_scaled,  ///< heading priority, step 2: t = 1, s = s* < 1
    moment_scaled, ///< heading priority, step 3: s = 0, t = t* < 1 (F_h dropped)
    common_factor, ///< no heading priority: s = t = c < 1
};
/// "none", "force_scaled", ... (the enumerator's name).
[[nodiscard]] std::string_view to_string(SaturationStep step) noexcept;

/// Solver parameters of the allocation.
struct AllocationOptions {
    /// A singular value of the scaled allocation matrix below this times the largest counts as
    /// zero: the controlled components it would need are out of reach (least squares) [-].
    double rank_tolerance = 1e-9;
    /// A unit counts as saturated when its force exceeds its capacity by more than this
    /// fraction; keeps rounding from triggering saturation at exactly full capacity [-].
    double capacity_tolerance = 1e-12;
};

/// The allocation of a demand to the ATA-controlled thrusters, saturation included.
struct AllocationResult {
    AllocationStatus status = AllocationStatus::no_demand;
    SaturationStep saturation = SaturationStep::none;
    bool saturated = false;     ///< saturation != none
    double s = 1.0;             ///< factor of the surge/sway part F_h [-]
    double t = 1.0;             ///< factor of the yaw part F_m [-]
    int controlled = 0;         ///< m: components the mask controls
    int dofs = 0;               ///< N: thruster DOFs (fixed 1, azimuth 2)
    int rank = 0;               ///< rank of the controlled allocation matrix
    Vec3 demand = Vec3::Zero(); ///< masked demand [N, N, N m]
    /// What the thrusters deliver, all three components (a masked component carries the side
    /// effect of the others' allocation) [N, N, N m].
    Vec3 delivered = Vec3::Zero();
    /// |A_c T - S F_c| before saturation, moment row divided by the length scale [N]; 0 unless
    /// least squares.
    double residual = 0.0;
    double length_scale = 1.0;             ///< L: moment row / L in the rank test [m]
    std::vector<ThrusterOutput> thrusters; ///< ATA-controlled ones, in file order
    /// d delivered / d demand (3x3): linear map when unsaturated; with saturation the
    /// derivative of the active branch (the limiting unit's factor varies with the demand).
    Mat3 d_delivered_d_demand = Mat3::Zero();
    /// "2 controlled component(s) (surge+sway), 6 thruster DOF(s), rank 2: minimum_norm", then
    /// the residual when least squares and "; saturated (force_scaled): s = ..., t = ...".
    std::string message;

    [[nodiscard]] double max_utilisation() const; ///< over `thrusters` [-]
};

/// One ATA-controlled thruster of an allocation plan: a copy of what the per-demand step needs
/// (no reference to the thruster system, so a plan may outlive or be copied apart from it).
struct AllocationUnit {
    int number = 0;         ///< ITHRUS
    Eigen::Index first = 0; ///< its first column of A and first row of P
    int columns = 1;        ///< 1: fixed, signed thrust along `axis`; 2: azimuth, along x1 and x2
    double capacity = 0.0;  ///< FTMAX, >= 0 [N]
    double direction = 0.0; ///< TDIR, from vessel x1, clockwise [rad]
    Vec2 axis{1.0, 0.0};    ///< e(TDIR), vessel axes [-]
    /// Its rows of P: its force components, (T_i, 0) for a fixed unit and (T_i, T_i+1) for an
    /// azimuth one, are `map * F` (the second row is zero for a fixed unit) [-, -, 1/m].
    Eigen::Matrix<double, 2, 3> map = Eigen::Matrix<double, 2, 3>::Zero();
};

/// The part of the allocation (2.94)-(2.97) that does not depend on the demand: the
/// ATA-controlled units of a thruster system, the allocation matrix A, the rank test of the
/// scaled, masked matrix and the linear map T = P F. Built once by make_allocation_plan and
/// applied to any number of demands by allocate_thrust(plan, ...).
struct AllocationPlan {
    std::array<bool, 3> mask{true, true, true}; ///< the control mask the plan was built for
    double rank_tolerance = 0.0;                ///< AllocationOptions::rank_tolerance used [-]
    AllocationStatus status = AllocationStatus::no_demand;
    int controlled = 0; ///< m: components the mask controls
    int dofs = 0;       ///< N: thruster DOFs (fixed 1, azimuth 2)
    int rank = 0;       ///< rank of the scaled, controlled allocation matrix
    /// The controlled components (planar indices), the first `controlled` entries.
    std::array<Eigen::Index, 3> rows{0, 0, 0};
    /// S per planar component: 1, 1, 1/L (the moment row over the length scale) [-, -, 1/m].
    Vec3 row_scale = Vec3::Ones();
    /// L: the largest distance of an ATA thruster from the origin (1 m when all sit there, and
    /// for no_demand and unlimited) [m].
    double length_scale = 1.0;
    std::vector<AllocationUnit> units;          ///< the ATA-controlled thrusters, in file order
    Eigen::Matrix<double, 3, Eigen::Dynamic> A; ///< 3 x N, all three rows [-, -, m]
    /// N x 3: T = P F on the full demand, zero columns for masked components [-, -, 1/m].
    Eigen::Matrix<double, Eigen::Dynamic, 3> P;
    /// A P = d delivered / d demand of an unsaturated allocation; it delivers AP F.
    Mat3 AP = Mat3::Zero();
    std::vector<ThrusterOutput> idle; ///< the units' outputs at zero force, in file order
    /// The demand-independent part of AllocationResult::message (all of it for no_demand and
    /// unlimited).
    std::string message;
};

/// The allocation plan of the ATA-controlled thrusters (ITHRDP = 2) of `system` under `mask`
/// (uses options.rank_tolerance; the rest of the options act per demand).
[[nodiscard]] AllocationPlan make_allocation_plan(const ThrusterSystem& system,
                                                  const std::array<bool, 3>& mask,
                                                  const AllocationOptions& options = {});

/// Allocates `demand` by a prebuilt plan (masked components are removed from the allocation,
/// not only zeroed), then resolves saturation with or without heading priority. The same
/// result as allocate_thrust(system, demand, plan.mask, ...) for the plan's system, to rounding.
[[nodiscard]] AllocationResult allocate_thrust(const AllocationPlan& plan,
                                               const Vec3& demand,
                                               bool heading_priority,
                                               const AllocationOptions& options = {});

/// Allocates `demand` (masked components are removed from the allocation, not only zeroed) to
/// the ATA-controlled thrusters (ITHRDP = 2) of `system`, then resolves saturation with or
/// without heading priority. A system without ATA-controlled thrusters delivers the masked
/// demand unlimited (manual 2.6.4.2). Builds the plan and applies it: for repeated
/// evaluations, build the plan once with make_allocation_plan.
[[nodiscard]] AllocationResult allocate_thrust(const ThrusterSystem& system,
                                               const Vec3& demand,
                                               const std::array<bool, 3>& mask,
                                               bool heading_priority,
                                               const AllocationOptions& options = {});

/// The ATA: demand (2.93), allocation and delivered force with its derivatives.
struct AtaResult {
    AtaDemand demand;
    AllocationResult allocation;
    Vec3 delivered = Vec3::Zero(); ///< = allocation.delivered, vessel axes [N, N, N m]
    /// d delivered / d pose and / d velocity; rows and columns in the 6-component order
    /// (surge, sway, heave, roll, pitch, yaw); only rows/columns 0, 1, 5 are non-zero.
    Mat6 d_pose = Mat6::Zero();
    Mat6 d_velocity = Mat6::Zero();
    /// True when unsaturated: the derivatives are those of a smooth map. With saturation they
    /// are the active branch's, exact only while the same unit limits the same factor.
    bool derivatives_exact = true;
};

/// The ATA at `pose` and `velocity`. `thrusters` null: no THRUSTER DATA, the demand is delivered
/// unlimited (manual 2.6.4.2). `plan`, when given, is make_allocation_plan(*thrusters (an empty
/// system when null), assistance.mask, options), built once by the caller; null: built here.
/// Throws InputError at "automatic_thrust(plan)" when the plan's mask is not assistance.mask.
[[nodiscard]] AtaResult automatic_thrust(const ThrusterAssistance& assistance,
                                         const ThrusterSystem* thrusters,
                                         const Vec6& pose,
                                         const Vec6& velocity,
                                         const AllocationOptions& options = {},
                                         const AllocationPlan* plan = nullptr);

struct ThrustOptions {
    bool ata_on = true; ///< ATA SYSTEM ON/OFF (manual 3.4.3.5): off = ATA thrusters give zero
    AllocationOptions allocation;
};

/// All thruster forces on the vessel, as the equilibrium and transient solvers need them.
struct ThrustForces {
    ManualThrust manual;            ///< empty without a thruster system
    bool ata_active = false;        ///< ATA data given and switched on
    AtaResult ata;                  ///< meaningful when ata_active
    Vec6 force = Vec6::Zero();      ///< manual + ATA, vessel axes, 6 components [N, N m]
    Mat6 d_pose = Mat6::Zero();     ///< d force / d pose (the manual thrusters add nothing)
    Mat6 d_velocity = Mat6::Zero(); ///< d force / d velocity
    bool derivatives_exact = true;  ///< as AtaResult::derivatives_exact
};

/// Manual thrusters plus the ATA. Either pointer may be null (no THRUSTER DATA, no AUTOMATIC
/// THRUSTER ASSISTANCE DATA); ATA-controlled thrusters give zero when the ATA is absent or off.
/// `plan`: the ATA's allocation plan as for automatic_thrust (options.allocation), or null.
[[nodiscard]] ThrustForces thrust_forces(const ThrusterSystem* thrusters,
                                         const ThrusterAssistance* assistance,
                                         const Vec6& pose,
                                         const Vec6& velocity,
                                         const ThrustOptions& options = {},
                                         const AllocationPlan* plan = nullptr);

} // namespace hawser::mooring
