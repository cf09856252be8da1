#pragma once
// Presentation of the environment (manual 3.4.2: the environment listing and LIST SPECTRA): a
// description of the sea state, the spectra tables with their moments, their CSV and JSON forms.
// Text in the manual's units (m, s, deg, m/s); CSV and JSON in SI (directions in rad). Nothing
// is printed here.
//
// Writers of `hawser spectrum`: spectrum_report (text), spectrum_csv, spectrum_json.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/env/sea_state.hpp"
#include "hawser/env/spectrum_summary.hpp"

namespace hawser::report {

/// The names of dialogue.md 8.11: "JONSWAP", "Pierson-Moskowitz, 1 parameter", ...
[[nodiscard]] std::string spectrum_name(const env::WaveSpectrum& spectrum);
/// "ISO 19901-1", "Davenport", "Harris" or "API".
[[nodiscard]] std::string gust_spectrum_name(const env::GustSpectrum& spectrum);

/// The block " * ENVIRONMENTAL CONDITIONS *" of dialogue.md 8.11: each part of the sea state
/// with its parameters and its going-to direction; "none" for absent parts.
[[nodiscard]] std::string environment_block(const env::SeaState& sea_state);

/// The blocks " * WAVE SPECTRUM *", " * SWELL SPECTRUM *" and " * WIND GUST SPECTRUM *" of the
/// parts present: moments, periods, the directional components, then the tabulated density.
[[nodiscard]] std::string spectrum_tables(const env::SpectrumSummary& summary);

/// The environment block of `sea_state`, a blank line, then the spectra tables of `summary`.
[[nodiscard]] std::string spectrum_report(const env::SeaState& sea_state,
                                          const env::SpectrumSummary& summary);

/// CSV: `omega_rad_s,S_waves_m2s_rad,S_swell_m2s_rad` (absent parts left out) with one row per
/// frequency; then, with wind, a blank line and `f_hz,S_wind_m2_s` rows. Numbers `%.9g`.
[[nodiscard]] std::string spectrum_csv(const env::SpectrumSummary& summary);

/// {"omega": [...], "waves": {"S": [...], "m0", "m1", "m2", "Tz", "Tm01", "Hm0", "Tp",
/// "directions" (going-to, rad), "weights"}, "swell": {...}, "f": [...], "wind": {"S": [...],
/// "U10", "speed", "reference_height", "variance"}}; SI, absent parts left out.
[[nodiscard]] nlohmann::json spectrum_json(const env::SpectrumSummary& summary);

} // namespace hawser::report
