#pragma once
// The error types of hawser (style.md 3.3, architecture.md "Errors"): bad input, a method that
// does not apply to the given input, a solver an analysis depends on that could not converge,
// and a bug. Only these cross the library boundary; no bare standard exception does.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace hawser {

/// Where a piece of input stood: file name (or a case-file key, or a command-line option),
/// 1-based line and column (0 = unknown), and the field of the format or the parameter of the
/// function that was given the value.
struct SourceLocation {
    SourceLocation() = default;
    SourceLocation(std::string file_name,
                   std::size_t line_number = 0,
                   std::size_t column_number = 0,
                   std::string field_name = {})
        : file(std::move(file_name)), line(line_number), column(column_number),
          field(std::move(field_name)) {}

    std::string file;
    std::size_t line = 0;
    std::size_t column = 0;
    std::string field;

    /// "file:line:column", leaving out the parts that are unknown; "field 'X'" when only the
    /// field is known; "<input>" when nothing is.
    [[nodiscard]] std::string to_string() const;
};

/// Bad input: a file, a command-line argument, a menu entry or a value a library caller passed.
/// `what()` is the bare message; `describe()` prefixes it with the location.
class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    [[nodiscard]] const SourceLocation& where() const noexcept { return where_; }
    /// "mooring.mim:42:21: error: field 'EMOD' expects a number, found \"7.5e9x\"".
    [[nodiscard]] std::string describe() const;

private:
    SourceLocation where_;
};

/// A bad value passed to a library function: InputError located at the parameter `field`
/// (e.g. "JonswapParameters::hs" or "--dt"), without a file.
[[nodiscard]] InputError invalid_value(std::string_view field, const std::string& message);

/// Throws invalid_value at `field` unless `value` is finite and > 0.
void require_positive(double value, std::string_view field);

/// Throws invalid_value at `field` unless `value` is finite and >= 0.
void require_non_negative(double value, std::string_view field);

/// `error` placed at `at` (its file, line and column): for a reader that passed a value to a lower
/// layer and got it back as an InputError. The field of `error` is kept (`at`'s when it names
/// none), and `context`, when given, goes before the message ("environment: ..."). An `error`
/// that already names a file is more precise than `at` and keeps its location.
[[nodiscard]] InputError
located(const InputError& error, const SourceLocation& at, std::string_view context = {});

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

/// A broken invariant: a bug in hawser, never the user's input. Thrown by HAWSER_ASSERT.
class InternalError : public std::logic_error {
public:
    explicit InternalError(const std::string& message);
};

namespace detail {
[[noreturn]] void
assertion_failed(const char* condition, const char* file, int line, std::string_view message);
} // namespace detail

} // namespace hawser

/// Checks an invariant the code relies on (not user input: that is InputError). Active in every
/// build type, because a wrong tension is worse than none; throws hawser::InternalError naming
/// the condition, the source file and line.
#define HAWSER_ASSERT(condition, message)                                                          \
    do {                                                                                           \
        if (!(condition)) [[unlikely]]                                                             \
            ::hawser::detail::assertion_failed(#condition, __FILE__, __LINE__, (message));         \
    } while (false)
