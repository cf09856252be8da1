// The tension optimisation (mooring/optimisation.hpp): the LP's optimum checked by its KKT
// conditions with Clp's multipliers, the SLP against an exhaustive grid search, an infeasible and
// a degenerate case, the least-change step among non-unique minimax optima against a hand
// solution and a grid, and the least squares (T.6) against hand solutions, an azimuth thruster
// within its capacity polygon.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/constants.hpp"
#include "hawser/mooring/optimisation.hpp"
#include "hawser/mooring/thrusters.hpp"

namespace hawser::mooring {
namespace {

constexpr double kN = 1e3;

/// A column [e1, e2, r1 e2 - r2 e1] of a line at direction `deg` (vessel axes) from fairlead r.
Vec3 column_of(double deg, const Vec2& r = Vec2::Zero()) {
    return planar_of(r, unit_vector(deg * M_PI / 180.0));
}

/// A four-line spread with moment arms, one SLP-like linearisation (slopes != 1), an
/// environment force and bounds: a LP with an interior optimum.
MinimaxLp four_line_lp() {
    MinimaxLp lp;
    const std::vector<Vec3> cols = {column_of(45, {40, 30}),
                                    column_of(135, {-40, 30}),
                                    column_of(225, {-40, -30}),
                                    column_of(315, {40, -30})};
    lp.columns.resize(3, 4);
    for (int j = 0; j < 4; ++j)
        lp.columns.col(j) = cols[static_cast<std::size_t>(j)];
    lp.required = Vec3(-300 * kN, 150 * kN, 2000 * kN);
    lp.constant = Eigen::Vector4d(20 * kN, -10 * kN, 0.0, 5 * kN);
    lp.slope = Eigen::Vector4d(1.1, 0.9, 1.0, 1.05);
    lp.lower = Eigen::Vector4d::Constant(200 * kN);
    lp.upper = Eigen::Vector4d::Constant(3000 * kN);
    lp.force_scale = 3000 * kN;
    lp.length_scale = 50.0;
    return lp;
}

TEST(MinimaxLp, OptimumSatisfiesKktConditionsWithClpMultipliers) {
    const MinimaxLp lp = four_line_lp();
    const MinimaxLpResult r = solve_minimax_lp(lp);
    ASSERT_TRUE(r.ok()) << r.message;
    const Eigen::Index n = lp.columns.cols();
    // Clp works to lp_tolerance = 1e-9 on the scaled LP (forces / 3000 kN): 1e-6 relative to the
    // force scale is a thousand times that and far below anything physical (3 N).
    const double force_tol = 1e-6 * lp.force_scale;
    const double mult_tol = 1e-6; // multipliers are O(1) (dimensionless shares of t)
    // Primal feasibility: A H = F (moment row over the length scale), bounds, max rows.
    const Vec3 misfit = lp.columns * r.tension - lp.required;
    EXPECT_LE(std::abs(misfit[0]), force_tol);
    EXPECT_LE(std::abs(misfit[1]), force_tol);
    EXPECT_LE(std::abs(misfit[2]) / lp.length_scale, force_tol);
    double sum_mu = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        EXPECT_GE(r.tension[i], lp.lower[i] - force_tol);
        EXPECT_LE(r.tension[i], lp.upper[i] + force_tol);
        const double slack = r.largest - (lp.constant[i] + lp.slope[i] * r.tension[i]);
        EXPECT_GE(slack, -force_tol) << "max row " << i;
        // Dual feasibility and complementary slackness of the max rows.
        EXPECT_GE(r.max_multipliers[i], -mult_tol);
        EXPECT_LE(std::abs(r.max_multipliers[i] * slack), mult_tol * lp.force_scale);
        sum_mu += r.max_multipliers[i];
    }
    // Stationarity in t: the multipliers of the max rows sum to one.
    EXPECT_NEAR(sum_mu, 1.0, mult_tol);
    // Stationarity in H: mu_i s_i - (A^T lambda)_i - nu_i = 0 with the unscaled multipliers, and
    // the sign of nu by where H_i stands (>= 0 at the lower bound, <= 0 at the upper, else 0).
    const Eigen::VectorXd at = lp.columns.transpose() * r.equilibrium_multipliers;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double nu = r.bound_multipliers[i];
        EXPECT_NEAR(r.max_multipliers[i] * lp.slope[i] - at[i] - nu, 0.0, mult_tol) << i;
        const bool at_lower = r.tension[i] <= lp.lower[i] + force_tol;
        const bool at_upper = r.tension[i] >= lp.upper[i] - force_tol;
        if (at_lower) {
            EXPECT_GE(nu, -mult_tol);
        }
        if (at_upper) {
            EXPECT_LE(nu, mult_tol);
        }
        if (!at_lower && !at_upper) {
            EXPECT_NEAR(nu, 0.0, mult_tol);
        }
    }
    // lambda is d t / d F: a finite difference of the optimum in the surge force agrees. The LP
    // value is piecewise linear in F; a 1 kN step on 300 kN stays on the same basis here, so the
    // slope is the multiplier to the solver's accuracy over the step (1e-6 x scale / 1 kN).
    MinimaxLp moved = lp;
    moved.required[0] += 1 * kN;
    const MinimaxLpResult m = solve_minimax_lp(moved);
    ASSERT_TRUE(m.ok());
    EXPECT_NEAR((m.largest - r.largest) / kN, r.equilibrium_multipliers[0], 1e-5);
}

