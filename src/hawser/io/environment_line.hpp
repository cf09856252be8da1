#pragma once
// The keyword groups of the LTS environment file's new form (formats.md 8.2, dialogue.md 5.3):
//
//     T1 T2 T3 T4 T5  WA JO 10 11 / / / / 190 0  WI I 22 / 120  CU 0.3 180 0  SW 2 14 1 90
//
// Groups WA (waves), WI (wind), SW (swell), CU (current) in any order; each takes the items of
// the interactive dialogue in its order; '/' (or a missing trailing item) takes the default,
// which is the current value (LE-3); groups not given keep the current settings.
// Directions are going-to directions in degrees (formats.md 0); the model gets radians.
// User guide: docs/user/environment-line.md.

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/env/sea_state.hpp"
#include "hawser/io/tokenizer.hpp"

namespace hawser::io {

/// Ranges of the items, as the dialogue asks them (dialogue.md 5.3). The reader rejects values
/// outside them with an InputError naming the field.
namespace environment_limits {
inline constexpr double max_wave_height = 30.0;        ///< Hs, Hs1, Hs2 of waves and swell [m]
inline constexpr double min_period = 0.5;              ///< Tp, Tz when Hs > 0 [s]
inline constexpr double max_period = 40.0;             ///< [s]
inline constexpr double max_direction = 360.0;         ///< |direction| [deg]
inline constexpr double max_spreading_exponent = 30.0; ///< [-]
inline constexpr double min_beta = 0.1, max_beta = 5.0;
inline constexpr double min_gamma = 1.0, max_gamma = 20.0;
inline constexpr double min_sigma = 0.01, max_sigma = 1.0;
inline constexpr double min_lambda = 0.1, max_lambda = 20.0;
inline constexpr double max_wind_speed = 100.0;                         ///< [m/s]
inline constexpr double min_wind_height = 1.0, max_wind_height = 200.0; ///< [m]
inline constexpr double min_api_c = 0.01, max_api_c = 0.1;              ///< [-]
inline constexpr double max_current_speed = 10.0;                       ///< [m/s]
inline constexpr int max_current_levels = 20;
inline constexpr std::size_t identification_items = 5; ///< T1..T5
/// The writer keeps records within this width when it can (LE-1); the reader takes any length.
inline constexpr std::size_t record_width = 256;
} // namespace environment_limits

/// The group keywords, matched as unique prefixes of at least 2 letters (LE-2), and the codes.
inline constexpr std::array<std::string_view, 4> environment_keywords = {
    "WAVE", "WIND", "SWELL", "CURRENT"};
inline constexpr std::array<std::string_view, 7> wave_spectrum_codes = {
    "PM-1", "PM-2", "JO", "DPS", "OH", "NUM", "NONE"};

/// Which groups a record gave (LTS pick items such as "SWELL HS on ENVFIL" exist only then).
struct EnvironmentGroups {
    bool waves = false;
    bool wind = false;
    bool swell = false;
    bool current = false;
};

/// One record of the new form.
struct EnvironmentRecord {
    std::array<double, environment_limits::identification_items> identification{}; ///< T1..T5
    env::SeaState sea_state; ///< the current state with the record's groups applied
    EnvironmentGroups given; ///< the groups the record gave
};

/// How `WA NUM <file>` finds its table, and how messages name the record.
struct EnvironmentLineOptions {
    /// Loads the spectrum a `WA NUM` group names; `at` is where the name stands. When empty,
    /// read_numerical_spectrum_file(base_directory / file) is used.
    std::function<env::NumericalSpectrum(const std::string& file, const SourceLocation& at)>
        load_numerical_spectrum;
    std::filesystem::path base_directory;     ///< relative file names are taken from here
    std::string label = "environment record"; ///< "environment record 3" names the record
};

/// Reads the keyword groups in `text` and applies them to `current`. `at` is the file, line and
/// column of text[0]. Throws InputError (with the column and the field name) for an unknown
/// keyword or code, a bad number, a value outside its range or a group given twice. `given`
/// (optional) receives the groups found.
[[nodiscard]] env::SeaState read_environment_groups(std::string_view text,
                                                    const env::SeaState& current,
                                                    const SourceLocation& at,
                                                    const EnvironmentLineOptions& options = {},
                                                    EnvironmentGroups* given = nullptr);

/// Reads a whole record: T1..T5 (required numbers), then the groups.
[[nodiscard]] EnvironmentRecord read_environment_record(std::string_view line,
                                                        const env::SeaState& current,
                                                        const SourceLocation& at,
                                                        const EnvironmentLineOptions& options = {});

/// Writes every group of `sea_state`, with every item given (no '/'), so that reading the text
/// back onto any current state gives `sea_state` again (WA NONE, SW 0 and WI I 0 for absent
/// parts). What the syntax cannot say keeps its current value on reading: the number of
/// spreading directions and the Torsethaugen variant and normalisation. A numerical spectrum is
/// written as its file name (InputError at "NumericalSpectrum::file" when it has none; a swell
/// given as the wave spectrum: at "Waves::spectrum"). A record longer than
/// environment_limits::record_width even in the compact number forms gives a warning.
[[nodiscard]] std::string write_environment_groups(const env::SeaState& sea_state,
                                                   std::vector<Diagnostic>* warnings = nullptr);
/// T1..T5 followed by the groups.
[[nodiscard]] std::string write_environment_record(
    const std::array<double, environment_limits::identification_items>& identification,
    const env::SeaState& sea_state,
    std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
