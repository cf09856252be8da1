// Fixed force (theory.md 2.4): rotation into vessel axes at heading 90 degrees, the moment of
// the point of attack, consistency of the global and local forms, 6-DOF rotation order and the
// pose derivatives by finite differences.

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/loads/fixed_force.hpp"

#include "support/close.hpp"
#include "unit/loads/loads_fixtures.hpp"

namespace hawser::loads {
namespace {

using namespace test_fixtures;
using test::is_close;

TEST(FixedForce, HeadingNinetyDegreesTurnsNorthToPort) {
    // x1 points east, x2 south: a force to the north is a force to port (-x2).
    const FixedForce fixed{.force = Vec3(1.0e5, 0.0, 0.0),
                           .moment = Vec3(0.0, 0.0, 2.0e6),
                           .point_of_attack = Vec3(50.0, 10.0, 0.0)};
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(90.0);
    for (const bool six : {false, true}) {
        const FixedForceResult F = fixed_force(fixed, pose, DofModel::with_six_dof(six));
        // Tolerances: cos(pi/2) = 6e-17, times 1e5 N.
        EXPECT_TRUE(is_close(F.local(0), 0.0, 0.0, 1e-9));
        EXPECT_TRUE(is_close(F.local(1), -1.0e5, 1e-15, 0.0));
        // M6 = Mc3 + rc1 F2 - rc2 F1 = 2e6 + 50 (-1e5) - 10 * 0 = -3e6 N m.
        EXPECT_TRUE(is_close(F.local(5), -3.0e6, 1e-14, 0.0));
        // Globally the force stays north; the yaw moment is the same about the vertical axis.
        EXPECT_TRUE(is_close(F.global(0), 1.0e5, 1e-15, 0.0));
        EXPECT_TRUE(is_close(F.global(1), 0.0, 0.0, 1e-9));
        EXPECT_TRUE(is_close(F.global(5), -3.0e6, 1e-14, 0.0));
    }
}

TEST(FixedForce, ThreeDofDropsTheOutOfPlaneParts) {
    const FixedForce fixed{.force = Vec3(1.0e5, 2.0e5, 3.0e5),
                           .moment = Vec3(1.0e6, 2.0e6, 3.0e6),
                           .point_of_attack = Vec3(5.0, -6.0, 7.0)};
    Vec6 pose = Vec6::Zero();
    pose << 0, 0, 0, 0.1, 0.2, 0.3; // roll and pitch ignored in 3-DOF
    const FixedForceResult F = fixed_force(fixed, pose, DofModel::planar());
    for (const int i : {2, 3, 4}) {
        EXPECT_EQ(F.local(i), 0.0);
        EXPECT_EQ(F.global(i), 0.0);
    }
    const double c = std::cos(0.3), s = std::sin(0.3);
    const double F1 = c * 1.0e5 + s * 2.0e5, F2 = -s * 1.0e5 + c * 2.0e5;
    EXPECT_TRUE(is_close(F.local(0), F1, 1e-15, 0.0));
    EXPECT_TRUE(is_close(F.local(5), 3.0e6 + 5.0 * F2 - (-6.0) * F1, 1e-14, 0.0));
}

TEST(FixedForce, GlobalIsTheRotatedLocal) {
    const FixedForce fixed{.force = Vec3(1.0e5, -2.0e5, 3.0e4),
                           .moment = Vec3(1.0e6, 2.0e6, -3.0e6),
                           .point_of_attack = Vec3(5.0, -6.0, 7.0)};
    Vec6 pose = Vec6::Zero();
    pose << 1, 2, 3, 0.1, -0.2, 2.3;
    const FixedForceResult F = fixed_force(fixed, pose, DofModel::full());
    const Mat3 T = DofModel::full().rotation(pose);
    EXPECT_TRUE(T.transpose().isApprox(T.inverse()));
    // Force and moment are vectors: the two frames differ by T (moments about the origin).
    EXPECT_TRUE((T * F.local.head<3>()).isApprox(F.global.head<3>(), 1e-14));
    EXPECT_TRUE((T * F.local.tail<3>()).isApprox(F.global.tail<3>(), 1e-14));
    // Project convention T = Rz Ry Rx: small roll only turns x2 towards x3.
    Vec6 roll = Vec6::Zero();
    roll(3) = deg(90.0);
    const Vec3 x2 = DofModel::full().rotation(roll) * Vec3::UnitY();
    EXPECT_TRUE(x2.isApprox(Vec3::UnitZ(), 1e-15));
}

TEST(FixedForce, PoseDerivativesMatchFiniteDifferences) {
    const FixedForce fixed{.force = Vec3(1.0e5, -2.0e5, 3.0e4),
                           .moment = Vec3(1.0e6, 2.0e6, -3.0e6),
                           .point_of_attack = Vec3(5.0, -6.0, 7.0)};
    Vec6 pose = Vec6::Zero();
    pose << 1, 2, 3, 0.1, -0.2, 2.3;
    for (const bool six : {false, true}) {
        const FixedForceResult F = fixed_force(fixed, pose, DofModel::with_six_dof(six));
        for (int j = 0; j < 6; ++j) {
            const auto at = [&](double x, bool global) {
                Vec6 p = pose;
                p(j) = x;
                const FixedForceResult r = fixed_force(fixed, p, DofModel::with_six_dof(six));
                return global ? r.global : r.local;
            };
            const Vec6 fd_local =
                central_difference([&](double x) { return at(x, false); }, pose(j), 1e-6);
            const Vec6 fd_global =
                central_difference([&](double x) { return at(x, true); }, pose(j), 1e-6);
            // Smooth trigonometry: truncation ~1e-12 relative; 1e-6 step rounding ~1e-10 of 3e6.
            for (int i = 0; i < 6; ++i) {
                EXPECT_TRUE(is_close(F.d_pose_local(i, j), fd_local(i), 1e-7, 1e-3)) << i << j;
                EXPECT_TRUE(is_close(F.d_pose_global(i, j), fd_global(i), 1e-7, 1e-3)) << i << j;
            }
        }
    }
}

} // namespace
} // namespace hawser::loads
