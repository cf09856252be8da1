#include "hawser/io/numerical_spectrum.hpp"

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/io/item_splitter.hpp"
#include "hawser/io/text.hpp"

namespace hawser::io {

namespace {

/// Minimum number of frequency rows (NS-6).
constexpr std::size_t min_frequency_rows = 2;

bool is_comment_or_blank(std::string_view line) {
    for (const char c : line) {
        if (is_blank(c)) continue;
        return c == '\'';
    }
    return true;
}

std::string field_name(std::string_view what, std::size_t index) {
    return fmt::format("{} {}", what, index);
}

} // namespace

env::NumericalSpectrum read_numerical_spectrum(std::string_view text,
                                               const std::string& file_name) {
    env::NumericalSpectrum spectrum;
    spectrum.file = file_name;
    std::size_t columns = 0; // ND + 1, fixed by the direction row
    std::size_t offset = 0;
    std::size_t line_number = 0;
    std::size_t last_line = 0;
    std::size_t row = 0;
    while (offset < text.size()) {
        const std::size_t eol = text.find('\n', offset);
        const std::size_t end = eol == std::string_view::npos ? text.size() : eol;
        std::string_view line = text.substr(offset, end - offset);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        offset = eol == std::string_view::npos ? text.size() : eol + 1;
        ++line_number;
        if (is_comment_or_blank(line)) continue; // NS-1
        last_line = line_number;
        Record record = split_items(line, {file_name, line_number, 1});
        if (record.items.empty()) continue; // only a trailing comment after blanks
        if (columns == 0) {
            // NS-2: direction row; entry (1,1) is not used.
            record.label = "numerical spectrum, direction row";
            columns = record.size();
            if (columns < 2) {
                throw field_error(
                    record, 1, "direction 1", "is missing (at least one direction is required)");
            }
            for (std::size_t k = 1; k < columns; ++k) {
                const double degrees = read_real(record, k, field_name("direction", k));
                for (std::size_t j = 0; j + 1 < k; ++j) {
                    if (units::from_degrees(degrees) == spectrum.directions[j]) {
                        throw field_error(
                            record,
                            k,
                            field_name("direction", k),
                            fmt::format("repeats direction {} ({} deg)", j + 1, degrees));
                    }
                }
                spectrum.directions.push_back(units::from_degrees(degrees));
            }
            spectrum.density.assign(columns - 1, {});
            continue;
        }
        ++row;
        record.label = fmt::format("numerical spectrum, frequency row {}", row);
        if (record.size() > columns) {
            throw field_error(record,
                              columns,
                              field_name("density", columns),
                              fmt::format("is one item too many: the direction row has {} "
                                          "directions",
                                          columns - 1));
        }
        const double omega = read_real(record, 0, "frequency");
        if (omega < 0.0 || (!spectrum.omega.empty() && !(omega > spectrum.omega.back()))) {
            throw field_error(record,
                              0,
                              "frequency",
                              spectrum.omega.empty()
                                  ? fmt::format("must be >= 0 rad/s, found {}", omega)
                                  : fmt::format("must be larger than the previous row's {} "
                                                "rad/s, found {}",
                                                spectrum.omega.back(),
                                                omega));
        }
        spectrum.omega.push_back(omega);
        for (std::size_t k = 1; k < columns; ++k) {
            const double value = read_real(record, k, field_name("density", k));
            if (value < 0.0) {
                throw field_error(record,
                                  k,
                                  field_name("density", k),
                                  fmt::format("must be >= 0, found {}", value));
            }
            spectrum.density[k - 1].push_back(value);
        }
    }
    if (columns == 0) {
        throw InputError({file_name, std::max<std::size_t>(1, line_number), 0},
                         "numerical spectrum: the file has no direction row");
    }
    if (spectrum.omega.size() < min_frequency_rows) {
        throw InputError({file_name, last_line, 0},
                         fmt::format("numerical spectrum: {} frequency rows, at least {} are "
                                     "required",
                                     spectrum.omega.size(),
                                     min_frequency_rows));
    }
    return spectrum;
}

env::NumericalSpectrum read_numerical_spectrum_file(const std::filesystem::path& path) {
    const std::string content = read_text_file(path, "numerical spectrum file");
    return read_numerical_spectrum(content, path.string());
}

std::string write_numerical_spectrum(const env::NumericalSpectrum& spectrum) {
    env::validate(env::WaveSpectrum{spectrum});
    // The header as one literal: appending its lines one by one trips GCC 12's
    // -Wstringop-overflow false positive on std::string in builds with a precompiled header.
    std::string out = "' Numerical wave spectrum (hawser)\n"
                      "' First column except entry (1,1) is frequency (rad/s)\n"
                      "' First row except entry (1,1) is direction (degrees, going to)\n"
                      "' Entry (1,1) is not used; densities in m^2 s/rad\n"
                      "0.";
    for (const double direction : spectrum.directions) {
        out += ' ';
        out += format_real(direction, units::degree).readable;
    }
    out += "\n";
    for (std::size_t i = 0; i < spectrum.omega.size(); ++i) {
        out += format_real(spectrum.omega[i]).readable;
        for (const auto& column : spectrum.density) {
            out += ' ';
            out += format_real(column[i]).readable;
        }
        out += "\n";
    }
    return out;
}

} // namespace hawser::io