TEST(MinimaxLp, RejectsBoundsThatCross) {
    MinimaxLp lp = four_line_lp();
    lp.lower[2] = lp.upper[2] + 1.0;
    const MinimaxLpResult r = solve_minimax_lp(lp);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("lower limit"), std::string::npos) << r.message;
}

/// A line whose horizontal characteristic is H(X) = k (X - X0)^2 (X > X0): X(H) = X0 + sqrt(H/k),
/// so at an offset delta g(H) = k (sqrt(H/k) + delta)^2, non-linear in H.
OffsetTension quadratic_line(double k, double delta, double h) {
    const double root = std::sqrt(h / k) + delta;
    return {k * root * root, root / std::sqrt(h * k) * k};
}

/// A turret-moored three-line system (fairleads at the origin: the yaw row is zero) with a
/// dynamic offset that stretches line 1 and slackens the others.
MinimaxProblem three_line_problem(double force_north) {
    MinimaxProblem p;
    const std::vector<double> dirs = {0.0, 120.0, 240.0};
    const std::vector<double> k = {2.0 * kN, 1.5 * kN, 1.0 * kN}; // N/m^2
    const std::vector<double> delta = {8.0, -4.0, -3.0};          // m
    for (std::size_t i = 0; i < 3; ++i) {
        MinimaxLine l;
        l.number = static_cast<int>(i + 1);
        l.column = column_of(dirs[i]);
        l.initial = 1000 * kN; // not an equilibrium for the required force
        l.lower = 300 * kN;
        l.upper = 4000 * kN;
        const double ki = k[i], di = delta[i];
        l.at_offset = [ki, di](double h) { return quadratic_line(ki, di, h); };
        p.lines.push_back(l);
    }
    p.required = Vec3(force_north, 0.0, 0.0);
    return p;
}

