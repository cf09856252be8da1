// The writing half of the free format (tokenizer.hpp): reals that read back to the same double
// after the reader's unit conversion, and records that fit 80 columns.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "hawser/io/tokenizer.hpp"

namespace hawser::io {

namespace {

/// Significant digits that identify any double (IEEE binary64).
constexpr int max_significant_digits = 17;
/// Neighbouring doubles tried when no decimal of the quotient reproduces the value.
constexpr int neighbour_steps = 16;
/// Decimal exponents written in fixed notation by the readable form (1E-4 <= |x| < 1E6).
constexpr int readable_fixed_min_exponent = -4;
constexpr int readable_fixed_max_exponent = 5;
/// Exponent range in which the compact form also tries fixed notation.
constexpr int compact_fixed_exponent_span = 24;

/// A decimal number: sign, significant digits (no trailing zeros) and the decimal exponent of
/// the first digit, value = d.ddd * 10^exponent.
struct Decimal {
    bool negative = false;
    std::string digits;
    int exponent = 0;
};

/// `value` rounded to `digits` significant digits (or the shortest round-trip form when
/// digits == 0).
Decimal to_decimal(double value, int digits) {
    constexpr std::size_t buffer_size = 64;
    char buffer[buffer_size];
    const auto result =
        digits > 0
            ? std::to_chars(
                  buffer, buffer + buffer_size, value, std::chars_format::scientific, digits - 1)
            : std::to_chars(buffer, buffer + buffer_size, value, std::chars_format::scientific);
    const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
    Decimal decimal;
    std::size_t i = 0;
    if (text[i] == '-') {
        decimal.negative = true;
        ++i;
    }
    const std::size_t e = text.find('e');
    for (; i < e; ++i) {
        if (text[i] != '.') decimal.digits += text[i];
    }
    std::from_chars(text.data() + e + (text[e + 1] == '+' ? 2 : 1),
                    text.data() + text.size(),
                    decimal.exponent);
    while (decimal.digits.size() > 1 && decimal.digits.back() == '0')
        decimal.digits.pop_back();
    return decimal;
}

std::string zeros(int count) {
    return std::string(static_cast<std::size_t>(count), '0');
}

/// Fixed notation; `trailing_point` writes "900." rather than "900", `leading_zero` "0.5".
/// (Strings are built with append: GCC 12 warns falsely on `"." + std::string`.)
std::string fixed_form(const Decimal& d, bool trailing_point, bool leading_zero) {
    const int n = static_cast<int>(d.digits.size());
    std::string text = d.negative ? "-" : "";
    if (d.exponent >= n - 1) {
        text.append(d.digits).append(zeros(d.exponent - n + 1));
        if (trailing_point) text.push_back('.');
    } else if (d.exponent >= 0) {
        const auto integer_digits = static_cast<std::size_t>(d.exponent + 1);
        text.append(d.digits, 0, integer_digits).push_back('.');
        text.append(d.digits, integer_digits);
    } else {
        text.append(leading_zero ? "0." : ".").append(zeros(-d.exponent - 1)).append(d.digits);
    }
    return text;
}

/// The digits with the point after `integer_digits` of them, and the exponent that makes it right.
std::string exponent_form(const Decimal& d, std::size_t integer_digits) {
    std::string text = d.negative ? "-" : "";
    text.append(d.digits, 0, integer_digits);
    if (integer_digits < d.digits.size()) {
        text.push_back('.');
        text.append(d.digits, integer_digits);
    }
    const int exponent = d.exponent - static_cast<int>(integer_digits) + 1;
    if (exponent != 0) text.append(fmt::format("E{}", exponent));
    return text;
}

std::string readable_form(const Decimal& d) {
    if (d.exponent >= readable_fixed_min_exponent && d.exponent <= readable_fixed_max_exponent) {
        return fixed_form(d, true, true);
    }
    return exponent_form(d, 1);
}

/// The shortest text of these digits: fixed notation or any placement of the point with an
/// exponent, without a leading zero, a trailing point or a '+'.
std::string compact_form(const Decimal& d) {
    std::string best;
    if (std::abs(d.exponent) <= compact_fixed_exponent_span) best = fixed_form(d, false, false);
    for (std::size_t j = 0; j <= d.digits.size(); ++j) {
        std::string candidate = exponent_form(d, j);
        if (best.empty() || candidate.size() < best.size()) best = std::move(candidate);
    }
    return best;
}

bool reads_back(const Decimal& d, double value, double unit) {
    const auto parsed = parse_number(exponent_form(d, 1));
    return parsed && *parsed * unit == value;
}

RealText make_text(const Decimal& d, bool exact) {
    return {readable_form(d), compact_form(d), static_cast<int>(d.digits.size()), exact};
}

/// Last resort: a double next to the quotient whose shortest form reads back exactly.
std::optional<Decimal> search_neighbours(double quotient, double value, double unit) {
    double up = quotient;
    double down = quotient;
    for (int step = 0; step < neighbour_steps; ++step) {
        up = std::nextafter(up, INFINITY);
        down = std::nextafter(down, -INFINITY);
        for (const double candidate : {up, down}) {
            const Decimal d = to_decimal(candidate, 0);
            if (reads_back(d, value, unit)) return d;
        }
    }
    return std::nullopt;
}

std::string join(const std::vector<std::string>& items) {
    std::string line;
    for (const auto& item : items) {
        if (!line.empty()) line += ' ';
        line += item;
    }
    return line;
}

} // namespace

RealText format_real(double value, double unit, int max_digits) {
    if (!std::isfinite(value)) {
        throw invalid_value("format_real(value)",
                            fmt::format("cannot write the non-finite value {}", value));
    }
    if (value == 0.0) return {"0.", "0", 1, true};
    const double quotient = value / unit;
    if (!std::isfinite(quotient) || quotient == 0.0) {
        throw invalid_value(
            "format_real(value)",
            fmt::format("cannot write {} in units of {}: out of range", value, unit));
    }
    const int limit = std::clamp(max_digits, 1, max_significant_digits);
    for (int digits = 1; digits <= limit; ++digits) {
        const Decimal d = to_decimal(quotient, digits);
        if (reads_back(d, value, unit)) return make_text(d, true);
    }
    if (limit == max_significant_digits) {
        if (const auto d = search_neighbours(quotient, value, unit)) return make_text(*d, true);
    }
    return make_text(to_decimal(quotient, limit), false);
}

RecordWriter& RecordWriter::integer(long long value) {
    items_.push_back({std::to_string(value), 0.0, 1.0, false});
    return *this;
}

RecordWriter& RecordWriter::real(double value, double unit) {
    items_.push_back({{}, value, unit, true});
    return *this;
}

RecordWriter& RecordWriter::word(std::string_view text) {
    items_.push_back({std::string(text), 0.0, 1.0, false});
    return *this;
}

std::string RecordWriter::str(bool* exact, std::span<const std::string_view> names) const {
    std::vector<RealText> reals;
    std::vector<std::string> readable;
    std::vector<std::string> compact;
    bool all_exact = true;
    for (std::size_t i = 0; i < items_.size(); ++i) {
        const Item& item = items_[i];
        try {
            reals.push_back(item.is_real ? format_real(item.value, item.unit) : RealText{});
        } catch (const InputError& e) {
            const std::string field =
                i < names.size() ? std::string(names[i]) : fmt::format("item {}", i + 1);
            throw invalid_value(field, fmt::format("{}: {}", field, e.what()));
        }
        all_exact = all_exact && reals.back().exact;
        readable.push_back(item.is_real ? reals.back().readable : item.fixed);
        compact.push_back(item.is_real ? reals.back().compact : item.fixed);
    }
    if (exact) *exact = all_exact;
    if (std::string line = join(readable); line.size() <= free_format::line_width) return line;
    std::string line = join(compact);
    // Shorten the longest reals one digit at a time until the record fits (lossy, reported).
    for (int digits = max_significant_digits - 1;
         line.size() > free_format::line_width && digits >= 1;
         --digits) {
        for (std::size_t i = 0; i < items_.size(); ++i) {
            if (items_[i].is_real && reals[i].digits > digits) {
                compact[i] = format_real(items_[i].value, items_[i].unit, digits).compact;
                if (exact) *exact = false;
            }
        }
        line = join(compact);
    }
    return line;
}

} // namespace hawser::io
