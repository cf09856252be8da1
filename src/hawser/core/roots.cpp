#include "hawser/core/roots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <numeric>
#include <optional>

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

namespace hawser {

namespace {

/// Below this |x| the x tolerance acts as an absolute tolerance, above it as a relative one.
constexpr double unit_scale = 1.0;

/// Largest step the x rule accepts at x.
double x_allowance(double x, const RootOptions& options) {
    return options.x_tolerance * (unit_scale + std::abs(x));
}

/// True when a and b have opposite signs or one of them is zero.
bool changes_sign(double a, double b) {
    return (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0);
}

/// Why the options are unusable, or nothing.
std::optional<std::string> check_options(const RootOptions& options) {
    if (!(options.x_tolerance >= std::numeric_limits<double>::epsilon()) ||
        !std::isfinite(options.x_tolerance))
        return fmt::format("x_tolerance {} must be finite and at least machine epsilon {:.3g}",
                           options.x_tolerance,
                           std::numeric_limits<double>::epsilon());
    if (!(options.f_tolerance >= 0.0) || !std::isfinite(options.f_tolerance))
        return fmt::format("f_tolerance {} must be finite and >= 0", options.f_tolerance);
    if (options.max_iterations < 1)
        return fmt::format("max_iterations {} must be at least 1", options.max_iterations);
    return std::nullopt;
}

/// Why the bracket is unusable, or nothing.
std::optional<std::string> check_bracket(const Bracket& bracket) {
    if (!std::isfinite(bracket.lower) || !std::isfinite(bracket.upper))
        return fmt::format("bracket [{}, {}] is not finite", bracket.lower, bracket.upper);
    if (!(bracket.lower < bracket.upper))
        return fmt::format(
            "bracket [{}, {}] must have lower < upper", bracket.lower, bracket.upper);
    return std::nullopt;
}

RootResult failed(SolveStatus status, std::string message, const Bracket& bracket) {
    RootResult result;
    result.status = status;
    result.message = std::move(message);
    result.bracket = bracket;
    result.x = std::midpoint(bracket.lower, bracket.upper);
    result.f = std::numeric_limits<double>::quiet_NaN();
    return result;
}

RootResult finished(SolveStatus status, double x, double fx, Bracket bracket, int iterations) {
    RootResult result;
    result.status = status;
    result.x = x;
    result.f = fx;
    result.bracket = bracket;
    result.iterations = iterations;
    if (status == SolveStatus::converged) {
        // x, f and iterations carry the numbers; formatting them on every success cost more
        // than a cheap f (and allocated), in solvers called thousands of times per analysis.
        result.message = "converged";
    } else {
        result.message = fmt::format(
            "no convergence after {} iterations: x = {:.12g}, f(x) = {:.3g}, bracket [{:.12g}, "
            "{:.12g}] of width {:.3g}",
            iterations,
            x,
            fx,
            bracket.lower,
            bracket.upper,
            bracket.width());
    }
    return result;
}

/// The checks every bracketed solver makes before iterating: options, bracket, finite end
/// values, an end that already is a root, a sign change. Returns the early result, if any.
std::optional<RootResult>
screen_ends(const Bracket& bracket, double f_lower, double f_upper, const RootOptions& options) {
    if (!std::isfinite(f_lower) || !std::isfinite(f_upper))
        return failed(SolveStatus::numerical_failure,
                      fmt::format("f is not finite at the bracket ends: f({:.12g}) = {}, "
                                  "f({:.12g}) = {}",
                                  bracket.lower,
                                  f_lower,
                                  bracket.upper,
                                  f_upper),
                      bracket);
    if (std::abs(f_lower) <= options.f_tolerance || std::abs(f_upper) <= options.f_tolerance) {
        const bool lower = std::abs(f_lower) <= std::abs(f_upper);
        return finished(SolveStatus::converged,
                        lower ? bracket.lower : bracket.upper,
                        lower ? f_lower : f_upper,
                        bracket,
                        0);
    }
    if (!changes_sign(f_lower, f_upper))
        return failed(SolveStatus::no_bracket,
                      fmt::format("f does not change sign on [{:.12g}, {:.12g}]: f(lower) = "
                                  "{:.6g}, f(upper) = {:.6g}",
                                  bracket.lower,
                                  bracket.upper,
                                  f_lower,
                                  f_upper),
                      bracket);
    return std::nullopt;
}

/// Thrown through Boost's solver when f is not finite; caught in toms748().
struct NonFiniteValue {
    double x;
    double f;
};

} // namespace

RootResult newton_bisection(FunctionRef<ValueAndDerivative(double)> f,
                            Bracket bracket,
                            const RootOptions& options) {
    if (auto problem = check_bracket(bracket))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    return newton_bisection(f, bracket, std::midpoint(bracket.lower, bracket.upper), options);
}

RootResult newton_bisection(FunctionRef<ValueAndDerivative(double)> f,
                            Bracket bracket,
                            double initial_guess,
                            const RootOptions& options) {
    if (auto problem = check_options(options))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    if (auto problem = check_bracket(bracket))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    if (!(initial_guess >= bracket.lower && initial_guess <= bracket.upper))
        return failed(SolveStatus::invalid_input,
                      fmt::format("initial guess {} lies outside the bracket [{}, {}]",
                                  initial_guess,
                                  bracket.lower,
                                  bracket.upper),
                      bracket);

    const double f_lower = f(bracket.lower).value;
    const double f_upper = f(bracket.upper).value;
    if (auto early = screen_ends(bracket, f_lower, f_upper, options)) return *early;

    // x_neg and x_pos are the ends where f < 0 and f > 0; the root lies between them.
    double x_neg = f_lower < 0.0 ? bracket.lower : bracket.upper;
    double x_pos = f_lower < 0.0 ? bracket.upper : bracket.lower;
    const auto current_bracket = [&] {
        return Bracket{std::min(x_neg, x_pos), std::max(x_neg, x_pos)};
    };

    double x = initial_guess;
    ValueAndDerivative fx = f(x);
    int iterations = 1;
    double step = bracket.width(); // the last step taken
    double step_before = step;     // the one before it
    for (;;) {
        if (!std::isfinite(fx.value))
            return failed(
                SolveStatus::numerical_failure,
                fmt::format(
                    "f is not finite at x = {:.12g} (iteration {}): {}", x, iterations, fx.value),
                current_bracket());
        if (std::abs(fx.value) <= options.f_tolerance)
            return finished(SolveStatus::converged, x, fx.value, current_bracket(), iterations);
        if (fx.value < 0.0) {
            x_neg = x;
        } else {
            x_pos = x;
        }
        const Bracket now = current_bracket();
        if (std::abs(step) <= x_allowance(x, options) || now.width() <= x_allowance(x, options))
            return finished(SolveStatus::converged, x, fx.value, now, iterations);
        if (iterations >= options.max_iterations)
            return finished(SolveStatus::max_iterations, x, fx.value, now, iterations);

        // Newton when its step stays strictly inside the bracket and the step before it was
        // more than twice as long as this one would be (|f| falls fast enough); else bisection.
        const double newton_step = fx.value / fx.derivative;
        const double x_newton = x - newton_step;
        const bool newton_ok = std::isfinite(newton_step) && fx.derivative != 0.0 &&
                               x_newton > now.lower && x_newton < now.upper &&
                               std::abs(2.0 * newton_step) <= std::abs(step_before);
        step_before = step;
        if (newton_ok) {
            step = newton_step;
            x = x_newton;
        } else {
            const double middle = std::midpoint(now.lower, now.upper);
            step = x - middle;
            x = middle;
        }
        fx = f(x);
        ++iterations;
    }
}

RootResult toms748(FunctionRef<double(double)> f, Bracket bracket, const RootOptions& options) {
    if (auto problem = check_options(options))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    if (auto problem = check_bracket(bracket))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    return toms748(f, bracket, f(bracket.lower), f(bracket.upper), options);
}

RootResult toms748(FunctionRef<double(double)> f,
                   Bracket bracket,
                   double f_lower,
                   double f_upper,
                   const RootOptions& options) {
    if (auto problem = check_options(options))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    if (auto problem = check_bracket(bracket))
        return failed(SolveStatus::invalid_input, *problem, bracket);
    if (auto early = screen_ends(bracket, f_lower, f_upper, options)) return *early;

    // f is needed at the ends Boost returns. Each new point replaces the end of the bracket
    // whose f has its sign, so those ends are the last point evaluated on each side of zero
    // (or one where f was taken as zero): three records, no log to allocate. Boost stops on an
    // exact zero only; a value within f_tolerance is passed to it as zero, which makes the
    // f_tolerance rule stop it as well.
    struct Evaluation {
        double x = std::numeric_limits<double>::quiet_NaN();
        double f = std::numeric_limits<double>::quiet_NaN();
    };
    Evaluation negative =
        f_lower < 0.0 ? Evaluation{bracket.lower, f_lower} : Evaluation{bracket.upper, f_upper};
    Evaluation positive =
        f_lower < 0.0 ? Evaluation{bracket.upper, f_upper} : Evaluation{bracket.lower, f_lower};
    Evaluation zero;
    const auto g = [&](double x) {
        const double value = f(x);
        if (!std::isfinite(value)) throw NonFiniteValue{x, value};
        if (std::abs(value) <= options.f_tolerance) {
            zero = {x, value};
            return 0.0;
        }
        (value < 0.0 ? negative : positive) = {x, value};
        return value;
    };
    const auto narrow_enough = [&](double a, double b) {
        return std::abs(b - a) <= x_allowance(std::min(std::abs(a), std::abs(b)), options);
    };
    const auto value_at = [&](double x) {
        for (const Evaluation& e : {zero, negative, positive})
            if (e.x == x) return e.f;
        return f(x);
    };

    auto evaluations = static_cast<std::uintmax_t>(options.max_iterations);
    std::pair<double, double> ends;
    try {
        ends = boost::math::tools::toms748_solve(
            g, bracket.lower, bracket.upper, f_lower, f_upper, narrow_enough, evaluations);
    } catch (const NonFiniteValue& bad) {
        return failed(SolveStatus::numerical_failure,
                      fmt::format("f is not finite at x = {:.12g}: {}", bad.x, bad.f),
                      bracket);
    } catch (const std::exception& error) {
        return failed(SolveStatus::numerical_failure,
                      fmt::format("TOMS 748 failed: {}", error.what()),
                      bracket);
    }

    const Bracket final_bracket{std::min(ends.first, ends.second),
                                std::max(ends.first, ends.second)};
    const double f_first = value_at(final_bracket.lower);
    const double f_second = value_at(final_bracket.upper);
    const bool lower_is_best = std::abs(f_first) <= std::abs(f_second);
    const double x = lower_is_best ? final_bracket.lower : final_bracket.upper;
    const double fx = lower_is_best ? f_first : f_second;
    const int iterations = static_cast<int>(evaluations);
    const bool converged = std::abs(fx) <= options.f_tolerance ||
                           narrow_enough(final_bracket.lower, final_bracket.upper);
    return finished(converged ? SolveStatus::converged : SolveStatus::max_iterations,
                    x,
                    fx,
                    final_bracket,
                    iterations);
}

BracketResult
expand_bracket(FunctionRef<double(double)> f, Bracket initial, const BracketOptions& options) {
    BracketResult result;
    result.bracket = initial;
    const auto reject = [&](std::string message) {
        result.status = SolveStatus::invalid_input;
        result.message = std::move(message);
        return result;
    };
    if (!(options.growth_factor > 0.0) || !std::isfinite(options.growth_factor))
        return reject(
            fmt::format("growth_factor {} must be finite and > 0", options.growth_factor));
    if (options.max_expansions < 0)
        return reject(fmt::format("max_expansions {} must be >= 0", options.max_expansions));
    if (!(options.lower_limit < options.upper_limit))
        return reject(fmt::format(
            "limits [{}, {}] must have lower < upper", options.lower_limit, options.upper_limit));
    if (auto problem = check_bracket(initial)) return reject(*problem);
    if (initial.lower < options.lower_limit || initial.upper > options.upper_limit)
        return reject(fmt::format("initial interval [{}, {}] leaves the limits [{}, {}]",
                                  initial.lower,
                                  initial.upper,
                                  options.lower_limit,
                                  options.upper_limit));

    double a = initial.lower;
    double b = initial.upper;
    double fa = f(a);
    double fb = f(b);
    for (int expansions = 0;; ++expansions) {
        result.bracket = {a, b};
        result.f_lower = fa;
        result.f_upper = fb;
        result.iterations = expansions;
        if (!std::isfinite(fa) || !std::isfinite(fb)) {
            result.status = SolveStatus::numerical_failure;
            result.message =
                fmt::format("f is not finite: f({:.12g}) = {}, f({:.12g}) = {}", a, fa, b, fb);
            return result;
        }
        if (changes_sign(fa, fb)) {
            result.status = SolveStatus::converged;
            result.message =
                fmt::format("bracket [{:.12g}, {:.12g}] after {} expansions: f = {:.6g}, {:.6g}",
                            a,
                            b,
                            expansions,
                            fa,
                            fb);
            return result;
        }
        const bool lower_free = a > options.lower_limit;
        const bool upper_free = b < options.upper_limit;
        if (expansions >= options.max_expansions || (!lower_free && !upper_free)) {
            result.status = SolveStatus::no_bracket;
            result.message = fmt::format(
                "no sign change found after {} expansions: [{:.12g}, {:.12g}] (limits [{}, {}]) "
                "has f = {:.6g}, {:.6g}",
                expansions,
                a,
                b,
                options.lower_limit,
                options.upper_limit,
                fa,
                fb);
            return result;
        }
        // Move the end nearer to a root (smaller |f|), unless it is held by its limit.
        const double step = options.growth_factor * (b - a);
        const bool move_lower = lower_free && (!upper_free || std::abs(fa) < std::abs(fb));
        if (move_lower) {
            a = std::max(options.lower_limit, a - step);
            fa = f(a);
        } else {
            b = std::min(options.upper_limit, b + step);
            fb = f(b);
        }
    }
}

} // namespace hawser
