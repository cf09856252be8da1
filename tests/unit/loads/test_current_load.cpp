// Current force (2.28) with the relative velocity and atan2, its derivatives with respect to the
// heading and the velocity by finite differences, the damping models (2.29)-(2.31) with their
// velocity derivatives, and the hydrostatic force (2.32).

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/loads/current_load.hpp"

#include "support/close.hpp"
#include "unit/loads/loads_fixtures.hpp"

namespace hawser::loads {
namespace {

using namespace test_fixtures;
using test::is_close;

vessel::DirectionalCoefficients coefficients_on_circle(double scale) {
    vessel::DirectionalCoefficients c;
    c.directions = circle(20.0);
    for (const double b : c.directions) {
        c.values.push_back(scale * vec6(-3.0 * std::cos(b) + 1.0,
                                        5.0 * std::sin(b),
                                        0.0,
                                        0.0,
                                        0.0,
                                        80.0 * std::sin(2.0 * b)));
    }
    return c;
}

CurrentCoefficients both_coefficients() {
    CurrentCoefficients c;
    c.linear.emplace(coefficients_on_circle(2.0e3));    // N s/m
    c.quadratic.emplace(coefficients_on_circle(5.0e4)); // N s^2/m^2
    return c;
}

TEST(CurrentForce, RelativeVelocityAndDirectionInEveryQuadrant) {
    const CurrentCoefficients c = both_coefficients();
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(90.0); // x1 east, x2 south
    // Current 1.5 m/s going north: in vessel axes (0, -1.5), i.e. towards port.
    const Vec2 current = Vec2(1.5, 0.0);
    for (const Vec2& v : {Vec2(0.5, 0.0), Vec2(-0.5, 0.0), Vec2(0.5, -2.0), Vec2(-0.5, -2.0)}) {
        Vec6 velocity = Vec6::Zero();
        velocity(0) = v.x();
        velocity(1) = v.y();
        const CurrentForce F = current_force(c, current, pose, velocity);
        const Vec2 r(0.0 - v.x(), -1.5 - v.y());
        EXPECT_TRUE(is_close(F.relative_speed, r.norm(), 1e-15, 0.0));
        EXPECT_TRUE(is_close(F.relative_direction, std::atan2(r.y(), r.x()), 1e-15, 0.0));
        const Vec6 expected = c.linear->value(F.relative_direction) * r.norm() +
                              c.quadratic->value(F.relative_direction) * r.squaredNorm();
        for (int i = 0; i < 6; ++i)
            EXPECT_TRUE(is_close(F.force(i), expected(i), 1e-14, 1e-9)) << i;
    }
}

TEST(CurrentForce, ZeroRelativeVelocityGivesZeroForce) {
    Vec6 velocity = Vec6::Zero();
    velocity(0) = 1.0;
    const CurrentForce F =
        current_force(both_coefficients(), Vec2(1.0, 0.0), Vec6::Zero(), velocity);
    EXPECT_EQ(F.relative_speed, 0.0);
    EXPECT_TRUE(F.force.isZero(0.0));
    EXPECT_TRUE(F.d_velocity.isZero(0.0));
}

TEST(CurrentForce, DerivativesMatchFiniteDifferences) {
    const CurrentCoefficients c = both_coefficients();
    const Vec2 current(0.7, -1.1);
    Vec6 pose = Vec6::Zero();
    pose(5) = 0.4321;
    Vec6 velocity = Vec6::Zero();
    velocity << 0.31, -0.27, 0.0, 0.0, 0.0, 0.01;
    const CurrentForce F = current_force(c, current, pose, velocity);
    const double scale = F.force.cwiseAbs().maxCoeff();
    // Smooth in V and piecewise linear in b_r (20-degree nodes): a step of 1e-6 stays inside one
    // interval; central differences are then accurate to ~1e-10 relative.
    const Vec6 fd_heading = central_difference(
        [&](double x6) {
            Vec6 p = pose;
            p(5) = x6;
            return current_force(c, current, p, velocity).force;
        },
        pose(5),
        1e-6);
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(is_close(F.d_pose(i, 5), fd_heading(i), 1e-6, 1e-8 * scale)) << i;
    for (int j = 0; j < 6; ++j) {
        const Vec6 fd = central_difference(
            [&](double x) {
                Vec6 v = velocity;
                v(j) = x;
                return current_force(c, current, pose, v).force;
            },
            velocity(j),
            1e-6);
        for (int i = 0; i < 6; ++i)
            EXPECT_TRUE(is_close(F.d_velocity(i, j), fd(i), 1e-6, 1e-8 * scale)) << i << j;
    }
    EXPECT_TRUE(F.d_pose.leftCols<5>().isZero(0.0)); // position and roll/pitch do not matter
}

vessel::Damping some_damping() {
    vessel::Damping d;
    d.point_of_attack = Vec3(-20.0, 3.0, 4.0);
    d.quadratic = vec6(1.0e5, 2.0e5, 3.0e5, 1.0e9, 2.0e9, 4.0e10);
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j)
            d.linear(i, j) = (i == j ? 1.0e5 : 1.0e3 * (i + 1) - 500.0 * j) * (i >= 3 ? 50.0 : 1.0);
    }
    d.linear_given = d.quadratic_given = true;
    d.six_dof = true;
    return d;
}