TEST(MinimaxSlp, MatchesExhaustiveGridSearchOnThreeLines) {
    const MinimaxProblem p = three_line_problem(500 * kN);
    const MinimaxResult r = optimise_minimax(p);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.rank, 2); // the turret: no moment arm
    // Grid over H1 (the third force equation is 0 = 0); H2, H3 from surge and sway.
    const double spacing = 0.5 * kN;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Matrix2d b;
    b << p.lines[1].column.x(), p.lines[2].column.x(), p.lines[1].column.y(), p.lines[2].column.y();
    const Eigen::Matrix2d binv = b.inverse();
    for (double h1 = p.lines[0].lower; h1 <= p.lines[0].upper; h1 += spacing) {
        const Vec2 rest = binv * (p.required.head<2>() - h1 * p.lines[0].column.head<2>());
        if (rest.minCoeff() < p.lines[1].lower || rest.maxCoeff() > p.lines[1].upper) continue;
        const double g = std::max({quadratic_line(2.0 * kN, 8.0, h1).value,
                                   quadratic_line(1.5 * kN, -4.0, rest[0]).value,
                                   quadratic_line(1.0 * kN, -3.0, rest[1]).value});
        best = std::min(best, g);
    }
    ASSERT_TRUE(std::isfinite(best));
    // The SLP optimum is at most the best grid point (it is the true minimum up to the step
    // tolerance of 0.1 % of the tension, theory.md 2.6.2) and the grid comes within one spacing
    // times the largest slope of g (about 1.6 here, so 2 x spacing bounds it).
    EXPECT_LE(r.largest_after, best + 1e-3 * best);
    EXPECT_GE(r.largest_after, best - 2.0 * spacing);
    EXPECT_LT(r.largest_after, r.largest_before);
    // The optimum satisfies the force balance exactly (the constraints are linear in H).
    Vec3 f = Vec3::Zero();
    for (std::size_t i = 0; i < 3; ++i)
        f += r.optimum[i] * p.lines[i].column;
    EXPECT_NEAR((f - p.required).norm(), 0.0, 1e-6 * 4000 * kN); // Clp's scaled tolerance
}

