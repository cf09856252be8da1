// Unit tests of hawser/core/roots: safeguarded Newton, TOMS 748 and bracket expansion.

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/roots.hpp"

#include "support/close.hpp"

namespace {

using hawser::Bracket;
using hawser::BracketOptions;
using hawser::ConvergenceError;
using hawser::RootOptions;
using hawser::RootResult;
using hawser::SolveStatus;
using hawser::ValueAndDerivative;
using hawser::test::is_close;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// f(x) = x^2 - 2, root sqrt(2).
ValueAndDerivative square_minus_two(double x) {
    return {x * x - 2.0, 2.0 * x};
}
// f(x) = cos x - x, root 0.739085133215160641655312087673873 (Dottie number).
constexpr double dottie = 0.739085133215160641655;
ValueAndDerivative cos_minus_x(double x) {
    return {std::cos(x) - x, -std::sin(x) - 1.0};
}

// A tolerance of `tolerance` on x means |x - root| <= tolerance·(1 + |root|) once converged:
// the rules bound the last step or the bracket, which for these smooth simple roots bound the
// error as well.
double allowed(double tolerance, double root) {
    return tolerance * (1.0 + std::abs(root));
}

// ------------------------------------------------------------------------------------------------
// newton_bisection

TEST(NewtonBisection, FindsKnownRoots) {
    const auto r = hawser::newton_bisection(square_minus_two, {0.0, 2.0});
    ASSERT_TRUE(r.ok()) << r.message;
    // Default x_tolerance 1e-12; Newton's last step is quadratically smaller than that bound.
    EXPECT_TRUE(is_close(r.x, std::numbers::sqrt2, 0.0, allowed(1e-12, std::numbers::sqrt2)));
    EXPECT_LE(r.iterations, 10); // quadratic convergence from the midpoint
    EXPECT_LE(r.bracket.lower, r.x);
    EXPECT_GE(r.bracket.upper, r.x);
    EXPECT_TRUE(contains(r.message, "converged")) << r.message;

    const auto c = hawser::newton_bisection(cos_minus_x, {-1.0, 3.0}, 2.5);
    ASSERT_TRUE(c.ok()) << c.message;
    EXPECT_TRUE(is_close(c.x, dottie, 0.0, allowed(1e-12, dottie)));
}

TEST(NewtonBisection, HonoursALooseXTolerance) {
    const RootOptions loose{.x_tolerance = 1e-4};
    const auto r = hawser::newton_bisection(square_minus_two, {0.0, 2.0}, loose);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(is_close(r.x, std::numbers::sqrt2, 0.0, allowed(1e-4, std::numbers::sqrt2)));
    const auto tight = hawser::newton_bisection(square_minus_two, {0.0, 2.0});
    EXPECT_LT(r.iterations, tight.iterations); // the loose tolerance stops earlier
}

TEST(NewtonBisection, HonoursTheFTolerance) {
    const RootOptions by_value{.x_tolerance = 1e-15, .f_tolerance = 1e-3};
    const auto r = hawser::newton_bisection(cos_minus_x, {0.0, 1.0}, by_value);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE(std::abs(r.f), 1e-3);
    EXPECT_EQ(r.f, cos_minus_x(r.x).value);
}

TEST(NewtonBisection, FallsBackToBisectionWherePureNewtonDiverges) {
    // Newton on atan from x0 = 2 overshoots further at every step; the safeguard keeps it in
    // the bracket.
    const auto f = [](double x) { return ValueAndDerivative{std::atan(x), 1.0 / (1.0 + x * x)}; };
    const auto r = hawser::newton_bisection(f, {-1.5, 2.5}, 2.0);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(is_close(r.x, 0.0, 0.0, allowed(1e-12, 0.0)));
}

TEST(NewtonBisection, CopesWithAZeroDerivative) {
    // x^3 - 1 from x0 = 0, where f' = 0: the first step must bisect.
    const auto f = [](double x) { return ValueAndDerivative{x * x * x - 1.0, 3.0 * x * x}; };
    const auto r = hawser::newton_bisection(f, {-1.0, 4.0}, 0.0);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(is_close(r.x, 1.0, 0.0, allowed(1e-12, 1.0)));
}

TEST(NewtonBisection, ReturnsARootAtABracketEnd) {
    const auto f = [](double x) { return ValueAndDerivative{x - 0.5, 1.0}; };
    const auto r = hawser::newton_bisection(f, {0.5, 3.0});
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.x, 0.5);
    EXPECT_EQ(r.f, 0.0);
}

