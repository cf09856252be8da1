#include "hawser/core/error.hpp"

#include <fmt/format.h>

namespace hawser {

std::string SourceLocation::to_string() const {
    std::string text = file.empty() ? std::string("<input>") : file;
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

ConvergenceError::ConvergenceError(std::string solver,
                                   int iterations,
                                   double residual,
                                   const std::string& message)
    : std::runtime_error(message), solver_(std::move(solver)), iterations_(iterations),
      residual_(residual) {}

NotApplicable::NotApplicable(const std::string& reason) : std::runtime_error(reason) {}

} // namespace hawser
