// Thrusters and automatic thruster assistance (theory.md 2.6.4, docs/theory/thrusters.md):
// manual thrusters, the ATA demand (2.93), allocation (2.94)-(2.97) and saturation with and
// without heading priority, the derivatives for the equilibrium solver, and the example deck.

#include <cmath>
#include <numbers>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/thrusters.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;
using test::throws_input_error;
constexpr double pi = std::numbers::pi;

double deg(double d) {
    return d * pi / 180.0;
}

Thruster thruster(int number,
                  double x1,
                  double x2,
                  double direction_deg,
                  ThrusterKind kind,
                  double capacity_kN,
                  ThrusterControl control = ThrusterControl::automatic,
                  double force_kN = 0.0) {
    Thruster t;
    t.number = number;
    t.position = Vec2(x1, x2);
    t.direction = deg(direction_deg);
    t.kind = kind;
    t.capacity = capacity_kN * units::kN;
    t.control = control;
    t.force = force_kN * units::kN;
    return t;
}

constexpr auto fixed = ThrusterKind::fixed;
constexpr auto azimuth = ThrusterKind::azimuth;
constexpr std::array<bool, 3> all_three{true, true, true};

/// Five fixed thrusters: two bow tunnels, a stern tunnel, two main propellers aft.
ThrusterSystem fixed_set() {
    ThrusterSystem s;
    s.thrusters = {thruster(1, 80.0, 0.0, 90.0, fixed, 400.0),
                   thruster(2, 72.0, 0.0, 90.0, fixed, 300.0),
                   thruster(3, -75.0, 0.0, 90.0, fixed, 400.0),
                   thruster(4, -90.0, -8.0, 0.0, fixed, 900.0),
                   thruster(5, -90.0, 8.0, 0.0, fixed, 900.0)};
    return s;
}
/// Four azimuth thrusters at the corners of a semisubmersible.
ThrusterSystem azimuth_set() {
    ThrusterSystem s;
    s.thrusters = {thruster(1, -45.0, -33.0, 0.0, azimuth, 600.0),
                   thruster(2, -45.0, 33.0, 0.0, azimuth, 600.0),
                   thruster(3, 45.0, -33.0, 0.0, azimuth, 500.0),
                   thruster(4, 45.0, 33.0, 0.0, azimuth, 500.0)};
    return s;
}
/// Two azimuths aft, one fixed bow tunnel, one fixed thruster at 30 degrees, one manual.
ThrusterSystem mixed_set() {
    ThrusterSystem s;
    s.thrusters = {thruster(1, -80.0, -10.0, 0.0, azimuth, 800.0),
                   thruster(2, -80.0, 10.0, 0.0, azimuth, 800.0),
                   thruster(3, 85.0, 0.0, 90.0, fixed, 350.0),
                   thruster(4, 60.0, 5.0, 30.0, fixed, 250.0),
                   thruster(5, 0.0, 0.0, 45.0, fixed, 100.0, ThrusterControl::manual, 80.0)};
    return s;
}

/// The allocation matrix and the thrust vector T in the order of (2.94), built by the test
/// from the thruster outputs (azimuth: components along x1 and x2; fixed: signed along TDIR).
struct Allocated {
    Eigen::MatrixXd A;
    Eigen::VectorXd T, capacity;
};
Allocated allocated(const ThrusterSystem& system, const AllocationResult& r) {
    std::vector<Vec3> columns;
    std::vector<double> T, cap;
    std::size_t k = 0;
    for (const Thruster& t : system.thrusters) {
        if (t.control != ThrusterControl::automatic) continue;
        const ThrusterOutput& out = r.thrusters.at(k++);
        const auto column = [&](const Vec2& e) {
            return Vec3(e.x(), e.y(), t.position.x() * e.y() - t.position.y() * e.x());
        };
        if (t.kind == azimuth) {
            columns.push_back(column(Vec2::UnitX()));
            columns.push_back(column(Vec2::UnitY()));
            T.push_back(out.force_vector.x());
            T.push_back(out.force_vector.y());
            cap.push_back(t.capacity);
            cap.push_back(t.capacity);
        } else {
            const Vec2 e(std::cos(t.direction), std::sin(t.direction));
            columns.push_back(column(e));
            T.push_back(out.force_vector.dot(e));
            cap.push_back(t.capacity);
        }
    }
    Allocated a;
    a.A.resize(3, static_cast<Eigen::Index>(columns.size()));
    a.T.resize(a.A.cols());
    a.capacity.resize(a.A.cols());
    for (Eigen::Index j = 0; j < a.A.cols(); ++j) {
        a.A.col(j) = columns[static_cast<std::size_t>(j)];
        a.T(j) = T[static_cast<std::size_t>(j)];
        a.capacity(j) = cap[static_cast<std::size_t>(j)];
    }
    return a;
}

/// |a - b| with the moment divided by the length L: one norm for forces and moments [N].
double scaled_distance(const Vec3& a, const Vec3& b, double L) {
    Vec3 d = a - b;
    d(2) /= L;
    return d.norm();
}
double scaled_norm(const Vec3& a, double L) {
    return scaled_distance(a, Vec3::Zero(), L);
}

struct NamedSet {
    std::string name;
    ThrusterSystem system;
};
void PrintTo(const NamedSet& set, std::ostream* os) {
    *os << set.name;
}
class FeasibleAllocation : public ::testing::TestWithParam<NamedSet> {};

TEST_P(FeasibleAllocation, ReproducesTheDemandExactly) {
    const ThrusterSystem& system = GetParam().system;
    for (const Vec3& F : {Vec3(2.0e5, 0.0, 0.0),
                          Vec3(0.0, -1.5e5, 0.0),
                          Vec3(0.0, 0.0, 8.0e6),
                          Vec3(1.2e5, -8.0e4, -5.0e6),
                          Vec3(-3.0e5, 1.0e5, 2.0e6)}) {
        const AllocationResult r = allocate_thrust(system, F, all_three, true);
        ASSERT_EQ(r.status, AllocationStatus::minimum_norm) << r.message;
        ASSERT_FALSE(r.saturated) << r.message;
        EXPECT_EQ(r.rank, 3);
        // Exact in exact arithmetic; 1e-9 allows the SVD's rounding (cond(A W^1/2) ~ 10).
        EXPECT_LE(scaled_distance(r.delivered, F, r.length_scale),
                  1e-9 * scaled_norm(F, r.length_scale))
            << r.message;
        // The thrusters' own resultant is the delivered force (a second path to A T).
        EXPECT_LE(scaled_distance(planar_resultant(r.thrusters), F, r.length_scale),
                  1e-9 * scaled_norm(F, r.length_scale));
        const Allocated a = allocated(system, r);
        EXPECT_LE(scaled_distance(a.A * a.T, F, r.length_scale),
                  1e-9 * scaled_norm(F, r.length_scale));
        EXPECT_LE(r.max_utilisation(), 1.0);
    }
}

