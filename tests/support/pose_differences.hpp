#pragma once
// Central differences of a force with respect to the vessel's pose for the stiffness tests: the
// pose perturbed along its own components, by a translation along and a rotation about the
// vessel axes (body), or the global axes (spatial); and the comparison of two stiffness
// matrices on the scale of their diagonals.

#include <cmath>
#include <functional>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"

#include "support/close.hpp"

namespace hawser::test {

// The pose (Euler angles of T = Rz Ry Rx) of the vessel at p with rotation T.
inline Vec6 pose_of(const Vec3& p, const Mat3& T) {
    Vec6 pose;
    pose << p, std::atan2(T(2, 1), T(2, 2)), -std::asin(T(2, 0)), std::atan2(T(1, 0), T(0, 0));
    return pose;
}

// How a pose is perturbed in a central difference: along the pose's own components, or by a
// translation along and a rotation about the vessel axes (body), or the global axes (spatial).
enum class Perturbation { pose, body, spatial };

inline Vec6 perturbed(const Vec6& pose, Eigen::Index j, double h, Perturbation kind, bool six_dof) {
    if (kind == Perturbation::pose) return pose + h * Vec6::Unit(j);
    const Mat3 T = DofModel::with_six_dof(six_dof).rotation(pose);
    Vec3 p = pose.head<3>();
    Mat3 R = T;
    const Vec3 axis = Vec3::Unit(j % 3);
    if (j < 3) {
        p += h * (kind == Perturbation::body ? Vec3(T * axis) : axis);
    } else {
        const Mat3 turn = Eigen::AngleAxisd(h, axis).toRotationMatrix();
        R = kind == Perturbation::body ? Mat3(T * turn) : Mat3(turn * T);
    }
    Vec6 result = pose_of(p, R);
    if (!six_dof) result.segment<3>(2) = pose.segment<3>(2); // ignored, kept as given
    return result;
}

// Central differences (f(x+) - f(x-)) / (2 h), column by column.
inline Mat6 central_differences(const std::function<Vec6(const Vec6&)>& f,
                                const Vec6& pose,
                                Perturbation kind,
                                bool six_dof) {
    constexpr double translation_step = 0.01; // [m]
    constexpr double rotation_step = 1e-4;    // [rad]: 5 mm at a 50 m lever arm
    Mat6 J = Mat6::Zero();
    for (Eigen::Index j = 0; j < 6; ++j) {
        const double h = j < 3 ? translation_step : rotation_step;
        J.col(j) =
            (f(perturbed(pose, j, h, kind, six_dof)) - f(perturbed(pose, j, -h, kind, six_dof))) /
            (2.0 * h);
    }
    return J;
}

// Entry (i, j) of two stiffness matrices agree to `rtol` of sqrt(|K_ii K_jj|), a scale with the
// units of K_ij (N/m, N/rad, N m/rad), so that one tolerance serves all blocks.
inline void
expect_matrix_close(const Mat6& actual, const Mat6& expected, double rtol, const char* what) {
    for (Eigen::Index i = 0; i < 6; ++i)
        for (Eigen::Index j = 0; j < 6; ++j) {
            const double scale = std::sqrt(std::abs(expected(i, i) * expected(j, j)));
            EXPECT_TRUE(is_close(actual(i, j), expected(i, j), 0.0, rtol * scale))
                << what << " entry (" << i + 1 << ", " << j + 1 << ")";
        }
}

} // namespace hawser::test