TEST(NewtonBisection, ReportsNonConvergenceWithItsNumbers) {
    const RootOptions two{.max_iterations = 2};
    const auto r = hawser::newton_bisection(cos_minus_x, {-1.0, 3.0}, two);
    EXPECT_EQ(r.status, SolveStatus::max_iterations);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.iterations, 2);
    EXPECT_TRUE(contains(r.message, "after 2 iterations")) << r.message;
    EXPECT_TRUE(contains(r.message, "bracket")) << r.message;
    EXPECT_TRUE(std::isfinite(r.x));
    EXPECT_TRUE(std::isfinite(r.f));
    try {
        (void)hawser::require_converged(r, "test solver");
        FAIL() << "require_converged did not throw";
    } catch (const ConvergenceError& e) {
        EXPECT_EQ(e.solver(), "test solver");
        EXPECT_EQ(e.iterations(), 2);
        EXPECT_EQ(e.residual(), r.f);
        EXPECT_TRUE(contains(e.what(), "max_iterations")) << e.what();
    }
}

TEST(NewtonBisection, ReportsAMissingBracket) {
    const auto f = [](double x) { return ValueAndDerivative{x * x + 1.0, 2.0 * x}; };
    const auto r = hawser::newton_bisection(f, {-1.0, 1.0});
    EXPECT_EQ(r.status, SolveStatus::no_bracket);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(contains(r.message, "f(lower) = 2")) << r.message;
    EXPECT_THROW((void)hawser::require_converged(r, "no bracket"), ConvergenceError);
}

TEST(NewtonBisection, RejectsBadInput) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {2.0, 0.0}).status,
              SolveStatus::invalid_input);
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {nan, 2.0}).status,
              SolveStatus::invalid_input);
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {0.0, 2.0}, 5.0).status,
              SolveStatus::invalid_input); // guess outside
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {0.0, 2.0}, {.max_iterations = 0}).status,
              SolveStatus::invalid_input);
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {0.0, 2.0}, {.x_tolerance = 1e-17}).status,
              SolveStatus::invalid_input); // below machine epsilon: cannot be met
    EXPECT_EQ(hawser::newton_bisection(square_minus_two, {0.0, 2.0}, {.f_tolerance = -1.0}).status,
              SolveStatus::invalid_input);
}

TEST(NewtonBisection, ReportsANonFiniteFunctionValue) {
    // f(x) = 1/(x - 1) - 0.5 has a root at 3 and a pole at 1, where f changes sign too.
    const auto f = [](double x) {
        const double v = x == 1.0 ? std::numeric_limits<double>::infinity() : 1.0 / (x - 1.0);
        return ValueAndDerivative{v - 0.5, -v * v};
    };
    const auto r = hawser::newton_bisection(f, {1.5, 4.0}, 1.5);
    EXPECT_TRUE(r.ok()) << r.message; // a finite branch: fine
    const auto bad = hawser::newton_bisection(f, {0.0, 2.0}, 1.0);
    EXPECT_EQ(bad.status, SolveStatus::numerical_failure) << bad.message;
    EXPECT_TRUE(contains(bad.message, "not finite")) << bad.message;
}

// ------------------------------------------------------------------------------------------------
// toms748

TEST(Toms748, FindsKnownRoots) {
    const auto r = hawser::toms748([](double x) { return x * x - 2.0; }, {0.0, 2.0});
    ASSERT_TRUE(r.ok()) << r.message;
    // The final bracket is within x_tolerance and holds the root.
    EXPECT_TRUE(is_close(r.x, std::numbers::sqrt2, 0.0, allowed(1e-12, std::numbers::sqrt2)));
    EXPECT_LE(r.bracket.lower, std::numbers::sqrt2);
    EXPECT_GE(r.bracket.upper, std::numbers::sqrt2 - allowed(1e-12, std::numbers::sqrt2));

    const auto c = hawser::toms748([](double x) { return std::cos(x) - x; }, {-1.0, 3.0});
    ASSERT_TRUE(c.ok()) << c.message;
    EXPECT_TRUE(is_close(c.x, dottie, 0.0, allowed(1e-12, dottie)));
    EXPECT_LE(c.iterations, 15); // superlinear: a dozen evaluations at most here
    EXPECT_EQ(c.f, std::cos(c.x) - c.x);
}

