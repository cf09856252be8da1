#include "hawser/core/dof.hpp"

#include <cmath>
#include <numbers>

#include "hawser/core/constants.hpp"

namespace hawser {

namespace {
using constants::full_circle;
} // namespace

double wrapped_angle(double angle) {
    double a = std::remainder(angle, full_circle); // in [-pi, pi]
    if (a <= -std::numbers::pi) a += full_circle;
    return a;
}

double relative_direction(double global_direction, double heading) {
    return wrapped_angle(global_direction - heading);
}

Vec2 to_vessel_axes(const Vec2& global, double heading) {
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    return {c * global.x() + s * global.y(), -s * global.x() + c * global.y()};
}

Vec2 to_vessel_axes_rate(const Vec2& local) {
    return {local.y(), -local.x()};
}

Mat3 rotation_x(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
    return R;
}
Mat3 rotation_y(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
    return R;
}
Mat3 rotation_z(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    return R;
}
Mat3 rotation_x_rate(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << 0.0, 0.0, 0.0, 0.0, -s, -c, 0.0, c, -s;
    return R;
}
Mat3 rotation_y_rate(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << -s, 0.0, c, 0.0, 0.0, 0.0, -c, 0.0, -s;
    return R;
}
Mat3 rotation_z_rate(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 R;
    R << -s, -c, 0.0, c, -s, 0.0, 0.0, 0.0, 0.0;
    return R;
}

Mat3 DofModel::rotation(const Vec6& pose) const {
    using namespace component;
    if (!six_) return rotation_z(pose(yaw));
    return rotation_z(pose(yaw)) * rotation_y(pose(pitch)) * rotation_x(pose(roll));
}

std::array<Mat3, 3> DofModel::rotation_rates(const Vec6& pose) const {
    using namespace component;
    if (!six_) return {Mat3::Zero(), Mat3::Zero(), rotation_z_rate(pose(yaw))};
    const Mat3 Rx = rotation_x(pose(roll)), Ry = rotation_y(pose(pitch)),
               Rz = rotation_z(pose(yaw));
    return {Rz * Ry * rotation_x_rate(pose(roll)),
            Rz * rotation_y_rate(pose(pitch)) * Rx,
            rotation_z_rate(pose(yaw)) * Ry * Rx};
}

Vec3 DofModel::to_global(const Vec6& pose, const Vec3& point) const {
    return pose.head<3>() + rotation(pose) * point;
}

void DofModel::restrict(Vec6& vector) const noexcept {
    if (six_) return;
    for (const Eigen::Index i : out_of_plane_components)
        vector(i) = 0.0;
}

void DofModel::restrict(Mat6& matrix) const noexcept {
    if (six_) return;
    for (const Eigen::Index i : out_of_plane_components) {
        matrix.row(i).setZero();
        matrix.col(i).setZero();
    }
}

} // namespace hawser
