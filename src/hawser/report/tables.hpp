#pragma once
// Building blocks of the MIMOSA-style result tables (dialogue.md §8, layout conventions): a title
// between asterisks with a dashed underline, and labelled values with the colon in column 48.
// Every function returns text ending in '\n'; nothing is printed here.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hawser::report {

/// 1-based column of the colon of a labelled line (dialogue.md §8).
inline constexpr std::size_t colon_column = 48;

/// The value field of a labelled line: F8.2.
inline constexpr int value_width = 8;
inline constexpr int value_decimals = 2;

/// " * <title> *" and a dashed line under it from column 2 to the closing asterisk.
[[nodiscard]] std::string title_block(std::string_view title);

/// " <label> ...... : <value>": label, one blank, dots up to column 46, one blank, the colon in
/// column 48, one blank, the value. A label too long for the dots ends directly before the colon;
/// one longer than 47 characters pushes the colon to the right.
[[nodiscard]] std::string labelled_line(std::string_view label, std::string_view value);

/// A number in Fortran F<width>.<decimals> style, right-justified; a value that rounds to zero
/// prints without a sign ("0.00", not "-0.00"). A value too wide for `width` widens the field
/// instead of printing asterisks.
[[nodiscard]] std::string fixed(double value, int width, int decimals);

/// labelled_line(label, "<F8.2 value> <unit>"), or without the unit when `unit` is empty.
[[nodiscard]] std::string
labelled_value(std::string_view label, double value, std::string_view unit);

/// An angle `radians` in degrees as "<F8.2> deg".
[[nodiscard]] std::string degrees(double radians);

/// A direction `radians` as a bearing in degrees, in [0, 360).
[[nodiscard]] double bearing_deg(double radians);

/// "warning: <w>\n" for each of `warnings` (for stderr); empty without warnings.
[[nodiscard]] std::string warning_lines(const std::vector<std::string>& warnings);

} // namespace hawser::report