TEST(MinimaxSlp, InfeasibleForceGivesAClearMessage) {
    // Three lines of at most 4000 kN cannot give 20 MN north (line 1 gives at most 4000 kN and
    // the others pull against it).
    const MinimaxResult r = optimise_minimax(three_line_problem(20000 * kN));
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.status, SolveStatus::numerical_failure);
    EXPECT_NE(r.message.find("no set of line tensions"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("surge 20000000 N"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("at most"), std::string::npos) << r.message;
}

TEST(MinimaxSlp, AFailedStepKeepsItsStatusAndMessage) {
    // Line 1's tension at the offset is known only at its initial tension: the first LP (about
    // the initial tensions) solves, the first SLP step's linearisation is not finite and its LP
    // refuses it (invalid_input), which must not turn into "did not converge".
    MinimaxProblem p = three_line_problem(500 * kN);
    const double initial = p.lines[0].initial;
    p.lines[0].at_offset = [initial](double h) {
        return h == initial ? quadratic_line(2.0 * kN, 8.0, h)
                            : OffsetTension{std::numeric_limits<double>::quiet_NaN(), 1.0};
    };
    const MinimaxResult r = optimise_minimax(p);
    EXPECT_EQ(r.status, SolveStatus::invalid_input) << r.message;
    EXPECT_NE(r.message.find("SLP step"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
}

TEST(MinimaxSlp, SymmetricSpreadInCalmWaterGoesToTheLowerLimit) {
    // Four lines in a symmetric spread, no environment: every line at its lower limit balances,
    // and no smaller largest tension is possible. The optimum vertex is not unique (degenerate
    // LP): only the objective is checked, and the force balance.
    MinimaxProblem p;
    const std::vector<double> dirs = {45, 135, 225, 315};
    const std::vector<Vec2> arms = {{40, 30}, {-40, 30}, {-40, -30}, {40, -30}};
    for (std::size_t i = 0; i < 4; ++i) {
        MinimaxLine l;
        l.number = static_cast<int>(i + 1);
        l.column = column_of(dirs[i], arms[i]);
        l.initial = (1000 + 100 * static_cast<double>(i)) * kN;
        l.lower = 400 * kN;
        l.upper = 5000 * kN;
        p.lines.push_back(l);
    }
    const MinimaxResult r = optimise_minimax(p);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.rank, 3);
    // Clp's tolerance on the scaled LP (1e-9 x 5000 kN) with margin: 1 N.
    EXPECT_NEAR(r.largest_after, 400 * kN, 1.0);
    for (double h : r.optimum)
        EXPECT_NEAR(h, 400 * kN, 1.0);
}

TEST(MinimaxSlp, ParallelLinesAreDegenerateAndSayWhy) {
    // Two free lines both pointing north cannot give a sway force.
    MinimaxProblem p;
    for (int i = 0; i < 2; ++i) {
        MinimaxLine l;
        l.number = i + 1;
        l.column = column_of(0.0);
        l.initial = 500 * kN;
        l.lower = 100 * kN;
        l.upper = 2000 * kN;
        p.lines.push_back(l);
    }
    p.required = Vec3(800 * kN, 300 * kN, 0.0);
    const MinimaxResult r = optimise_minimax(p);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.rank, 1);
    EXPECT_NE(r.message.find("degenerate"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("no set of line tensions"), std::string::npos) << r.message;
    // Without the sway force the same lines share 800 kN: 400 kN each (the minimax of two
    // parallel lines), 1 N as above.
    p.required = Vec3(800 * kN, 0.0, 0.0);
    const MinimaxResult ok = optimise_minimax(p);
    ASSERT_TRUE(ok.ok()) << ok.message;
    EXPECT_NEAR(ok.largest_after, 400 * kN, 1.0);
    ASSERT_FALSE(ok.warnings.empty());
}

TEST(MinimaxSlp, NoFreeLineIsRefused) {
    MinimaxProblem p = three_line_problem(0.0);
    for (auto& l : p.lines)
        l.free = false;
    const MinimaxResult r = optimise_minimax(p);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("no line may be winched"), std::string::npos);
}

/// Two lines along +x and a thruster along -x (no arms): the hand solution of T.6 in the text.
std::vector<LeastSquaresElement> one_dimensional_elements() {
    std::vector<LeastSquaresElement> e(3);
    const std::vector<double> initial = {320, 480, 10}, bias = {300, 500, 0},
                              reference = {100, 200, 50};
    for (std::size_t i = 0; i < 3; ++i) {
        e[i].number = static_cast<int>(i + 1);
        e[i].thruster = i == 2;
        e[i].column = i == 2 ? Vec3(-1, 0, 0) : Vec3(1, 0, 0);
        e[i].initial = initial[i] * kN;
        e[i].bias = bias[i] * kN;
        e[i].reference = reference[i] * kN;
        e[i].lower = i == 2 ? -50 * kN : 0.0;
        e[i].upper = i == 2 ? 50 * kN : 1000 * kN;
    }
    return e;
}

TEST(LeastSquares, MatchesHandSolution) {
    // F_now = 320 + 480 - 10 = 790 kN; A H0 = 800 kN; A W^-1 A^T = 100^2 + 200^2 + 50^2 = 52500;
    // H = H0 + W^-1 A^T (-10 / 52500): 300 - 10^5/52500, 500 - 4 10^5/52500, +2.5 10^4/52500 kN.
    const LeastSquaresResult r = optimise_least_squares(one_dimensional_elements());
    ASSERT_TRUE(r.ok()) << r.message;
    // Closed form on exact inputs: rounding only, 1e-9 relative to the 500 kN scale.
    const double tol = 1e-9 * 500 * kN;
    EXPECT_NEAR(r.optimum[0], (300 - 1e5 / 52500) * kN, tol);
    EXPECT_NEAR(r.optimum[1], (500 - 4e5 / 52500) * kN, tol);
    EXPECT_NEAR(r.optimum[2], (2.5e4 / 52500) * kN, tol);
    EXPECT_NEAR(r.resultant[0], 790 * kN, tol);
    EXPECT_LT(r.objective_after, r.objective_before);
}

TEST(LeastSquares, HoldsAnElementAtItsBound) {
    // Line 1 may not go below 299 kN: held there, the rest solves 491.5294 + (-0.5294) = 491 kN
    // (hand: residual -9 kN shared by 200^2 : 50^2 over 42500).
    auto e = one_dimensional_elements();
    e[0].lower = 299 * kN;
    const LeastSquaresResult r = optimise_least_squares(e);
    ASSERT_TRUE(r.ok()) << r.message;
    const double tol = 1e-9 * 500 * kN; // closed form, rounding only
    EXPECT_NEAR(r.optimum[0], 299 * kN, tol);
    EXPECT_NEAR(r.optimum[1], (500 - 4e4 * 9 / 42500) * kN, tol);
    EXPECT_NEAR(r.optimum[2], (2500.0 * 9 / 42500) * kN, tol);
    ASSERT_EQ(r.at_bound.size(), 1U);
    EXPECT_EQ(r.at_bound[0], 0);
}

TEST(LeastSquares, RejectsAZeroReference) {
    auto e = one_dimensional_elements();
    e[1].reference = 0.0;
    const LeastSquaresResult r = optimise_least_squares(e);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("line 2"), std::string::npos) << r.message;
}

