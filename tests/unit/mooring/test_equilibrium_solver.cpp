// The equilibrium solver on force models whose roots are known.

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/mooring/equilibrium_solver.hpp"

namespace hawser::mooring {
namespace {

/// F = F0 - K (x - x0): linear, root x = x0 + K^-1 F0.
StaticForceModel linear(const Mat6& K, const Vec6& F0) {
    return [K, F0](const Vec6& x) {
        StaticEvaluation e;
        e.force = F0 - K * x;
        e.d_pose = -K;
        return e;
    };
}

Mat6 spread_stiffness() {
    Mat6 K = Mat6::Zero();
    K.diagonal() << 2e5, 3e5, 4e7, 8e9, 9e9, 5e8;
    K(0, 5) = K(5, 0) = 1e6; // surge-yaw coupling of an asymmetric system
    return K;
}

TEST(EquilibriumSolver, LinearSystemIn3DofConvergesToTheExactRoot) {
    const Mat6 K = spread_stiffness();
    Vec6 F0;
    F0 << 1e6, -5e5, 7e6, 0.0, 0.0, 2e6;
    const auto r = solve_equilibrium(linear(K, F0), Vec6::Zero(), DofModel::planar());
    ASSERT_TRUE(r.ok()) << r.message;
    // The planar sub-system {surge, sway, yaw} solved by hand.
    Eigen::Matrix3d k3;
    k3 << K(0, 0), K(0, 1), K(0, 5), K(1, 0), K(1, 1), K(1, 5), K(5, 0), K(5, 1), K(5, 5);
    const Eigen::Vector3d x3 = k3.fullPivLu().solve(Eigen::Vector3d(F0[0], F0[1], F0[5]));
    // A linear model is solved by the first Newton step to rounding, ~1e-15 relative.
    EXPECT_NEAR(r.pose[0], x3[0], 1e-12 * std::abs(x3[0]));
    EXPECT_NEAR(r.pose[1], x3[1], 1e-12 * std::abs(x3[1]));
    EXPECT_NEAR(r.pose[5], x3[2], 1e-12 * std::abs(x3[2]));
    EXPECT_EQ(r.pose[2], 0.0); // heave is not a 3-DOF unknown: its force is ignored
    EXPECT_LE(r.iterations, 3);
}

TEST(EquilibriumSolver, LinearSystemIn6DofConvergesToTheExactRoot) {
    const Mat6 K = spread_stiffness();
    Vec6 F0;
    F0 << 1e6, -5e5, 7e6, 1e8, -2e8, 2e6;
    Vec6 start = Vec6::Zero();
    const auto r = solve_equilibrium(linear(K, F0), start, DofModel::full());
    ASSERT_TRUE(r.ok()) << r.message;
    const Vec6 exact = K.fullPivLu().solve(F0);
    EXPECT_TRUE(r.pose.isApprox(exact, 1e-12)) << r.pose.transpose() << "\n" << exact.transpose();
}

TEST(EquilibriumSolver, HardeningSpringNeedsSeveralLimitedSteps) {
    // Surge: F = F0 - k x - k3 x^3 (a taut spread mooring); the root of k x + k3 x^3 = F0 is
    // x = 40 m for these numbers: 1e4 * 40 + 50 * 64000 = 3.6e6.
    const double k = 1e4, k3 = 50.0, F0 = 3.6e6;
    const StaticForceModel model = [=](const Vec6& x) {
        StaticEvaluation e;
        e.force[0] = F0 - k * x[0] - k3 * std::pow(x[0], 3);
        e.d_pose(0, 0) = -k - 3.0 * k3 * x[0] * x[0];
        e.force[1] = -1e5 * x[1];
        e.d_pose(1, 1) = -1e5;
        e.force[5] = -1e8 * x[5];
        e.d_pose(5, 5) = -1e8;
        return e;
    };
    const auto r = solve_equilibrium(model, Vec6::Zero(), DofModel::planar());
    ASSERT_TRUE(r.ok()) << r.message;
    // Converged on the Newton correction < 1e-4 m; quadratic convergence leaves far less.
    EXPECT_NEAR(r.pose[0], 40.0, 1e-6);
    EXPECT_GT(r.iterations, 2); // the first step (360 m) was limited to 25 m
}

TEST(EquilibriumSolver, StepsIntoPosesThatCannotBeEvaluatedAreBacktracked) {
    // A line that cannot be solved beyond 12 m: the first Newton step (20 m) lands there.
    const StaticForceModel model = [](const Vec6& x) {
        StaticEvaluation e;
        if (std::abs(x[0]) > 12.0) {
            e.ok = false;
            e.message = "line 3 has no solution";
            return e;
        }
        const double k = 1e4 + 1e4 * x[0]; // stiffening
        e.force[0] = 2e5 - 1e4 * x[0] - 5e3 * x[0] * x[0];
        e.d_pose(0, 0) = -k;
        e.force[1] = -x[1];
        e.d_pose(1, 1) = -1.0;
        e.force[5] = -x[5];
        e.d_pose(5, 5) = -1.0;
        return e;
    };
    const auto r = solve_equilibrium(model, Vec6::Zero(), DofModel::planar());
    ASSERT_TRUE(r.ok()) << r.message;
    // Root of 5e3 x^2 + 1e4 x - 2e5 = 0.
    EXPECT_NEAR(r.pose[0], (-1e4 + std::sqrt(1e8 + 4.0 * 5e3 * 2e5)) / 1e4, 1e-6);
}

TEST(EquilibriumSolver, NoRestoringForceMeansNoEquilibriumAndSaysSo) {
    // A wind force on a vessel without lines: nothing can balance it.
    const StaticForceModel model = [](const Vec6&) {
        StaticEvaluation e;
        e.force[0] = 1e5;
        return e;
    };
    const auto r = solve_equilibrium(model, Vec6::Zero(), DofModel::planar());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.message.find("no equilibrium"), std::string::npos) << r.message;
    EXPECT_NEAR(r.residual_norm, 1e5, 1e-6); // the best residual is reported
}

TEST(EquilibriumSolver, SaturatingRestoringForceThatCannotHoldIsReported) {
    // Restoring force that saturates at 1e5 N (tanh) against a 2e5 N load: the residual falls
    // monotonically as the vessel drifts away, so the solver must stop at max_offset.
    const StaticForceModel model = [](const Vec6& x) {
        StaticEvaluation e;
        e.force[0] = 2e5 - 1e5 * std::tanh(x[0] / 50.0);
        e.d_pose(0, 0) = -1e5 / 50.0 / std::pow(std::cosh(x[0] / 50.0), 2);
        e.force[1] = -1e4 * x[1];
        e.d_pose(1, 1) = -1e4;
        e.force[5] = -1e6 * x[5];
        e.d_pose(5, 5) = -1e6;
        return e;
    };
    EquilibriumOptions options;
    options.max_offset = 1000.0;
    const auto r = solve_equilibrium(model, Vec6::Zero(), DofModel::planar(), options);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.message.find("no equilibrium"), std::string::npos) << r.message;
}

TEST(EquilibriumSolver, InitialPoseThatCannotBeEvaluatedIsInvalidInput) {
    const StaticForceModel model = [](const Vec6&) {
        StaticEvaluation e;
        e.ok = false;
        e.message = "line 1: no solution";
        return e;
    };
    const auto r = solve_equilibrium(model, Vec6::Zero(), DofModel::planar());
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("line 1: no solution"), std::string::npos) << r.message;
}

TEST(EquilibriumSolver, AStartAtTheEquilibriumConvergesAtOnce) {
    const auto r =
        solve_equilibrium(linear(spread_stiffness(), Vec6::Zero()), Vec6::Zero(), DofModel::full());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.iterations, 1);
    EXPECT_EQ(r.residual_norm, 0.0);
}

} // namespace
} // namespace hawser::mooring