TEST_P(FeasibleAllocation, IsTheWeightedMinimumNorm) {
    const ThrusterSystem& system = GetParam().system;
    const Vec3 F(1.2e5, -8.0e4, -5.0e6);
    const AllocationResult r = allocate_thrust(system, F, all_three, true);
    const Allocated a = allocated(system, r);
    const Eigen::VectorXd w_inv = a.capacity.array().square().inverse();
    const auto J = [&](const Eigen::VectorXd& T) { return T.dot(w_inv.asDiagonal() * T); };
    const Eigen::MatrixXd null_space = Eigen::FullPivLU<Eigen::MatrixXd>(a.A).kernel();
    ASSERT_EQ(null_space.cols(), a.A.cols() - 3);
    for (Eigen::Index j = 0; j < null_space.cols(); ++j) {
        const Eigen::VectorXd z = null_space.col(j).normalized() * 1.0e3; // 1 kN perturbation
        // A T is unchanged along the null space, and J grows in both directions.
        EXPECT_LE(scaled_distance(a.A * (a.T + z), F, r.length_scale),
                  1e-9 * scaled_norm(F, r.length_scale));
        EXPECT_GT(J(a.T + z), J(a.T));
        EXPECT_GT(J(a.T - z), J(a.T));
        // Stationarity: z^T W^-1 T = 0 (relative to |z| |W^-1 T|; rounding of the SVD).
        const Eigen::VectorXd g = w_inv.asDiagonal() * a.T;
        EXPECT_LE(std::abs(z.dot(g)), 1e-9 * z.norm() * g.norm());
    }
}

INSTANTIATE_TEST_SUITE_P(Thrusters,
                         FeasibleAllocation,
                         ::testing::Values(NamedSet{"fixed", fixed_set()},
                                           NamedSet{"azimuth", azimuth_set()},
                                           NamedSet{"mixed", mixed_set()}),
                         [](const auto& p) { return p.param.name; });

