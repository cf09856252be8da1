#include "hawser/io/frequency_grid.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::io {

namespace {

/// Fraction of a step by which B may miss the grid and still be its last point.
constexpr double end_tolerance = 1e-6;

[[noreturn]] void refuse(std::string_view option, std::string_view text, std::string_view why) {
    throw InputError({}, fmt::format("{} '{}': {}", option, text, why));
}

double number(std::string_view option, std::string_view whole, std::string_view item) {
    double value = 0.0;
    const auto* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, value);
    if (item.empty() || ec != std::errc{} || ptr != end || !std::isfinite(value))
        refuse(option, whole, fmt::format("'{}' is not a number", item));
    return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> items;
    std::size_t start = 0;
    while (true) {
        const auto at = text.find(separator, start);
        items.push_back(text.substr(start, at == std::string_view::npos ? at : at - start));
        if (at == std::string_view::npos) return items;
        start = at + 1;
    }
}

} // namespace

std::vector<double>
parse_signed_grid(std::string_view option, std::string_view text, const GridLimit& limit) {
    const auto too_many = [&](double count) {
        refuse(
            option,
            text,
            fmt::format(
                "{:.6g} points, more than the limit of {} ({})", count, limit.points, limit.name));
    };
    std::vector<double> values;
    if (text.find(':') != std::string_view::npos) {
        const auto items = split(text, ':');
        if (items.size() != 3) refuse(option, text, "expected A:B:STEP or a comma-separated list");
        const double a = number(option, text, items[0]);
        const double b = number(option, text, items[1]);
        const double step = number(option, text, items[2]);
        if (!(step > 0.0)) refuse(option, text, "STEP must be positive");
        if (b < a) refuse(option, text, "B must not be below A");
        const double count = std::floor((b - a) / step + end_tolerance) + 1.0;
        if (!(count <= static_cast<double>(limit.points))) too_many(count);
        for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
            values.push_back(a + static_cast<double>(i) * step);
    } else {
        const auto items = split(text, ',');
        if (items.size() > limit.points) too_many(static_cast<double>(items.size()));
        for (const auto item : items)
            values.push_back(number(option, text, item));
        for (std::size_t i = 1; i < values.size(); ++i)
            if (!(values[i] > values[i - 1])) refuse(option, text, "values must increase strictly");
    }
    return values;
}

std::vector<double>
parse_grid(std::string_view option, std::string_view text, const GridLimit& limit) {
    auto values = parse_signed_grid(option, text, limit);
    if (values.front() < 0.0) refuse(option, text, "frequencies must not be negative");
    return values;
}

} // namespace hawser::io
