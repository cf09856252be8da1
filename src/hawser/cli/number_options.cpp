#include "hawser/cli/number_options.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/error.hpp"

namespace hawser::cli {

namespace {

constexpr std::string_view blanks = " \t";

std::string_view trimmed(std::string_view s) {
    const auto first = s.find_first_not_of(blanks);
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

/// The number `item` spells in full, or none.
std::optional<double> number(std::string_view item) {
    if (!item.empty() && item.front() == '+') item.remove_prefix(1);
    double value = 0.0;
    const auto* end = item.data() + item.size();
    const auto [stop, error] = std::from_chars(item.data(), end, value);
    if (item.empty() || error != std::errc() || stop != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace

std::vector<double> parse_numbers(std::string_view option,
                                  std::string_view text,
                                  std::initializer_list<std::size_t> counts) {
    const auto fail = [&](const std::string& what) {
        return InputError({std::string(option)},
                          fmt::format("'{}': {}; expects {} comma-separated numbers",
                                      text,
                                      what,
                                      fmt::join(counts, " or ")));
    };
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const auto item = trimmed(text.substr(start, comma - start));
        const auto value = number(item);
        if (!value)
            throw fail(fmt::format("item {} '{}' is not a number", values.size() + 1, item));
        values.push_back(*value);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    bool allowed = false;
    for (const auto n : counts)
        allowed = allowed || values.size() == n;
    if (!allowed)
        throw fail(fmt::format("{} number{} given", values.size(), values.size() == 1 ? "" : "s"));
    return values;
}

Vec3 parse_point(std::string_view option, std::string_view text) {
    const auto v = parse_numbers(option, text, {2, 3});
    return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

} // namespace hawser::cli
