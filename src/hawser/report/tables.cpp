#include "hawser/report/tables.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/units.hpp"

namespace hawser::report {

namespace {
constexpr std::size_t dots_end_column = colon_column - 2; // the dots stop one blank before ':'
using constants::full_circle_deg;
} // namespace

std::string title_block(std::string_view title) {
    const std::string heading = fmt::format("* {} *", title);
    return fmt::format(" {}\n {}\n", heading, std::string(heading.size(), '-'));
}

std::string labelled_line(std::string_view label, std::string_view value) {
    std::string line = fmt::format(" {}", label);
    if (line.size() + 1 < dots_end_column) {
        line += ' ';
        line.append(dots_end_column - line.size(), '.');
    }
    if (line.size() + 1 < colon_column) line.append(colon_column - 1 - line.size(), ' ');
    line += ':';
    if (!value.empty()) {
        line += ' ';
        line += value;
    }
    line += '\n';
    return line;
}

std::string fixed(double value, int width, int decimals) {
    std::string text = fmt::format("{:{}.{}f}", value, width, decimals);
    const auto sign = text.find('-');
    if (sign != std::string::npos &&
        text.find_first_not_of(" -0.", sign) == std::string::npos) { // "-0.00"
        text.erase(sign, 1);
        text.insert(0, 1, ' ');
    }
    return text;
}

std::string labelled_value(std::string_view label, double value, std::string_view unit) {
    std::string text = fixed(value, value_width, value_decimals);
    if (!unit.empty()) {
        text += ' ';
        text += unit;
    }
    return labelled_line(label, text);
}

std::string degrees(double radians) {
    return fmt::format("{} deg", fixed(units::to_degrees(radians), value_width, value_decimals));
}

double bearing_deg(double radians) {
    const double d = std::fmod(units::to_degrees(radians), full_circle_deg);
    return d < 0.0 ? d + full_circle_deg : d;
}

std::string warning_lines(const std::vector<std::string>& warnings) {
    std::string text;
    for (const auto& w : warnings)
        text += fmt::format("warning: {}\n", w);
    return text;
}

} // namespace hawser::report
