#pragma once
// The numerical wave spectrum file (formats.md 5, manual 2.2.1.7): reader and writer. Row 1
// holds the directions [deg, going to] after an unused entry; every further row a frequency
// [rad/s] and one density [m^2 s/rad] per direction. The column table is in
// docs/user/environment-line.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/env/spectrum.hpp"
#include "hawser/io/tokenizer.hpp"

namespace hawser::io {

/// Reads the text of a numerical spectrum file. `file_name` is used in messages and stored in
/// the result's `file`. Throws InputError (file, line, column, field) for a malformed table:
/// rows of different lengths, fewer than 2 frequency rows, frequencies not >= 0 and strictly
/// increasing, negative densities, repeated directions (NS-1 .. NS-7). Lines may be longer than
/// 80 columns (NS-6).
[[nodiscard]] env::NumericalSpectrum read_numerical_spectrum(std::string_view text,
                                                             const std::string& file_name);
/// Reads a numerical spectrum file; throws InputError when it cannot be opened.
[[nodiscard]] env::NumericalSpectrum
read_numerical_spectrum_file(const std::filesystem::path& path);

/// The file text: comment lines, the direction row, one row per frequency. Numbers are written
/// so that reading them back gives the same doubles. Throws InputError at the member
/// ("NumericalSpectrum::omega", ...) for a table that env::validate rejects.
[[nodiscard]] std::string write_numerical_spectrum(const env::NumericalSpectrum& spectrum);

} // namespace hawser::io
