#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/core/dof.hpp"

namespace hawser {
namespace {

constexpr double pi = std::numbers::pi;

TEST(DofModel, IndexSetsAndNames) {
    const DofModel planar = DofModel::planar();
    const DofModel full = DofModel::full();
    EXPECT_FALSE(planar.six());
    EXPECT_TRUE(full.six());
    EXPECT_EQ(planar.size(), 3);
    EXPECT_EQ(full.size(), 6);
    ASSERT_EQ(planar.components().size(), 3u);
    EXPECT_EQ(planar.components()[0], component::surge);
    EXPECT_EQ(planar.components()[1], component::sway);
    EXPECT_EQ(planar.components()[2], component::yaw);
    ASSERT_EQ(full.components().size(), 6u);
    for (Eigen::Index i = 0; i < 6; ++i) {
        EXPECT_EQ(full.components()[static_cast<std::size_t>(i)], i);
        EXPECT_TRUE(full.has(i));
    }
    EXPECT_TRUE(planar.has(component::yaw));
    EXPECT_FALSE(planar.has(component::heave));
    EXPECT_FALSE(planar.has(component::roll));
    EXPECT_EQ(planar.name(), "3-DOF");
    EXPECT_EQ(full.name(), "6-DOF");
    EXPECT_EQ(DofModel::with_six_dof(true), full);
    EXPECT_EQ(DofModel{}, planar);
}

TEST(DofModel, RestrictZeroesWhatThePlanarModelLeavesOut) {
    Vec6 v;
    v << 1, 2, 3, 4, 5, 6;
    Mat6 m = Mat6::Constant(1.0);
    DofModel::full().restrict(v);
    DofModel::full().restrict(m);
    EXPECT_EQ(v.sum(), 21.0);
    EXPECT_EQ(m.sum(), 36.0);
    DofModel::planar().restrict(v);
    DofModel::planar().restrict(m);
    EXPECT_EQ(v, (Vec6() << 1, 2, 0, 0, 0, 6).finished());
    // Rows and columns 0, 1, 5 remain: 3 x 3 ones.
    EXPECT_EQ(m.sum(), 9.0);
    EXPECT_EQ(m(5, 0), 1.0);
    EXPECT_EQ(m(2, 2), 0.0);
}

TEST(DofModel, RotationTurnsVesselAxesToGlobal) {
    // Heading 90 deg (bow east): the bow axis x1 points east (X2), starboard x2 south (-X1).
    Vec6 pose = Vec6::Zero();
    pose << 100.0, -50.0, 2.0, 0.1, -0.05, pi / 2.0;
    const Mat3 planar = DofModel::planar().rotation(pose);
    // Exact to round-off of cos(pi/2) (6e-17).
    EXPECT_NEAR((planar * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((planar * Vec3::UnitY() + Vec3::UnitX()).norm(), 0.0, 1e-15);
    // The 3-DOF model ignores roll and pitch.
    EXPECT_EQ((planar * Vec3::UnitZ()), Vec3::UnitZ());
    // 6-DOF: Rz Ry Rx, orthonormal with determinant 1.
    const Mat3 full = DofModel::full().rotation(pose);
    EXPECT_NEAR((full * full.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(full.determinant(), 1.0, 1e-15);
    EXPECT_NEAR(
        (full - rotation_z(pi / 2.0) * rotation_y(-0.05) * rotation_x(0.1)).norm(), 0.0, 1e-15);
    // A point 10 m forward of the origin is 10 m east of the vessel's position in either model.
    const Vec3 bow = DofModel::planar().to_global(pose, Vec3(10.0, 0.0, 0.0));
    EXPECT_NEAR((bow - Vec3(100.0, -40.0, 2.0)).norm(), 0.0, 1e-12);
}

TEST(DofModel, RotationRatesAreTheDerivativesOfTheRotation) {
    Vec6 pose = Vec6::Zero();
    pose << 0.0, 0.0, 0.0, 0.2, -0.3, 1.1;
    // Central differences with h = 1e-6 rad: truncation h^2/6 |T'''| ~ 2e-13, round-off
    // eps / h ~ 2e-10: 1e-8 bounds both.
    constexpr double h = 1e-6;
    for (const DofModel dof : {DofModel::planar(), DofModel::full()}) {
        const auto rates = dof.rotation_rates(pose);
        for (int a = 0; a < 3; ++a) {
            Vec6 up = pose, down = pose;
            up[component::roll + a] += h;
            down[component::roll + a] -= h;
            const Mat3 fd = (dof.rotation(up) - dof.rotation(down)) / (2.0 * h);
            EXPECT_NEAR((rates[static_cast<std::size_t>(a)] - fd).norm(), 0.0, 1e-8)
                << dof.name() << " angle " << a;
        }
    }
}

TEST(DofModel, WrappedAndRelativeDirections) {
    EXPECT_DOUBLE_EQ(wrapped_angle(3.0 * pi / 2.0), -pi / 2.0);
    EXPECT_DOUBLE_EQ(wrapped_angle(-pi), pi);
    EXPECT_DOUBLE_EQ(wrapped_angle(pi), pi);
    EXPECT_NEAR(relative_direction(0.1, 2.0 * pi - 0.1), 0.2, 1e-15);
    const Vec2 local = to_vessel_axes(Vec2(0.0, 1.0), pi / 2.0); // east seen from a bow east
    EXPECT_NEAR((local - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
}

} // namespace
} // namespace hawser