/// Five lines on a turret (no moment arms), calm water: line 1 north is fixed at 800 kN, so no
/// largest tension below 800 kN exists and every balance of lines 2 (south), 3 (east), 4 (240
/// deg) and 5 (300 deg) within 800 kN is an optimum: a two-parameter family (H4, H5), with
/// H2 = 800 + (H5 - H4) / 2 and H3 = sqrt(3) / 2 (H4 + H5) kN.
MinimaxProblem fixed_line_problem() {
    MinimaxProblem p;
    const std::vector<double> dirs = {0, 180, 90, 240, 300};
    const std::vector<double> present = {800, 900, 700, 450, 350};
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        MinimaxLine l;
        l.number = static_cast<int>(i + 1);
        l.free = i != 0;
        l.column = column_of(dirs[i]);
        l.initial = present[i] * kN;
        l.lower = 200 * kN;
        l.upper = 2000 * kN;
        p.lines.push_back(l);
    }
    return p;
}

TEST(MinimaxSlp, TheLeastChangeStepPicksTheUniqueNearestOptimum) {
    const MinimaxProblem p = fixed_line_problem();
    OptimisationOptions plain;
    plain.least_change = false;
    const MinimaxResult slp = optimise_minimax(p, plain);
    const MinimaxResult r = optimise_minimax(p);
    ASSERT_TRUE(slp.ok()) << slp.message;
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.least_change_step, 1);
    // Both at the floor of the fixed line; the second step does not lift the largest tension
    // above the cap (1e-7 relative) beyond Clp's scaled tolerance (1e-9 x 2000 kN = 2 mN, 1 N
    // with margin).
    EXPECT_NEAR(slp.largest_after, 800 * kN, 1.0);
    EXPECT_LE(r.largest_after, slp.largest_after * (1.0 + 1e-7) + 1.0);
    EXPECT_GE(r.largest_after, slp.largest_after - 1.0);
    // Hand solution of min sum |dH|: lines 3 and 4 keep 700 and 450 kN (two free parameters,
    // an L1 optimum at a vertex), H5 = 700 / (sqrt 3 / 2) - 450, H2 = 800 + (H5 - 450) / 2. 1 N:
    // the LP's tolerance as above.
    const double s3 = std::sqrt(3.0) / 2.0;
    const double h5 = 700.0 / s3 - 450.0;
    const std::vector<double> hand = {800, 800 + 0.5 * (h5 - 450), 700, 450, h5};
    for (std::size_t i = 0; i < hand.size(); ++i)
        EXPECT_NEAR(r.optimum[i], hand[i] * kN, 1.0) << "line " << i + 1;
    double change = 0.0;
    for (std::size_t i = 0; i < hand.size(); ++i)
        change += std::abs(r.optimum[i] - r.initial[i]);
    EXPECT_NEAR(r.change_after, change, 1e-6);
    // The first LP's vertex is another optimum that changes the tensions more: the second step
    // is what finds the least change.
    EXPECT_GT(slp.change_before, r.change_after + 1 * kN)
        << slp.change_before << " vs " << r.change_after;
    // An exhaustive grid over the family (0.5 kN spacing): no optimum changes the tensions less
    // (the grid comes within its spacing times the largest coefficient, 1.5, of the hand
    // answer), and the grid points within 0.5 kN of the least change all lie within 2 kN of it:
    // the answer is unique (the sum grows by at least 0.37 kN per kN away from it, the least
    // along H5 at fixed H4: -1 for H5 nearer 350, +sqrt(3)/2 for H3 off 700, +1/2 for H2
    // further from 900; so 0.5 / 0.37 kN plus a spacing bounds the band).
    const double spacing = 0.5;
    double best = std::numeric_limits<double>::infinity();
    double far = 0.0;
    for (double h4 = 200; h4 <= 800; h4 += spacing)
        for (double g5 = 200; g5 <= 800; g5 += spacing) {
            const double h2 = 800 + 0.5 * (g5 - h4);
            const double h3 = s3 * (h4 + g5);
            if (h2 > 800 || h3 > 800 || h2 < 200 || h3 < 200) continue;
            const double j =
                std::abs(h2 - 900) + std::abs(h3 - 700) + std::abs(h4 - 450) + std::abs(g5 - 350);
            best = std::min(best, j);
            if (j <= change / kN + 0.5)
                far = std::max(far, std::max(std::abs(h4 - 450), std::abs(g5 - h5)));
        }
    EXPECT_GE(best, change / kN - 1.5 * spacing);
    EXPECT_LE(far, 2.0);
}