TEST(DampingForce, ExtendedModelByHand) {
    // 3-DOF: F = -L v - C_t |v_t| v_t; M6 = -C6 |v6| v6 + r1 F2q - r2 F1q.
    const vessel::Damping d = some_damping();
    Vec6 v = Vec6::Zero();
    v << 0.3, -0.4, 0.0, 0.0, 0.0, 0.02;
    const DampingForce F = damping_force(d, v, DampingModel::extended, DofModel::planar());
    const double vt = 0.5; // |(0.3, -0.4)|
    const double F1q = -1.0e5 * vt * 0.3;
    const double F2q = -2.0e5 * vt * -0.4;
    const double linear1 = -(d.linear(0, 0) * 0.3 + d.linear(0, 1) * -0.4 + d.linear(0, 5) * 0.02);
    const double linear6 = -(d.linear(5, 0) * 0.3 + d.linear(5, 1) * -0.4 + d.linear(5, 5) * 0.02);
    EXPECT_TRUE(is_close(F.force(0), linear1 + F1q, 1e-14, 0.0));
    EXPECT_TRUE(is_close(
        F.force(5), linear6 - 4.0e10 * 0.02 * 0.02 + (-20.0 * F2q - 3.0 * F1q), 1e-14, 0.0));
    EXPECT_EQ(F.force(2), 0.0);
    EXPECT_EQ(F.force(3), 0.0);
    EXPECT_EQ(F.force(4), 0.0);
}

TEST(DampingForce, OpposesMotionInBothModels) {
    const vessel::Damping d = some_damping();
    for (const DampingModel model : {DampingModel::extended, DampingModel::original}) {
        for (const int i : {0, 1, 5}) {
            Vec6 v = Vec6::Zero();
            v(i) = i == 5 ? 0.05 : 0.5;
            const DampingForce F = damping_force(d, v, model, DofModel::planar());
            EXPECT_LT(F.force(i) * v(i), 0.0) << i;
        }
    }
}

TEST(DampingForce, DerivativesMatchFiniteDifferences) {
    const vessel::Damping d = some_damping();
    Vec6 v;
    v << 0.3, -0.4, 0.1, 0.01, -0.02, 0.03;
    for (const bool six : {false, true}) {
        for (const DampingModel model : {DampingModel::extended, DampingModel::original}) {
            const DampingForce F = damping_force(d, v, model, DofModel::with_six_dof(six));
            const double scale = F.force.cwiseAbs().maxCoeff();
            for (int j = 0; j < 6; ++j) {
                const Vec6 fd = central_difference(
                    [&](double x) {
                        Vec6 vv = v;
                        vv(j) = x;
                        return damping_force(d, vv, model, DofModel::with_six_dof(six)).force;
                    },
                    v(j),
                    1e-7);
                // Smooth away from v = 0: truncation ~ (1e-7)^2 relative.
                for (int i = 0; i < 6; ++i) {
                    EXPECT_TRUE(is_close(F.d_velocity(i, j), fd(i), 1e-6, 1e-9 * scale))
                        << i << j << " six " << six << " model " << static_cast<int>(model);
                }
            }
        }
    }
}

TEST(HydrostaticForce, RestoresHeaveRollPitch) {
    Mat3 H;
    H << 5.0e6, 0.0, 1.0e7, 0.0, 2.0e9, 0.0, 1.0e7, 0.0, 8.0e9;
    Vec6 pose = Vec6::Zero();
    pose << 10.0, 20.0, 0.5, 0.01, -0.02, 1.0;
    const StiffnessForce F = hydrostatic_force(H, pose);
    const Vec3 expected = -H * Vec3(0.5, 0.01, -0.02);
    EXPECT_TRUE(F.force.segment<3>(2).isApprox(expected));
    EXPECT_EQ(F.force(0), 0.0);
    EXPECT_EQ(F.force(5), 0.0);
    const Mat3 block = F.d_pose.block<3, 3>(2, 2);
    EXPECT_TRUE(block.isApprox(-H));
}

} // namespace
} // namespace hawser::loads
