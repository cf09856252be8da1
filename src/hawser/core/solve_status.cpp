#include "hawser/core/solve_status.hpp"

#include <string>

#include <fmt/format.h>

namespace hawser {

std::string_view to_string(SolveStatus status) noexcept {
    switch (status) {
    case SolveStatus::converged:
        return "converged";
    case SolveStatus::max_iterations:
        return "max_iterations";
    case SolveStatus::invalid_input:
        return "invalid_input";
    case SolveStatus::numerical_failure:
        return "numerical_failure";
    case SolveStatus::no_bracket:
        return "no_bracket";
    }
    return "unknown";
}

void throw_convergence_error(std::string_view solver,
                             SolveStatus status,
                             int iterations,
                             double residual,
                             std::string_view message) {
    throw ConvergenceError(
        std::string(solver),
        iterations,
        residual,
        fmt::format("{} did not converge ({}): {}", solver, to_string(status), message));
}

} // namespace hawser
