#pragma once
// The outcome of an iterative solver (style.md E1): every solver of hawser returns a result
// struct with a SolveStatus, the iterations it took, its residual and a message that carries
// the numbers. Solvers never throw for non-convergence; an analysis that cannot go on without
// the answer calls require_converged(), which turns a failed result into ConvergenceError.

#include <concepts>
#include <string_view>
#include <type_traits>
#include <utility>

#include "hawser/core/error.hpp"

namespace hawser {

/// How an iterative solver stopped.
enum class SolveStatus {
    converged,         ///< the stopping rule of the solver's options was met
    max_iterations,    ///< the iteration cap was reached before the stopping rule
    invalid_input,     ///< inputs or options were rejected before any iteration
    numerical_failure, ///< a non-finite value or a breakdown stopped the solver
    no_bracket,        ///< the interval given (or searched) holds no sign change of f
};

/// "converged", "max_iterations", ... (the enumerator's name).
[[nodiscard]] std::string_view to_string(SolveStatus status) noexcept;

/// Throws ConvergenceError{solver, iterations, residual} with the message
/// "<solver> did not converge (<status>): <message>".
[[noreturn]] void throw_convergence_error(std::string_view solver,
                                          SolveStatus status,
                                          int iterations,
                                          double residual,
                                          std::string_view message);

/// A solver result as style.md E1 describes it: status, ok(), iterations, message and a
/// residual, either as a member `residual` or as the function value `f` of a root finder.
template <typename Result>
concept SolverResult = requires(const Result& result) {
    { result.ok() } -> std::convertible_to<bool>;
    { result.status } -> std::convertible_to<SolveStatus>;
    { result.iterations } -> std::convertible_to<int>;
    { result.message } -> std::convertible_to<std::string_view>;
}
&&(
    requires(const Result& result) {
        { result.residual } -> std::convertible_to<double>;
    } ||
    requires(const Result& result) {
        { result.f } -> std::convertible_to<double>;
    });

namespace detail {
template <SolverResult Result> double residual_of(const Result& result) {
    if constexpr (requires { result.residual; }) {
        return static_cast<double>(result.residual);
    } else {
        return static_cast<double>(result.f);
    }
}
} // namespace detail

/// Returns `result` when it converged, else throws ConvergenceError carrying the solver's name,
/// iterations, residual and message. For an analysis that cannot go on without the answer.
template <SolverResult Result>
const Result& require_converged(const Result& result, std::string_view solver) {
    if (!result.ok()) {
        throw_convergence_error(
            solver, result.status, result.iterations, detail::residual_of(result), result.message);
    }
    return result;
}

/// The same for a temporary: returns it by value, so that
/// `const auto& r = require_converged(solve(...), "name");` does not dangle.
template <SolverResult Result>
requires(!std::is_lvalue_reference_v<Result>) Result
    require_converged(Result&& result, std::string_view solver) {
    require_converged(static_cast<const Result&>(result), solver);
    return std::move(result);
}

} // namespace hawser
