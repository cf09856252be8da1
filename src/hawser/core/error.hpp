#pragma once
// The error types of hawser (style.md 3.3): bad input, a solver that could not converge and a
// method that does not apply to the given input.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hawser {

/// Where a piece of input stood: file name, 1-based line and column (0 = unknown).
struct SourceLocation {
    std::string file;
    std::size_t line = 0;
    std::size_t column = 0;

    /// "file:line:column", leaving out the parts that are unknown.
    [[nodiscard]] std::string to_string() const;
};

/// Bad input: a file, a command-line argument or a menu entry. `what()` is the bare message;
/// `describe()` prefixes it with the location.
class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    [[nodiscard]] const SourceLocation& where() const noexcept { return where_; }
    /// "mooring.mim:42:21: error: field 'EMOD' expects a number, found \"7.5e9x\"".
    [[nodiscard]] std::string describe() const;

private:
    SourceLocation where_;
};

/// A solver that an analysis depends on stopped short of its tolerance.
class ConvergenceError : public std::runtime_error {
public:
    ConvergenceError(std::string solver,
                     int iterations,
                     double residual,
                     const std::string& message);
    [[nodiscard]] const std::string& solver() const noexcept { return solver_; }
    [[nodiscard]] int iterations() const noexcept { return iterations_; }
    [[nodiscard]] double residual() const noexcept { return residual_; }

private:
    std::string solver_;
    int iterations_;
    double residual_;
};

/// The chosen method of calculation is not valid for this input (MIMOSA prints
/// "** Chosen method of calculation not applicable **").
class NotApplicable : public std::runtime_error {
public:
    explicit NotApplicable(const std::string& reason);
};

} // namespace hawser
