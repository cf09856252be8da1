#pragma once
// One-dimensional root finding for the solvers (architecture.md, "Key numerical designs"):
//   newton_bisection  safeguarded Newton on a bracket (f and f' given), the "rtsafe" scheme:
//                     a Newton step is taken when it stays inside the bracket and shrinks |f|
//                     fast enough, a bisection step otherwise;
//   toms748           derivative-free bracketed solver: Boost.Math's TOMS Algorithm 748
//                     (Alefeld, Potra and Shi 1995), wrapped in hawser's options and result;
//   expand_bracket    widens an interval until f changes sign.
// None of them throws for a failure: the result carries a SolveStatus and a message with the
// numbers (style.md E1). require_converged() (solve_status.hpp) turns a failure into
// ConvergenceError for an analysis that cannot go on without the root.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "hawser/core/solve_status.hpp"

namespace hawser {

/// A non-owning reference to a callable (lambda, function object or function), so that a solver
/// takes any of them without a heap allocation. It must not outlive the callable: pass lambdas
/// directly to the solver.
template <typename Signature> class FunctionRef;

template <typename R, typename... Args> class FunctionRef<R(Args...)> {
public:
    template <typename F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, FunctionRef> &&
             std::is_invocable_r_v<R, std::remove_reference_t<F>&, Args...>)
        FunctionRef(F&& callable)
    noexcept { // NOLINT(google-explicit-constructor): binds lambdas
        using Target = std::remove_reference_t<F>;
        if constexpr (std::is_function_v<Target>) {
            target_.function = reinterpret_cast<void (*)()>(&callable);
            call_ = [](Pointer target, Args... args) -> R {
                return std::invoke(reinterpret_cast<Target*>(target.function),
                                   std::forward<Args>(args)...);
            };
        } else {
            target_.object = const_cast<void*>(static_cast<const void*>(std::addressof(callable)));
            call_ = [](Pointer target, Args... args) -> R {
                return std::invoke(*static_cast<Target*>(target.object),
                                   std::forward<Args>(args)...);
            };
        }
    }

    R operator()(Args... args) const { return call_(target_, std::forward<Args>(args)...); }

private:
    union Pointer {
        void* object;
        void (*function)();
    };
    Pointer target_{nullptr};
    R (*call_)(Pointer, Args...) = nullptr;
};

/// A function value with its derivative at one point, for newton_bisection.
struct ValueAndDerivative {
    double value = 0.0;      ///< f(x)
    double derivative = 0.0; ///< f'(x)
};

/// A closed interval of the unknown, lower < upper.
struct Bracket {
    double lower = 0.0;
    double upper = 0.0;

    [[nodiscard]] double width() const noexcept { return upper - lower; }
};

/// Stopping rules of the root finders. Iteration stops at the first rule met.
struct RootOptions {
    /// Converged when the last step, or the bracket known to hold the root, is no wider than
    /// x_tolerance·(1 + |x|): a relative tolerance for |x| >> 1, an absolute one for |x| << 1.
    /// Must be at least machine epsilon (2.2e-16), the best that doubles can resolve [-].
    double x_tolerance = 1e-12;
    /// Converged when |f(x)| <= f_tolerance [unit of f]. The default 0 accepts only an exact
    /// zero, so that the x rule decides; set it when f has a known scale (a force balance in N).
    double f_tolerance = 0.0;
    /// Stop with status max_iterations after this many iterations; one iteration is one new
    /// evaluation of f (and f') after the two at the bracket ends. Must be at least 1.
    int max_iterations = 100;
};

/// Outcome of a root finder.
struct RootResult {
    double x = 0.0;     ///< best estimate of the root
    double f = 0.0;     ///< f(x): the residual [unit of f]
    Bracket bracket;    ///< last interval known to hold a sign change of f
    int iterations = 0; ///< evaluations after the two at the bracket ends
    SolveStatus status = SolveStatus::invalid_input;
    /// "converged" (x, f and iterations carry the numbers), or what stopped the solver, with
    /// its numbers: "no convergence after 2 iterations: x = 0.7390851, f(x) = 3e-09, ...".
    std::string message;

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Safeguarded Newton–bisection on `bracket`, which must hold a sign change of f (an end where
/// |f| <= f_tolerance is returned at once). Starts from the middle of the bracket.
/// Status: converged, max_iterations, no_bracket, invalid_input (bad bracket or options) or
/// numerical_failure (f not finite; a non-finite or zero derivative only forces bisection).
[[nodiscard]] RootResult newton_bisection(FunctionRef<ValueAndDerivative(double)> f,
                                          Bracket bracket,
                                          const RootOptions& options = {});

/// The same, starting from `initial_guess`, which must lie in the bracket.
[[nodiscard]] RootResult newton_bisection(FunctionRef<ValueAndDerivative(double)> f,
                                          Bracket bracket,
                                          double initial_guess,
                                          const RootOptions& options = {});

/// Derivative-free root of f on `bracket` by TOMS Algorithm 748 (Boost.Math): superlinear with
/// guaranteed bracketing. Same statuses as newton_bisection; the returned x is the end of the
/// final bracket with the smaller |f|.
[[nodiscard]] RootResult
toms748(FunctionRef<double(double)> f, Bracket bracket, const RootOptions& options = {});

/// The same with f already known at the ends, f_lower = f(bracket.lower) and f_upper =
/// f(bracket.upper) (as expand_bracket returns them), so that they are not evaluated again.
[[nodiscard]] RootResult toms748(FunctionRef<double(double)> f,
                                 Bracket bracket,
                                 double f_lower,
                                 double f_upper,
                                 const RootOptions& options = {});

/// How expand_bracket searches.
struct BracketOptions {
    /// Each expansion moves the end with the smaller |f| outwards by this multiple of the
    /// current width [-]; must be > 0.
    double growth_factor = 1.6;
    /// Stop with status no_bracket after this many expansions (function evaluations after the
    /// two at the initial ends). Must be at least 0.
    int max_expansions = 50;
    /// The domain of the unknown: the bracket never leaves [lower_limit, upper_limit], e.g.
    /// lower_limit = 0 for a tension. The initial interval must lie inside it.
    double lower_limit = -std::numeric_limits<double>::infinity();
    double upper_limit = std::numeric_limits<double>::infinity();
};

/// Outcome of expand_bracket.
struct BracketResult {
    Bracket bracket;      ///< the interval reached; holds a sign change when ok()
    double f_lower = 0.0; ///< f(bracket.lower)
    double f_upper = 0.0; ///< f(bracket.upper)
    int iterations = 0;   ///< expansions made
    SolveStatus status = SolveStatus::invalid_input; ///< converged, no_bracket, invalid_input
                                                     ///< or numerical_failure
    std::string message;

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Widens `initial` until f changes sign between its ends (or is zero at one), within the
/// limits of `options`. Status no_bracket when the expansions or the limits run out first.
[[nodiscard]] BracketResult
expand_bracket(FunctionRef<double(double)> f, Bracket initial, const BracketOptions& options = {});

} // namespace hawser
