#include "hawser/core/error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace hawser {

std::string SourceLocation::to_string() const {
    if (file.empty())
        return field.empty() ? std::string("<input>") : fmt::format("field '{}'", field);
    std::string text = file;
    if (line > 0) {
        text += fmt::format(":{}", line);
        if (column > 0) text += fmt::format(":{}", column);
    }
    return text;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(message), where_(std::move(where)) {}

std::string InputError::describe() const {
    return fmt::format("{}: error: {}", where_.to_string(), what());
}

InputError invalid_value(std::string_view field, const std::string& message) {
    return InputError(SourceLocation({}, 0, 0, std::string(field)), message);
}

void require_positive(double value, std::string_view field) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw invalid_value(field, fmt::format("must be finite and > 0, found {}", value));
}

void require_non_negative(double value, std::string_view field) {
    if (!(value >= 0.0) || !std::isfinite(value))
        throw invalid_value(field, fmt::format("must be finite and >= 0, found {}", value));
}

InputError located(const InputError& error, const SourceLocation& at, std::string_view context) {
    const std::string message =
        context.empty() ? std::string(error.what()) : fmt::format("{}: {}", context, error.what());
    if (!error.where().file.empty()) return InputError(error.where(), message);
    return InputError(SourceLocation(at.file,
                                     at.line,
                                     at.column,
                                     error.where().field.empty() ? at.field : error.where().field),
                      message);
}

ConvergenceError::ConvergenceError(std::string solver,
                                   int iterations,
                                   double residual,
                                   const std::string& message)
    : std::runtime_error(message), solver_(std::move(solver)), iterations_(iterations),
      residual_(residual) {}

NotApplicable::NotApplicable(const std::string& reason) : std::runtime_error(reason) {}

InternalError::InternalError(const std::string& message) : std::logic_error(message) {}

namespace detail {
void assertion_failed(const char* condition, const char* file, int line, std::string_view message) {
    throw InternalError(
        fmt::format("internal error at {}:{}: {} ({} is false)", file, line, message, condition));
}
} // namespace detail

} // namespace hawser
