#pragma once
// Current force, additional damping and hydrostatic stiffness force on the vessel (theory.md
// 2.3.4, 2.3.5; docs/theory/loads.md "Current", "Damping", "Hydrostatics"):
//   F_i = C_L,i(b_r) V_rel + C_Q,i(b_r) V_rel^2                              (2.28)
//   V_rel = |u_c - v|, b_r = atan2(u_c2 - v2, u_c1 - v1)  (vessel axes)
//   damping, original model (2.29) or extended model (2.30), (2.31), forces opposing motion
//   [F3 F4 F5] = -H [x3 x4 x5] (6-DOF only)                                 (2.32)
// Each function returns the force and its analytic derivatives with respect to pose and
// velocity (the equilibrium solver's Jacobian and the LF linearisation use them).

#include <optional>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::loads {

/// The current coefficients of a vessel, either of which may be absent.
struct CurrentCoefficients {
    std::optional<vessel::DirectionalInterpolator> linear;    ///< C_L [N s/m, N m s/m]
    std::optional<vessel::DirectionalInterpolator> quadratic; ///< C_Q [N s^2/m^2, N m s^2/m^2]
    [[nodiscard]] bool empty() const { return !linear && !quadratic; }
};
/// The vessel's current coefficients (absent tables stay absent).
[[nodiscard]] CurrentCoefficients current_coefficients(const vessel::Vessel& vessel);

/// Current force in vessel axes and its derivatives.
struct CurrentForce {
    Vec6 force = Vec6::Zero();       ///< (2.28) [N, N m]
    Mat6 d_pose = Mat6::Zero();      ///< d force / d pose; only the heading column is non-zero
    Mat6 d_velocity = Mat6::Zero();  ///< d force / d velocity; only the surge and sway columns
    double relative_speed = 0.0;     ///< V_rel [m/s]
    double relative_direction = 0.0; ///< b_r, going-to, in (-pi, pi] [rad]; 0 when V_rel = 0
};

/// The current force (2.28) for the vessel current `current` (north, east) [m/s] at pose `pose`
/// (only the heading matters) moving with `velocity` (over ground, vessel axes). V_rel = 0
/// gives zero force; there the derivative of the linear term (a cone) is taken as zero.
[[nodiscard]] CurrentForce current_force(const CurrentCoefficients& coefficients,
                                         const Vec2& current,
                                         const Vec6& pose,
                                         const Vec6& velocity);

/// Which damping model of the vessel data applies (theory.md 2.3.4).
enum class DampingModel {
    extended, ///< version-6 MOSSI: full linear matrix (2.30) and quadratic terms (2.31)
    original, ///< old MOSSI (2.29): C11, C22, C26, C62, C66 linear, v_i |v_i| quadratic
};

/// A force that depends on velocity only.
struct DampingForce {
    Vec6 force = Vec6::Zero();      ///< [N, N m]
    Mat6 d_velocity = Mat6::Zero(); ///< d force / d velocity [N s/m, ...]
};

/// The additional damping force opposing the velocity `velocity` (over ground, vessel axes).
/// Extended model: F = -C^DL v - F^QD with |v_t| over the translations and |Omega| over the
/// rotations of the model (3-DOF: surge and sway; yaw), and the moment of the translational
/// quadratic force about the vessel origin from the point of attack (2.31). In the 3-DOF model
/// heave, roll and pitch are zero.
[[nodiscard]] DampingForce damping_force(const vessel::Damping& damping,
                                         const Vec6& velocity,
                                         DampingModel model,
                                         DofModel dof);

/// Force that depends on pose only.
struct StiffnessForce {
    Vec6 force = Vec6::Zero();  ///< [N, N m]
    Mat6 d_pose = Mat6::Zero(); ///< [N/m, N/rad, N m/rad, ...]
};
/// [F3 F4 F5] = -H [x3 x4 x5] (2.32, restoring; H includes gravity). Used in 6-DOF only.
[[nodiscard]] StiffnessForce hydrostatic_force(const Mat3& hydrostatic, const Vec6& pose);

} // namespace hawser::loads