/// One line along `deg` with present H 600 kN and bias 100 kN (expensive: H_max 10 kN) and an
/// azimuth thruster of 300 kN (present force 0): the optimum moves the line towards its bias
/// and the thruster takes the difference along the line, saturated.
std::vector<LeastSquaresElement> saturating_elements(double deg) {
    std::vector<LeastSquaresElement> e(3);
    e[0].number = 1;
    e[0].column = column_of(deg);
    e[0].initial = 600 * kN;
    e[0].bias = 100 * kN;
    e[0].reference = 10 * kN;
    e[0].lower = 0.0;
    e[0].upper = 2000 * kN;
    for (std::size_t k = 1; k < 3; ++k) {
        e[k].number = 7;
        e[k].thruster = true;
        e[k].column = k == 1 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
        e[k].reference = 300 * kN;
        e[k].lower = -300 * kN;
        e[k].upper = 300 * kN;
    }
    return e;
}

TEST(LeastSquares, AnAzimuthThrusterStaysWithinItsCapacityPolygon) {
    const double capacity = 300 * kN;
    const std::vector<AzimuthCapacity> azimuth = {{1, 2, capacity}};
    const double side = std::cos(std::numbers::pi / azimuth_polygon_sides);
    // 45 deg (and 225, 0 deg) are the middles of sides: the force reaches capacity cos(pi / 16)
    // there (a box of +-capacity / sqrt 2 per component would give only 0.707 capacity along
    // an axis); 11.25 deg is a corner: the full capacity.
    for (const double deg : {45.0, 225.0, 0.0, 11.25}) {
        const LeastSquaresResult r = optimise_least_squares(saturating_elements(deg), {}, azimuth);
        ASSERT_TRUE(r.ok()) << deg << ": " << r.message;
        const Vec2 f(r.optimum[1], r.optimum[2]);
        const Vec2 u = unit_vector(deg * std::numbers::pi / 180.0);
        // The resultant is kept: H1 u + f = 600 kN u, so f lies along u (the sideways part
        // zero) with |f| = 600 kN - H1. Tolerances: rounding of the active set's solves on a
        // 600 kN scale, 1e-6 N.
        const double reach = deg == 11.25 ? capacity : capacity * side;
        EXPECT_LE(f.norm(), capacity * (1.0 + 1e-12)) << deg;
        EXPECT_GT(f.norm(), 0.99 * capacity * side) << deg;
        EXPECT_NEAR(f.norm(), reach, 1e-6) << deg;
        EXPECT_NEAR(f.dot(u), reach, 1e-6) << deg;
        EXPECT_NEAR(r.optimum[0], 600 * kN - reach, 1e-6) << deg;
        if (deg == 0.0) {
            EXPECT_GT(std::abs(f.x()), capacity / std::sqrt(2.0)) << deg;
        }
        EXPECT_EQ(r.at_bound, (std::vector<int>{1, 2})) << deg;
    }
    // A bias within reach leaves the thruster inside: H1 at 450 kN with the thruster at 150 kN
    // in the direction that 2.77 shares out (weights 1/10^2 and 1/300^2: almost all on it).
    auto e = saturating_elements(45.0);
    e[0].bias = 450 * kN;
    const LeastSquaresResult inside = optimise_least_squares(e, {}, azimuth);
    ASSERT_TRUE(inside.ok()) << inside.message;
    const double share = (1.0 / 100.0) / (1.0 / 100.0 + 1.0 / 90000.0);
    EXPECT_NEAR(std::hypot(inside.optimum[1], inside.optimum[2]), 150 * kN * share, 1e-6);
    EXPECT_TRUE(inside.at_bound.empty());
}