TEST(Toms748, HonoursTheTolerances) {
    const auto f = [](double x) { return std::exp(x) - 10.0; };
    const double root = std::log(10.0);
    const auto loose = hawser::toms748(f, {0.0, 5.0}, {.x_tolerance = 1e-5});
    ASSERT_TRUE(loose.ok()) << loose.message;
    EXPECT_TRUE(is_close(loose.x, root, 0.0, allowed(1e-5, root)));
    EXPECT_LE(loose.bracket.width(), allowed(1e-5, loose.bracket.lower) * (1.0 + 1e-12));

    const auto by_value = hawser::toms748(f, {0.0, 5.0}, {.f_tolerance = 0.5});
    ASSERT_TRUE(by_value.ok()) << by_value.message;
    EXPECT_LE(std::abs(by_value.f), 0.5);
    EXPECT_LE(by_value.iterations, loose.iterations);
}

TEST(Toms748, KnowsFAtItsAnswerWithoutEvaluatingItAgain) {
    // The residual returned is f at the returned x, from the evaluations the solver made: one
    // call per iteration after the two at the bracket ends, none more.
    for (const double f_tolerance : {0.0, 1e-6}) {
        int calls = 0;
        const auto f = [&calls](double x) {
            ++calls;
            return std::exp(x) - 10.0;
        };
        const auto r = hawser::toms748(f, {0.0, 5.0}, {.f_tolerance = f_tolerance});
        ASSERT_TRUE(r.ok()) << r.message;
        EXPECT_EQ(calls, r.iterations + 2) << f_tolerance;
        EXPECT_EQ(r.f, std::exp(r.x) - 10.0) << f_tolerance;
        EXPECT_TRUE(r.x == r.bracket.lower || r.x == r.bracket.upper);
        EXPECT_LE(std::exp(r.bracket.lower) - 10.0, f_tolerance);
        EXPECT_GE(std::exp(r.bracket.upper) - 10.0, -f_tolerance);
    }
}

TEST(Toms748, TakesTheValuesAtTheEndsWhenTheyAreKnown) {
    // After expand_bracket f is known at both ends: the solver evaluates it only inside, and
    // finds the same root as when it evaluates the ends itself.
    int calls = 0;
    const auto f = [&calls](double x) {
        ++calls;
        return x * x * x - 1000.0; // root 10
    };
    const auto found = hawser::expand_bracket(f, {0.0, 1.0});
    ASSERT_TRUE(found.ok()) << found.message;
    calls = 0;
    const auto r = hawser::toms748(f, found.bracket, found.f_lower, found.f_upper);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(calls, r.iterations);
    const auto again = hawser::toms748(f, found.bracket);
    EXPECT_EQ(again.x, r.x);
    EXPECT_TRUE(is_close(r.x, 10.0, 0.0, allowed(1e-12, 10.0)));
    EXPECT_EQ(hawser::toms748(f, found.bracket, 1.0, 2.0).status, SolveStatus::no_bracket);
}

TEST(Toms748, ReportsNonConvergence) {
    const auto r = hawser::toms748(
        [](double x) { return std::cos(x) - x; }, {-1.0, 3.0}, {.max_iterations = 2});
    EXPECT_EQ(r.status, SolveStatus::max_iterations);
    EXPECT_EQ(r.iterations, 2);
    EXPECT_TRUE(contains(r.message, "no convergence after 2 iterations")) << r.message;
    EXPECT_THROW((void)hawser::require_converged(r, "toms748"), ConvergenceError);
}

TEST(Toms748, ReportsAMissingBracketAndBadInput) {
    const auto f = [](double x) { return x * x + 1.0; };
    EXPECT_EQ(hawser::toms748(f, {-1.0, 1.0}).status, SolveStatus::no_bracket);
    EXPECT_EQ(hawser::toms748(f, {1.0, 1.0}).status, SolveStatus::invalid_input);
    EXPECT_EQ(hawser::toms748(f, {-1.0, 1.0}, {.max_iterations = -3}).status,
              SolveStatus::invalid_input);
}

