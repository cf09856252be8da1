// Gauss–Hermite rules of run-time size (core/gauss_hermite.hpp): nodes and weights against
// values computed independently (mpmath, 40 digits: roots of H_n by polyroots, weights
// 2^(n-1) n! sqrt(pi) / (n^2 H_(n-1)(t)^2)), and the rule's exactness for polynomials.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/gauss_hermite.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser {
namespace {

using test::is_close;

struct Node {
    double t;
    double w;
};

/// The non-negative half of each rule (the rule is symmetric), from mpmath.
struct ReferenceRule {
    int n;
    std::vector<Node> upper;
};

std::vector<ReferenceRule> reference_rules() {
    return {
        {2, {{0.70710678118654752440, 0.88622692545275801365}}},
        {3, {{0.0, 1.1816359006036773515}, {1.2247448713915890491, 0.29540897515091933788}}},
        {5,
         {{0.0, 0.94530872048294188123},
          {0.95857246461381850711, 0.39361932315224115983},
          {2.0201828704560856329, 0.019953242059045913208}}},
        {10,
         {{0.34290132722370460879, 0.61086263373532579878},
          {1.0366108297895136542, 0.24013861108231468642},
          {1.7566836492998817735, 0.033874394455481063136},
          {2.5327316742327897964, 0.0013436457467812326922},
          {3.4361591188377376033, 7.6404328552326206292e-6}}},
        {20,
         {{0.2453407083009012499, 0.46224366960061008965},
          {0.73747372854539435871, 0.28667550536283412972},
          {1.2340762153953230079, 0.10901720602002332001},
          {1.7385377121165862068, 0.024810520887463610882},
          {2.2549740020892755231, 0.0032437733422378618322},
          {2.7888060584281304805, 0.00022833863601635396726},
          {3.3478545673832163269, 7.8025564785320636941e-6},
          {3.9447640401156252104, 1.086069370769281694e-7},
          {4.6036824495507442731, 4.3993409922731805536e-10},
          {5.387480890011232862, 2.2293936455341512925e-13}}},
    };
}

TEST(GaussHermite, NodesAndWeightsMatchIndependentValues) {
    for (const ReferenceRule& ref : reference_rules()) {
        const GaussHermiteRule rule = gauss_hermite(ref.n);
        ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(ref.n));
        // The upper half starts at index n/2 (the middle node 0 for odd n).
        const std::size_t first = rule.nodes.size() / 2;
        for (std::size_t k = 0; k < ref.upper.size(); ++k) {
            const std::size_t i = first + k;
            // Nodes: eigenvalues of the Jacobi matrix, accurate to a few ulp of the largest
            // node (5.4 for n = 20). Weights: Christoffel numbers, accurate to rounding in
            // relative terms, also the smallest (2.2e-13).
            EXPECT_TRUE(is_close(rule.nodes[i], ref.upper[k].t, 0.0, 1e-14)) << ref.n << " " << k;
            EXPECT_TRUE(is_close(rule.weights[i], ref.upper[k].w, 1e-13, 0.0)) << ref.n << " " << k;
            // Symmetry is exact by construction.
            EXPECT_EQ(rule.nodes[rule.nodes.size() - 1 - i], -rule.nodes[i]);
            EXPECT_EQ(rule.weights[rule.nodes.size() - 1 - i], rule.weights[i]);
        }
    }
}

TEST(GaussHermite, IsExactForPolynomialsUpToDegreeTwoNMinusOne) {
    // int t^(2k) exp(-t^2) dt = Gamma(k + 1/2) = (2k-1)!! sqrt(pi) / 2^k; odd moments vanish.
    for (int n = 1; n <= 20; ++n) {
        const GaussHermiteRule rule = gauss_hermite(n);
        for (int degree = 0; degree <= 2 * n - 1; ++degree) {
            double sum = 0.0;
            for (std::size_t i = 0; i < rule.nodes.size(); ++i)
                sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
            const double exact = degree % 2 == 1 ? 0.0 : std::tgamma(0.5 * degree + 0.5);
            // Sums of up to 20 terms with moments up to Gamma(20) ~ 1e17: relative rounding.
            EXPECT_TRUE(is_close(sum, exact, 1e-12, 1e-13 * std::tgamma(0.5 * degree + 1.0)))
                << "n " << n << " degree " << degree;
        }
    }
}

TEST(GaussHermite, NormalRuleGivesStandardNormalMoments) {
    // E[Z^2] = 1, E[Z^4] = 3, E[Z^6] = 15; the weights sum to 1.
    const GaussHermiteRule rule = normal_gauss_hermite(4);
    double m0 = 0.0, m2 = 0.0, m4 = 0.0, m6 = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double z2 = rule.nodes[i] * rule.nodes[i];
        m0 += rule.weights[i];
        m2 += rule.weights[i] * z2;
        m4 += rule.weights[i] * z2 * z2;
        m6 += rule.weights[i] * z2 * z2 * z2;
    }
    // Sums of four terms: rounding only.
    EXPECT_TRUE(is_close(m0, 1.0, 1e-15, 0.0));
    EXPECT_TRUE(is_close(m2, 1.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(m4, 3.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(m6, 15.0, 1e-14, 0.0));
    // n = 2 of the normal rule: z = +-1, w = 1/2 (theory.md 2.5.4.2).
    const GaussHermiteRule two = normal_gauss_hermite(2);
    EXPECT_TRUE(is_close(two.nodes[1], 1.0, 1e-15, 0.0));
    EXPECT_TRUE(is_close(two.weights[1], 0.5, 1e-15, 0.0));
}

TEST(GaussHermite, RefusesPointCountsOutsideTheLimits) {
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)gauss_hermite(0); }, "gauss_hermite(points)", "0 points, expected 1 to 40"));
    EXPECT_TRUE(
        test::throws_input_error([] { (void)gauss_hermite(gauss_hermite_limits::max_points + 1); },
                                 "gauss_hermite(points)"));
    EXPECT_NO_THROW((void)gauss_hermite(1));
}

} // namespace
} // namespace hawser