TEST(LeastSquares, RandomProblemsReachAFeasibleMinimum) {
    // Four lines with moment arms and two azimuth thrusters (16-sided polygons), random present
    // values within the limits, random biases and references: the answer keeps the resultant and
    // every limit, and no feasible point near it along the force balance's null space has a
    // smaller J2 (the QP is convex: a local minimum is the minimum).
    std::mt19937 rng(20261224);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double capacity = 400 * kN;
    const double side = std::cos(std::numbers::pi / azimuth_polygon_sides);
    int on_polygon = 0; // trials with a thruster on a side of its polygon
    int on_bound = 0;   // ... and with a line at a limit
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<LeastSquaresElement> e;
        for (int i = 0; i < 4; ++i) {
            LeastSquaresElement l;
            l.number = i + 1;
            l.column = column_of(90.0 * i + 60.0 * unit(rng),
                                 Vec2(80.0 * unit(rng) - 40.0, 60.0 * unit(rng) - 30.0));
            l.lower = 200 * kN;
            l.upper = 2000 * kN;
            l.initial = l.lower + (l.upper - l.lower) * unit(rng);
            l.bias = 3000 * kN * unit(rng);
            l.reference = (100 + 900 * unit(rng)) * kN;
            e.push_back(l);
        }
        std::vector<AzimuthCapacity> azimuths;
        for (int t = 0; t < 2; ++t) {
            const Vec2 at(t == 0 ? 50.0 : -50.0, 20.0 * unit(rng));
            const double angle = constants::two_pi * unit(rng);
            const double magnitude = 0.9 * side * capacity * unit(rng);
            azimuths.push_back(
                {static_cast<int>(e.size()), static_cast<int>(e.size()) + 1, capacity});
            for (int k = 0; k < 2; ++k) {
                LeastSquaresElement c;
                c.number = 10 + t;
                c.thruster = true;
                const Vec2 u = k == 0 ? Vec2::UnitX() : Vec2::UnitY();
                c.column = planar_of(at, u);
                c.initial = magnitude * (k == 0 ? std::cos(angle) : std::sin(angle));
                c.reference = capacity;
                c.weight_factor = 0.2 + unit(rng);
                c.lower = -capacity;
                c.upper = capacity;
                e.push_back(c);
            }
        }
        const LeastSquaresResult r = optimise_least_squares(e, {}, azimuths);
        ASSERT_TRUE(r.ok()) << trial << ": " << r.message;
        const auto n = static_cast<Eigen::Index>(e.size());
        on_polygon +=
            std::any_of(r.at_bound.begin(), r.at_bound.end(), [](int j) { return j >= 4; });
        on_bound += std::any_of(r.at_bound.begin(), r.at_bound.end(), [](int j) { return j < 4; });
        Eigen::Matrix<double, 3, Eigen::Dynamic> a(3, n);
        Eigen::VectorXd h(n), h0(n);
        for (Eigen::Index j = 0; j < n; ++j) {
            a.col(j) = e[static_cast<std::size_t>(j)].column;
            h[j] = r.optimum[static_cast<std::size_t>(j)];
            h0[j] = e[static_cast<std::size_t>(j)].initial;
        }
        const auto j2 = [&](const Eigen::VectorXd& x) {
            double sum = 0.0;
            for (Eigen::Index j = 0; j < n; ++j) {
                const auto& el = e[static_cast<std::size_t>(j)];
                const double d = (x[j] - el.bias) / (el.weight_factor * el.reference);
                sum += d * d;
            }
            return sum;
        };
        // Feasibility to the active set's rounding (1e-6 N on forces of 1000 kN; the moment row
        // over its 50 m arms).
        const double force_tol = 1e-6;
        const auto feasible = [&](const Eigen::VectorXd& x) {
            for (Eigen::Index j = 0; j < n; ++j) {
                const auto& el = e[static_cast<std::size_t>(j)];
                if (x[j] < el.lower - force_tol || x[j] > el.upper + force_tol) return false;
            }
            for (const auto& t : azimuths) {
                const Vec2 f(x[t.x_element], x[t.y_element]);
                for (int k = 0; k < azimuth_polygon_sides; ++k) {
                    const double angle = constants::two_pi * k / azimuth_polygon_sides;
                    if (f.dot(Vec2(std::cos(angle), std::sin(angle))) >
                        t.capacity * side + force_tol)
                        return false;
                }
            }
            return true;
        };
        ASSERT_TRUE(feasible(h)) << trial;
        for (const auto& t : azimuths)
            EXPECT_LE(std::hypot(h[t.x_element], h[t.y_element]), capacity + force_tol);
        const Vec3 misfit = a * (h - h0);
        EXPECT_LE(misfit.head<2>().cwiseAbs().maxCoeff(), force_tol) << trial;
        EXPECT_LE(std::abs(misfit[2]), 50.0 * force_tol) << trial;
        // J2 relative rounding 1e-9: far below any change a feasible step makes here.
        const double best = j2(h);
        EXPECT_LE(best, j2(h0) * (1.0 + 1e-9)) << trial;
        const Eigen::MatrixXd kernel = Eigen::FullPivLU<Eigen::MatrixXd>(a).kernel();
        for (int probe = 0; probe < 100; ++probe) {
            Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
            for (Eigen::Index k = 0; k < kernel.cols(); ++k)
                d += (2.0 * unit(rng) - 1.0) * kernel.col(k);
            d *= (10 * kN) * std::pow(10.0, -3.0 * unit(rng)) / d.norm();
            const Eigen::VectorXd x = h + d;
            if (!feasible(x)) continue;
            EXPECT_GE(j2(x), best * (1.0 - 1e-9)) << trial << " probe " << probe;
        }
    }
    // The sample exercises the active set on both kinds of constraint.
    EXPECT_GE(on_polygon, 5) << on_polygon;
    EXPECT_GE(on_bound, 5) << on_bound;
}

} // namespace
} // namespace hawser::mooring