TEST(Toms748, ReportsANonFiniteFunctionValue) {
    int calls = 0;
    const auto f = [&calls](double x) {
        ++calls;
        return calls > 3 ? std::numeric_limits<double>::quiet_NaN() : std::exp(x) - 1.5;
    };
    const auto r = hawser::toms748(f, {0.0, 1.0});
    EXPECT_EQ(r.status, SolveStatus::numerical_failure) << r.message;
    EXPECT_TRUE(contains(r.message, "not finite")) << r.message;
}

TEST(Toms748, RequireConvergedPassesAConvergedResultThrough) {
    const auto r = hawser::require_converged(
        hawser::toms748([](double x) { return x - 0.25; }, {0.0, 1.0}), "linear");
    EXPECT_EQ(r.status, SolveStatus::converged);
    EXPECT_TRUE(is_close(r.x, 0.25, 0.0, allowed(1e-12, 0.25)));
}

// ------------------------------------------------------------------------------------------------
// expand_bracket

TEST(ExpandBracket, FindsASignChangeFarAway) {
    const auto f = [](double x) { return x - 100.0; };
    const auto b = hawser::expand_bracket(f, {0.0, 1.0});
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_LE(b.bracket.lower, 100.0);
    EXPECT_GE(b.bracket.upper, 100.0);
    EXPECT_EQ(b.f_upper, b.bracket.upper - 100.0);
    EXPECT_GT(b.iterations, 0);
    // The bracket then feeds a solver.
    const auto r = hawser::toms748(f, b.bracket);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(is_close(r.x, 100.0, 0.0, allowed(1e-12, 100.0)));
}

TEST(ExpandBracket, GrowsDownwardsForADecreasingFunction) {
    const auto f = [](double x) { return -x - 50.0; }; // root at -50
    const auto b = hawser::expand_bracket(f, {0.0, 2.0});
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_LE(b.bracket.lower, -50.0);
}

TEST(ExpandBracket, StaysInsideTheLimits) {
    // log(x) - 3 has its root at e^3 ~ 20.1; x must stay positive.
    const auto f = [](double x) { return std::log(x) - 3.0; };
    const BracketOptions positive{.lower_limit = 1e-12};
    const auto b = hawser::expand_bracket(f, {0.5, 1.0}, positive);
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_GT(b.bracket.lower, 0.0);
    EXPECT_GE(b.bracket.upper, std::exp(3.0));

    const BracketOptions capped{.lower_limit = 1e-12, .upper_limit = 10.0};
    const auto none = hawser::expand_bracket(f, {0.5, 1.0}, capped);
    EXPECT_EQ(none.status, SolveStatus::no_bracket);
    EXPECT_EQ(none.bracket.upper, 10.0);
    EXPECT_TRUE(contains(none.message, "no sign change")) << none.message;
}

TEST(ExpandBracket, GivesUpAfterMaxExpansions) {
    const auto f = [](double x) { return x * x + 1.0; };
    const auto none = hawser::expand_bracket(f, {-1.0, 1.0}, {.max_expansions = 5});
    EXPECT_EQ(none.status, SolveStatus::no_bracket);
    EXPECT_EQ(none.iterations, 5);
}

TEST(ExpandBracket, RejectsBadInput) {
    const auto f = [](double x) { return x; };
    EXPECT_EQ(hawser::expand_bracket(f, {1.0, 0.0}).status, SolveStatus::invalid_input);
    EXPECT_EQ(hawser::expand_bracket(f, {0.0, 1.0}, {.growth_factor = 0.0}).status,
              SolveStatus::invalid_input);
    EXPECT_EQ(hawser::expand_bracket(f, {-1.0, 1.0}, {.lower_limit = 0.0}).status,
              SolveStatus::invalid_input);
    const auto nan = [](double) { return std::numeric_limits<double>::quiet_NaN(); };
    EXPECT_EQ(hawser::expand_bracket(nan, {0.0, 1.0}).status, SolveStatus::numerical_failure);
}

TEST(SolveStatus, NamesItsValues) {
    EXPECT_EQ(hawser::to_string(SolveStatus::converged), "converged");
    EXPECT_EQ(hawser::to_string(SolveStatus::no_bracket), "no_bracket");
    EXPECT_EQ(hawser::to_string(SolveStatus::numerical_failure), "numerical_failure");
}

} // namespace
