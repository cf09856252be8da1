#pragma once
// Fixed force (theory.md 2.4, manual 2.4; docs/theory/loads.md "Fixed force"): a force Fc
// constant in global axes, a moment Mc constant in vessel axes and the point of attack rc of Fc
// in vessel axes. T(gamma) = DofModel::rotation turns vessel axes into global axes: 3-DOF
// T = Rz(x6); 6-DOF T = Rz(x6) Ry(x5) Rx(x4) (project convention).
//   global: F = Fc,          M = T Mc + (T rc) x Fc        (2.42)
//   local:  F = T^-1 Fc,     M = Mc + rc x (T^-1 Fc)       (2.43)
// Moments are about the vessel origin.

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"

namespace hawser::loads {

struct FixedForce {
    Vec3 force = Vec3::Zero();           ///< Fc, global axes [N]
    Vec3 moment = Vec3::Zero();          ///< Mc, vessel axes [N m]
    Vec3 point_of_attack = Vec3::Zero(); ///< rc, vessel axes [m]
};

/// The fixed force and moment in both frames, with derivatives with respect to the pose.
struct FixedForceResult {
    Vec6 global = Vec6::Zero();        ///< (2.42): [F; M] in global axes [N, N m]
    Vec6 local = Vec6::Zero();         ///< (2.43): [F; M] in vessel axes [N, N m]
    Mat6 d_pose_global = Mat6::Zero(); ///< d global / d pose (angle columns only)
    Mat6 d_pose_local = Mat6::Zero();  ///< d local / d pose (angle columns only)
};

/// The fixed force at pose `pose`. In the 3-DOF model only surge, sway and the yaw moment
/// M6 = Mc3 + rc1 F2 - rc2 F1 (vessel axes; the same in global axes) are non-zero.
[[nodiscard]] FixedForceResult fixed_force(const FixedForce& fixed, const Vec6& pose, DofModel dof);

} // namespace hawser::loads