TEST(ThrustAllocation, ThreeIndependentThrustersByHand) {
    // Stern tunnel at x1 = -40 m, bow tunnel at +40 m (both to starboard), main propeller at the
    // origin. Columns (0, 1, -40), (0, 1, 40), (1, 0, 0):
    //   T3 = F1; T1 + T2 = F2; 40 (T2 - T1) = M3.
    ThrusterSystem s;
    s.thrusters = {thruster(1, -40.0, 0.0, 90.0, fixed, 200.0),
                   thruster(2, 40.0, 0.0, 90.0, fixed, 200.0),
                   thruster(3, 0.0, 0.0, 0.0, fixed, 500.0)};
    const AllocationResult r = allocate_thrust(s, Vec3(1.0e5, 6.0e4, 1.2e6), all_three, true);
    ASSERT_EQ(r.status, AllocationStatus::direct) << r.message;
    // T2 - T1 = 3e4, T1 + T2 = 6e4 -> T1 = 1.5e4, T2 = 4.5e4, T3 = 1e5. LU of a 3x3: ~1e-16.
    EXPECT_TRUE(is_close(r.thrusters[0].force, 1.5e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.thrusters[1].force, 4.5e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.thrusters[2].force, 1.0e5, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.thrusters[0].direction, deg(90.0), 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.thrusters[0].utilisation, 0.075, 1e-12, 0.0)); // 15 of 200 kN
    EXPECT_TRUE(is_close(r.thrusters[2].direction, 0.0, 0.0, 1e-15));

    // M3 = -4e6: T2 - T1 = -1e5 -> T1 = 8e4, T2 = -2e4: the bow tunnel reverses (to port).
    const AllocationResult rev = allocate_thrust(s, Vec3(1.0e5, 6.0e4, -4.0e6), all_three, true);
    EXPECT_TRUE(is_close(rev.thrusters[0].force, 8.0e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(rev.thrusters[1].force, 2.0e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(rev.thrusters[1].direction, deg(-90.0), 1e-12, 0.0));
    EXPECT_TRUE(is_close(rev.thrusters[1].force_vector.y(), -2.0e4, 1e-12, 0.0));
}

TEST(ThrustAllocation, HeadingPriorityKeepsTheMomentAndScalesSurgeAndSway) {
    const ThrusterSystem s = azimuth_set();
    const Vec3 F(2.5e6, 1.0e6, 3.0e7); // well beyond the 2200 kN of the four units
    const AllocationResult r = allocate_thrust(s, F, all_three, true);
    ASSERT_TRUE(r.saturated);
    ASSERT_EQ(r.saturation, SaturationStep::force_scaled) << r.message;
    EXPECT_EQ(r.t, 1.0);
    EXPECT_GT(r.s, 0.0);
    EXPECT_LT(r.s, 1.0);
    // The moment as demanded; surge and sway by the same factor s (rounding of the SVD).
    EXPECT_TRUE(is_close(r.delivered(2), F(2), 1e-9, 0.0));
    EXPECT_TRUE(is_close(r.delivered(0), r.s * F(0), 1e-9, 0.0));
    EXPECT_TRUE(is_close(r.delivered(1), r.s * F(1), 1e-9, 0.0));
    // s is the largest feasible: the limiting unit sits at its capacity.
    EXPECT_TRUE(is_close(r.max_utilisation(), 1.0, 1e-12, 0.0));
    EXPECT_LE(r.max_utilisation(), 1.0 + 1e-12); // capacity_tolerance
}

TEST(ThrustAllocation, HeadingPriorityScalesTheMomentWhenItAloneIsTooLarge) {
    const ThrusterSystem s = azimuth_set();
    // The four units give at most 4 x ~55 m x 550 kN ~ 1.2e8 N m; ask for twice that.
    const Vec3 F(2.0e5, 1.0e5, 2.5e8);
    const AllocationResult r = allocate_thrust(s, F, all_three, true);
    ASSERT_EQ(r.saturation, SaturationStep::moment_scaled) << r.message;
    EXPECT_EQ(r.s, 0.0);
    EXPECT_LT(r.t, 1.0);
    // F_h dropped, the moment reduced by t (absolute tolerance: 1e-9 of the 2.5e8 N m scale).
    EXPECT_TRUE(is_close(r.delivered(0), 0.0, 0.0, 1e-9 * F(2) / r.length_scale));
    EXPECT_TRUE(is_close(r.delivered(1), 0.0, 0.0, 1e-9 * F(2) / r.length_scale));
    EXPECT_TRUE(is_close(r.delivered(2), r.t * F(2), 1e-9, 0.0));
    EXPECT_TRUE(is_close(r.max_utilisation(), 1.0, 1e-12, 0.0));
}

TEST(ThrustAllocation, WithoutHeadingPriorityTheForceKeepsItsDirection) {
    const ThrusterSystem s = azimuth_set();
    const Vec3 F(2.5e6, 1.0e6, 3.0e7);
    const AllocationResult r = allocate_thrust(s, F, all_three, false);
    ASSERT_EQ(r.saturation, SaturationStep::common_factor) << r.message;
    EXPECT_EQ(r.s, r.t);
    EXPECT_LT(r.s, 1.0);
    for (Eigen::Index i = 0; i < 3; ++i) // one factor for all three (rounding of the SVD)
        EXPECT_TRUE(is_close(r.delivered(i), r.s * F(i), 1e-9, 0.0)) << i;
    EXPECT_TRUE(is_close(r.max_utilisation(), 1.0, 1e-12, 0.0));
    // The moment is reduced too, unlike with heading priority.
    EXPECT_LT(r.delivered(2), F(2));
}

TEST(ThrustAllocation, UtilisationNeverExceedsOneAfterSaturation) {
    for (const ThrusterSystem& s : {fixed_set(), azimuth_set(), mixed_set()}) {
        for (int k = 0; k < 24; ++k) {
            const double a = deg(15.0 * k);
            const Vec3 F(4.0e6 * std::cos(a), 3.0e6 * std::sin(a), 2.0e8 * std::sin(2.7 * a));
            for (const bool priority : {true, false}) {
                const AllocationResult r = allocate_thrust(s, F, all_three, priority);
                ASSERT_TRUE(r.saturated) << r.message;
                // capacity_tolerance (1e-12) plus the rounding of the closed-form root.
                EXPECT_LE(r.max_utilisation(), 1.0 + 1e-12) << r.message;
                EXPECT_GT(r.max_utilisation(), 1.0 - 1e-12) << r.message;
            }
        }
    }
}

TEST(ThrustAllocation, MaskRemovesComponentsFromTheAllocation) {
    const ThrusterSystem s = mixed_set();
    const Vec3 F(2.0e5, -1.0e5, 7.0e6);
    const AllocationResult r = allocate_thrust(s, F, {true, true, false}, true);
    ASSERT_EQ(r.status, AllocationStatus::minimum_norm) << r.message;
    EXPECT_EQ(r.controlled, 2);
    EXPECT_EQ(r.demand(2), 0.0);
    // Surge and sway as demanded (SVD rounding); the yaw row is free, not held at zero.
    EXPECT_TRUE(is_close(r.delivered(0), F(0), 1e-9, 0.0));
    EXPECT_TRUE(is_close(r.delivered(1), F(1), 1e-9, 0.0));
    // The same as minimum norm over the two rows, written out: T = W A2^T (A2 W A2^T)^-1 F2.
    const Allocated a = allocated(s, r);
    const Eigen::MatrixXd A2 = a.A.topRows(2);
    const Eigen::VectorXd W = a.capacity.array().square();
    const Eigen::MatrixXd AW = A2 * W.asDiagonal();
    const Eigen::VectorXd T = W.asDiagonal() * A2.transpose() *
                              (AW * A2.transpose()).ldlt().solve(Eigen::Vector2d(F(0), F(1)));
    EXPECT_LE((a.T - T).norm(), 1e-9 * T.norm()); // two ways of rounding
    EXPECT_TRUE(is_close(r.delivered(2), (a.A * T)(2), 1e-9, 0.0));
    EXPECT_GT(std::abs(r.delivered(2)), 1.0e5); // a real side effect in yaw

    // Heading control only (manual 2.6.4.5): one stern tunnel, 1 DOF for 1 component.
    ThrusterSystem stern;
    stern.thrusters = {thruster(1, -100.0, 0.0, 90.0, fixed, 300.0)};
    const AllocationResult h =
        allocate_thrust(stern, Vec3(1.0e5, 1.0e5, 5.0e6), {false, false, true}, true);
    ASSERT_EQ(h.status, AllocationStatus::direct) << h.message;
    // Moment of a starboard force at x1 = -100 m is -100 T: T = -5e4 N (to port), sway -5e4.
    EXPECT_TRUE(is_close(h.thrusters[0].force_vector.y(), -5.0e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(h.delivered(1), -5.0e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(h.delivered(2), 5.0e6, 1e-12, 0.0));
    EXPECT_TRUE(is_close(h.delivered(0), 0.0, 0.0, 1e-9)); // cos(90 deg) = 6e-17 of 5e4 N

    const AllocationResult none = allocate_thrust(s, F, {false, false, false}, true);
    EXPECT_EQ(none.status, AllocationStatus::no_demand);
    EXPECT_EQ(none.delivered, Vec3::Zero());
}

TEST(ThrustAllocation, ThrustersInLineGiveLeastSquaresWithAStatus) {
    // Three surge propellers on the centre line: A has rank 1 (surge only).
    ThrusterSystem s;
    s.thrusters = {thruster(1, -50.0, 0.0, 0.0, fixed, 500.0),
                   thruster(2, 0.0, 0.0, 0.0, fixed, 500.0),
                   thruster(3, 50.0, 0.0, 0.0, fixed, 500.0)};
    const Vec3 F(3.0e5, 1.0e5, 2.0e6);
    const AllocationResult r = allocate_thrust(s, F, all_three, true);
    EXPECT_EQ(r.status, AllocationStatus::least_squares);
    EXPECT_EQ(r.rank, 1);
    EXPECT_NE(r.message.find("least_squares"), std::string::npos) << r.message;
    // Surge delivered, equally shared (equal weights); sway and yaw out of reach.
    EXPECT_TRUE(is_close(r.delivered(0), F(0), 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.thrusters[0].force, 1.0e5, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.delivered(1), 0.0, 0.0, 1e-6));
    EXPECT_TRUE(is_close(r.delivered(2), 0.0, 0.0, 1e-4));
    // Residual: sway 1e5 N and yaw 2e6 N m over L = 50 m -> sqrt(1e10 + 1.6e9).
    EXPECT_TRUE(is_close(r.residual, std::sqrt(1.0e10 + 1.6e9), 1e-12, 0.0));

    // Fewer DOFs than components: two tunnels for three components; the fit satisfies the
    // normal equations of the scaled residual.
    ThrusterSystem two;
    two.thrusters = {thruster(1, -40.0, 0.0, 90.0, fixed, 200.0),
                     thruster(2, 40.0, 0.0, 90.0, fixed, 200.0)};
    const AllocationResult f = allocate_thrust(two, Vec3(1.0e5, 6.0e4, 1.2e6), all_three, true);
    EXPECT_EQ(f.status, AllocationStatus::least_squares);
    EXPECT_EQ(f.rank, 2);
    EXPECT_TRUE(is_close(f.delivered(1), 6.0e4, 1e-12, 0.0));
    EXPECT_TRUE(is_close(f.delivered(2), 1.2e6, 1e-12, 0.0));
    EXPECT_TRUE(is_close(f.residual, 1.0e5, 1e-12, 0.0)); // surge out of reach
}

TEST(ManualThrusters, ForceAndDirectionAsGivenCappedAtCapacity) {
    ThrusterSystem s;
    s.thrusters = {thruster(1, 45.0, 33.0, 90.0, azimuth, 600.0, ThrusterControl::manual, 100.0),
                   thruster(2, -30.0, -10.0, 30.0, fixed, 250.0, ThrusterControl::manual, 400.0),
                   thruster(3, 0.0, 0.0, 0.0, fixed, 250.0, ThrusterControl::automatic, 100.0)};
    const ManualThrust m = manual_thrust(s);
    ASSERT_EQ(m.thrusters.size(), 2U); // the ATA one is not manual
    EXPECT_FALSE(m.thrusters[0].limited);
    EXPECT_TRUE(m.thrusters[1].limited);
    EXPECT_TRUE(m.capped);
    EXPECT_TRUE(is_close(m.thrusters[1].force, 2.5e5, 1e-15, 0.0));
    EXPECT_TRUE(is_close(m.thrusters[1].utilisation, 1.0, 1e-15, 0.0));
    // 100 kN to starboard at (45, 33): moment 45 x 1e5; 250 kN at 30 deg at (-30, -10).
    const double f1 = 2.5e5 * std::cos(deg(30.0)), f2 = 2.5e5 * std::sin(deg(30.0));
    EXPECT_TRUE(is_close(m.resultant(0), f1, 1e-12, 1e-9)); // cos(90 deg) = 6e-17 of 1e5
    EXPECT_TRUE(is_close(m.resultant(1), 1.0e5 + f2, 1e-12, 0.0));
    EXPECT_TRUE(is_close(m.resultant(2), 45.0 * 1.0e5 + (-30.0 * f2 + 10.0 * f1), 1e-12, 0.0));
}

ThrusterAssistance assistance() {
    ThrusterAssistance a;
    a.position_gain << 6.0e4, 2.0e3, 0.0, 2.0e3, 6.0e4, 1.5e5, 0.0, 1.5e5, 2.0e8;
    a.velocity_gain << 1.5e6, 0.0, 1.0e4, 0.0, 1.5e6, 3.75e6, 2.0e4, 3.75e6, 3.0e9;
    a.target = Vec2(10.0, -5.0);
    a.target_heading = deg(30.0);
    a.reference_point = Vec2(12.0, -4.0);
    a.constant_force = Vec3(5.0e4, -2.0e4, 1.0e6);
    return a;
}

TEST(AtaDemand, ErrorOfTheReferencePointInVesselAxes) {
    const ThrusterAssistance a = assistance();
    Vec6 pose = Vec6::Zero();
    pose << 13.0, -1.0, 0.0, 0.0, 0.0, deg(120.0);
    const AtaDemand d = ata_demand(a, pose, Vec6::Zero());
    // Heading 120 deg: x1 points ESE (cos 120, sin 120). Origin error (3, 4) north/east is
    // (3 c + 4 s, -3 s + 4 c) = (1.9641, -4.5981) in vessel axes, plus r_P = (12, -4).
    const double c = std::cos(deg(120.0)), s = std::sin(deg(120.0));
    EXPECT_TRUE(is_close(d.error(0), 3.0 * c + 4.0 * s + 12.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(d.error(1), -3.0 * s + 4.0 * c - 4.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(d.error(2), deg(90.0), 1e-14, 0.0));
    // The reference point's global position minus the target, turned into vessel axes.
    const Vec2 P(13.0 + c * 12.0 - s * (-4.0), -1.0 + s * 12.0 + c * (-4.0));
    const Vec2 e = P - a.target;
    EXPECT_TRUE(is_close(d.error(0), c * e.x() + s * e.y(), 1e-13, 0.0));
    EXPECT_TRUE(is_close(d.error(1), -s * e.x() + c * e.y(), 1e-13, 0.0));
    const Vec3 expected = -a.position_gain * d.error + a.constant_force;
    for (Eigen::Index i = 0; i < 3; ++i)
        EXPECT_TRUE(is_close(d.demand(i), expected(i), 1e-14, 0.0)) << i;
}

TEST(AtaDemand, HeadingErrorIsWrappedIntoMinusPiPi) {
    ThrusterAssistance a = assistance();
    const auto error_at = [&](double heading, double target) {
        a.target_heading = target;
        Vec6 pose = Vec6::Zero();
        pose(5) = heading;
        return ata_demand(a, pose, Vec6::Zero()).error(2);
    };
    // 10 deg against a target of 350 deg: +20 deg, not -340 (rounding of 2 pi multiples).
    EXPECT_TRUE(is_close(error_at(deg(10.0), deg(350.0)), deg(20.0), 1e-13, 0.0));
    EXPECT_TRUE(is_close(error_at(deg(350.0), deg(10.0)), deg(-20.0), 1e-13, 0.0));
    // Just past +pi goes to just above -pi; -pi itself maps to +pi (the interval is (-pi, pi]).
    EXPECT_TRUE(is_close(error_at(pi + 0.01, 0.0), -pi + 0.01, 1e-13, 0.0));
    EXPECT_TRUE(is_close(error_at(pi - 0.01, 0.0), pi - 0.01, 1e-13, 0.0));
    EXPECT_EQ(error_at(-pi, 0.0), pi);
    EXPECT_EQ(error_at(pi, 0.0), pi);
    EXPECT_TRUE(is_close(error_at(5.0 * pi + 0.2, 0.0), -pi + 0.2, 1e-12, 0.0));
}

TEST(AtaDemand, MaskZeroesComponents) {
    ThrusterAssistance a = assistance();
    Vec6 pose = Vec6::Zero();
    pose << 13.0, -1.0, 0.0, 0.0, 0.0, deg(40.0);
    Vec6 velocity = Vec6::Zero();
    velocity << 0.3, -0.2, 0.0, 0.0, 0.0, 0.01;
    const AtaDemand full = ata_demand(a, pose, velocity);
    a.mask = {false, true, false};
    const AtaDemand masked = ata_demand(a, pose, velocity);
    EXPECT_EQ(masked.demand(0), 0.0);
    EXPECT_EQ(masked.demand(2), 0.0);
    EXPECT_EQ(masked.demand(1), full.demand(1)); // the heading error still feeds sway via G_P
    EXPECT_EQ(masked.unmasked, full.unmasked);
}

TEST(Ata, WithoutThrustersTheDemandIsDelivered) {
    const ThrusterAssistance a = assistance();
    Vec6 pose = Vec6::Zero();
    pose << 13.0, -1.0, 0.0, 0.1, -0.05, deg(40.0);
    Vec6 velocity = Vec6::Zero();
    velocity << 0.3, -0.2, 0.0, 0.0, 0.0, 0.01;
    const AtaResult r = automatic_thrust(a, nullptr, pose, velocity);
    EXPECT_EQ(r.allocation.status, AllocationStatus::unlimited);
    EXPECT_FALSE(r.allocation.saturated);
    EXPECT_EQ(r.delivered, r.demand.demand);
    EXPECT_TRUE(r.allocation.thrusters.empty());
    // d delivered / d velocity = -G_V on the planar rows and columns.
    EXPECT_EQ(r.d_velocity(0, 0), -a.velocity_gain(0, 0));
    EXPECT_EQ(r.d_velocity(5, 1), -a.velocity_gain(2, 1));
    EXPECT_EQ(r.d_velocity(2, 2), 0.0);
}

/// Central differences of the delivered ATA force in one pose or velocity component.
Vec3 difference(const ThrusterAssistance& a,
                const ThrusterSystem* s,
                Vec6 pose,
                Vec6 velocity,
                bool of_pose,
                Eigen::Index j,
                double h) {
    Vec6& x = of_pose ? pose : velocity;
    const double x0 = x(j);
    x(j) = x0 + h;
    const Vec3 plus = automatic_thrust(a, s, pose, velocity).delivered;
    x(j) = x0 - h;
    const Vec3 minus = automatic_thrust(a, s, pose, velocity).delivered;
    return (plus - minus) / (2.0 * h);
}

/// Checks d_pose and d_velocity of the ATA against central differences.
void expect_derivatives_match(const ThrusterAssistance& a,
                              const ThrusterSystem* s,
                              const Vec6& pose,
                              const Vec6& velocity) {
    const AtaResult r = automatic_thrust(a, s, pose, velocity);
    constexpr std::array<Eigen::Index, 3> planar_rows = {0, 1, 5};
    for (Eigen::Index j = 0; j < 6; ++j) {
        // Steps: 1e-4 m and 1e-6 rad, 1e-6 m/s and 1e-8 rad/s; the map is piecewise linear in
        // the demand and trigonometric in the heading, so truncation is ~h^2 and rounding
        // ~1e-16 |F| / h: 1e-6 relative with 1 N (N m per m for the moment) absolute is ample.
        const bool angle = j >= 3;
        const Vec3 fd_pose = difference(a, s, pose, velocity, true, j, angle ? 1e-6 : 1e-4);
        const Vec3 fd_velocity = difference(a, s, pose, velocity, false, j, angle ? 1e-8 : 1e-6);
        for (std::size_t i = 0; i < 3; ++i) {
            const Eigen::Index row = planar_rows[i];
            const auto k = static_cast<Eigen::Index>(i);
            const double moment_scale = i == 2 ? 100.0 : 1.0;
            EXPECT_TRUE(is_close(r.d_pose(row, j), fd_pose(k), 1e-6, moment_scale))
                << "pose " << row << "," << j << " " << r.allocation.message;
            EXPECT_TRUE(is_close(r.d_velocity(row, j), fd_velocity(k), 1e-6, 100.0 * moment_scale))
                << "velocity " << row << "," << j << " " << r.allocation.message;
        }
    }
    for (const Eigen::Index i : {2, 3, 4}) {
        EXPECT_EQ(r.d_pose.row(i).norm(), 0.0);
        EXPECT_EQ(r.d_velocity.row(i).norm(), 0.0);
    }
}

TEST(AtaDerivatives, MatchFiniteDifferencesUnsaturated) {
    const ThrusterAssistance a = assistance();
    const ThrusterSystem s = mixed_set();
    Vec6 pose = Vec6::Zero();
    pose << 11.0, -4.0, 0.0, 0.02, -0.01, deg(32.0);
    Vec6 velocity = Vec6::Zero();
    velocity << 0.02, -0.03, 0.0, 0.0, 0.0, 0.0004;
    const AtaResult r = automatic_thrust(a, &s, pose, velocity);
    ASSERT_FALSE(r.allocation.saturated) << r.allocation.message;
    EXPECT_TRUE(r.derivatives_exact);
    expect_derivatives_match(a, &s, pose, velocity);
    expect_derivatives_match(a, nullptr, pose, velocity);
    ThrusterAssistance masked = a;
    masked.mask = {true, false, true};
    expect_derivatives_match(masked, &s, pose, velocity);
}

TEST(AtaDerivatives, FollowTheActiveBranchWhenSaturated) {
    const ThrusterSystem s = azimuth_set();
    Vec6 velocity = Vec6::Zero();
    velocity << 0.1, -0.05, 0.0, 0.0, 0.0, 0.001;
    struct Case {
        bool priority;
        Vec6 pose;
        SaturationStep step;
    };
    Vec6 far = Vec6::Zero(), turned = Vec6::Zero();
    far << 40.0, -25.0, 0.0, 0.0, 0.0, deg(33.0);    // 2 MN of surge/sway demand
    turned << 11.0, -4.0, 0.0, 0.0, 0.0, deg(100.0); // 2.4e8 N m of yaw demand
    for (const Case& c : {Case{true, far, SaturationStep::force_scaled},
                          Case{true, turned, SaturationStep::moment_scaled},
                          Case{false, far, SaturationStep::common_factor}}) {
        ThrusterAssistance a = assistance();
        a.heading_priority = c.priority;
        const AtaResult r = automatic_thrust(a, &s, c.pose, velocity);
        ASSERT_EQ(r.allocation.saturation, c.step) << r.allocation.message;
        EXPECT_FALSE(r.derivatives_exact);
        expect_derivatives_match(a, &s, c.pose, velocity);
    }
}

TEST(ThrustForces, ManualPlusAtaAndTheSwitch) {
    const ThrusterAssistance a = assistance();
    const ThrusterSystem s = mixed_set();
    Vec6 pose = Vec6::Zero();
    pose << 11.0, -4.0, 0.0, 0.0, 0.0, deg(32.0);
    const ThrustForces on = thrust_forces(&s, &a, pose, Vec6::Zero());
    const ThrustForces off =
        thrust_forces(&s, &a, pose, Vec6::Zero(), {.ata_on = false, .allocation = {}});
    ASSERT_TRUE(on.ata_active);
    EXPECT_FALSE(off.ata_active);
    // Off: the manual thruster only (80 kN at 45 deg at the origin), no derivatives.
    const double f = 8.0e4 / std::sqrt(2.0);
    EXPECT_TRUE(is_close(off.force(0), f, 1e-12, 0.0));
    EXPECT_TRUE(is_close(off.force(1), f, 1e-12, 0.0));
    EXPECT_TRUE(is_close(off.force(5), 0.0, 0.0, 1e-9));
    EXPECT_EQ(off.d_pose, Mat6::Zero());
    for (const Eigen::Index i : {0, 1, 5}) { // sums are exact to rounding
        const Eigen::Index k = i == 5 ? 2 : i;
        EXPECT_TRUE(is_close(on.force(i), off.force(i) + on.ata.delivered(k), 1e-14, 1e-6));
    }
    EXPECT_EQ(on.d_pose, on.ata.d_pose);
    const ThrustForces none = thrust_forces(&s, nullptr, pose, Vec6::Zero());
    EXPECT_EQ(none.force, off.force); // no ATA data: the ATA thrusters give nothing
}

// The plan-based allocation against the wrapper, which builds the plan and applies it at every
// call. Both run the same arithmetic on the same numbers, so they agree bit for bit in practice;
// the tolerance, 1e-14 relative with 1e-14 of the largest entry of the same vector or matrix as
// the absolute floor (for entries that round to about zero), only admits a compiler fusing or
// reordering the same few sums differently in the two inlined copies (a few ulps).
constexpr double same_rounding = 1e-14;

template <typename Matrix>
void expect_same(const Matrix& actual, const Matrix& expected, const std::string& what) {
    const double scale = expected.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < expected.size(); ++i) {
        EXPECT_TRUE(is_close(actual(i), expected(i), same_rounding, same_rounding * scale))
            << what << " entry " << i;
    }
}

void expect_same_allocation(const AllocationResult& actual, const AllocationResult& expected) {
    EXPECT_EQ(actual.status, expected.status);
    EXPECT_EQ(actual.saturation, expected.saturation);
    EXPECT_EQ(actual.saturated, expected.saturated);
    EXPECT_EQ(actual.controlled, expected.controlled);
    EXPECT_EQ(actual.dofs, expected.dofs);
    EXPECT_EQ(actual.rank, expected.rank);
    EXPECT_EQ(actual.message, expected.message);
    EXPECT_TRUE(is_close(actual.s, expected.s, same_rounding, same_rounding));
    EXPECT_TRUE(is_close(actual.t, expected.t, same_rounding, same_rounding));
    EXPECT_EQ(actual.length_scale, expected.length_scale);
    EXPECT_EQ(actual.demand, expected.demand); // masked, not computed
    expect_same(actual.delivered, expected.delivered, "delivered");
    expect_same(actual.d_delivered_d_demand, expected.d_delivered_d_demand, "d delivered");
    const double force_scale = scaled_norm(expected.demand, expected.length_scale);
    EXPECT_TRUE(
        is_close(actual.residual, expected.residual, same_rounding, same_rounding * force_scale));
    ASSERT_EQ(actual.thrusters.size(), expected.thrusters.size());
    for (std::size_t k = 0; k < expected.thrusters.size(); ++k) {
        const ThrusterOutput& a = actual.thrusters[k];
        const ThrusterOutput& e = expected.thrusters[k];
        EXPECT_EQ(a.number, e.number);
        EXPECT_EQ(a.kind, e.kind);
        EXPECT_EQ(a.control, e.control);
        EXPECT_EQ(a.position, e.position);
        EXPECT_EQ(a.limited, e.limited);
        const double capacity = e.utilisation > 0.0 ? e.force / e.utilisation : e.force;
        for (Eigen::Index i = 0; i < 2; ++i) {
            EXPECT_TRUE(is_close(
                a.force_vector(i), e.force_vector(i), same_rounding, same_rounding * capacity))
                << "thruster " << e.number;
        }
        EXPECT_TRUE(is_close(a.force, e.force, same_rounding, same_rounding * capacity));
        EXPECT_TRUE(is_close(a.direction, e.direction, same_rounding, same_rounding * pi));
        EXPECT_TRUE(is_close(a.utilisation, e.utilisation, same_rounding, same_rounding));
    }
}

TEST(AllocationPlan, OnePlanForManyDemandsEqualsTheWrapperInEveryCase) {
    // One plan per thruster set and mask, applied to every demand in turn: the plan does not
    // depend on the demand, and applying it leaves nothing behind for the next one.
    ThrusterSystem by_hand; // 3 DOFs for 3 components: direct
    by_hand.thrusters = {thruster(1, -40.0, 0.0, 90.0, fixed, 200.0),
                         thruster(2, 40.0, 0.0, 90.0, fixed, 200.0),
                         thruster(3, 0.0, 0.0, 0.0, fixed, 500.0)};
    ThrusterSystem in_line; // rank 1: least squares
    in_line.thrusters = {thruster(1, -50.0, 0.0, 0.0, fixed, 500.0),
                         thruster(2, 0.0, 0.0, 0.0, fixed, 500.0),
                         thruster(3, 50.0, 0.0, 0.0, fixed, 500.0)};
    ThrusterSystem two_tunnels; // 2 DOFs for 3 components: least squares
    two_tunnels.thrusters = {thruster(1, -40.0, 0.0, 90.0, fixed, 200.0),
                             thruster(2, 40.0, 0.0, 90.0, fixed, 200.0)};
    ThrusterSystem stern; // heading control only: direct
    stern.thrusters = {thruster(1, -100.0, 0.0, 90.0, fixed, 300.0)};
    struct Case {
        std::string name;
        ThrusterSystem system;
        std::array<bool, 3> mask;
    };
    const std::vector<Case> cases = {{"by_hand", by_hand, all_three},
                                     {"fixed", fixed_set(), all_three},
                                     {"azimuth", azimuth_set(), all_three},
                                     {"mixed", mixed_set(), all_three},
                                     {"mixed_surge_sway", mixed_set(), {true, true, false}},
                                     {"in_line", in_line, all_three},
                                     {"two_tunnels", two_tunnels, all_three},
                                     {"stern_yaw", stern, {false, false, true}},
                                     {"no_thrusters", ThrusterSystem{}, all_three},
                                     {"nothing_controlled", azimuth_set(), {false, false, false}}};
    // Feasible ones, the demands that saturate in the heading-priority steps 2 and 3 above, and
    // a ring of large ones.
    std::vector<Vec3> demands = {Vec3(1.0e5, 6.0e4, 1.2e6),
                                 Vec3(-3.0e5, 1.0e5, 2.0e6),
                                 Vec3(2.5e6, 1.0e6, 3.0e7),
                                 Vec3(2.0e5, 1.0e5, 2.5e8),
                                 Vec3::Zero()};
    for (int k = 0; k < 8; ++k) {
        const double a = deg(45.0 * k);
        demands.emplace_back(4.0e6 * std::cos(a), 3.0e6 * std::sin(a), 2.0e8 * std::sin(2.7 * a));
    }
    std::set<std::pair<AllocationStatus, SaturationStep>> met;
    for (const Case& c : cases) {
        const AllocationPlan plan = make_allocation_plan(c.system, c.mask);
        for (std::size_t k = 0; k < demands.size(); ++k) {
            for (const bool priority : {true, false}) {
                SCOPED_TRACE(c.name + ", demand " + std::to_string(k) +
                             (priority ? ", heading priority" : ", no priority"));
                const AllocationResult planned = allocate_thrust(plan, demands[k], priority);
                const AllocationResult fresh =
                    allocate_thrust(c.system, demands[k], c.mask, priority);
                expect_same_allocation(planned, fresh);
                met.emplace(planned.status, planned.saturation);
            }
        }
    }
    using enum AllocationStatus;
    using enum SaturationStep;
    for (const auto& expected : {std::pair{direct, none},
                                 std::pair{minimum_norm, none},
                                 std::pair{least_squares, none},
                                 std::pair{minimum_norm, force_scaled},
                                 std::pair{minimum_norm, moment_scaled},
                                 std::pair{minimum_norm, common_factor},
                                 std::pair{least_squares, common_factor},
                                 std::pair{unlimited, none},
                                 std::pair{no_demand, none}}) {
        EXPECT_EQ(met.count(expected), 1U)
            << to_string(expected.first) << " with " << to_string(expected.second) << " not met";
    }
}

TEST(AllocationPlan, HoldsTheLinearMapOfTheDemand) {
    // The mixed set under surge and sway: 2 azimuths (4 DOFs) and 2 fixed units, 6 DOFs.
    const AllocationPlan plan = make_allocation_plan(mixed_set(), {true, true, false});
    EXPECT_EQ(plan.status, AllocationStatus::minimum_norm);
    EXPECT_EQ(plan.controlled, 2);
    EXPECT_EQ(plan.dofs, 6);
    EXPECT_EQ(plan.rank, 2);
    ASSERT_EQ(plan.units.size(), 4U); // the manual thruster takes no part
    ASSERT_EQ(plan.P.rows(), 6);
    EXPECT_EQ(plan.P.col(planar::yaw).cwiseAbs().maxCoeff(), 0.0); // the masked column
    // A P is the identity on the controlled rows (SVD rounding, cond ~ 10, as above).
    const Mat3 AP = plan.A * plan.P;
    EXPECT_EQ(plan.AP, AP);
    for (Eigen::Index i = 0; i < 2; ++i) {
        for (Eigen::Index j = 0; j < 2; ++j)
            EXPECT_TRUE(is_close(plan.AP(i, j), i == j ? 1.0 : 0.0, 0.0, 1e-12)) << i << j;
    }
    // Each unit's map is its rows of P; a fixed unit's second row is zero.
    for (const AllocationUnit& u : plan.units) {
        EXPECT_TRUE(
            (u.map.topRows(u.columns).array() == plan.P.middleRows(u.first, u.columns).array())
                .all())
            << u.number;
        if (u.columns == 1) {
            EXPECT_EQ(u.map.row(1).cwiseAbs().maxCoeff(), 0.0) << u.number;
        }
    }
    EXPECT_EQ(plan.message.find("2 controlled component(s) (surge+sway), 6 thruster DOF(s)"), 0U)
        << plan.message;
}

TEST(AllocationPlan, AutomaticThrustWithAPlanEqualsWithout) {
    const ThrusterSystem s = azimuth_set();
    Vec6 velocity = Vec6::Zero();
    velocity << 0.1, -0.05, 0.0, 0.0, 0.0, 0.001;
    Vec6 near = Vec6::Zero(), far = Vec6::Zero(), turned = Vec6::Zero();
    near << 11.0, -4.0, 0.0, 0.0, 0.0, deg(32.0);    // unsaturated
    far << 40.0, -25.0, 0.0, 0.0, 0.0, deg(33.0);    // steps 2 / common factor
    turned << 11.0, -4.0, 0.0, 0.0, 0.0, deg(100.0); // step 3
    for (const bool priority : {true, false}) {
        ThrusterAssistance a = assistance();
        a.heading_priority = priority;
        const AllocationPlan plan = make_allocation_plan(s, a.mask);
        const AllocationPlan none = make_allocation_plan(ThrusterSystem{}, a.mask);
        for (const Vec6& pose : {near, far, turned}) {
            for (const bool with_thrusters : {true, false}) {
                const ThrusterSystem* thrusters = with_thrusters ? &s : nullptr;
                const AllocationPlan* p = with_thrusters ? &plan : &none;
                const AtaResult planned = automatic_thrust(a, thrusters, pose, velocity, {}, p);
                const AtaResult fresh = automatic_thrust(a, thrusters, pose, velocity);
                SCOPED_TRACE(fresh.allocation.message);
                expect_same_allocation(planned.allocation, fresh.allocation);
                EXPECT_EQ(planned.delivered, planned.allocation.delivered);
                expect_same(planned.d_pose, fresh.d_pose, "d_pose");
                expect_same(planned.d_velocity, fresh.d_velocity, "d_velocity");
                EXPECT_EQ(planned.derivatives_exact, fresh.derivatives_exact);
                // thrust_forces passes the plan on.
                const ThrustForces forces = thrust_forces(thrusters, &a, pose, velocity, {}, p);
                expect_same(forces.force, thrust_forces(thrusters, &a, pose, velocity).force, "F");
            }
        }
    }
}

TEST(AllocationPlan, APlanForAnotherMaskIsRejected) {
    const ThrusterSystem s = azimuth_set();
    const ThrusterAssistance a = assistance(); // all three components
    const AllocationPlan plan = make_allocation_plan(s, {true, true, false});
    EXPECT_TRUE(throws_input_error(
        [&] { (void)automatic_thrust(a, &s, Vec6::Zero(), Vec6::Zero(), {}, &plan); },
        "automatic_thrust(plan)",
        "mask 1 1 0"));
}

TEST(ExampleDeck, SemiThrustersAndAssistance) {
    const MooringSystem system =
        io::read_mooring_file(std::string(HAWSER_SOURCE_DIR) + "/examples/semi-400m/mooring.mim");
    ASSERT_TRUE(system.thrusters.has_value());
    ASSERT_TRUE(system.assistance.has_value());
    ASSERT_TRUE(system.vessel.has_value());
    const ThrusterSystem& thrusters = *system.thrusters;
    const ThrusterAssistance& ata = *system.assistance;

    // Manual: thruster 4, 100 kN to starboard at (45, 33) (azimuth set manually), and thruster
    // 5, a 50 kN tunnel to starboard at (0, -33): (0, 150 kN, 45 m x 100 kN).
    const ManualThrust manual = manual_thrust(thrusters);
    ASSERT_EQ(manual.thrusters.size(), 2U);
    EXPECT_TRUE(is_close(manual.resultant(0), 0.0, 0.0, 1e-9)); // cos(90 deg) of 1.5e5 N
    EXPECT_TRUE(is_close(manual.resultant(1), 1.5e5, 1e-14, 0.0));
    EXPECT_TRUE(is_close(manual.resultant(2), 4.5e6, 1e-14, 1e-6));

    // At the deck's position (12.5 N, 8 W, heading 20 deg = target heading), at rest.
    Vec6 pose = Vec6::Zero();
    pose << system.vessel->x1, system.vessel->x2, 0.0, 0.0, 0.0, system.vessel->heading;
    const AtaResult r = automatic_thrust(ata, &thrusters, pose, Vec6::Zero());
    // Written out from the deck's numbers (kN, m, deg), independently of the reader's units.
    const double c = std::cos(deg(20.0)), s = std::sin(deg(20.0));
    const double dx1 = c * 12.5 + s * -8.0 + 2.5, dx2 = -s * 12.5 + c * -8.0;
    const double F1 = (-(60.0 * dx1 + 2.0 * dx2) + 50.0) * 1.0e3;
    const double F2 = -(2.0 * dx1 + 60.0 * dx2) * 1.0e3; // heading error 0: no 150 kN/rad term
    EXPECT_TRUE(is_close(r.demand.error(2), 0.0, 0.0, 1e-15));
    EXPECT_TRUE(is_close(r.demand.demand(0), F1, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.demand.demand(1), F2, 1e-12, 0.0));
    EXPECT_EQ(r.demand.demand(2), 0.0); // MASK6 = 0
    // Three ATA azimuths (6 DOFs) for surge and sway: minimum norm, well within 3 x 600 kN.
    EXPECT_EQ(r.allocation.status, AllocationStatus::minimum_norm) << r.allocation.message;
    EXPECT_EQ(r.allocation.controlled, 2);
    EXPECT_EQ(r.allocation.dofs, 6);
    ASSERT_EQ(r.allocation.thrusters.size(), 3U);
    EXPECT_FALSE(r.allocation.saturated);
    EXPECT_TRUE(is_close(r.delivered(0), F1, 1e-9, 0.0)); // SVD rounding
    EXPECT_TRUE(is_close(r.delivered(1), F2, 1e-9, 0.0));
    EXPECT_LT(r.allocation.max_utilisation(), 1.0);
    expect_derivatives_match(ata, &thrusters, pose, Vec6::Zero());
}

} // namespace
} // namespace hawser::mooring
