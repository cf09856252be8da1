#include "hawser/loads/fixed_force.hpp"

#include <array>
#include <cmath>

#include "hawser/loads/frames.hpp"

namespace hawser::loads {

namespace {

Mat3 rotation_x(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
    return R;
}
Mat3 rotation_y(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
    return R;
}
Mat3 rotation_z(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    return R;
}
// Derivatives of the elementary rotations with respect to their angle.
Mat3 rotation_x_rate(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << 0.0, 0.0, 0.0, 0.0, -s, -c, 0.0, c, -s;
    return R;
}
Mat3 rotation_y_rate(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << -s, 0.0, c, 0.0, 0.0, 0.0, -c, 0.0, -s;
    return R;
}
Mat3 rotation_z_rate(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Mat3 R;
    R << -s, -c, 0.0, c, -s, 0.0, 0.0, 0.0, 0.0;
    return R;
}

/// dT/d(x4), dT/d(x5), dT/d(x6) (6-DOF) or only the last (3-DOF: the others are zero).
std::array<Mat3, 3> rotation_rates(const Vec6& pose, bool six_dof) {
    using namespace component;
    if (!six_dof) return {Mat3::Zero(), Mat3::Zero(), rotation_z_rate(pose(yaw))};
    const Mat3 Rx = rotation_x(pose(roll)), Ry = rotation_y(pose(pitch)),
               Rz = rotation_z(pose(yaw));
    return {Rz * Ry * rotation_x_rate(pose(roll)),
            Rz * rotation_y_rate(pose(pitch)) * Rx,
            rotation_z_rate(pose(yaw)) * Ry * Rx};
}

} // namespace

Mat3 local_to_global(const Vec6& pose, bool six_dof) {
    using namespace component;
    if (!six_dof) return rotation_z(pose(yaw));
    return rotation_z(pose(yaw)) * rotation_y(pose(pitch)) * rotation_x(pose(roll));
}

FixedForceResult fixed_force(const FixedForce& fixed, const Vec6& pose, bool six_dof) {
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
    const Mat3 T = local_to_global(pose, six_dof);
    const Vec3 F_local = T.transpose() * Fc;
    result.global.head<3>() = Fc;
    result.global.tail<3>() = T * Mc + (T * rc).cross(Fc);
    result.local.head<3>() = F_local;
    result.local.tail<3>() = Mc + rc.cross(F_local);

    const auto rates = rotation_rates(pose, six_dof);
    for (std::size_t a = 0; a < 3; ++a) {
        const Eigen::Index column = component::roll + static_cast<Eigen::Index>(a);
        const Mat3& dT = rates[a];
        const Vec3 dF_local = dT.transpose() * Fc;
        result.d_pose_local.block<3, 1>(0, column) = dF_local;
        result.d_pose_local.block<3, 1>(3, column) = rc.cross(dF_local);
        result.d_pose_global.block<3, 1>(3, column) = dT * Mc + (dT * rc).cross(Fc);
    }
    if (!six_dof) {
        restrict_to_plane(result.global);
        restrict_to_plane(result.local);
        restrict_to_plane(result.d_pose_global);
        restrict_to_plane(result.d_pose_local);
    }
    return result;
}

} // namespace hawser::loads
