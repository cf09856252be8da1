#include "hawser/loads/fixed_force.hpp"

#include <array>
#include <cmath>

#include "hawser/loads/frames.hpp"

namespace hawser::loads {

FixedForceResult fixed_force(const FixedForce& fixed, const Vec6& pose, DofModel dof) {
    const bool six_dof = dof.six();
    FixedForceResult result;
    Vec3 Fc = fixed.force;
    Vec3 Mc = fixed.moment;
    Vec3 rc = fixed.point_of_attack;
    if (!six_dof) {
        // Planar model: horizontal force, yaw moment, point of attack in the plane.
        Fc.z() = 0.0;
        Mc.x() = Mc.y() = 0.0;
        rc.z() = 0.0;
    }
    const Mat3 T = dof.rotation(pose);
    const Vec3 F_local = T.transpose() * Fc;
    result.global.head<3>() = Fc;
    result.global.tail<3>() = T * Mc + (T * rc).cross(Fc);
    result.local.head<3>() = F_local;
    result.local.tail<3>() = Mc + rc.cross(F_local);

    const auto rates = dof.rotation_rates(pose);
    for (std::size_t a = 0; a < 3; ++a) {
        const Eigen::Index column = component::roll + static_cast<Eigen::Index>(a);
        const Mat3& dT = rates[a];
        const Vec3 dF_local = dT.transpose() * Fc;
        result.d_pose_local.block<3, 1>(0, column) = dF_local;
        result.d_pose_local.block<3, 1>(3, column) = rc.cross(dF_local);
        result.d_pose_global.block<3, 1>(3, column) = dT * Mc + (dT * rc).cross(Fc);
    }
    dof.restrict(result.global);
    dof.restrict(result.local);
    dof.restrict(result.d_pose_global);
    dof.restrict(result.d_pose_local);
    return result;
}

} // namespace hawser::loads
