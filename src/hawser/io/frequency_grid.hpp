#pragma once
// Frequency grids (and other grids) given on the command line: `A:B:STEP` (A, A + STEP, ... up to
// B) or a comma-separated list.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hawser::io {

/// A largest number of grid points, and its name for messages.
struct GridLimit {
    std::size_t points = 0;
    std::string_view name;
};

/// The grid limits of the command line's options, by use: what one point costs decides.
namespace grid_limits {
/// `restoring --offsets` and `--yaw`: each point solves every line and the thruster allocation
/// at a pose (about 50 us for the 12-line example) and prints a row. 10 000 points are half a
/// second and a 10 000-row table, where a restoring curve has tens of points.
inline constexpr GridLimit restoring{10'000, "grid_limits::restoring"};
/// `spectrum --omega` and `--freq`: each point evaluates every spectrum (microseconds) and prints
/// a row. 100 000 points resolve 1e-5 rad/s over 0-1 rad/s, far finer than any spectral peak
/// (the narrowest JONSWAP peak is some 0.02 rad/s wide), in a table of a few megabytes.
inline constexpr GridLimit spectrum{100'000, "grid_limits::spectrum"};
} // namespace grid_limits

/// The values of `text`. A range includes B when it falls on the grid within a millionth of a
/// step. Throws InputError naming `option` for a malformed value, a step <= 0, B < A, a list that
/// does not increase strictly, a negative value or more points than `limit` (counted before any
/// point is made).
[[nodiscard]] std::vector<double>
parse_grid(std::string_view option, std::string_view text, const GridLimit& limit);
/// The same for a grid whose values may be negative (offsets, angles).
[[nodiscard]] std::vector<double>
parse_signed_grid(std::string_view option, std::string_view text, const GridLimit& limit);

} // namespace hawser::io
